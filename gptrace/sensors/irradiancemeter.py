"""The ``irradiancemeter``: the irradiance, incident power per unit area, averaged over
the shape it is nested in (Mitsuba's ``irradiancemeter``).

It is declared inside a shape (``<shape><sensor type="irradiancemeter"/></shape>``)
and takes that shape's placement (its own ``to_world`` is an error). The film sample
picks a point uniformly by area on the shape (all its triangles, for a mesh), the
aperture sample a direction about the shape's normal there, cosine-weighted; the ray
starts at the point, nudged by Mitsuba's ray epsilon along the direction, and carries
the weight π, so that the mean of π L over those rays is the mean irradiance on the
shape's front side. Its film is meant to be 1 x 1 pixels (a larger one splits the
film sample, and so the shape, among its pixels, as in Mitsuba).
"""
from __future__ import annotations

import math

from gptrace.backend import Array2f, Bool, Float, UInt32, dr
from gptrace.core.frame import Frame
from gptrace.core.ray import LARGEST, RAY_EPSILON, Ray
from gptrace.core.warp import square_to_cosine_hemisphere
from gptrace.registry import register

from .sensor import Sensor


@register("sensor", "irradiancemeter")
class IrradianceMeter(Sensor):
    """The irradiance meter of one shape, and its film and sampler."""

    needs_aperture_sample = True
    #: Declared inside a shape; the loader calls :meth:`attach`.
    on_shape = True

    def __init__(self, props):
        super().__init__(props)
        if props.has("to_world"):
            raise props.error("a 'to_world' transform is not allowed: the irradiance "
                              "meter takes its placement from the shape it is nested in")
        self.shape = self.shapes = None

    def attach(self, shape_index: int, shapes) -> None:
        """Measure on shape ``shape_index`` of the scene's ``shapes`` (a ShapeGroup)."""
        self.shape, self.shapes = shape_index, shapes

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        """A ray leaving the shape (see the module docstring)."""
        if self.shapes is None:
            raise RuntimeError("irradiancemeter: not attached to a shape (it must be "
                               "nested in one)")
        n_lanes = dr.width(film_uv)
        p, n, _, _ = self.shapes.sample_position(dr.full(UInt32, self.shape, n_lanes), film_uv,
                                                 dr.full(Bool, True, n_lanes))
        d = Frame.from_normal(n).to_world(square_to_cosine_hemisphere(aperture_uv))
        return Ray(dr.fma(d, RAY_EPSILON, p), d, dr.full(Float, LARGEST, n_lanes))

    def sample(self, film_uv: Array2f, aperture_uv: Array2f | None = None):
        """(ray, π): cosine-weighted directions, so that π L estimates irradiance."""
        return self.sample_ray(film_uv, aperture_uv), math.pi
