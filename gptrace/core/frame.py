"""Orthonormal frames and local shading coordinates.

Convention (stated once, used by every BSDF): a shading frame has its normal along local
+z; directions are unit vectors pointing *away* from the surface (``wi`` towards the
previous path vertex, ``wo`` towards the next), so ``cos_theta(w) = w.z`` and a
direction is on the front side when ``w.z > 0``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..backend import Array3f, dr


def coordinate_system(n: Array3f) -> tuple[Array3f, Array3f]:
    """Two unit tangents (s, t) with (s, t, n) right-handed and orthonormal.

    Branchless construction of Duff et al., "Building an Orthonormal Basis, Revisited",
    JCGT 6(1), 2017 (the same one Mitsuba uses).
    """
    sign = dr.copysign(1.0, n.z)
    a = -dr.rcp(sign + n.z)
    b = n.x * n.y * a
    s = Array3f(dr.fma(n.x * n.x, sign * a, 1.0), sign * b, -sign * n.x)
    t = Array3f(b, dr.fma(n.y * n.y, a, sign), -n.y)
    return s, t


@dataclass
class Frame:
    """An orthonormal frame (s, t, n)."""

    s: Array3f = field(default_factory=Array3f)
    t: Array3f = field(default_factory=Array3f)
    n: Array3f = field(default_factory=Array3f)
    DRJIT_STRUCT = {"s": Array3f, "t": Array3f, "n": Array3f}

    @staticmethod
    def from_normal(n: Array3f) -> "Frame":
        s, t = coordinate_system(n)
        return Frame(s, t, n)

    def to_local(self, v: Array3f) -> Array3f:
        return Array3f(dr.dot(v, self.s), dr.dot(v, self.t), dr.dot(v, self.n))

    def to_world(self, v: Array3f) -> Array3f:
        return self.s * v.x + self.t * v.y + self.n * v.z

