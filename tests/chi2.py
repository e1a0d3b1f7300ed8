"""χ² goodness-of-fit of a 2D warp against its density (test helper).

Directions are histogrammed in (φ, cos θ), in which the solid-angle measure is uniform
(dω = dφ d cos θ); planar warps directly in their bounding box. Expected counts come from
integrating the density over each cell on a finer midpoint grid.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, PCG32
from gptrace.validation.stats import chi2_test


def uniform_2d(n: int, seed: int = 1) -> Array2f:
    rng = PCG32(n, seed)
    return Array2f(rng.next_float32(), rng.next_float32())


def _run(points: np.ndarray, pdf_grid, bounds, res, sub: int = 12):
    (x0, x1), (y0, y1) = bounds
    H, _, _ = np.histogram2d(points[:, 0], points[:, 1], bins=res, range=bounds)
    # Sub-cell points off-centre, so none falls exactly on a domain edge like x + y = 1.
    fx = x0 + (np.arange(res[0] * sub) + 1 / 3) * (x1 - x0) / (res[0] * sub)
    fy = y0 + (np.arange(res[1] * sub) + 1 / 3) * (y1 - y0) / (res[1] * sub)
    X, Y = np.meshgrid(fx, fy, indexing="ij")
    dens = pdf_grid(X, Y) * ((x1 - x0) * (y1 - y0) / (res[0] * res[1] * sub * sub))
    expected = dens.reshape(res[0], sub, res[1], sub).sum(axis=(1, 3)) * len(points)
    return chi2_test(H, expected)


def chi2_directions(sample, pdf, n: int = 200_000, res=(24, 12), seed: int = 1):
    """p-value of ``sample(u) -> Array3f`` against ``pdf(Array3f) -> Float`` (solid angle)."""
    w = sample(uniform_2d(n, seed))
    d = np.stack([np.asarray(c) for c in (w.x, w.y, w.z)], axis=1)
    pts = np.stack([np.arctan2(d[:, 1], d[:, 0]), np.clip(d[:, 2], -1, 1)], axis=1)

    def grid(phi, cos_t):
        sin_t = np.sqrt(np.maximum(1 - cos_t ** 2, 0))
        v = Array3f(np.ravel(np.cos(phi) * sin_t), np.ravel(np.sin(phi) * sin_t), np.ravel(cos_t))
        return np.asarray(pdf(v)).reshape(phi.shape)

    return _run(pts, grid, ((-np.pi, np.pi), (-1.0, 1.0)), res)[2]


def chi2_planar(sample, pdf, bounds, n: int = 200_000, res=(20, 20), seed: int = 1):
    """p-value of a planar ``sample(u) -> Array2f`` against ``pdf(Array2f) -> Float``."""
    p = sample(uniform_2d(n, seed))
    pts = np.stack([np.asarray(p.x), np.asarray(p.y)], axis=1)

    def grid(x, y):
        return np.asarray(pdf(Array2f(np.ravel(x), np.ravel(y)))).reshape(x.shape)

    return _run(pts, grid, bounds, res)[2]
