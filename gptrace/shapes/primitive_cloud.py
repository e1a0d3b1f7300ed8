"""Analytic shapes made of many primitives, each with a BVH of its own over the
primitives' boxes (:class:`~gptrace.accel.box_bvh.BoxBVH`): ``ellipsoids``,
``ellipsoidsmesh``, ``sdfgrid``, ``linearcurve``, ``bsplinecurve``.

A subclass sets ``self.bvh`` and implements ``_hit_t(ray, prim, t_max, active)``, the
distance of primitive ``prim``'s hit in (0, t_max) or inf, for the ray
:meth:`~PrimitiveCloud.primitive_ray` makes of the scene's (by default that ray). Its
kernels read its own buffers, so each such shape has a kernel of its own
(:meth:`~PrimitiveCloud.static_key`). None is sampled: each refuses an emitter or a
sensor, and its samples are zero points of zero density, as Mitsuba's ellipsoids and
sdfgrid sample (Mitsuba's linearcurve cannot sample at all).
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Array2f, Array3f, Float, UInt32, dr

from .shape import Shape


class PrimitiveCloud(Shape):
    inv_area = param.float()      # no area density: the shape is never sampled

    def static_key(self) -> tuple:
        return (id(self),)

    def surface_area(self) -> float:
        return 0.0   # never sampled (no emitter or sensor may sit on it)

    def primitive_ray(self, ray):
        """The ray ``_hit_t`` tests (its parameter t the scene ray's)."""
        return ray

    def _closest(self, ray, t_max: Float, active):
        local = self.primitive_ray(ray)
        return self.bvh.closest(ray.o, ray.d, t_max,
                                lambda k, tm, here: self._hit_t(local, k, tm, here), active)

    def ray_t(self, ray, maxt: Float) -> Float:
        found, t, _ = self._closest(ray, maxt, True)
        return dr.select(found, t, dr.inf)

    def hit_prim(self, ray, t: Float, active) -> UInt32:
        """The primitive hit at distance ``t``: the same query again, up to just past t."""
        _, _, prim = self._closest(ray, t * (1 + 2 ** -20) + 1e-30, active)
        return prim

    def sample_position(self, u, active):
        """Zero points of zero density, as Mitsuba samples these shapes (traced with the
        other analytic shapes; never drawn, as no emitter may sit on them)."""
        w = dr.width(u.x)
        return (dr.zeros(Array3f, w), dr.zeros(Array3f, w), dr.zeros(Array2f, w),
                dr.zeros(Float, w))
