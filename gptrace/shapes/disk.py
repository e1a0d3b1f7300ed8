"""``disk``: the unit disk at z = 0 of its ``to_world``, normal +z (as a normal:
through the inverse transpose).

Conventions (Mitsuba's ``src/shapes/disk.cpp``): with ``x`` the hit point in the disk's
own frame, ``r = |x.xy|`` and ``φ = atan2(x.y, x.x)``, ``uv = (r, φ / 2π)`` with ``v`` in
[0, 1), ``∂p/∂u = to_world (cos φ, sin φ, 0)`` and ``∂p/∂v = 2π to_world (-x.y, x.x, 0)``
(``2π r`` times the unit tangent: the derivative of the point along ``v``, as Mitsuba
3.9.1 returns it).
Position samples are uniform by area (concentric map, Shirley and Chiu 1997).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.transform import Transform
from gptrace.core.warp import square_to_uniform_disk_concentric
from gptrace.plugin import apply_rows, literal_rows, vector
from gptrace.registry import register

from .shape import Shape


@register("shape", "disk")
class Disk(Shape):
    def __init__(self, props):
        super().__init__(props)
        self.to_world = props.transform("to_world")
        normal = Transform(self.to_world).transform_normal(np.array([0.0, 0.0, 1.0]))
        self.normal = normal / np.linalg.norm(normal)

    def bbox(self):
        c = np.array([[x, y, 0, 1] for x in (-1, 1) for y in (-1, 1)]) @ self.to_world.T
        return c[:, :3].min(0), c[:, :3].max(0)

    def surface_area(self) -> float:
        m = self.to_world
        return float(np.pi * np.linalg.norm(np.cross(m[:3, 0], m[:3, 1])))

    def _local(self, v: Array3f) -> Array3f:
        return apply_rows(literal_rows(np.linalg.inv(self.to_world)), v, 1.0)

    def ray_t(self, ray, maxt):
        inv = literal_rows(np.linalg.inv(self.to_world))
        o, d = apply_rows(inv, ray.o, 1.0), apply_rows(inv, ray.d, 0.0)
        t = -o.z / d.z
        x, y = dr.fma(d.x, t, o.x), dr.fma(d.y, t, o.y)
        ok = (t > 0) & (t < maxt) & (x * x + y * y <= 1.0) & dr.isfinite(t)
        return dr.select(ok, t, dr.inf)

    @staticmethod
    def _uv(x: Array3f) -> Array2f:
        v = dr.atan2(x.y, x.x) / (2.0 * dr.pi)
        return Array2f(dr.sqrt(dr.fma(x.x, x.x, x.y * x.y)), dr.select(v < 0, v + 1.0, v))

    def surface(self, ray, t, active):
        p = ray(t)
        x = self._local(p)
        uv = self._uv(x)
        r = uv.x
        cos_phi = dr.select(r != 0, x.x / r, 1.0)
        sin_phi = dr.select(r != 0, x.y / r, 0.0)
        rows = literal_rows(self.to_world)
        n = vector(self.normal) * self.flip
        return dict(p=p, n=n, sh_n=n, uv=uv,
                    dp_du=apply_rows(rows, Array3f(cos_phi, sin_phi, 0.0), 0.0),
                    dp_dv=apply_rows(rows, Array3f(-x.y, x.x, 0.0), 0.0) * (2.0 * dr.pi))

    def sample_position(self, u, active):
        q = square_to_uniform_disk_concentric(u)
        p = apply_rows(literal_rows(self.to_world), Array3f(q.x, q.y, 0.0), 1.0)
        return p, vector(self.normal) * self.flip, self._uv(Array3f(q.x, q.y, 0.0)), \
            Float(float(np.float32(1.0 / self.surface_area())))
