"""The ``perspective`` pinhole camera, with Mitsuba's conventions.

Camera frame (from ``to_world``, usually a look-at): local +z is the viewing direction,
local +x is the image's *left* and local +y its top. A film position ``(u, v)`` in
[0, 1]², ``u`` rightwards and ``v`` downwards (row 0 is the top row, the pixel origin is
the top-left corner), maps to the local direction
``((1 - 2u) tan(fov_x/2), (1 - 2v) tan(fov_x/2) / aspect, 1)``. Every field of view is
converted to the horizontal one, ``fov_x``. Ray origins sit on the near plane, so
geometry closer than ``near_clip`` is invisible.
"""
from __future__ import annotations

import math

import numpy as np

from .backend import Array2f, Array3f, dr
from .ray import Ray

FOV_AXES = ("x", "y", "diagonal", "smaller", "larger")


def x_fov(fov_deg: float, axis: str, width: int, height: int) -> float:
    """Horizontal field of view in degrees for a ``fov`` given along ``axis``
    (Mitsuba's ``parse_fov``)."""
    aspect = width / height
    if axis == "smaller":
        axis = "y" if aspect > 1 else "x"
    elif axis == "larger":
        axis = "x" if aspect > 1 else "y"
    half = math.radians(fov_deg) / 2
    if axis == "x":
        return fov_deg
    if axis == "y":
        return math.degrees(2 * math.atan(math.tan(half) * aspect))
    if axis == "diagonal":
        diagonal = 2 * math.tan(half)
        width_ = diagonal / math.sqrt(1 + 1 / (aspect * aspect))
        return math.degrees(2 * math.atan(width_ / 2))
    raise ValueError(f"fov_axis {axis!r}: expected one of {', '.join(FOV_AXES)}")


class PerspectiveCamera:
    def __init__(self, to_world: np.ndarray, fov_x_deg: float, width: int, height: int,
                 near_clip: float = 0.01, far_clip: float = 10000.0):
        m = np.asarray(to_world, dtype=np.float64)
        scale = np.linalg.norm(m[:3, :3], axis=0)
        if not np.allclose(scale, 1.0, atol=1e-4):
            raise ValueError(f"perspective: to_world must not scale (column norms {scale})")
        if not 0 < near_clip < far_clip:
            raise ValueError(f"perspective: need 0 < near_clip < far_clip "
                             f"(got {near_clip}, {far_clip})")
        self.to_world = m
        self.fov_x = float(fov_x_deg)
        self.width, self.height = int(width), int(height)
        self.near_clip, self.far_clip = float(near_clip), float(far_clip)
        self.tan_half = math.tan(math.radians(self.fov_x) / 2)
        self.aspect = self.width / self.height

    def sample_ray(self, film_uv: Array2f) -> Ray:
        """The ray through film position ``film_uv`` in [0, 1]² (see the module docstring)."""
        m = self.to_world
        dx = (1.0 - 2.0 * film_uv.x) * self.tan_half
        dy = (1.0 - 2.0 * film_uv.y) * (self.tan_half / self.aspect)
        inv_len = dr.rsqrt(dx * dx + dy * dy + 1.0)
        local = Array3f(dx * inv_len, dy * inv_len, inv_len)
        d = Array3f(
            float(m[0, 0]) * local.x + float(m[0, 1]) * local.y + float(m[0, 2]) * local.z,
            float(m[1, 0]) * local.x + float(m[1, 1]) * local.y + float(m[1, 2]) * local.z,
            float(m[2, 0]) * local.x + float(m[2, 1]) * local.y + float(m[2, 2]) * local.z,
        )
        inv_z = dr.rcp(local.z)
        origin = Array3f(float(m[0, 3]), float(m[1, 3]), float(m[2, 3]))
        o = dr.fma(d, self.near_clip * inv_z, origin)
        return Ray(o, d, (self.far_clip - self.near_clip) * inv_z)
