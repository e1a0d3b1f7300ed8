r"""``plastic``: a diffuse base under a smooth dielectric coating, one-sided.

As Mitsuba's ``src/bsdfs/plastic.cpp``, with ``η = int_ior / ext_ior`` and ``F(cos) =
fresnel(cos, η)``:

- a delta reflection in the mirror direction of weight ``F(cos θi)`` (times
  ``specular_reflectance``);
- a diffuse lobe ``f |cos θo| = ρ' (1 − F(cos θi)) (1 − F(cos θo)) cos θo / (π η²)``,
  where ``ρ' = ρ / (1 − Fdr_int)``, or ``ρ / (1 − ρ Fdr_int)`` per channel with
  ``nonlinear``: light bounces between the base and the coating's inside, whose
  hemispherical reflectance is ``Fdr_int = fresnel_diffuse_reflectance(1 / η)``; the
  nonlinear form sums those bounces (a geometric series), the linear one keeps the
  texture's colours.

``sample`` picks the specular lobe with probability ``ps / (ps + pd)``, ``ps = F(cos θi)
w``, ``pd = (1 − F(cos θi)) (1 − w)``, where the steering weight ``w = s / (d + s)``
comes from the textures' means ``d`` (``diffuse_reflectance``) and ``s``
(``specular_reflectance``, 1 when absent), as Mitsuba defines a mean in each variant
(:func:`gptrace.textures.mean.texture_mean`: in spectral, of the spectrum, not of the RGB colour). A specular sample has ``pdf`` equal to that
probability and ``delta`` set; ``eval_pdf`` holds the diffuse lobe only, its density the
cosine one times ``pd / (ps + pd)``.

The parameters both plastics share are read by :class:`Coating`, which ``roughplastic``
builds on.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.core.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf
from gptrace.plugin import f32
from gptrace.registry import register
from gptrace.textures.mean import texture_mean

from .bsdf import BSDF, BSDFSample
from .fresnel import fresnel, fresnel_diffuse_reflectance, reflect
from .ior import dielectric_ior


class Coating(BSDF):
    """What ``plastic`` and ``roughplastic`` share: a diffuse base of reflectance
    ``diffuse_reflectance`` under a dielectric interface of relative index ``eta``, its
    specular reflection scaled by ``specular_reflectance``."""

    diffuse_reflectance = param.texture("diffuse_reflectance", 0.5, "reflectance")
    specular_reflectance = param.texture("specular_reflectance", 1.0, "reflectance")
    eta = param.float()
    inv_eta_2 = param.float()
    specular_weight = param.float()

    def __init__(self, props, distinct_iors: bool = False):
        super().__init__(props)
        int_ior = dielectric_ior(props, "int_ior", "polypropylene")
        ext_ior = dielectric_ior(props, "ext_ior", "air")
        if distinct_iors and int_ior == ext_ior:
            raise props.error(f"'int_ior' and 'ext_ior' must differ (both {int_ior})")
        self.eta = f32(np.float32(int_ior) / np.float32(ext_ior))
        self.inv_eta_2 = f32(1.0 / (self.eta * self.eta))
        self.nonlinear = props.bool("nonlinear", False)
        # Lobe selection steered by the textures' means over their whole domain.
        d_mean = texture_mean(self.diffuse_reflectance)
        s_mean = texture_mean(self.specular_reflectance)
        # Both lobes black: any weight gives the same (zero) estimate; Mitsuba's is NaN.
        self.specular_weight = f32(s_mean / (d_mean + s_mean) if d_mean + s_mean > 0 else 0.5)

    def static_key(self) -> tuple:
        return (self.nonlinear,)

    def base_albedo(self, si, internal_reflectance, active):
        """``ρ / (1 − R)`` (``ρ / (1 − ρ R)`` per channel with ``nonlinear``): the base's
        reflectance with the bounces under a coating of internal reflectance ``R``."""
        rho = self.diffuse_reflectance.eval(si, active)
        return rho / (1.0 - (rho * internal_reflectance if self.nonlinear
                             else internal_reflectance))

    def selection(self, specular, diffuse):
        """(specular, diffuse) lobe probabilities from the two lobes' unsteered weights."""
        ps = specular * self.specular_weight
        pd = diffuse * (1.0 - self.specular_weight)
        ps = ps / (ps + pd)
        return ps, 1.0 - ps


@register("bsdf", "plastic")
class Plastic(Coating):
    variants = ("rgb", "spectral", "mono")
    fdr_int = param.float()

    def __init__(self, props):
        super().__init__(props)
        # The coating's hemispherical reflectance seen from inside (relative index 1/η).
        self.fdr_int = f32(fresnel_diffuse_reflectance(1.0 / self.eta))

    def _diffuse(self, si, f_i, wo, active):
        """The diffuse lobe's ``f |cos θo|`` over its cosine density ``cos θo / π``."""
        f_o = fresnel(wo.z, self.eta)[0]
        return self.base_albedo(si, self.fdr_int, active) * (
            self.inv_eta_2 * (1.0 - f_i) * (1.0 - f_o))

    def eval_pdf(self, si, wo, active=True):
        ok = Bool(active) & (si.wi.z > 0) & (wo.z > 0)
        f_i = fresnel(si.wi.z, self.eta)[0]
        _, pd = self.selection(f_i, 1.0 - f_i)
        cos_pdf = square_to_cosine_hemisphere_pdf(wo)
        return (dr.select(ok, self._diffuse(si, f_i, wo, ok) * cos_pdf, 0.0),
                dr.select(ok, cos_pdf * pd, 0.0))

    def sample(self, si, u1, u2, active=True):
        ok = Bool(active) & (si.wi.z > 0)
        f_i = fresnel(si.wi.z, self.eta)[0]
        ps, pd = self.selection(f_i, 1.0 - f_i)
        specular = ok & (u1 < ps)
        diffuse = ok & ~specular
        wo = dr.select(specular, reflect(si.wi), square_to_cosine_hemisphere(u2))
        weight = dr.select(
            specular, self.specular_reflectance.eval(si, specular) * (f_i / ps),
            self._diffuse(si, f_i, wo, diffuse) / pd)
        pdf = dr.select(specular, ps, square_to_cosine_hemisphere_pdf(wo) * pd)
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(specular),
                        eta=Float(1.0), null=Bool(False))
        return bs, dr.select(ok, weight, 0.0)
