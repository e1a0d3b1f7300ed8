"""All shapes of a scene on the device: ray intersection, and sampling by shape index.

Meshes are one merged, accelerated :class:`~gptrace.shapes.mesh.MeshSet`; analytic
shapes are one :class:`~gptrace.shapes.analytic_set.AnalyticSet` (tested one by one when
they are few, through a BVH over their boxes when many); instances are one
:class:`~gptrace.shapes.instance.InstanceSet`. The shapes of a shapegroup are scene
shapes too (their BSDFs and media are looked up by their index), but only through the
instances that place them. A ray is tested against the meshes first, then against the
analytic shapes and the instances nearer than the hit found so far.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.core.frame import Frame
from gptrace.core.interaction import SurfaceInteraction, shading_frame

from gptrace.plugin import select

from .analytic_set import AnalyticSet
from .mesh import MeshSet
from .shape import Shape, area_to_solid_angle


def _world() -> Frame:
    """The world frame, the shading frame of a miss. Built per call: Dr.Jit literals
    kept alive between kernels are placed differently in the code of the first kernel
    that uses them and of later ones, which then compile again."""
    return Frame(Array3f(1.0, 0.0, 0.0), Array3f(0.0, 1.0, 0.0), Array3f(0.0, 0.0, 1.0))


class ShapeGroup:
    def __init__(self, shapes: list[Shape]):
        self.shapes = shapes
        member = [getattr(s, "instanced", False) for s in shapes]
        placed = [getattr(s, "is_instance", False) for s in shapes]
        mesh_ids = [k for k, s in enumerate(shapes) if s.is_mesh and not member[k]]
        self.meshes = MeshSet([shapes[k] for k in mesh_ids], mesh_ids, len(shapes))
        self.n_triangles = self.meshes.n_triangles
        analytic = [k for k, s in enumerate(shapes)
                    if not (s.is_mesh or placed[k] or member[k])]
        self.analytic = AnalyticSet([shapes[k] for k in analytic], analytic, len(shapes))
        self.instances = None
        if any(placed):
            from .instance import InstanceSet
            self.instances = InstanceSet([s for s, i in zip(shapes, placed) if i],
                                         {id(s): k for k, s in enumerate(shapes) if member[k]},
                                         len(shapes))
        self.is_mesh = device_array(UInt32, [s.is_mesh and not m for s, m in
                                             zip(shapes, member)] or [0])
        # Instances and their groups' shapes carry no emitter: their areas are never a
        # density, and an instance's (all its triangles carried) would be costly.
        self.area = np.array([0.0 if p or m else s.surface_area()
                              for s, p, m in zip(shapes, placed, member)] or [0.0])
        self._visible = [s for s, m in zip(shapes, member) if not m]
        self.inv_area = device_array(Float, np.where(self.area > 0, 1.0 / np.maximum(
            self.area, 1e-300), 0.0))

    def bbox(self) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for s in self._visible:   # a group's shapes are in the group's space
            a, b = s.bbox()
            lo, hi = np.minimum(lo, a), np.maximum(hi, b)
        return lo, hi

    # --- intersection ----------------------------------------------------------------
    def intersect(self, ray, active=True) -> SurfaceInteraction:
        """Closest hit along ``ray`` within (0, ray.maxt)."""
        active = Bool(active)
        width = dr.width(ray.o)
        t = dr.full(Float, dr.inf, width)
        shape, prim = dr.zeros(UInt32, width), dr.zeros(UInt32, width)
        b1, b2 = dr.zeros(Float, width), dr.zeros(Float, width)
        on_mesh = dr.zeros(Bool, width)
        if self.n_triangles > 0:
            on_mesh, t, prim, b1, b2, shape = self.meshes.intersect(ray, active)
        if len(self.analytic):
            t, shape, closer = self.analytic.intersect(ray, t, shape, active)
            on_mesh &= ~closer
        on_instance = None   # without instances, the kernels stay as they were
        instance = dr.zeros(UInt32, width)
        if self.instances is not None:
            on_instance, t, instance, ip, ib1, ib2, ishape, analytic = \
                self.instances.intersect(ray, t, active)
            prim, b1, b2 = (dr.select(on_instance, a, b) for a, b in ((ip, prim), (ib1, b1),
                                                                      (ib2, b2)))
            shape = dr.select(on_instance, ishape, shape)
            on_mesh &= ~on_instance
        valid = active & dr.isfinite(t)
        t = dr.select(valid, t, dr.inf)
        ts = dr.select(valid, t, 0.0)
        f = dict(p=ray(ts), n=Array3f(0.0, 0.0, 1.0), sh_n=Array3f(0.0, 0.0, 1.0),
                 uv=Array2f(0.0), dp_du=Array3f(0.0), dp_dv=Array3f(0.0))
        if self.n_triangles > 0:
            here = valid & on_mesh
            fm = self.meshes.surface(shape, prim, b1, b2, here)
            f = {key: dr.select(here, fm[key], f[key]) for key in f}
        if len(self.analytic):
            here = valid & ~on_mesh if on_instance is None else valid & ~on_mesh & ~on_instance
            fa = self.analytic.surface(shape, ray, ts, here)
            f = {key: dr.select(here, fa[key], f[key]) for key in f}
        if self.instances is not None:
            here = valid & on_instance
            fi = self.instances.surface(instance, shape, prim, b1, b2, ray, ts, analytic,
                                        here)
            f = {key: dr.select(here, fi[key], f[key]) for key in f}
        frame = shading_frame(f["sh_n"], f["dp_du"])
        frame = dr.select(valid, frame, _world())
        return SurfaceInteraction(valid=valid, t=t, p=f["p"], n=f["n"], sh_frame=frame,
                                  uv=f["uv"], dp_du=f["dp_du"], dp_dv=f["dp_dv"],
                                  wi=frame.to_local(-ray.d), shape=dr.select(valid, shape, 0),
                                  prim=dr.select(valid & (on_mesh if on_instance is None else
                                                          on_mesh | (on_instance & ~analytic)),
                                                 prim, 0),
                                  instance=instance if on_instance is None else
                                  dr.select(valid & on_instance, instance, 0),
                                  time=ray.time, wavelengths=ray.wavelengths)

    def occluded(self, ray, active=True) -> Bool:
        """Whether anything lies along ``ray`` within (0, ray.maxt)."""
        active = Bool(active)
        blocked = dr.zeros(Bool, dr.width(ray.o))
        if self.n_triangles > 0:
            blocked = self.meshes.occluded(ray, active)
        if len(self.analytic):
            blocked |= self.analytic.occluded(ray, active & ~blocked)
        if self.instances is not None:
            blocked |= self.instances.occluded(ray, active & ~blocked)
        return blocked

    # --- sampling (for area emitters) ------------------------------------------------
    def sample_position(self, shape: UInt32, u: Array2f, active=True):
        """(p, n, uv, pdf per area) of a point uniformly distributed on shape ``shape``."""
        active = Bool(active)
        result = (Array3f(0.0), Array3f(0.0, 0.0, 1.0), Array2f(0.0), Float(0.0))
        if self.n_triangles > 0:
            here = active & (dr.gather(UInt32, self.is_mesh, shape, active) != 0)
            pm, nm, uvm = self.meshes.sample_position(shape, u, here)
            result = select(here, (pm, nm, uvm, dr.gather(Float, self.inv_area, shape, here)),
                            result)
        if len(self.analytic):
            here = self.analytic.has(shape, active)
            result = select(here, self.analytic.sample_position(shape, u, here), result)
        return result

    def sample_direction(self, shape: UInt32, ref_p: Array3f, u: Array2f, active=True):
        """(p, n, uv, pdf per solid angle at ``ref_p``) of a point on shape ``shape``
        (per lane), as that shape samples it."""
        active = Bool(active)
        result = (Array3f(0.0), Array3f(0.0, 0.0, 1.0), Array2f(0.0), Float(0.0))
        if self.n_triangles > 0:
            here = active & (dr.gather(UInt32, self.is_mesh, shape, active) != 0)
            pm, nm, uvm = self.meshes.sample_position(shape, u, here)
            pdf_a = dr.gather(Float, self.inv_area, shape, here)
            result = select(here, (pm, nm, uvm, area_to_solid_angle(pdf_a, ref_p, pm, nm)),
                            result)
        if len(self.analytic):
            here = self.analytic.has(shape, active)
            result = select(here, self.analytic.sample_direction(shape, ref_p, u, here), result)
        return result

    def pdf_direction(self, shape: UInt32, ref_p: Array3f, si: SurfaceInteraction, active=True):
        """The density per solid angle with which :meth:`sample_direction` from ``ref_p``
        yields the point of ``si`` on shape ``shape``. As Mitsuba, the conversion uses
        the shading normal."""
        active = Bool(active)
        n = si.sh_frame.n
        pdf = Float(0.0)
        if self.n_triangles > 0:
            here = active & (dr.gather(UInt32, self.is_mesh, shape, active) != 0)
            pdf_a = dr.gather(Float, self.inv_area, shape, here)
            pdf = dr.select(here, area_to_solid_angle(pdf_a, ref_p, si.p, n), pdf)
        if len(self.analytic):
            here = self.analytic.has(shape, active)
            pdf = dr.select(here, self.analytic.pdf_direction(shape, ref_p, si.p, n, here), pdf)
        return pdf
