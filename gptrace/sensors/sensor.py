"""The sensor interface: what every sensor holds (a film, a sampler, the medium it sits
in) and the calls the render loop makes (Mitsuba's ``Sensor``).

A sensor turns a *film sample* ``film_uv`` in [0, 1]² (the position on the whole film,
``u`` rightwards, ``v`` downwards) and, where :attr:`Sensor.needs_aperture_sample`
says so, an *aperture sample* in [0, 1]² into a ray and the weight of what that ray
measures (:meth:`Sensor.sample`). The render loop draws the film sample as the first 2D
sample of every path and the aperture sample as the second, only for the sensors that
need one, then a 1D time sample where the shutter is open for a while
(:attr:`Sensor.shutter_open_time` > 0), as Mitsuba does: the other sensors' sampler
dimensions stay where they were.

The film and the sampler are nested in the sensor or referenced by id from it
(``<ref id="..."/>``, ``{"type": "ref", "id": ...}``); without them the sensor gets
Mitsuba's defaults, an ``hdrfilm`` and an ``independent`` sampler.
"""
from __future__ import annotations

import numpy as np

from gptrace import registry
from gptrace.backend import Array2f, Float, dr
from gptrace.core.ray import Ray
from gptrace.plugin import Plugin


class Sensor(Plugin):
    """A sensor plugin: its film, sampler and medium, and its rays."""

    kind = "sensor"
    #: Whether :meth:`sample` reads an aperture sample (a second 2D sample per path).
    needs_aperture_sample = False
    #: Nested plugin kinds a sensor keeps for itself (in :attr:`nested`), beyond its
    #: film, sampler and medium: the sub-sensors of a batch, the target of a distant one.
    NESTED_KINDS: tuple[str, ...] = ()

    def __init__(self, props):
        super().__init__(props)
        film = sampler = None
        self.medium = None   # the medium the sensor sits in: its dict entry, for the loader
        self.nested = []     # (key, dict) of the NESTED_KINDS children, in order
        for key, child in props.children():
            kind = registry.kind_of(child.get("type"))
            if kind == "film":
                if film is not None:
                    raise props.error("only one film can be specified per sensor")
                film = props.ctx.build(child, "film", key)
            elif kind == "sampler":
                if sampler is not None:
                    raise props.error("only one sampler can be specified per sensor")
                sampler = props.ctx.build(child, "sampler", key)
            elif kind == "medium":
                self.medium = (key, child)
            elif kind in self.NESTED_KINDS:
                self.nested.append((key, child))
            else:
                raise props.error(f"unexpected nested plugin '{child.get('type')}'")
        self.film = film or props.ctx.build({"type": "hdrfilm"}, "film", "film")
        self.sampler = sampler or props.ctx.build({"type": "independent"}, "sampler", "sampler")
        self.sampler.set_film_size(*self.film.size)
        # Mitsuba's shutter: the time of a ray is drawn in [open, close] (:meth:`draw_time`).
        self.shutter_open = props.float("shutter_open", 0.0)
        close = props.float("shutter_close", 0.0)
        if close < self.shutter_open:
            raise props.error(f"the shutter closes ('shutter_close' {close:g}) before it "
                              f"opens ('shutter_open' {self.shutter_open:g})")
        self.shutter_open_time = close - self.shutter_open

    def draw_time(self, sampler):
        """The ray's time (a ``Float``): ``shutter_open``, plus Mitsuba's 1D time sample
        times the shutter's interval where it is open a while. The render loop draws it
        after the film and aperture samples, the light tracer first. Nothing in a scene
        moves; the time reaches time-dependent emitters (``timed_sunsky``)."""
        if self.shutter_open_time > 0:
            return dr.fma(sampler.next_1d(), self.shutter_open_time, self.shutter_open)
        return Float(self.shutter_open)

    @property
    def width(self) -> int:
        return self.film.width

    @property
    def height(self) -> int:
        return self.film.height

    def set_film_size(self, width: int, height: int) -> None:
        """Give the film (and the sampler) ``width`` x ``height`` pixels; a sensor whose
        projection depends on the film's aspect ratio follows it (:meth:`film_resized`)."""
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            raise ValueError(f"film size must be at least 1x1 (got {width}x{height})")
        before = self.film.size
        self.film.width, self.film.height = width, height
        try:
            self.film_resized()
        except ValueError:
            self.film.width, self.film.height = before   # a size the sensor refuses
            raise
        self.sampler.set_film_size(width, height)

    def film_resized(self) -> None:
        """Called by :meth:`set_film_size` with the film resized; a ``ValueError``
        refuses the size. Nothing for most sensors."""

    def set_scene(self, bbox: tuple[np.ndarray, np.ndarray]) -> None:
        """The scene's bounds (lower, upper corners), before the first ray: nothing for
        most sensors."""

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        """The ray of film sample ``film_uv`` (and aperture sample ``aperture_uv``)."""
        raise NotImplementedError

    def sample(self, film_uv: Array2f, aperture_uv: Array2f | None = None):
        """(ray, weight): :meth:`sample_ray` and the factor its radiance is multiplied
        by, None where that is 1 (a camera measures radiance itself)."""
        return self.sample_ray(film_uv, aperture_uv), None


def transform_has_scale(m: np.ndarray) -> bool:
    """Whether the 3x3 part of ``m`` scales (Mitsuba's ``has_scale``, at float32's
    tolerance of a look-at built in float32)."""
    scale = np.linalg.norm(m[:3, :3], axis=0)
    return not np.allclose(scale, 1.0, atol=1e-4)


def frame_along(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The two tangents (s, t) Mitsuba's ``coordinate_system`` builds for the unit
    vector ``n`` on the host (:func:`gptrace.core.frame.coordinate_system` on lanes)."""
    x, y, z = (float(c) for c in n)
    sign = np.copysign(1.0, z)
    a = -1.0 / (sign + z)
    b = x * y * a
    return (np.array([1.0 + sign * x * x * a, sign * b, -sign * x]),
            np.array([b, sign + y * y * a, -y]))


def unit_vector(props, name: str) -> np.ndarray:
    """The vector parameter ``name``, normalized; a zero vector is an error."""
    v = props.vector(name)
    n = np.linalg.norm(v)
    if not n > 0:
        raise props.error(f"'{name}' must not be the zero vector (got {v.tolist()})")
    return v / n
