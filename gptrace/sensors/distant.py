"""The ``distant`` sensor: the radiance leaving the scene in one direction, averaged over
a target (Mitsuba's ``distant``), the adjoint of a ``directional`` emitter.

Every ray runs along ``to_world``'s image of +z, normalized (or ``direction``; not
both), which points *into* the scene, and starts outside the scene's bounding sphere (radius R,
enlarged by Mitsuba's ray epsilon). The aperture sample picks where it aims:

- ``target`` a point: at that point, from 2R before it;
- ``target`` a nested shape: at a point uniform by area on that shape (which is a
  sampling target only, not part of the scene), from 2R before it;
- no target: at a point uniform on the disk of radius R through the sphere's centre,
  perpendicular to the direction, from R before it.

The film must be 1 x 1 pixels; the film sample is not read.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, UInt32, dr
from gptrace.core.ray import LARGEST, RAY_EPSILON, Ray
from gptrace.core.transform import look_at
from gptrace.core.warp import square_to_uniform_disk_concentric
from gptrace.plugin import apply_rows, literal_rows, vector
from gptrace.registry import register

from .radiancemeter import one_pixel
from .sensor import Sensor, frame_along, unit_vector


@register("sensor", "distant")
class DistantSensor(Sensor):
    """The distant sensor, its target, and its (1 x 1) film and sampler."""

    needs_aperture_sample = True
    NESTED_KINDS = ("shape",)

    def __init__(self, props):
        super().__init__(props)
        one_pixel(self.film)
        if props.has("direction"):
            if props.has("to_world"):
                raise props.error("give either 'direction' or 'to_world', not both")
            d = unit_vector(props, "direction")
            self.to_world = look_at([0, 0, 0], d, frame_along(d)[1]).matrix
        else:
            self.to_world = props.transform("to_world")
        self.direction = self.to_world[:3, 2] / np.linalg.norm(self.to_world[:3, 2])
        self.target_point = self.target_shape = None
        if self.nested:
            if len(self.nested) > 1 or self.nested[0][0] != "target":
                raise props.error("a nested shape is the sensor's 'target' (got "
                                  f"{', '.join(repr(k) for k, _ in self.nested)})")
            from gptrace.shapes.group import ShapeGroup
            shape = props.ctx.build(self.nested[0][1], "shape", "target")
            self.target_shape = ShapeGroup([shape])
        elif props.has("target"):
            v = props.raw("target")
            if isinstance(v, dict) or np.size(v) != 3:
                raise props.error(f"'target' must be a point or a nested shape (got {v!r})")
            self.target_point = props.vector("target")
        self.center, self.radius = np.zeros(3), RAY_EPSILON

    def film_resized(self) -> None:
        one_pixel(self.film)

    def set_scene(self, bbox) -> None:
        lo, hi = (np.asarray(c, np.float64) for c in bbox)
        if not np.all(np.isfinite(lo)) or not np.all(np.isfinite(hi)):
            lo = hi = np.zeros(3)   # an empty scene: a sphere of radius epsilon at 0
        self.center = (lo + hi) / 2
        self.radius = max(RAY_EPSILON, float(np.linalg.norm(hi - self.center))
                          * (1 + RAY_EPSILON))

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        """The ray of aperture sample ``aperture_uv`` (see the module docstring)."""
        n = dr.width(aperture_uv)
        rows = literal_rows(self.to_world)
        d = dr.zeros(Array3f, n) + vector(self.direction)
        r = float(np.float32(self.radius))
        if self.target_shape is not None:
            p = self.target_shape.sample_position(dr.zeros(UInt32, n), aperture_uv,
                                                  dr.full(Bool, True, n))[0]
            o = dr.fma(d, -2.0 * r, p)
        elif self.target_point is not None:
            o = dr.fma(d, -2.0 * r, vector(self.target_point))
        else:
            disk = square_to_uniform_disk_concentric(aperture_uv)
            offset = apply_rows(rows, Array3f(disk.x, disk.y, 0.0), 0.0)
            o = vector(self.center) + offset * r - d * r
        return Ray(o, d, dr.full(Float, LARGEST, n))
