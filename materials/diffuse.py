"""``diffuse``: the Lambertian BRDF ``f = ρ / π``, one-sided (black from behind).

Sampling is cosine-weighted (pdf ``cos θo / π``), so the sample weight is exactly ``ρ``.
``reflectance`` (default 0.5) is a texture.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.core.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf
from gptrace.registry import register

from .bsdf import BSDF, BSDFSample


@register("bsdf", "diffuse")
class Diffuse(BSDF):
    variants = ("rgb", "spectral", "mono")
    reflectance = param.texture("reflectance", 0.5, "reflectance")

    def eval_pdf(self, si, wo, active=True):
        ok = Bool(active) & (si.wi.z > 0) & (wo.z > 0)
        rho = self.reflectance.eval(si, ok)
        value = dr.select(ok, rho * (wo.z / dr.pi), 0.0)
        pdf = dr.select(ok, square_to_cosine_hemisphere_pdf(wo), 0.0)
        return value, pdf

    def sample(self, si, u1, u2, active=True):
        wo = square_to_cosine_hemisphere(u2)
        pdf = square_to_cosine_hemisphere_pdf(wo)
        ok = Bool(active) & (si.wi.z > 0) & (pdf > 0)
        rho = self.reflectance.eval(si, ok)
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(False), eta=Float(1.0),
                        null=Bool(False))
        return bs, dr.select(ok, rho, 0.0)
