"""``disk``: the unit disk at z = 0 of its ``to_world``, normal +z (as a normal:
through the inverse transpose).

Conventions (Mitsuba's ``src/shapes/disk.cpp``): with ``x`` the hit point in the disk's
own frame, ``r = |x.xy|`` and ``φ = atan2(x.y, x.x)``, ``uv = (r, φ / 2π)`` with ``v`` in
[0, 1), ``∂p/∂u = to_world (cos φ, sin φ, 0)`` and ``∂p/∂v = 2π to_world (-x.y, x.x, 0)``
(``2π r`` times the unit tangent: the derivative of the point along ``v``, as Mitsuba
3.9.1 returns it).
Position samples are uniform by area (concentric map, Shirley and Chiu 1997).

The kernels read the disk's declared parameters (and ``flip_normals``; literals for one
disk, gathered per lane for many): the columns ``w_x, w_y, w_z, w_o`` of ``to_world``
and ``l_x, l_y, l_z, l_o`` of its inverse, the ``normal`` and ``inv_area``.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.transform import Transform
from gptrace.core.warp import square_to_uniform_disk_concentric
from gptrace.plugin import vector
from gptrace.registry import register

from .shape import Shape, affine, linear, scalar


@register("shape", "disk")
class Disk(Shape):
    normal = param.vector()
    inv_area = param.float()
    w_x, w_y, w_z, w_o = param.vector(), param.vector(), param.vector(), param.vector()
    l_x, l_y, l_z, l_o = param.vector(), param.vector(), param.vector(), param.vector()
    to_world = param.host()   # read by bbox() and surface_area()

    def __init__(self, props):
        super().__init__(props)
        self.to_world = props.transform("to_world")
        normal = Transform(self.to_world).transform_normal(np.array([0.0, 0.0, 1.0]))
        self.normal = normal / np.linalg.norm(normal)
        self.w_x, self.w_y, self.w_z, self.w_o = self.to_world[:3].T
        self.l_x, self.l_y, self.l_z, self.l_o = np.linalg.inv(self.to_world)[:3].T
        self.inv_area = 1.0 / self.surface_area()

    def static_key(self) -> tuple:
        return (self.flip_normals,)

    def _world(self):
        return self.w_x, self.w_y, self.w_z, self.w_o

    def bbox(self):
        c = np.array([[x, y, 0, 1] for x in (-1, 1) for y in (-1, 1)]) @ self.to_world.T
        return c[:, :3].min(0), c[:, :3].max(0)

    def surface_area(self) -> float:
        m = self.to_world
        return float(np.pi * np.linalg.norm(np.cross(m[:3, 0], m[:3, 1])))

    def _local(self, v: Array3f) -> Array3f:
        return affine((self.l_x, self.l_y, self.l_z, self.l_o), v)

    def ray_t(self, ray, maxt):
        o, d = self._local(ray.o), linear((self.l_x, self.l_y, self.l_z), ray.d)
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
        axes = self._world()[:3]
        n = vector(self.normal) * self.flip
        return dict(p=p, n=n, sh_n=n, uv=uv,
                    dp_du=linear(axes, Array3f(cos_phi, sin_phi, 0.0)),
                    dp_dv=linear(axes, Array3f(-x.y, x.x, 0.0)) * (2.0 * dr.pi))

    def sample_position(self, u, active):
        q = square_to_uniform_disk_concentric(u)
        p = affine(self._world(), Array3f(q.x, q.y, 0.0))
        return p, vector(self.normal) * self.flip, self._uv(Array3f(q.x, q.y, 0.0)), \
            Float(scalar(self.inv_area))
