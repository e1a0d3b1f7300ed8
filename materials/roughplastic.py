r"""``roughplastic``: a diffuse base under a rough dielectric coating, one-sided.

As Mitsuba's ``src/bsdfs/roughplastic.cpp``, the rough counterpart of ``plastic``: with
``η = int_ior / ext_ior``, the isotropic distribution ``D`` and Smith's ``G`` of
``materials/microfacet.py`` and the half vector ``h = normalize(wi + wo)``, a microfacet
reflection (Walter et al. 2007) over a diffuse base,

    f |cos θo| = F(wi·h, η) D(h) G(wi, wo, h) / (4 cos θi) specular_reflectance
               + ρ' t(cos θi) t(cos θo) cos θo / (π η²),

where ``t(μ)`` is the coating's transmittance from the 64-entry table of
``materials/microfacet_albedo.py``, interpolated linearly, and ``ρ' = ρ / (1 − R_int)``
(``ρ / (1 − ρ R_int)`` per channel with ``nonlinear``), ``R_int`` the coating's internal
reflectance.

``sample`` picks the specular lobe with probability ``ps / (ps + pd)``, ``ps = (1 − t(cos
θi)) w``, ``pd = t(cos θi) (1 − w)`` (``w`` as in ``plastic``), then reflects ``wi`` about
a sampled microfacet normal (visible normals by default) or draws a cosine-weighted
direction; its density is the mixture of both, the specular lobe's ``D(h) G1(wi, h) /
(4 cos θi)`` (without visible normals ``D(h) cos θh / (4 wo·h)``). Where ``wo`` lies
below the surface the value and density are 0 (Mitsuba leaves the density formula
unmasked there; the sample weight is 0 in both).

The tables depend on the distribution, ``alpha`` and ``η``, which are plain numbers
(``alpha`` is not a texture, as in Mitsuba). Each instance holds its transmittance
table (a :class:`~gptrace.param.Table`), so instances that differ in ``alpha`` or
``η`` still share one kernel and read their own table per lane.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Bool, Float, UInt32, dr
from gptrace.core.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf
from gptrace.plugin import f32
from gptrace.registry import register

from .bsdf import BSDFSample
from .fresnel import fresnel, reflect
from .microfacet import MicrofacetDistribution, read_distribution
from .microfacet_albedo import TABLE_SIZE, rough_interface
from .plastic import Coating


@register("bsdf", "roughplastic")
class RoughPlastic(Coating):
    variants = ("rgb", "spectral", "mono")
    alpha = param.float()
    internal_reflectance = param.float()
    #: ``t(μ)`` at the 64 cosines of ``microfacet_albedo.table_cosines``.
    transmittance = param.table()

    def __init__(self, props):
        super().__init__(props, distinct_iors=True)
        self.distribution, alpha_u, alpha_v, self.sample_visible = read_distribution(props)
        if alpha_u.constant is None or alpha_v.constant is None:
            raise props.error("the roughness must be a number, not a texture")
        if alpha_u.constant[0] != alpha_v.constant[0]:
            raise props.error(f"anisotropic roughness is not supported (alpha_u "
                              f"{alpha_u.constant[0]}, alpha_v {alpha_v.constant[0]})")
        self.alpha = f32(alpha_u.constant[0])
        table, r_int = rough_interface(self.distribution, self.alpha, self.eta)
        self.internal_reflectance = f32(r_int)
        self.transmittance = param.Table(t=(Float, table))

    def static_key(self) -> tuple:
        return (self.distribution, self.sample_visible, self.nonlinear)

    def _transmittance(self, mu, active):
        """``t(μ)``, linear between the table's entries (Mitsuba's ``lerp_gather``)."""
        x = mu * float(TABLE_SIZE - 1)
        index = dr.minimum(UInt32(x), TABLE_SIZE - 2)
        v0, v1 = self.transmittance.gather("t", index, active, count=2)
        return dr.lerp(v0, v1, x - Float(index))

    def eval_pdf(self, si, wo, active=True):
        wi = si.wi
        ok = Bool(active) & (wi.z > 0) & (wo.z > 0)
        t_i = self._transmittance(wi.z, ok)
        t_o = self._transmittance(wo.z, ok)
        # Light the coating lets through reaches the base: that share steers to it.
        ps, pd = self.selection(1.0 - t_i, t_i)

        distr = MicrofacetDistribution(self.distribution, self.alpha,
                                       sample_visible=self.sample_visible)
        h = dr.normalize(wo + wi)
        D = distr.eval(h)
        g1_i = distr.smith_g1(wi, h)
        # The density of h, times the Jacobian 1 / (4 wo·h) of reflecting about it.
        if self.sample_visible:
            pdf_specular = D * distr.visible_g1(wi, h) / (4.0 * wi.z)
        else:
            pdf_specular = D * h.z / (4.0 * dr.dot(wo, h))
        pdf = ps * pdf_specular + pd * square_to_cosine_hemisphere_pdf(wo)

        F = fresnel(dr.dot(wi, h), self.eta)[0]
        specular = self.specular_reflectance.eval(si, ok) * (
            F * D * g1_i * distr.smith_g1(wo, h) / (4.0 * wi.z))
        diffuse = self.base_albedo(si, self.internal_reflectance, ok) * (
            (1.0 / np.pi) * self.inv_eta_2 * wo.z * t_i * t_o)
        return dr.select(ok, specular + diffuse, 0.0), dr.select(ok, pdf, 0.0)

    def sample(self, si, u1, u2, active=True):
        ok = Bool(active) & (si.wi.z > 0)
        t_i = self._transmittance(si.wi.z, ok)
        ps, _ = self.selection(1.0 - t_i, t_i)
        distr = MicrofacetDistribution(self.distribution, self.alpha,
                                       sample_visible=self.sample_visible)
        m, _ = distr.sample(si.wi, u2)
        wo = dr.select(u1 < ps, reflect(si.wi, m), square_to_cosine_hemisphere(u2))
        # As Mitsuba: the weight is the mixture's, whichever lobe drew wo.
        value, pdf = self.eval_pdf(si, wo, ok)
        ok &= pdf > 0
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(False),
                        eta=Float(1.0), null=Bool(False))
        return bs, dr.select(ok, value / pdf, 0.0)
