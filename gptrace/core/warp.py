"""Warps from the unit square to sampling domains, each with the density it produces.

Every ``square_to_X(u)`` has a matching ``square_to_X_pdf(...)``: the density of its
output with respect to the domain's natural measure (area for planar domains, solid
angle for directions). The tests check each pair with a chi-square test.
"""
from __future__ import annotations

from ..backend import Array2f, Array3f, Float, dr

INV_PI = 1.0 / dr.pi
INV_FOUR_PI = 1.0 / (4.0 * dr.pi)


def square_to_uniform_disk_concentric(u: Array2f) -> Array2f:
    """Shirley & Chiu's concentric map ("A Low Distortion Map Between Disk and Square",
    JGT 2(3), 1997), in the branch-free form of Mitsuba's ``warp.h``."""
    x = dr.fma(2.0, u.x, -1.0)
    y = dr.fma(2.0, u.y, -1.0)
    is_zero = (x == 0) & (y == 0)
    quadrant_1_or_3 = dr.abs(x) < dr.abs(y)
    r = dr.select(quadrant_1_or_3, y, x)
    rp = dr.select(quadrant_1_or_3, x, y)
    phi = 0.25 * dr.pi * rp / r
    phi = dr.select(quadrant_1_or_3, 0.5 * dr.pi - phi, phi)
    phi = dr.select(is_zero, 0.0, phi)
    s, c = dr.sincos(phi)
    return Array2f(r * c, r * s)


def square_to_uniform_disk_concentric_pdf(p: Array2f) -> Float:
    return dr.select(dr.squared_norm(p) <= 1.0, INV_PI, 0.0)


def square_to_cosine_hemisphere(u: Array2f) -> Array3f:
    """Malley's method: project a uniform disk sample up to the hemisphere; pdf cos/π."""
    p = square_to_uniform_disk_concentric(u)
    z = dr.safe_sqrt(1.0 - dr.squared_norm(p))
    return Array3f(p.x, p.y, z)


def square_to_cosine_hemisphere_pdf(w: Array3f) -> Float:
    return dr.select(w.z > 0, w.z * INV_PI, 0.0)


def square_to_uniform_sphere(u: Array2f) -> Array3f:
    """Archimedes' hat-box theorem: z uniform in [-1, 1]; pdf 1/(4π)."""
    z = dr.fma(-2.0, u.y, 1.0)
    r = dr.safe_sqrt(1.0 - z * z)
    s, c = dr.sincos(2.0 * dr.pi * u.x)
    return Array3f(r * c, r * s, z)


def square_to_uniform_sphere_pdf(w: Array3f) -> Float:
    return dr.full(Float, INV_FOUR_PI, dr.width(w))


def square_to_uniform_cone(u: Array2f, cos_cutoff) -> Array3f:
    """Uniform directions within angle acos(cos_cutoff) of +z; pdf 1/(2π(1-cos_cutoff)).

    Mitsuba's mapping (``warp::square_to_uniform_cone``): the concentric disk point p,
    lifted to cos θ = 1 - |p|² (1 - cos_cutoff) along its own azimuth."""
    one_minus = 1.0 - cos_cutoff
    p = square_to_uniform_disk_concentric(u)
    pn = dr.squared_norm(p)
    xy_scale = dr.safe_sqrt(one_minus * (2.0 - pn * one_minus))
    return Array3f(p.x * xy_scale, p.y * xy_scale, dr.fma(-pn, one_minus, 1.0))


def square_to_uniform_cone_pdf(w: Array3f, cos_cutoff) -> Float:
    return dr.select(w.z >= cos_cutoff, dr.rcp(2.0 * dr.pi * (1.0 - cos_cutoff)), 0.0)


def square_to_uniform_triangle(u: Array2f) -> Array2f:
    """Barycentrics (b1, b2) uniform over the triangle; pdf 2 w.r.t. barycentric area.

    Square-root parameterisation (Osada et al. 2002): b1 = 1 - sqrt(1-u.x)."""
    t = dr.safe_sqrt(1.0 - u.x)
    return Array2f(1.0 - t, t * u.y)


def square_to_uniform_triangle_pdf(b: Array2f) -> Float:
    inside = (b.x >= 0) & (b.y >= 0) & (b.x + b.y <= 1)
    return dr.select(inside, 2.0, 0.0)
