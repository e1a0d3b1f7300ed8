"""Rays and the offsets that keep spawned rays off their own surface.

A ray is ``o + t d`` for ``0 < t < maxt``, with ``d`` unit length. Spawned rays start at
a point pushed off the surface along the geometric normal (Mitsuba's ``offset_p``), by
``(1 + max|p_i|) * RAY_EPSILON`` — a bound on the absolute rounding error of a hit point
of that magnitude — so that the new ray cannot re-hit the surface it leaves, whatever its
direction; ``t`` is not clamped.

A ray also carries what its path evaluates spectra and time-dependent emitters with, as
Mitsuba's ``Ray3f`` does: its ``time`` (drawn by the sensor within the shutter's
interval, 0 by default) and its ``wavelengths`` (the variant's ``Wavelength``,
:mod:`gptrace.core.variant`: four wavelengths in the spectral variant, none in RGB).
Rays spawned from an interaction inherit both.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..backend import Array3f, Float, dr
from . import variant

RAY_EPSILON = 1500.0 * 2.0 ** -24  # Mitsuba's math::RayEpsilon for float32
SHADOW_EPSILON = 10.0 * RAY_EPSILON
LARGEST = float(dr.largest(Float))


@variant.carries_wavelengths
@dataclass
class Ray:
    o: Array3f = field(default_factory=Array3f)
    d: Array3f = field(default_factory=Array3f)
    maxt: Float = field(default_factory=Float)
    time: Float = field(default_factory=lambda: Float(0.0))
    wavelengths: object = field(default_factory=variant.no_wavelengths)
    DRJIT_STRUCT = {"o": Array3f, "d": Array3f, "maxt": Float, "time": Float,
                    "wavelengths": None}   # the variant's Wavelength

    def __call__(self, t: Float) -> Array3f:
        return dr.fma(self.d, t, self.o)


def offset_p(p: Array3f, n: Array3f, d: Array3f) -> Array3f:
    """``p`` moved off its surface (geometric normal ``n``) to the side ``d`` points to."""
    mag = (1.0 + dr.max(dr.abs(p))) * RAY_EPSILON
    return dr.fma(n, dr.copysign(mag, dr.dot(n, d)), p)


def spawn_ray(p: Array3f, n: Array3f, d: Array3f, time=None, wavelengths=None) -> Ray:
    """The ray from a surface point along ``d``; it carries ``time`` and ``wavelengths``
    (the defaults where None)."""
    return _carrying(Ray(offset_p(p, n, d), Array3f(d), Float(LARGEST)), time, wavelengths)


def spawn_ray_to(p: Array3f, n: Array3f, target: Array3f, time=None,
                 wavelengths=None) -> Ray:
    """Shadow ray from a surface point to ``target``, stopping just short of it."""
    o = offset_p(p, n, target - p)
    d = target - o
    dist = dr.norm(d)
    return _carrying(Ray(o, d / dist, dist * (1.0 - SHADOW_EPSILON)), time, wavelengths)


def _carrying(ray: Ray, time, wavelengths) -> Ray:
    if time is not None:
        ray.time = time
    if wavelengths is not None:
        ray.wavelengths = wavelengths
    return ray
