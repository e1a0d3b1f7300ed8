"""Ray–triangle intersection: Möller & Trumbore, "Fast, Minimum Storage Ray/Triangle
Intersection", JGT 2(1), 1997, written with the triangle's stored normal n = e1 × e2.

A hit needs ``0 < t < t_max`` and barycentrics inside the triangle, the inside test
widened by ``BARY_EPS`` (relative to the triangle), so that a ray through an edge or a
vertex shared by several triangles hits at least one of them: closed meshes do not leak.
NaN (a ray parallel to the plane) compares false everywhere and so never hits.
"""
from __future__ import annotations

from ..backend import Array3f, Bool, Float, dr

BARY_EPS = 1e-6


def intersect_triangle(p0: Array3f, e1: Array3f, e2: Array3f, n: Array3f, o: Array3f,
                       d: Array3f, t_max: Float, active: Bool):
    """(hit, t, u, v) of the ray ``o + t d`` against the triangle (p0, p0 + e1, p0 + e2);
    the hit point is ``(1 - u - v) p0 + u p1 + v p2``."""
    s = o - p0
    sd = dr.cross(s, d)
    det = -dr.dot(d, n)
    inv_det = dr.rcp(det)
    u = dr.dot(e2, sd) * inv_det
    v = -dr.dot(e1, sd) * inv_det
    t = dr.dot(s, n) * inv_det
    hit = (active & (det != 0.0) & (u >= -BARY_EPS) & (v >= -BARY_EPS)
           & (u + v <= 1.0 + BARY_EPS) & (t > 0.0) & (t < t_max))
    return hit, t, u, v
