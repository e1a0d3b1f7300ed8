r"""``principled``: the Disney BSDF of B. Burley, "Extending the Disney BRDF to a BSDF
with Integrated Subsurface Scattering" (SIGGRAPH 2015 course notes), as Mitsuba's
``src/bsdfs/principled.cpp`` computes it (no subsurface scattering).

With ``brdf = (1 − metallic)(1 − spec_trans)``, ``bsdf = (1 − metallic) spec_trans``,
``η`` = ``eta`` (or ``2 / (1 − sqrt(0.08 specular)) − 1``) seen from ``wi``'s side,
``h`` the half vector of reflection (``wi + wo``) or refraction (``wi + η wo``) turned
to +z, ``D``, ``G`` the GGX distribution of :func:`~.principled_lobes.roughness_to_alpha`
with separable Smith shadowing and ``F`` the dielectric Fresnel at ``wi·h``::

    f |cos θo| =  F_p D G / (4 |cos θi|)                                  main specular
               +  sqrt(base_color) bsdf (1 − F) D G |(wi·h)(wo·h)|
                  / (|cos θi| (wi·h + η wo·h)²)                           transmission
               +  clearcoat / 4 · Schlick(0.04) D_GTR1 G_cc |cos θo|       clearcoat
               +  brdf base_color / π |cos θo| lerp(f_d + f_retro, f_ss, flatness)
               +  sheen (1 − metallic) (1 − h·wo)⁵ c_sheen |cos θo|        sheen

``F_p`` (:func:`~.principled_lobes.principled_fresnel`) blends the dielectric, metallic
and tinted responses from outside and is ``bsdf F`` from inside; the diffuse,
clearcoat and sheen lobes exist on the front side only, the main lobe on both (the
transmission carries radiance's ``1/η²``, not importance's). Sampling picks cosine-weighted diffuse, GTR1 clearcoat, or a GGX visible
normal (reflected or refracted) with the probabilities Mitsuba gives them (the sampling
rates times the lobe weights, the dielectric ``F`` splitting the main lobe) and
returns ``eval / pdf`` of the whole mixture at the sampled direction.

Every parameter but ``eta``, ``specular`` and the sampling rates is a texture; lobes
whose parameter the scene omits (or gives as the float 0) are left out of the kernel,
as Mitsuba decides at load time: that choice is the ``static_key``.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core import variant
from gptrace.core.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf
from gptrace.registry import register

from .bsdf import BSDFSample, radiance_scale
from .fresnel import fresnel, reflect, refract
from .microfacet import GGX, MicrofacetDistribution
from .principled_lobes import (GTR1, DisneyBSDF, burley_diffuse, clearcoat_g, compatible,
                               luminance, pick_lobes, principled_fresnel, roughness_to_alpha,
                               schlick, schlick_weight, sheen_color)


@register("bsdf", "principled")
class Principled(DisneyBSDF):
    variants = ("rgb", "spectral", "mono")
    #: Texture parameters and their defaults (Mitsuba's).
    TEXTURES = {"base_color": 0.5, "roughness": 0.5, "anisotropic": 0.0, "metallic": 0.0,
                "spec_trans": 0.0, "spec_tint": 0.0, "sheen": 0.0, "sheen_tint": 0.0,
                "clearcoat": 0.0, "clearcoat_gloss": 0.0, "flatness": 0.0}
    #: The parameters whose presence adds code (Mitsuba's ``m_has_*`` flags).
    FLAGS = ("anisotropic", "spec_trans", "sheen", "sheen_tint", "flatness", "spec_tint",
             "metallic", "clearcoat")
    #: Sampling rates (attribute, parameter).
    RATES = (("diffuse_rate", "diffuse_reflectance_sampling_rate"),
             ("specular_rate", "main_specular_sampling_rate"),
             ("clearcoat_rate", "clearcoat_sampling_rate"))
    eta = param.float()

    def __init__(self, props):
        super().__init__(props)
        self.eta = self._read_eta(props)

    def _read_eta(self, props) -> float:
        """``eta``, or the index whose normal-incidence reflectance is ``0.08 specular``;
        an index-matched interface (1, or specular 0) becomes 1.001 (or specular 1e-3)
        where there is transmission, which needs a refracting interface."""
        if props.has("eta") and props.has("specular"):
            raise props.error("give either 'eta' or 'specular', not both")
        transmissive = self.has["spec_trans"]
        if props.has("eta"):
            eta = np.float32(props.float("eta"))
            if not eta > 0:
                raise props.error(f"'eta' must be positive (got {props.raw('eta')})")
            if transmissive and eta == 1:
                eta = np.float32(1.001)
            return float(eta)
        specular = np.float32(props.float("specular", 0.5))
        if not 0 <= specular < 12.5:  # 0.08 specular < 1, or the index is negative
            raise props.error(f"'specular' must lie in [0, 12.5) (got {props.raw('specular')})")
        if transmissive and specular == 0:
            specular = np.float32(1e-3)
        # In float32, as Mitsuba computes it.
        one = np.float32(1)
        return float((one + one) / (one - np.sqrt(np.float32(0.08) * specular)) - one)

    # ---------------------------------------------------------------- parameters

    def _distribution(self, si, active) -> MicrofacetDistribution:
        ax, ay = roughness_to_alpha(self._value("anisotropic", si, active),
                                    self.roughness.eval_1(si, active),
                                    self.has["anisotropic"])
        return MicrofacetDistribution(GGX, ax, ay, True)

    def _probabilities(self, f, front, bsdf, brdf, clearcoat):
        """(diffuse, clearcoat, transmission, main reflection) probabilities of the
        lobes, normalised; from inside only the main lobe's reflection and refraction."""
        spec_rate = Float(self.specular_rate)
        reflect_p = dr.select(front, spec_rate * (1.0 - bsdf * (1.0 - f)), f)
        trans_p = (dr.select(front, spec_rate * bsdf * (1.0 - f), 1.0 - f)
                   if self.has["spec_trans"] else Float(0.0))
        clearcoat_p = (dr.select(front, 0.25 * clearcoat * Float(self.clearcoat_rate), 0.0)
                       if self.has["clearcoat"] else Float(0.0))
        diffuse_p = dr.select(front, brdf * Float(self.diffuse_rate), 0.0)
        rcp_total = dr.rcp(reflect_p + trans_p + clearcoat_p + diffuse_p)
        return (diffuse_p * rcp_total, clearcoat_p * rcp_total, trans_p * rcp_total,
                reflect_p * rcp_total)

    # ---------------------------------------------------------------- eval, pdf

    def eval_pdf(self, si, wo, active=True):
        wi = si.wi
        cos_i, cos_o = wi.z, wo.z
        active = Bool(active) & (cos_i != 0.0)  # perfectly grazing: nothing
        metallic = self._value("metallic", si, active)
        spec_trans = self._value("spec_trans", si, active)
        clearcoat = self._value("clearcoat", si, active)
        roughness = self.roughness.eval_1(si, active)
        base_color = self.base_color.eval(si, active)
        brdf = (1.0 - metallic) * (1.0 - spec_trans)
        bsdf = (1.0 - metallic) * spec_trans

        reflected, refracted = cos_i * cos_o > 0.0, cos_i * cos_o < 0.0
        front = cos_i > 0.0
        eta = Float(self.eta)
        inv_eta = dr.rcp(eta)
        eta_path = dr.select(front, eta, inv_eta)  # η seen from wi's side
        h = dr.normalize(wi + wo * dr.select(reflected, 1.0, eta_path))
        h = dr.mulsign(h, h.z)
        wi_h, wo_h = dr.dot(wi, h), dr.dot(wo, h)
        f = fresnel(wi_h, eta)[0]
        reflect_ok = compatible(h, wi, wo, cos_i, True)
        refract_ok = compatible(h, wi, wo, cos_i, False)

        distr = self._distribution(si, active)
        D, G = distr.eval(h), distr.G(wi, wo, h)
        value = variant.spectrum_type()(0.0)

        # Main specular reflection.
        spec_on = active & reflected & reflect_ok & (f > 0.0)
        spec_tint = self._value("spec_tint", si, active)
        lum = luminance(base_color, si.wavelengths) if self.has["spec_tint"] else Float(1.0)
        f_p = principled_fresnel(f, metallic, spec_tint, base_color, lum, wi_h, front, bsdf,
                                 eta, self.has["metallic"], self.has["spec_tint"])
        value += dr.select(spec_on, f_p * D * G / (4.0 * dr.abs(cos_i)), 0.0)

        # Specular transmission, with radiance's 1/η² (Veach 1997, §5.2; not importance's).
        if self.has["spec_trans"]:
            trans_on = active & (bsdf > 0.0) & refracted & refract_ok & (f < 1.0)
            inv_eta_path = dr.select(front, inv_eta, eta)
            t = dr.abs(radiance_scale(inv_eta_path) * (1.0 - f) * D * G * eta_path * eta_path *
                       wi_h * wo_h / (cos_i * dr.square(wi_h + eta_path * wo_h)))
            value += dr.select(trans_on, dr.sqrt(base_color) * bsdf * t, 0.0)

        # Clearcoat: GTR1 with roughness from 0.1 (gloss 0) to 0.001 (gloss 1).
        cc_distr = None
        if self.has["clearcoat"]:
            cc_distr = GTR1(dr.lerp(0.1, 0.001, self.clearcoat_gloss.eval_1(si, active)))
            cc_on = active & (clearcoat > 0.0) & reflected & reflect_ok & front
            cc = (clearcoat * 0.25) * schlick(0.04, wi_h, eta) * cc_distr.eval(h) * \
                clearcoat_g(wi, wo, h) * dr.abs(cos_o)
            value += dr.select(cc_on, cc, 0.0)

        # Diffuse with retro-reflection, flattened towards a fake subsurface term.
        diffuse_on = active & (brdf > 0.0) & reflected & front
        cos_d = dr.dot(h, wo)
        lobe = burley_diffuse(schlick_weight(dr.abs(cos_i)), schlick_weight(dr.abs(cos_o)),
                              cos_d, roughness, self._optional("flatness", si, active),
                              dr.abs(cos_o) + dr.abs(cos_i))
        value += dr.select(diffuse_on, brdf * dr.abs(cos_o) * base_color * (1.0 / dr.pi) * lobe,
                           0.0)

        # Sheen, tinted towards the base colour's hue. Mitsuba's vectorised variants
        # add it where the diffuse lobe is off too (spec_trans 1).
        if self.has["sheen"]:
            sheen = self.sheen.eval_1(si, active)
            sheen_on = active & (sheen > 0.0) & reflected & (1.0 - metallic > 0.0) & front
            s = sheen * (1.0 - metallic) * schlick_weight(dr.abs(cos_d)) * dr.abs(cos_o)
            c_sheen = sheen_color(base_color, si.wavelengths, self._optional("sheen_tint", si, active))
            value += dr.select(sheen_on, s * c_sheen, 0.0)

        # The density of sample(), the lobes' mixture. As Mitsuba's, it does not repeat
        # the value's tests: from inside without a transmission lobe, say, the value is
        # 0 and the density the main reflection's.
        diffuse_p, clearcoat_p, trans_p, reflect_p = self._probabilities(
            f, front, bsdf, brdf, clearcoat)
        if self.has["spec_trans"]:
            dwh_dwo = dr.abs(dr.select(reflected, dr.rcp(4.0 * wo_h),
                                       dr.square(eta_path) * wo_h /
                                       dr.square(wi_h + eta_path * wo_h)))
        else:
            dwh_dwo = dr.abs(dr.rcp(4.0 * wo_h))
        normal_pdf = distr.pdf(dr.mulsign(wi, cos_i), h)
        macro_reflect = reflect_ok & reflected
        pdf = dr.select(macro_reflect, reflect_p * normal_pdf * dwh_dwo, 0.0)
        pdf += dr.select(reflected, diffuse_p * square_to_cosine_hemisphere_pdf(wo), 0.0)
        if self.has["spec_trans"]:
            pdf += dr.select(refract_ok & refracted, trans_p * normal_pdf * dwh_dwo, 0.0)
        if cc_distr is not None:
            pdf += dr.select(macro_reflect, clearcoat_p * cc_distr.pdf(h) * dwh_dwo, 0.0)
        return dr.select(active, value, 0.0), dr.select(active, pdf, 0.0)

    # ---------------------------------------------------------------- sampling

    def sample(self, si, u1, u2, active=True):
        wi = si.wi
        cos_i = wi.z
        active = Bool(active) & (cos_i != 0.0)
        metallic = self._value("metallic", si, active)
        spec_trans = self._value("spec_trans", si, active)
        clearcoat = self._value("clearcoat", si, active)
        brdf = (1.0 - metallic) * (1.0 - spec_trans)
        bsdf = (1.0 - metallic) * spec_trans
        front = cos_i > 0.0

        distr = self._distribution(si, active)
        m = distr.sample(dr.mulsign(wi, cos_i), u2)[0]
        f, cos_t, eta_it, eta_ti = fresnel(dr.dot(wi, m), self.eta)
        # Without a transmission lobe nothing is sampled from inside.
        active &= front | (bsdf > 0.0)

        diffuse_p, clearcoat_p, trans_p, _ = self._probabilities(f, front, bsdf, brdf,
                                                                 clearcoat)
        # u1 picks a lobe: [diffuse | clearcoat | transmission | main reflection).
        pick_diffuse, pick_clearcoat, pick_trans, pick_reflect = pick_lobes(
            u1, active, (diffuse_p, clearcoat_p, trans_p))

        wo = Array3f(0.0)
        ok = Bool(True)
        w = reflect(wi, m)
        wo = dr.select(pick_reflect, w, wo)
        ok &= ~pick_reflect | (compatible(m, wi, w, cos_i, True) & (cos_i * w.z > 0.0))
        if self.has["spec_trans"]:
            w = refract(wi, cos_t, eta_ti, m)
            wo = dr.select(pick_trans, w, wo)
            ok &= ~pick_trans | (compatible(m, wi, w, cos_i, False) & (cos_i * w.z < 0.0))
        if self.has["clearcoat"]:
            gloss = self.clearcoat_gloss.eval_1(si, active)
            m_cc = GTR1(dr.lerp(0.1, 0.001, gloss)).sample(u2)
            w = reflect(wi, m_cc)
            wo = dr.select(pick_clearcoat, w, wo)
            ok &= ~pick_clearcoat | (compatible(m_cc, wi, w, cos_i, True) & (cos_i * w.z > 0.0))
        w = square_to_cosine_hemisphere(u2)
        wo = dr.select(pick_diffuse, w, wo)
        ok &= ~pick_diffuse | (cos_i * w.z > 0.0)
        active &= ok

        value, pdf = self.eval_pdf(si, wo, active)
        active &= pdf > 0.0
        bs = BSDFSample(wo=wo, pdf=dr.select(active, pdf, 0.0), delta=Bool(False),
                        eta=dr.select(pick_trans, eta_it, 1.0), null=Bool(False))
        return bs, dr.select(active, value / pdf, 0.0)
