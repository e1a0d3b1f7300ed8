"""χ² goodness-of-fit of a 2D warp against its density (test helper).

Directions are histogrammed in (φ, cos θ), in which the solid-angle measure is uniform
(dω = dφ d cos θ), optionally in a rotated frame and over a band of cos θ; planar warps
directly in their bounding box. Expected counts come from integrating the density over
each cell on a finer grid of sub-cell points.

A sampler may fail (a direction with pdf 0, given here as a row of NaNs): failed samples
count in the total N but fall in no cell, so the density they are compared with may
integrate to less than 1.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, PCG32
from gptrace.validation.stats import chi2_test


def uniform_2d(n: int, seed: int = 1) -> Array2f:
    rng = PCG32(n, seed)
    return Array2f(rng.next_float32(), rng.next_float32())


def histograms(points: np.ndarray, pdf_grid, bounds, res, sub: int = 12, total=None,
               refine: int = 4):
    """(observed, expected) counts on a ``res`` grid over ``bounds`` of ``points`` (M, 2),
    ``total`` (default M) samples having been drawn; ``pdf_grid(X, Y)`` is the density on
    arrays of cell coordinates.

    Each cell's density is integrated on ``sub`` x ``sub`` points; cells across an edge
    of the density's support (zero at some of their points and not at others), and empty
    looking cells that hold samples, again on ``refine`` times as many points per axis:
    a support edge that only grazes a cell would otherwise leave it no expectation."""
    (x0, x1), (y0, y1) = bounds
    H, _, _ = np.histogram2d(points[:, 0], points[:, 1], bins=res, range=bounds)
    n = len(points) if total is None else total

    def integrate(i, j, k):
        """The mean density over cells (i, j) on k x k off-centre points (so that none
        falls exactly on a domain edge like x + y = 1)."""
        f = (np.arange(k) + 1 / 3) / k
        X = x0 + (i[:, None, None] + f[None, :, None]) * (x1 - x0) / res[0]
        Y = y0 + (j[:, None, None] + f[None, None, :]) * (y1 - y0) / res[1]
        X, Y = np.broadcast_arrays(X, Y)
        return pdf_grid(X, Y)

    i, j = np.meshgrid(np.arange(res[0]), np.arange(res[1]), indexing="ij")
    i, j = i.ravel(), j.ravel()
    dens = integrate(i, j, sub)
    mean = dens.mean(axis=(1, 2))
    zero, nonzero = (dens == 0).any(axis=(1, 2)), (dens != 0).any(axis=(1, 2))
    edge = (zero & nonzero) | (~nonzero & (H.ravel() > 0))
    if refine > 1 and edge.any():
        mean[edge] = integrate(i[edge], j[edge], sub * refine).mean(axis=(1, 2))
    cell = (x1 - x0) * (y1 - y0) / (res[0] * res[1])
    return H, (mean * cell * n).reshape(res)


def direction_histograms(d: np.ndarray, pdf, res=(24, 12), frame=None, cos_range=(-1.0, 1.0),
                         sub: int = 12):
    """(observed, expected, outside) for unit directions ``d`` (N, 3) against
    ``pdf(Array3f) -> Float`` (solid angle).

    ``frame`` (3x3, its rows the local x, y, z axes) is the frame the directions are
    histogrammed in (default: the world frame); ``cos_range`` the band of local cos θ the
    grid covers. ``outside`` counts the samples that fell outside that band."""
    R = np.eye(3) if frame is None else np.asarray(frame, np.float64)
    ok = np.all(np.isfinite(d), axis=1)
    local = np.asarray(d, np.float64)[ok] @ R.T
    pts = np.stack([np.arctan2(local[:, 1], local[:, 0]), np.clip(local[:, 2], -1, 1)], axis=1)
    lo, hi = cos_range
    outside = int(np.sum((pts[:, 1] < lo) | (pts[:, 1] > hi)))

    def grid(phi, cos_t):
        sin_t = np.sqrt(np.maximum(1 - cos_t ** 2, 0))
        v = np.stack([np.cos(phi) * sin_t, np.sin(phi) * sin_t, cos_t], axis=-1).reshape(-1, 3)
        w = v @ R  # local to world
        return np.asarray(pdf(Array3f(*w.T))).reshape(phi.shape)

    H, E = histograms(pts, grid, ((-np.pi, np.pi), (lo, hi)), res, sub, total=len(d))
    return H, E, outside


def chi2_direction_points(d: np.ndarray, pdf, res=(24, 12), frame=None,
                          cos_range=(-1.0, 1.0)) -> float:
    """p-value of sampled unit directions ``d`` (N, 3; NaN rows: failed samples) against
    ``pdf(Array3f) -> Float``; 0 if any sample falls outside the histogrammed band."""
    H, E, outside = direction_histograms(d, pdf, res, frame, cos_range)
    return 0.0 if outside else chi2_test(H, E)[2]


def chi2_directions(sample, pdf, n: int = 200_000, res=(24, 12), seed: int = 1):
    """p-value of ``sample(u) -> Array3f`` against ``pdf(Array3f) -> Float`` (solid angle)."""
    w = sample(uniform_2d(n, seed))
    d = np.stack([np.asarray(c) for c in (w.x, w.y, w.z)], axis=1)
    return chi2_direction_points(d, pdf, res)


def chi2_planar(sample, pdf, bounds, n: int = 200_000, res=(20, 20), seed: int = 1):
    """p-value of a planar ``sample(u) -> Array2f`` against ``pdf(Array2f) -> Float``."""
    p = sample(uniform_2d(n, seed))
    pts = np.stack([np.asarray(p.x), np.asarray(p.y)], axis=1)

    def grid(x, y):
        return np.asarray(pdf(Array2f(np.ravel(x), np.ravel(y)))).reshape(x.shape)

    return chi2_test(*histograms(pts, grid, bounds, res))[2]
