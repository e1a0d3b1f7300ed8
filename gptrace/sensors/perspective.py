"""The ``perspective`` pinhole camera, with Mitsuba's conventions.

Camera frame as in :mod:`gptrace.sensors.projective`. A film position ``(u, v)`` in
[0, 1]², ``u`` rightwards and ``v`` downwards (row 0 is the top row, the pixel origin is
the top-left corner), maps to the local direction
``((1 - 2u) tan(fov_x/2), (1 - 2v) tan(fov_x/2) / aspect, 1)``. Every field of view is
converted to the horizontal one, ``fov_x``; a film of another size keeps it. Ray origins
sit on the near plane.

For a light tracer, :meth:`PerspectiveCamera.sample_direction` connects a point to the
pinhole (:meth:`ProjectiveCamera.connect`).
"""
from __future__ import annotations

from gptrace.backend import Array2f, Array3f, dr
from gptrace.core.ray import Ray
from gptrace.registry import register

from .projective import ProjectiveCamera


@register("sensor", "perspective")
class PerspectiveCamera(ProjectiveCamera):
    """The pinhole camera, its film and its sampler."""

    def __init__(self, props):
        super().__init__(props)
        for name in ("principal_point_offset_x", "principal_point_offset_y"):
            if props.has(name) and props.float(name) != 0:
                raise props.error(f"'{name}' other than 0 is not supported")
        self.perspective(props)

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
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

    def sample_direction(self, p: Array3f, u: Array2f | None = None, active=True):
        """(DirectionSample from ``p`` to the pinhole (pdf 1 where it sees ``p``, else 0),
        the image position of ``p`` in pixels of the crop window, We / dist²); ``u``,
        the aperture sample of other cameras, is not used."""
        return self.connect(p, Array3f(0.0), None, active)
