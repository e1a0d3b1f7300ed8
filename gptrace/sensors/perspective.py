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

from gptrace import registry
from gptrace.backend import Array2f, Array3f, dr
from gptrace.core.ray import Ray
from gptrace.plugin import Plugin
from gptrace.registry import register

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


@register("sensor", "perspective")
class PerspectiveCamera(Plugin):
    """The camera, its film and its sampler (nested in the sensor, as in Mitsuba)."""

    def __init__(self, props):
        film = sampler = None
        self.medium = None  # the medium the camera sits in: its dict entry, for the loader
        for key, child in props.children():
            kind = registry.kind_of(child.get("type"))
            if kind == "film":
                film = props.ctx.build(child, "film", key)
            elif kind == "sampler":
                sampler = props.ctx.build(child, "sampler", key)
            elif kind == "medium":
                self.medium = (key, child)
            else:
                raise props.error(f"unexpected nested plugin '{child.get('type')}'")
        self.film = film or props.ctx.build({"type": "hdrfilm"}, "film", "film")
        self.sampler = sampler or props.ctx.build({"type": "independent"}, "sampler", "sampler")
        self.sampler.set_film_size(*self.film.size)
        if props.has("fov") and props.has("focal_length"):
            raise props.error("give either 'fov' or 'focal_length', not both")
        axis = props.string("fov_axis", "x").lower()
        if axis not in FOV_AXES:
            raise props.error(f"fov_axis '{axis}' is not one of {', '.join(FOV_AXES)}")
        if props.has("fov"):
            fov = props.float("fov")
        else:
            # Mitsuba: a focal length (default 50mm) on a 36 x 24 mm frame gives a
            # diagonal field of view.
            fl = str(props.raw("focal_length", "50mm")).strip()
            try:
                f_mm = float(fl[:-2] if fl.endswith("mm") else fl)
            except ValueError:
                raise props.error(f"focal_length {fl!r} is not a length like '50mm'") from None
            fov = float(np.degrees(2 * np.arctan(np.hypot(36.0, 24.0) / (2 * f_mm))))
            axis = "diagonal"
        if not 0 < fov < 180:
            raise props.error(f"fov must lie in (0, 180) degrees (got {fov})")
        near, far = props.float("near_clip", 0.01), props.float("far_clip", 10000.0)
        props.raw("focus_distance")  # a pinhole has no focus: read and, as in Mitsuba, unused
        for name in ("principal_point_offset_x", "principal_point_offset_y",
                     "shutter_open", "shutter_close"):
            if props.has(name) and props.float(name) != 0:
                raise props.error(f"'{name}' other than 0 is not supported")
        m = props.transform("to_world")
        scale = np.linalg.norm(m[:3, :3], axis=0)
        if not np.allclose(scale, 1.0, atol=1e-4):
            raise props.error(f"to_world must not scale (column norms {scale})")
        if not 0 < near < far:
            raise props.error(f"need 0 < near_clip < far_clip (got {near}, {far})")
        self.to_world = m
        self.width, self.height = self.film.width, self.film.height
        self.fov_x = x_fov(fov, axis, self.width, self.height)
        self.near_clip, self.far_clip = near, far
        self.tan_half = math.tan(math.radians(self.fov_x) / 2)
        self.aspect = self.width / self.height

    def set_film_size(self, width: int, height: int) -> None:
        """Give the film (and the sampler) ``width`` x ``height`` pixels, keeping the
        horizontal field of view ``fov_x``, the transform and the clip planes, as a
        Mitsuba ``perspective`` with ``x_fov`` and a film of that size would: the vertical
        extent follows the new aspect ratio."""
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            raise ValueError(f"film size must be at least 1x1 (got {width}x{height})")
        self.film.width, self.film.height = width, height
        self.sampler.set_film_size(width, height)
        self.width, self.height = width, height
        self.aspect = width / height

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
