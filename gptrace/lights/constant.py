"""``constant``: an environment of uniform radiance ``radiance`` in every direction.

Sampled uniformly over the sphere of directions (pdf ``1 / 4π``); the sampled emitter
point lies beyond all geometry, at twice the radius of the scene's bounding sphere, or
of the sphere about its centre through the reference point where that point lies
outside it (Mitsuba's ``src/emitters/constant.cpp``).
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Bool, dr
from gptrace.core.warp import square_to_uniform_sphere, square_to_uniform_sphere_pdf
from gptrace.plugin import vector
from gptrace.registry import register

from .emitter import Emitter, direction_sample


@register("emitter", "constant")
class ConstantLight(Emitter):
    environment = True
    radiance = param.texture("radiance", 1.0, "emission")

    def __init__(self, props):
        super().__init__(props)
        if self.radiance.constant is None:
            raise props.error("'radiance' must be uniform (a spectrum, an rgb or a number); "
                              "for a textured environment use 'envmap'")
        self.bsphere_radius = 1.0
        self.bsphere_center = np.zeros(3)

    def set_scene(self, bbox):
        lo, hi = bbox
        valid = np.all(hi >= lo)
        r = float(np.linalg.norm(hi - lo) / 2) if valid else 1.0
        self.bsphere_radius = max(r, 1e-3)
        self.bsphere_center = (lo + hi) / 2 if valid else np.zeros(3)

    def eval(self, si, active=True):
        miss = Bool(active) & ~si.valid
        return dr.select(miss, self.radiance.eval(si, miss), 0.0)

    def sample_direction(self, ref, u, active=True):
        d = square_to_uniform_sphere(u)
        pdf = square_to_uniform_sphere_pdf(d)
        radius = dr.maximum(self.bsphere_radius, dr.norm(ref.p - vector(self.bsphere_center)))
        ds = direction_sample(ref.p, dr.fma(d, 2.0 * radius, ref.p), pdf, False)
        Le = self.radiance.eval(None, active)
        return ds, dr.select(Bool(active), Le / pdf, 0.0)

    def pdf_direction(self, ref, si, active=True):
        return dr.select(Bool(active) & ~si.valid, square_to_uniform_sphere_pdf(si.wi), 0.0)
