"""``diffuse``: the Lambertian BRDF ``f = ρ / π``, one-sided (black from behind).

Sampling is cosine-weighted (pdf ``cos θo / π``), so the sample weight is exactly ``ρ``.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Bool, Float, UInt32, device_array, dr
from .bsdf_sample import BSDFSample
from gptrace.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf


class Diffuse:
    name = "diffuse"
    smooth = True

    def __init__(self, reflectance=(0.5, 0.5, 0.5)):
        rho = np.broadcast_to(np.asarray(reflectance, dtype=np.float64), (3,)).copy()
        if np.any(rho < 0) or np.any(rho > 1):
            raise ValueError(f"diffuse: reflectance must lie in [0, 1] (got {rho.tolist()})")
        self.reflectance = rho

    @staticmethod
    def pack(materials: list["Diffuse"]) -> Float:
        return device_array(Float, np.array([m.reflectance for m in materials],
                                         dtype=np.float32).ravel())

    @staticmethod
    def eval_pdf(params: Float, slot: UInt32, wi: Array3f, wo: Array3f, active: Bool):
        ok = active & (wi.z > 0) & (wo.z > 0)
        rho = dr.gather(Array3f, params, slot, ok)
        value = dr.select(ok, rho * (wo.z / dr.pi), 0.0)
        pdf = dr.select(ok, square_to_cosine_hemisphere_pdf(wo), 0.0)
        return value, pdf

    @staticmethod
    def sample(params: Float, slot: UInt32, wi: Array3f, u1: Float, u2, active: Bool):
        ok = active & (wi.z > 0)
        wo = square_to_cosine_hemisphere(u2)
        pdf = square_to_cosine_hemisphere_pdf(wo)
        ok &= pdf > 0
        rho = dr.gather(Array3f, params, slot, ok)
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(False),
                        eta=Float(1.0))
        return bs, dr.select(ok, rho, 0.0)
