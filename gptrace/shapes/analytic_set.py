"""The analytic shapes of a scene (spheres, disks, cylinders) on the device: ray queries, surface
interactions and sampling, addressed by scene shape index.

A shape's kernels read only its declared parameters and static attributes. The set runs them
through a :class:`~gptrace.plugin.PluginTable`: shapes of one class and static key share
one kernel whose parameters are gathered per lane, and a lone shape's parameters are
literals, so the code does not grow with the number of shapes.

Ray queries: up to :data:`UNROLL_MAX` shapes are each tested against every ray with
their parameters compiled in (a loop unrolled at trace time: straight-line code, no
memory traffic); more are indexed by a BVH over their boxes
(:class:`~gptrace.accel.box_bvh.BoxBVH`) whose leaves test a shape with its parameters
gathered. A hit must be nearer than the distance found so far, ties keeping it.
"""
from __future__ import annotations

import numpy as np

from gptrace.accel.box_bvh import BoxBVH
from gptrace.backend import Bool, Float, UInt32, device_array, dr
from gptrace.plugin import PluginTable

from .shape import Shape

#: Most analytic shapes tested one by one. Measured (docs/benchmarks.md, "Many shapes"):
#: one by one is faster to compile and to render up to 16 spheres, the BVH from 32.
UNROLL_MAX = 16

#: The fields of a surface interaction a shape's ``surface`` returns, in order.
SURFACE_FIELDS = ("p", "n", "sh_n", "uv", "dp_du", "dp_dv")


class AnalyticSet:
    """``shapes[k]`` is scene shape ``shape_ids[k]``, of ``shape_count`` in the scene."""

    def __init__(self, shapes: list[Shape], shape_ids: list[int], shape_count: int,
                 unroll_max: int | None = None):
        self.shapes, self.shape_ids = list(shapes), list(shape_ids)
        self.table = PluginTable(self.shapes)
        local = np.full(max(shape_count, 1), len(self.shapes), np.uint32)
        local[self.shape_ids] = np.arange(len(self.shapes))
        self.local = device_array(UInt32, local)
        self.scene_id = device_array(UInt32, self.shape_ids or [0])
        self.bvh = None
        if len(self.shapes) > (UNROLL_MAX if unroll_max is None else unroll_max):
            lo, hi = zip(*(s.bbox() for s in self.shapes))
            self.bvh = BoxBVH(np.array(lo), np.array(hi))

    def __len__(self) -> int:
        return len(self.shapes)

    def _ray_t(self, ray):
        """The BVH's primitive test: shape ``k``'s nearest hit in (0, t_max), or inf."""
        def test(k: UInt32, t_max: Float, active: Bool) -> Float:
            return self.table.dispatch(k, active, lambda s, here: s.ray_t(ray, t_max),
                                       dr.full(Float, dr.inf, dr.width(active)))
        return test

    # --- ray queries -------------------------------------------------------------------
    def intersect(self, ray, t: Float, shape: UInt32, active: Bool):
        """``(t, shape, hit)``: where a shape is hit nearer than ``t`` (and within
        ``ray.maxt``), ``t`` and ``shape`` (scene index) become that hit's, and ``hit``
        is set."""
        hit = dr.zeros(Bool, dr.width(t))
        if self.bvh is None:
            for s, k in zip(self.shapes, self.shape_ids):
                tk = s.ray_t(ray, dr.minimum(t, ray.maxt))
                closer = active & (tk < t)
                t = dr.select(closer, tk, t)
                shape = dr.select(closer, k, shape)
                hit |= closer
            return t, shape, hit
        hit, t_hit, k = self.bvh.closest(ray.o, ray.d, dr.minimum(t, ray.maxt),
                                         self._ray_t(ray), active)
        return (dr.select(hit, t_hit, t),
                dr.select(hit, dr.gather(UInt32, self.scene_id, k, hit), shape), hit)

    def occluded(self, ray, active: Bool) -> Bool:
        """Whether some shape is hit within (0, ray.maxt)."""
        if self.bvh is None:
            blocked = dr.zeros(Bool, dr.width(active))
            for s in self.shapes:
                blocked |= active & dr.isfinite(s.ray_t(ray, ray.maxt))
            return blocked
        return self.bvh.any_hit(ray.o, ray.d, ray.maxt, self._ray_t(ray), active)

    # --- per shape ---------------------------------------------------------------------
    def has(self, shape: UInt32, active) -> Bool:
        """Whether scene shape ``shape`` is one of the set's."""
        return Bool(active) & (dr.gather(UInt32, self.local, shape, active) < len(self.shapes))

    def _call(self, shape: UInt32, active, call):
        """``call(s, here)`` with each lane's shape ``s`` (lanes of other shapes: zeros)."""
        active = Bool(active)
        return self.table.dispatch(dr.gather(UInt32, self.local, shape, active), active, call)

    def surface(self, shape: UInt32, ray, t: Float, active) -> dict:
        """The interaction of ``ray`` at distance ``t`` on scene shape ``shape``."""
        values = self._call(shape, active, lambda s, here: tuple(
            s.surface(ray, t, here)[key] for key in SURFACE_FIELDS))
        return dict(zip(SURFACE_FIELDS, values))

    def sample_position(self, shape: UInt32, u, active):
        """(p, n, uv, pdf per area) of a point uniformly distributed on ``shape``."""
        return self._call(shape, active, lambda s, here: s.sample_position(u, here))

    def sample_direction(self, shape: UInt32, ref_p, u, active):
        """(p, n, uv, pdf per solid angle at ``ref_p``), as ``shape`` samples it."""
        return self._call(shape, active, lambda s, here: s.sample_direction(ref_p, u, here))

    def pdf_direction(self, shape: UInt32, ref_p, p, n, active) -> Float:
        """The density per solid angle of :meth:`sample_direction` at the point ``p``
        (normal ``n``)."""
        return self._call(shape, active, lambda s, here: s.pdf_direction(ref_p, p, n, here))
