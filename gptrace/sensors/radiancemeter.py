"""The ``radiancemeter``: the radiance arriving at one point from one direction
(Mitsuba's ``radiancemeter``), the limit of a camera whose field of view shrinks to 0.

Its one ray starts at ``to_world``'s image of the origin, nudged by Mitsuba's ray
epsilon along the direction, ``to_world``'s image of +z, normalized (Mitsuba leaves the
image of a scaling ``to_world`` as long as it is). Instead of ``to_world``, ``origin``
and ``direction`` may give it (both; ``to_world`` wins where all three are given). The
film must be 1 x 1 pixels; film and aperture samples are not read.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.ray import LARGEST, RAY_EPSILON, Ray
from gptrace.core.transform import look_at
from gptrace.registry import register

from .sensor import Sensor, frame_along, unit_vector


def one_pixel(film) -> None:
    """Mitsuba's rule for the meters that measure one quantity: a 1 x 1 film."""
    if tuple(film.size) != (1, 1):
        raise ValueError(f"this sensor only supports films of 1 x 1 pixels "
                         f"(got {film.width} x {film.height})")


@register("sensor", "radiancemeter")
class RadianceMeter(Sensor):
    """The radiance meter and its (1 x 1) film and sampler."""

    def __init__(self, props):
        super().__init__(props)
        if props.has("to_world"):
            props.raw("origin"), props.raw("direction")  # overridden, as in Mitsuba
            m = props.transform("to_world")
        elif props.has("origin") != props.has("direction"):
            raise props.error("give both 'origin' and 'direction', or 'to_world'")
        elif props.has("origin"):
            origin, direction = props.vector("origin"), unit_vector(props, "direction")
            up, _ = frame_along(direction)
            m = look_at(origin, origin + props.vector("direction"), up).matrix
        else:
            m = np.eye(4)
        one_pixel(self.film)
        self.to_world = m
        self.origin, self.direction = m[:3, 3], m[:3, 2] / np.linalg.norm(m[:3, 2])

    def film_resized(self) -> None:
        one_pixel(self.film)

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        """The meter's ray, on every lane."""
        n = dr.width(film_uv)
        d = dr.zeros(Array3f, n) + Array3f(*[float(np.float32(c)) for c in self.direction])
        o = Array3f(*[float(np.float32(c)) for c in self.origin])
        return Ray(dr.fma(d, RAY_EPSILON, o), d, dr.full(Float, LARGEST, n))
