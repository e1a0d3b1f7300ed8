"""The BSDF interface and the per-lane dispatch over a scene's materials.

Directions are local to the shading frame (normal = +z) and point away from the surface:
``wi`` towards where the light goes (the camera side), ``wo`` towards where it comes from.
As in Mitsuba, ``eval`` returns the BSDF times the foreshortening, ``f(wi, wo) |cos θo|``,
and ``sample`` returns ``wo`` with the weight ``f |cos θo| / pdf``.

A shape binds a *front* material and a *back* material (``-1`` for none: one-sided). Hits
on the back side (``wi.z < 0``) of a shape with a back material are evaluated with the
back material after mirroring both directions through the tangent plane (``twosided``).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Bool, Float, Int32, UInt32, device_array, dr

from .bsdf_sample import BSDFSample
from .diffuse import Diffuse

# Material types, in dispatch order.
TYPES = [Diffuse]


class BSDFTable:
    """All materials of a scene; ``materials`` is a list of plugin objects (e.g. ``Diffuse``)."""

    def __init__(self, materials: list, shape_front: list[int], shape_back: list[int]):
        self.materials = materials
        self.type_of = np.array([TYPES.index(type(m)) for m in materials], dtype=np.uint32)
        self.present = sorted(set(self.type_of.tolist()))
        self.mat_type = device_array(UInt32, self.type_of if len(materials) else np.zeros(1))
        self.params = {t: TYPES[t].pack([m for m in materials if isinstance(m, TYPES[t])])
                       for t in self.present}
        # Index of each material among the materials of its own type.
        slot = np.zeros(max(len(materials), 1), dtype=np.uint32)
        for t in self.present:
            slot[self.type_of == t] = np.arange(int((self.type_of == t).sum()))
        self.slot = device_array(UInt32, slot)
        self.front = device_array(Int32, np.asarray(shape_front or [0], dtype=np.int32))
        self.back = device_array(Int32, np.asarray(shape_back or [-1], dtype=np.int32))

    def _side(self, shape: UInt32, wi: Array3f, active: Bool):
        """(material id, z sign) for a hit on ``shape`` seen from local direction ``wi``."""
        front = dr.gather(Int32, self.front, shape, active)
        back = dr.gather(Int32, self.back, shape, active)
        use_back = (wi.z < 0) & (back >= 0)
        mat = dr.select(use_back, back, front)
        sign = dr.select(use_back, -1.0, 1.0)
        return UInt32(dr.maximum(mat, 0)), sign

    @staticmethod
    def _mirror(w: Array3f, sign: Float) -> Array3f:
        return Array3f(w.x, w.y, w.z * sign)

    def eval_pdf(self, shape: UInt32, wi: Array3f, wo: Array3f, active=True):
        """(f |cos θo|, pdf) for the material bound to ``shape``."""
        active = Bool(active)
        mat, sign = self._side(shape, wi, active)
        wi_, wo_ = self._mirror(wi, sign), self._mirror(wo, sign)
        value, pdf = Array3f(0.0), Float(0.0)
        for t in self.present:
            here = active & (dr.gather(UInt32, self.mat_type, mat, active) == t)
            slot = dr.gather(UInt32, self.slot, mat, here)
            v, p = TYPES[t].eval_pdf(self.params[t], slot, wi_, wo_, here)
            value = dr.select(here, v, value)
            pdf = dr.select(here, p, pdf)
        return value, pdf

    def sample(self, shape: UInt32, wi: Array3f, u1: Float, u2, active=True):
        """(BSDFSample, weight) for the material bound to ``shape``."""
        active = Bool(active)
        mat, sign = self._side(shape, wi, active)
        wi_ = self._mirror(wi, sign)
        bs = dr.zeros(BSDFSample, dr.width(wi))
        weight = Array3f(0.0)
        for t in self.present:
            here = active & (dr.gather(UInt32, self.mat_type, mat, active) == t)
            slot = dr.gather(UInt32, self.slot, mat, here)
            bs_t, w_t = TYPES[t].sample(self.params[t], slot, wi_, u1, u2, here)
            bs = dr.select(here, bs_t, bs)
            weight = dr.select(here, w_t, weight)
        bs.wo = self._mirror(bs.wo, sign)
        return bs, weight

    def has_smooth(self, shape: UInt32, wi: Array3f, active=True) -> Bool:
        """Whether the bound material has a non-delta lobe (then the integrator samples
        emitters there)."""
        active = Bool(active)
        mat, _ = self._side(shape, wi, active)
        smooth = Bool(False)
        for t in self.present:
            here = dr.gather(UInt32, self.mat_type, mat, active) == t
            smooth |= here & TYPES[t].smooth
        return smooth
