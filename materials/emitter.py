"""The scene's emitters and the per-lane dispatch over them.

Emitter selection is uniform, ``pmf = 1 / N`` over all N emitters including the
environment, as in Mitsuba (not proportional to power). Every density returned here is
the product of that pmf and the emitter's own solid-angle density, so integrators can put
it straight into a MIS weight.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, Int32, UInt32, device_array, dr
from gptrace.interaction import Interaction, SurfaceInteraction
from gptrace.warp import square_to_uniform_sphere, square_to_uniform_sphere_pdf

from .area import AreaLight
from .constant import ConstantLight
from .point import PointLight

AREA, POINT, CONSTANT = 0, 1, 2
TYPES = {AreaLight: AREA, PointLight: POINT, ConstantLight: CONSTANT}


@dataclass
class DirectionSample:
    p: Array3f = field(default_factory=Array3f)      # sampled point on the emitter
    d: Array3f = field(default_factory=Array3f)      # unit direction from the reference point towards p
    dist: Float = field(default_factory=Float)     # distance to p
    pdf: Float = field(default_factory=Float)      # selection pmf × solid-angle density (1 × pmf for delta lights)
    delta: Bool = field(default_factory=Bool)     # sampled from a delta light (its MIS weight is 1)
    DRJIT_STRUCT = {"p": Array3f, "d": Array3f, "dist": Float, "pdf": Float, "delta": Bool}


class EmitterTable:
    def __init__(self, emitters: list, shape_emitter: list[int], geometry, bsphere_radius: float):
        self.emitters = emitters
        self.geometry = geometry
        self.count = len(emitters)
        kinds = [TYPES[type(e)] for e in emitters]
        self.present = sorted(set(kinds))
        envs = [i for i, e in enumerate(emitters) if isinstance(e, ConstantLight)]
        if len(envs) > 1:
            raise ValueError("a scene can hold only one environment emitter")
        self.env = envs[0] if envs else -1
        self.env_radiance = emitters[self.env].radiance if envs else np.zeros(3)
        self.bsphere_radius = max(float(bsphere_radius), 1e-3)
        self.kind = device_array(UInt32, np.array(kinds or [0], dtype=np.uint32))
        radiance = [getattr(e, "radiance", getattr(e, "intensity", None)) for e in emitters]
        self.radiance = device_array(Float, np.array(radiance or [[0, 0, 0]], np.float32).ravel())
        self.position = device_array(Float, np.array(
            [getattr(e, "position", np.zeros(3)) for e in emitters] or [[0, 0, 0]],
            np.float32).ravel())
        self.shape = device_array(UInt32, np.array(
            [max(getattr(e, "shape", 0), 0) for e in emitters] or [0], np.uint32))
        self.shape_emitter = device_array(Int32, np.array(shape_emitter or [-1], np.int32))
        self.pmf = 1.0 / self.count if self.count else 0.0

    # ---------------------------------------------------------------------------------

    def eval(self, si: SurfaceInteraction, active=True) -> Array3f:
        """Radiance arriving along the ray that produced ``si``: from the area emitter it
        hit (front side only), or from the environment if it escaped."""
        active = Bool(active)
        L = Array3f(0.0)
        if AREA in self.present:
            em = dr.gather(Int32, self.shape_emitter, si.shape, active & si.valid)
            lit = active & si.valid & (em >= 0) & (si.wi.z > 0)
            L = dr.select(lit, dr.gather(Array3f, self.radiance, UInt32(em), lit), L)
        if self.env >= 0:
            L = dr.select(active & ~si.valid, Array3f(*self.env_radiance.tolist()), L)
        return L

    def is_emitter(self, si: SurfaceInteraction) -> Bool:
        """Whether the hit shape carries an area emitter."""
        if AREA not in self.present:
            return Bool(False)
        return si.valid & (dr.gather(Int32, self.shape_emitter, si.shape, si.valid) >= 0)

    def pdf_direction(self, ref: Interaction, si: SurfaceInteraction,
                      active=True) -> Float:
        """Density (pmf × solid angle) with which emitter sampling at ``ref`` would have
        produced the emitter point ``si`` (or the escaped direction, for the
        environment)."""
        active = Bool(active)
        pdf = Float(0.0)
        if AREA in self.present:
            em = dr.gather(Int32, self.shape_emitter, si.shape, active & si.valid)
            hit = active & si.valid & (em >= 0)
            p = AreaLight.pdf_direction(self.geometry, si.shape, ref.p, si.p, si.sh_frame.n, hit)
            pdf = dr.select(hit, p, pdf)
        if self.env >= 0:
            pdf = dr.select(active & ~si.valid, square_to_uniform_sphere_pdf(si.wi), pdf)
        return pdf * self.pmf

    def sample_direction(self, ref: SurfaceInteraction, u: Array2f, active=True):
        """Pick an emitter uniformly, then a direction towards it.

        Returns (DirectionSample, Le / pdf); the weight is 0 where the sample is invalid.
        Visibility is not tested here (see ``Scene.sample_emitter_direction``)."""
        if self.count == 0:  # no emitters: nothing to sample
            return dr.zeros(DirectionSample, dr.width(ref.p)), Array3f(0.0)
        active = Bool(active)
        n = self.count
        idx = dr.minimum(UInt32(u.x * float(n)), n - 1)
        u = Array2f(u.x * float(n) - Float(idx), u.y)  # reuse the sample (Mitsuba)
        kind = dr.gather(UInt32, self.kind, idx, active)
        Le = dr.gather(Array3f, self.radiance, idx, active)
        p = Array3f(0.0)
        pdf = Float(0.0)
        delta = Bool(False)
        valid = Bool(False)
        if AREA in self.present:
            here = active & (kind == AREA)
            shape = dr.gather(UInt32, self.shape, idx, here)
            pa, na, pdf_a = AreaLight.sample_direction(self.geometry, shape, ref.p, u, here)
            front = dr.dot(pa - ref.p, na) < 0  # one-sided: the light must face ref
            p = dr.select(here, pa, p)
            pdf = dr.select(here, pdf_a, pdf)
            valid |= here & front & (pdf_a > 0)
        if POINT in self.present:
            here = active & (kind == POINT)
            pp = dr.gather(Array3f, self.position, idx, here)
            inv_d2 = dr.rcp(dr.squared_norm(pp - ref.p))
            Le = dr.select(here, Le * inv_d2, Le)  # intensity → irradiance: I / d²
            p = dr.select(here, pp, p)
            pdf = dr.select(here, 1.0, pdf)
            delta |= here
            valid |= here
        if CONSTANT in self.present:
            here = active & (kind == CONSTANT)
            d = square_to_uniform_sphere(u)
            p = dr.select(here, dr.fma(d, 2.0 * self.bsphere_radius, ref.p), p)
            pdf = dr.select(here, square_to_uniform_sphere_pdf(d), pdf)
            valid |= here
        dvec = p - ref.p
        dist = dr.norm(dvec)
        pdf = pdf * self.pmf
        ds = DirectionSample(p=p, d=dvec / dist, dist=dist, pdf=pdf, delta=delta)
        weight = dr.select(valid & (pdf > 0), Le / pdf, 0.0)
        return ds, weight
