"""Rays and the offsets that keep spawned rays off their own surface.

A ray is ``o + t d`` for ``0 < t < maxt``, with ``d`` unit length. Spawned rays start at
a point pushed off the surface along the geometric normal (Mitsuba's ``offset_p``), by
``(1 + max|p_i|) * RAY_EPSILON`` — a bound on the absolute rounding error of a hit point
of that magnitude — so that the new ray cannot re-hit the surface it leaves, whatever its
direction; ``t`` is not clamped.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..backend import Array3f, Float, dr

RAY_EPSILON = 1500.0 * 2.0 ** -24  # Mitsuba's math::RayEpsilon for float32
SHADOW_EPSILON = 10.0 * RAY_EPSILON
LARGEST = float(dr.largest(Float))


@dataclass
class Ray:
    o: Array3f = field(default_factory=Array3f)
    d: Array3f = field(default_factory=Array3f)
    maxt: Float = field(default_factory=Float)
    DRJIT_STRUCT = {"o": Array3f, "d": Array3f, "maxt": Float}

    def __call__(self, t: Float) -> Array3f:
        return dr.fma(self.d, t, self.o)


def offset_p(p: Array3f, n: Array3f, d: Array3f) -> Array3f:
    """``p`` moved off its surface (geometric normal ``n``) to the side ``d`` points to."""
    mag = (1.0 + dr.max(dr.abs(p))) * RAY_EPSILON
    return dr.fma(n, dr.copysign(mag, dr.dot(n, d)), p)


def spawn_ray(p: Array3f, n: Array3f, d: Array3f) -> Ray:
    return Ray(offset_p(p, n, d), Array3f(d), Float(LARGEST))


def spawn_ray_to(p: Array3f, n: Array3f, target: Array3f) -> Ray:
    """Shadow ray from a surface point to ``target``, stopping just short of it."""
    o = offset_p(p, n, target - p)
    d = target - o
    dist = dr.norm(d)
    return Ray(o, d / dist, dist * (1.0 - SHADOW_EPSILON))
