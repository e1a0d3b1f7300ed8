"""The ``thinlens`` camera: a perspective camera whose rays leave a circular aperture and
meet on the focal plane, for depth of field (Mitsuba's ``thinlens``).

Camera frame and film mapping as in :mod:`gptrace.sensors.perspective`. The aperture is
the disk of radius ``aperture_radius`` around the camera's origin in its local z = 0
plane; the aperture sample ``(a, b)`` picks its point ``r · concentric_disk(a, b)``.
The ray goes from there to the point of the pinhole ray through ``film_uv`` that lies
at depth ``focus_distance`` (local z), which is therefore in focus; its origin is moved
along the ray to local depth ``near_clip``, and it ends at depth ``far_clip``.

``aperture_radius`` is required. As in Mitsuba, a radius of 0 becomes float32's
epsilon (with a warning); a negative radius, and a focus distance that is not positive,
are errors here (Mitsuba accepts them: the first mirrors the aperture, the second turns
the rays backwards).

For a light tracer, :meth:`ThinLensCamera.sample_direction` connects a point to a point
of the aperture drawn as ``sample_ray`` draws it (uniform, density 1 / (π r²))
(:meth:`~gptrace.sensors.projective.ProjectiveCamera.connect`), as Mitsuba's.
"""
from __future__ import annotations

import math
import warnings

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.ray import Ray
from gptrace.core.warp import square_to_uniform_disk_concentric
from gptrace.plugin import apply_rows, literal_rows
from gptrace.registry import register

from .projective import ProjectiveCamera

#: Mitsuba's dr::Epsilon<float>, the radius of a zero aperture.
FLOAT32_EPSILON = 2.0 ** -24


@register("sensor", "thinlens")
class ThinLensCamera(ProjectiveCamera):
    """The thin-lens camera, its film and its sampler."""

    needs_aperture_sample = True

    def __init__(self, props):
        super().__init__(props)
        self.perspective(props)
        radius = props.float("aperture_radius")
        if radius < 0:
            raise props.error(f"aperture_radius must not be negative (got {radius})")
        if radius == 0:
            warnings.warn(f"{props.where}: sensor 'thinlens': a zero aperture radius "
                          f"becomes {FLOAT32_EPSILON:g}, as in Mitsuba", stacklevel=2)
            radius = FLOAT32_EPSILON
        if not self.focus_distance > 0:
            raise props.error(f"focus_distance must be positive (got {self.focus_distance})")
        self.aperture_radius = radius

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        """The ray of film sample ``film_uv`` through aperture sample ``aperture_uv``
        (see the module docstring)."""
        # The in-focus point, local: the pinhole direction scaled to z = focus_distance.
        fd = self.focus_distance
        focus = Array3f((1.0 - 2.0 * film_uv.x) * (self.tan_half * fd),
                        (1.0 - 2.0 * film_uv.y) * (self.tan_half / self.aspect * fd), fd)
        lens = square_to_uniform_disk_concentric(aperture_uv) * self.aperture_radius
        local = dr.normalize(focus - Array3f(lens.x, lens.y, 0.0))
        rows = literal_rows(self.to_world)
        d = apply_rows(rows, local, 0.0)
        o = apply_rows(rows, Array3f(lens.x, lens.y, 0.0), 1.0)
        inv_z = dr.rcp(local.z)
        near_t = self.near_clip * inv_z
        return Ray(dr.fma(d, near_t, o), d, self.far_clip * inv_z - near_t)

    def sample_direction(self, p: Array3f, u: Array2f, active=True):
        """(DirectionSample from ``p`` to the aperture point of ``u``, the image position
        of ``p`` through it in pixels of the crop window, We / dist²)."""
        lens = square_to_uniform_disk_concentric(u) * self.aperture_radius
        inv_area = 1.0 / (math.pi * self.aperture_radius ** 2)
        return self.connect(p, Array3f(lens.x, lens.y, 0.0), Float(inv_area), active)
