"""Directional albedos of a rough dielectric interface, as ``roughplastic`` precomputes them.

For light arriving from ``wi`` at an interface of relative index ``eta`` whose normals
follow a microfacet distribution (``materials/microfacet.py``), Mitsuba's
``eval_reflectance`` and ``eval_transmittance`` (``include/mitsuba/render/microfacet.h``)
integrate over the visible normals ``m`` (Heitz and d'Eon 2014):

- reflectance ``R(wi) = E_m[F(wi·m) G1(wo, m)]``, ``wo = reflect(wi, m)``, 0 where ``wi``
  or ``wo`` lies below the macro-surface;
- transmittance ``T(wi) = E_m[(1 − F(wi·m)) G1(wo, m)]``, ``wo = refract(wi, m)``, 0 where
  ``wo`` stays on ``wi``'s side.

The expectation is a tensor-product Gauss–Legendre rule on the square of uniform numbers
that visible-normal sampling maps to ``m``: 32 x 32 nodes for ``eta > 1``, 128 x 128
otherwise (total internal reflection makes the integrand less smooth). The integrand is
evaluated in float32, like Mitsuba's, and summed in float64.

From these, :func:`rough_interface` builds what ``roughplastic`` needs (Mitsuba's
``RoughPlastic::parameters_changed``): the transmittance at ``μ = cos θ`` on 64 equally
spaced ``μ`` in [0, 1] (``μ >= 1e-6``), and the internal reflectance
``R_int = 2 mean_μ[R(μ; 1/eta) μ]``, the cosine-weighted hemispherical average of the
reflectance seen from inside.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from gptrace.backend import Array2f, Array3f, Float, UInt32, device_array, dr

from .fresnel import fresnel, reflect, refract
from .microfacet import MicrofacetDistribution

#: Entries of the transmittance table (Mitsuba's ``MI_ROUGH_TRANSMITTANCE_RES``).
TABLE_SIZE = 64


def _quadrature(eta: float) -> tuple[np.ndarray, np.ndarray]:
    """(nodes (K, 2) in [0, 1]², weights (K,) summing to 1) of the tensor-product rule."""
    nodes, weights = np.polynomial.legendre.leggauss(32 if eta > 1 else 128)
    nx, ny = np.meshgrid(nodes, nodes, indexing="ij")
    wx, wy = np.meshgrid(weights, weights, indexing="ij")
    u = np.stack([nx.ravel(), ny.ravel()], axis=1) * 0.5 + 0.5
    return u, (wx * wy).ravel() * 0.25


def _integrate(kind: str, alpha: float, mu: np.ndarray, eta: float, transmit: bool):
    """Reflectance (``transmit`` False) or transmittance at incident cosines ``mu``."""
    u, w = _quadrature(eta)
    n, k = len(mu), len(u)
    # Lane i: cosine i // k at node i % k, gathered on the device (n k is up to 10⁶).
    lane = dr.arange(UInt32, n * k)
    cos_i = dr.gather(Float, device_array(Float, mu), lane // k)
    node = dr.gather(Array2f, device_array(Float, np.ravel(u)), lane % k)
    wi = Array3f(dr.sqrt(1.0 - cos_i * cos_i), 0.0, cos_i)
    # Opaque roughness and index: the kernel is compiled once, not once per material.
    distr = MicrofacetDistribution(kind, dr.opaque(Float, alpha), sample_visible=True)
    m, _ = distr.sample(wi, node)
    f, cos_t, _, eta_ti = fresnel(dr.dot(wi, m), dr.opaque(Float, eta))
    if transmit:
        wo = refract(wi, cos_t, eta_ti, m)
        value = dr.select(wo.z * wi.z >= 0, 0.0, distr.smith_g1(wo, m) * (1.0 - f))
    else:
        wo = reflect(wi, m)
        value = dr.select((wo.z <= 0) | (wi.z <= 0), 0.0, distr.smith_g1(wo, m) * f)
    return np.asarray(value, np.float64).reshape(n, k) @ w


def eval_reflectance(kind: str, alpha: float, mu, eta: float) -> np.ndarray:
    """``R(wi)`` for ``wi`` at incident cosines ``mu`` (see the module docstring)."""
    return _integrate(kind, alpha, np.atleast_1d(np.asarray(mu, np.float64)), eta, False)


def eval_transmittance(kind: str, alpha: float, mu, eta: float) -> np.ndarray:
    """``T(wi)`` for ``wi`` at incident cosines ``mu`` (see the module docstring)."""
    return _integrate(kind, alpha, np.atleast_1d(np.asarray(mu, np.float64)), eta, True)


def table_cosines() -> np.ndarray:
    """The ``μ`` of the transmittance table's entries."""
    return np.maximum(1e-6, np.linspace(0.0, 1.0, TABLE_SIZE))


@lru_cache(maxsize=None)
def rough_interface(kind: str, alpha: float, eta: float) -> tuple[np.ndarray, float]:
    """(transmittance table (64,), internal reflectance ``R_int``) of a rough interface,
    computed once per (distribution, roughness, index). The roughness is clamped to
    1e-4 like every microfacet distribution's."""
    mu = table_cosines()
    table = eval_transmittance(kind, alpha, mu, eta)
    r_int = 2.0 * float(np.mean(eval_reflectance(kind, alpha, mu, 1.0 / eta) * np.float32(mu)))
    table.flags.writeable = False  # shared by every caller of the cache
    return table, r_int
