"""``roughconductor``: a rough metal, the microfacet BRDF of Walter et al., "Microfacet
Models for Refraction through Rough Surfaces" (EGSR 2007), as Mitsuba's
``src/bsdfs/roughconductor.cpp``.

With the half vector ``h = normalize(wi + wo)``::

    f |cos θo| = F(wi·h, η + i k) D(h) G1(wi, h) G1(wo, h) / (4 cos θi)

for ``cos θi > 0``, ``cos θo > 0`` (one-sided), ``D`` and ``G1`` of
:class:`~.microfacet.MicrofacetDistribution` (``distribution`` beckmann or ggx, ``alpha``
or ``alpha_u``/``alpha_v``, ``sample_visible``; :func:`~.microfacet.read_distribution`).
Sampling draws ``h`` from the distribution and reflects ``wi`` about it, so the density
of ``wo`` is the density of ``h`` over ``4 wo·h``: with visible normals
``D(h) G1(wi, h) / (4 cos θi)``, the weight then being ``F G1(wo, h)``. The index
``eta``/``k``/``material`` is read as for ``conductor``; ``specular_reflectance``
(default 1) scales the value.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.registry import register

from .bsdf import BSDF, BSDFSample
from .conductor import conductor_fresnel, read_complex_ior
from .fresnel import reflect
from .microfacet import MicrofacetDistribution, read_distribution


@register("bsdf", "roughconductor")
class RoughConductor(BSDF):
    variants = ("rgb", "spectral", "mono")
    alpha_u = param.texture()
    alpha_v = param.texture()
    eta = param.texture()
    k = param.texture()
    # Mitsuba applies specular_reflectance only when it is given; its default here, 1,
    # multiplies exactly, which is the same.
    specular_reflectance = param.texture("specular_reflectance", 1.0, "reflectance")

    def __init__(self, props):
        super().__init__(props)
        self.eta, self.k = read_complex_ior(props)
        (self.distribution, self.alpha_u, self.alpha_v,
         self.sample_visible) = read_distribution(props)
        self.isotropic = self.alpha_u is self.alpha_v

    def static_key(self):
        return (self.distribution, self.sample_visible, self.isotropic)

    def _microfacets(self, si, active) -> MicrofacetDistribution:
        """The distribution at the roughness of each lane (a texture's channel average,
        as Mitsuba's ``eval_1``)."""
        alpha_u = self.alpha_u.eval_1(si, active)
        alpha_v = None if self.isotropic else self.alpha_v.eval_1(si, active)
        return MicrofacetDistribution(self.distribution, alpha_u, alpha_v, self.sample_visible)

    def eval_pdf(self, si, wo, active=True):
        wi = si.wi
        h = dr.normalize(wi + wo)
        # Both directions above the surface, and on the front of the microfacet h (which
        # G1 requires of eval and of sample, so the density has to agree).
        ok = (Bool(active) & (wi.z > 0) & (wo.z > 0) & (dr.dot(wi, h) > 0) &
              (dr.dot(wo, h) > 0))
        distr = self._microfacets(si, ok)
        D = distr.eval(h)
        ok &= D != 0
        g1_wi = distr.smith_g1(wi, h)
        value = (D * g1_wi * distr.smith_g1(wo, h) / (4.0 * wi.z) *
                 conductor_fresnel(self, si, dr.dot(wi, h), ok) *
                 self.specular_reflectance.eval(si, ok))
        if self.sample_visible:
            pdf = D * distr.visible_g1(wi, h) / (4.0 * wi.z)
        else:
            pdf = distr.pdf(wi, h) / (4.0 * dr.dot(wo, h))
        return dr.select(ok, value, 0.0), dr.select(ok, pdf, 0.0)

    def sample(self, si, u1, u2, active=True):
        wi = si.wi
        ok = Bool(active) & (wi.z > 0)
        distr = self._microfacets(si, ok)
        m, pdf_m = distr.sample(wi, u2)
        wo = reflect(wi, m)
        ok &= (pdf_m != 0) & (wo.z > 0)
        if self.sample_visible:
            weight = distr.smith_g1(wo, m) * distr.visible_weight(wi, m)
        else:
            weight = distr.G(wi, wo, m) * dr.dot(wi, m) / (wi.z * m.z)
        weight = (weight * conductor_fresnel(self, si, dr.dot(wi, m), ok) *
                  self.specular_reflectance.eval(si, ok))
        # The Jacobian of the reflection h -> wo: dω_o = 4 (wo·h) dω_h.
        pdf = pdf_m / (4.0 * dr.dot(wo, m))
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(False), eta=Float(1.0),
                        null=Bool(False))
        return bs, dr.select(ok, weight, 0.0)
