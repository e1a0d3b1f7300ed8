r"""``roughdielectric``: a rough interface between two dielectrics (frosted glass).

The microfacet BSDF of Walter et al., "Microfacet Models for Refraction through Rough
Surfaces" (EGSR 2007), as Mitsuba's ``src/bsdfs/roughdielectric.cpp`` computes it, with
``eta = int_ior / ext_ior`` (they must differ), ``η`` the relative index seen from
``wi``'s side (``eta``, or ``1 / eta`` for ``wi.z < 0``), ``D`` and the separable Smith
``G`` of :mod:`materials.microfacet` and ``F = fresnel(wi·m, eta)``:

- reflection (``wi.z wo.z > 0``), ``m = normalize(wi + wo)``:
  ``f |cos θo| = F D G / (4 |cos θi|)``;
- refraction, ``m = normalize(wi + η wo)`` turned to the +z side:
  ``f |cos θo| = |(1 - F) D G (wi·m)(wo·m) / (cos θi (wi·m + η wo·m)²)|``, eq. 21 with
  the radiance scale ``1/η²`` of crossing the interface (Veach 1997, §5.2), η² times
  that tracing importance (:func:`materials.bsdf.radiance_scale`);

times ``specular_reflectance`` or ``specular_transmittance``; zero unless ``wi`` and
``wo`` lie each on the side of ``m`` that their own hemisphere faces.

Sampling draws ``m`` from the distribution seen from ``wi`` mirrored to the +z side
(visible normals, or ``D cos θm`` with Walter's roughness scaled by
``1.2 - 0.2 sqrt|cos θi|`` when ``sample_visible`` is false), then ``u1 <= F`` reflects
about ``m`` and otherwise refracts through it. The density is the normal's times ``F``
or ``1 - F`` times the Jacobian ``|dm/dwo|``: ``1 / (4 |wo·m|)`` for reflection,
``η² |wo·m| / (wi·m + η wo·m)²`` for refraction (eqs. 14, 16). Refraction sets
``bs.eta = eta_it``. The weight is ``f |cos θo| / pdf``; without visible normals that
keeps the ratio ``D / D'`` of the distribution to the widened one, which Mitsuba 3.9.1
drops (its weight there is not its own eval over pdf: a bias gptrace does not copy).

``distribution``, ``alpha``/``alpha_u``/``alpha_v`` (textures) and ``sample_visible`` as
for every microfacet BSDF (:func:`materials.microfacet.read_distribution`).
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, dr
from gptrace.registry import register

from .bsdf import BSDFSample, radiance_scale, transports_importance
from .dielectric import GlassInterface
from .fresnel import fresnel, reflect, refract
from .microfacet import MicrofacetDistribution, read_distribution


@register("bsdf", "roughdielectric")
class RoughDielectric(GlassInterface):
    variants = ("rgb", "spectral", "mono")
    alpha_u = param.texture()
    alpha_v = param.texture()
    smooth = True

    def __init__(self, props):
        super().__init__(props, distinct=True)
        self.distribution, self.alpha_u, self.alpha_v, self.sample_visible = \
            read_distribution(props)

    def static_key(self):
        return (self.distribution, self.sample_visible)

    def _distributions(self, si, active, cos_theta_i):
        """(the distribution at ``si``, the one normals are sampled from): Walter's
        widened lobe when visible normals are not sampled, which lowers the weights'
        variance (Walter et al. 2007, §5.3)."""
        alpha_u = self.alpha_u.eval_1(si, active)
        alpha_v = alpha_u if self.alpha_v is self.alpha_u else self.alpha_v.eval_1(si, active)
        distr = MicrofacetDistribution(self.distribution, alpha_u, alpha_v, self.sample_visible)
        if self.sample_visible:
            return distr, distr
        widened = MicrofacetDistribution(self.distribution, alpha_u, alpha_v, False)
        # Scaled after the 1e-4 clamp, as Mitsuba's scale_alpha.
        scale = 1.2 - 0.2 * dr.sqrt(dr.abs(cos_theta_i))
        widened.alpha_u, widened.alpha_v = widened.alpha_u * scale, widened.alpha_v * scale
        return distr, widened

    def eval_pdf(self, si, wo, active=True):
        wi = si.wi
        cos_i, cos_o = wi.z, wo.z
        active = Bool(active) & (cos_i != 0)  # perfectly grazing: nothing
        reflected = cos_i * cos_o > 0
        front = cos_i > 0
        inv_eta = dr.rcp(self.eta)
        eta = dr.select(front, self.eta, inv_eta)       # η seen from wi's side
        m = dr.normalize(wi + wo * dr.select(reflected, 1.0, eta))
        m = dr.mulsign(m, m.z)
        dot_wi_m, dot_wo_m = dr.dot(wi, m), dr.dot(wo, m)
        # Each direction on the side of m its own hemisphere faces (G1 would be 0
        # otherwise; the density needs the same test).
        active &= (dot_wi_m * cos_i > 0) & (dot_wo_m * cos_o > 0)

        distr, sample_distr = self._distributions(si, active, cos_i)
        D, G = distr.eval(m), distr.G(wi, wo, m)
        F = fresnel(dot_wi_m, self.eta)[0]
        eval_r, eval_t = active & reflected, active & ~reflected
        value_r = F * D * G / (4.0 * dr.abs(cos_i))
        # Walter's η² (eq. 21) cancels against the radiance scale 1/η² (not importance's).
        value_t = dr.abs((1.0 - F) * D * G * dot_wi_m * dot_wo_m /
                         (cos_i * dr.square(dot_wi_m + eta * dot_wo_m)))
        if transports_importance():
            value_t = value_t * dr.square(eta)
        value = dr.select(eval_r, value_r * self.specular_reflectance.eval(si, eval_r),
                          value_t * self.specular_transmittance.eval(si, eval_t))

        pdf = sample_distr.pdf(dr.mulsign(wi, cos_i), m) * dr.select(reflected, F, 1.0 - F)
        dwh_dwo = dr.select(reflected, dr.rcp(4.0 * dot_wo_m),
                            eta * eta * dot_wo_m / dr.square(dot_wi_m + eta * dot_wo_m))
        return dr.select(active, value, 0.0), dr.select(active, pdf * dr.abs(dwh_dwo), 0.0)

    def sample(self, si, u1, u2, active=True):
        wi = si.wi
        cos_i = wi.z
        active = Bool(active) & (cos_i != 0)
        distr, sample_distr = self._distributions(si, active, cos_i)
        m, pdf = sample_distr.sample(dr.mulsign(wi, cos_i), u2)
        active &= pdf != 0

        F, cos_t, eta_it, eta_ti = fresnel(dr.dot(wi, m), self.eta)
        reflected = active & (u1 <= F)
        refracted = active & ~reflected
        pdf *= dr.select(reflected, F, 1.0 - F)
        eta_o = dr.select(reflected, 1.0, eta_it)
        wo = dr.select(reflected, reflect(wi, m), refract(wi, cos_t, eta_ti, m))
        dot_wi_m, dot_wo_m = dr.dot(wi, m), dr.dot(wo, m)
        # A sample is valid where eval_pdf finds it again: on the side its lobe says, each
        # direction on the side of m its hemisphere faces. Elsewhere G is 0 and the sample
        # fails (Mitsuba returns weight 0 there, with a nonzero pdf).
        crossed = cos_i * wo.z < 0
        active &= dr.select(reflected, cos_i * wo.z > 0, crossed) & \
            (dot_wi_m * cos_i > 0) & (dot_wo_m * wo.z > 0)
        weight = dr.select(reflected, self.specular_reflectance.eval(si, reflected),
                           self.specular_transmittance.eval(si, refracted) * radiance_scale(eta_ti))
        dwh_dwo = dr.select(reflected, dr.rcp(4.0 * dot_wo_m), dr.square(eta_o) * dot_wo_m /
                            dr.square(dot_wi_m + eta_o * dot_wo_m))
        if self.sample_visible:
            # D G1(wi) |wi·m| / cos θi of the density cancels all of f but G1(wo) (and,
            # for Beckmann, the ratio of f's G1 to the density's: visible_weight).
            weight *= distr.smith_g1(wo, m) * distr.visible_weight(dr.mulsign(wi, cos_i), m)
        else:
            # The density's D' cos θm of the widened lobe leaves D / D'. Mitsuba 3.9.1
            # drops that ratio, so its weight is not its f |cos θo| / pdf here; this is.
            d_sampled = sample_distr.eval(m)
            ratio = dr.select(d_sampled > 0, distr.eval(m) / d_sampled, 0.0)
            weight *= ratio * distr.G(wi, wo, m) * dot_wi_m / (cos_i * m.z)
        bs = BSDFSample(wo=wo, pdf=dr.select(active, pdf * dr.abs(dwh_dwo), 0.0),
                        delta=Bool(False), eta=eta_o, null=Bool(False))
        return bs, dr.select(active, weight, 0.0)
