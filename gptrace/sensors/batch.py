"""The ``batch`` sensor: several sensors side by side in one film (Mitsuba's ``batch``).

With ``n`` nested sensors the film's width must be a multiple of ``n``; sensor ``k``
gets the ``k``-th vertical strip, of ``width / n`` x ``height`` pixels (its own film is
resized to that, and its sampler is not used: the batch's film and sampler are). A film
sample ``(u, v)`` goes to sensor ``k = min(floor(n u), n - 1)`` as ``(n u - floor(n u),
v)``, with the aperture sample unchanged; the batch draws an aperture sample when any of
its sensors needs one. A nested shape stands for the sensor nested in it (an irradiance
meter then measures on that shape alone, which is not part of the scene).

For a light tracer (:meth:`BatchSensor.sample_direction`, Mitsuba's): every nested
sensor connects to the point, and one of the m that see it is picked uniformly by
reservoir sampling (the sample's x reused after each); its density is divided and its
weight multiplied by m / n (1 / m for the pick, n because each strip gets the light
paths of the whole film), its image position moved to its strip. It needs every nested
sensor to have a ``sample_direction``.
"""
from __future__ import annotations

from gptrace import registry
from gptrace.backend import Array2f, Bool, Float, UInt32, dr
from gptrace.core.ray import Ray
from gptrace.registry import register

from .sensor import Sensor


@register("sensor", "batch")
class BatchSensor(Sensor):
    """The sensors of a batch, its film and its sampler."""

    NESTED_KINDS = ("sensor", "shape")

    def __init__(self, props):
        super().__init__(props)
        self.sensors = []
        for key, child in self.nested:
            if registry.kind_of(child.get("type")) == "sensor":
                self.sensors.append(props.ctx.build(child, "sensor", key))
                continue
            # A shape stands for the sensor it carries, which measures on it alone (the
            # shape is not part of the scene).
            shape = props.ctx.build(child, "shape", key)
            if shape.sensor is None:
                raise props.error(f"nested shape '{key}' carries no sensor: a batch takes "
                                  "sensors, or shapes with a sensor nested in them")
            sensor = props.ctx.build(shape.sensor[1], "sensor", shape.sensor[0])
            if getattr(sensor, "on_shape", False):
                from gptrace.shapes.group import ShapeGroup
                sensor.attach(0, ShapeGroup([shape]))
            self.sensors.append(sensor)
        if not self.sensors:
            raise props.error("at least one nested sensor is needed")
        self.film_resized()
        self.needs_aperture_sample = any(s.needs_aperture_sample for s in self.sensors)

    def film_resized(self) -> None:
        count = len(self.sensors)
        if self.width % count:
            raise ValueError(f"the film's width ({self.width}) must be a multiple of the "
                             f"number of nested sensors ({count})")
        for s in self.sensors:
            s.set_film_size(self.width // count, self.height)

    def set_scene(self, bbox) -> None:
        for s in self.sensors:
            s.set_scene(bbox)

    def sample(self, film_uv: Array2f, aperture_uv: Array2f | None = None):
        """(ray, weight) of the nested sensor whose strip ``film_uv`` falls in."""
        count = len(self.sensors)
        x = film_uv.x * float(count)
        whole = UInt32(x)
        index = dr.minimum(whole, count - 1)
        local = Array2f(x - Float(whole), film_uv.y)
        ray, weight = self.sensors[0].sample(local, aperture_uv)
        for k, s in enumerate(self.sensors[1:], start=1):
            ray_k, weight_k = s.sample(local, aperture_uv)
            here = index == k
            # The wavelengths are the render loop's to draw (none yet, in any variant).
            ray = Ray(dr.select(here, ray_k.o, ray.o), dr.select(here, ray_k.d, ray.d),
                      dr.select(here, ray_k.maxt, ray.maxt),
                      dr.select(here, ray_k.time, ray.time), ray.wavelengths)
            if weight is not None or weight_k is not None:
                weight = dr.select(here, Float(1.0 if weight_k is None else weight_k),
                                   Float(1.0 if weight is None else weight))
        return ray, weight

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        return self.sample(film_uv, aperture_uv)[0]


    def sample_direction(self, p, u: Array2f, active=True):
        """(DirectionSample, image position, weight) of one nested sensor that sees
        ``p``, picked by reservoir sampling (the module docstring)."""
        count = len(self.sensors)
        active = Bool(active)
        u = Array2f(u)
        valid = dr.zeros(UInt32, dr.width(p))
        result = None
        for k, s in enumerate(self.sensors):
            ds, pos, weight = s.sample_direction(p, u, active)
            ok = active & (ds.pdf != 0)
            valid += dr.select(ok, 1, 0)
            x = u.x * Float(valid)
            accept = ok & (UInt32(x) == valid - 1)
            u = Array2f(dr.select(ok, x - Float(UInt32(x)), u.x), u.y)
            pos = Array2f(pos.x + k * s.width, pos.y)
            if result is None:
                result = dr.zeros(type(ds), dr.width(p)), dr.zeros(Array2f, dr.width(p)), \
                    dr.zeros(Float, dr.width(p))
            result = tuple(dr.select(accept, new, old) for new, old in
                           zip((ds, pos, weight), result))
        ds, pos, weight = result
        ox, oy = self.film.crop_offset
        share = Float(dr.select(valid > 0, valid, 1)) / count
        ds.pdf = ds.pdf / share
        return ds, Array2f(pos.x - ox, pos.y - oy), weight * share
