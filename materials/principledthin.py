r"""``principledthin``: the thin-surface Disney BSDF of B. Burley, "Extending the Disney
BRDF to a BSDF with Integrated Subsurface Scattering" (SIGGRAPH 2015 course notes),
as Mitsuba's ``src/bsdfs/principledthin.cpp`` computes it: a sheet with the same medium
on both sides, so the same from either side (``wi`` and ``wo`` are mirrored to
``wi.z > 0``) and without bending.

With ``st`` = ``spec_trans``, ``dt`` = ``diff_trans / 2``, ``η`` = ``eta`` (a texture),
``wo'`` = ``wo`` mirrored to the upper side, ``h = normalize(wi + wo')``, ``D``, ``G`` the
GGX distribution of roughness ``r`` (``D'``, ``G'`` of the roughness ``(0.65 η − 0.35) r``
that stands for the two interfaces of the sheet, Burley 2015, fig. 15) and ``F`` the
dielectric Fresnel at ``wi·h``::

    f |cos θo| =  st F_thin D G / (4 cos θi)                               reflection
               +  st base_color (1 − F) D' G' / (4 cos θi)                 transmission
               +  (1 − st)(1 − dt) base_color / π |cos θo| lerp(f_d + f_retro, f_ss, flatness)
               +  sheen (1 − st)(1 − dt) (1 − h·wo)⁵ c_sheen |cos θo|
               +  (1 − st) dt base_color / π |cos θo|                      diffuse transmission

(reflections for ``wo`` on ``wi``'s side, transmissions for the other side; ``F_thin``
blends ``F`` with the tinted Schlick term, :func:`~.principled_lobes.thin_fresnel`).
The specular transmission also needs ``wo·h < 0`` of ``wo`` itself, not of its mirror
image, as Mitsuba tests it; that makes it nonzero one way only for some pairs.
Sampling picks the specular reflection (GGX visible normals), the specular
transmission (the same reflected through the sheet), cosine-weighted reflection or
cosine-weighted transmission with probabilities ``st`` times the specular sampling
rates over 2 and ``(1 − st)(1 − dt)``, ``(1 − st) dt`` times the diffuse ones; it
returns ``eval / pdf`` of the whole mixture at the sampled direction, and ``eta`` 1.

Lobes whose parameter the scene omits (or gives as the float 0) are left out of the
kernel, as Mitsuba decides at load time: that choice is the ``static_key``.
"""
from __future__ import annotations

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core import variant
from gptrace.core.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf
from gptrace.registry import register

from .bsdf import BSDFSample
from .fresnel import fresnel, reflect
from .microfacet import GGX, MicrofacetDistribution
from .principled_lobes import (DisneyBSDF, burley_diffuse, compatible, luminance, pick_lobes,
                               roughness_to_alpha, schlick_weight, sheen_color, thin_fresnel)


@register("bsdf", "principledthin")
class PrincipledThin(DisneyBSDF):
    variants = ("rgb", "spectral", "mono")
    #: Texture parameters and their defaults (Mitsuba's).
    TEXTURES = {"base_color": 0.5, "roughness": 0.5, "anisotropic": 0.0, "spec_trans": 0.0,
                "spec_tint": 0.0, "sheen": 0.0, "sheen_tint": 0.0, "flatness": 0.0,
                "diff_trans": 0.0, "eta": 1.5}
    #: The parameters whose presence adds code (Mitsuba's ``m_has_*`` flags).
    FLAGS = ("anisotropic", "spec_trans", "sheen", "sheen_tint", "flatness", "spec_tint",
             "diff_trans")
    #: Sampling rates (attribute, parameter).
    RATES = (("spec_reflect_rate", "specular_reflectance_sampling_rate"),
             ("spec_trans_rate", "specular_transmittance_sampling_rate"),
             ("diffuse_reflect_rate", "diffuse_reflectance_sampling_rate"),
             ("diffuse_trans_rate", "diffuse_transmittance_sampling_rate"))
    HALVED = ("diff_trans",)  # Mitsuba's range 0 to 2, used from 0 to 1

    def __init__(self, props):
        super().__init__(props)
        if self.eta.constant is not None and not self.eta.constant.min() > 0:
            raise props.error(f"'eta' must be positive (got {self.eta.constant.tolist()})")

    # ---------------------------------------------------------------- parameters

    def _distributions(self, si, active, roughness, eta):
        """(the reflection's GGX, the transmission's, of the roughness scaled by η)."""
        anisotropic = self._value("anisotropic", si, active)
        aniso = self.has["anisotropic"]
        reflection = MicrofacetDistribution(GGX, *roughness_to_alpha(anisotropic, roughness,
                                                                     aniso))
        scaled = (0.65 * eta - 0.35) * roughness
        transmission = MicrofacetDistribution(GGX, *roughness_to_alpha(anisotropic, scaled,
                                                                       aniso))
        return reflection, transmission

    def _probabilities(self, spec_trans, diff_trans):
        """(specular reflection, specular transmission, diffuse reflection, diffuse
        transmission) probabilities of the lobes, normalised."""
        if self.has["spec_trans"]:
            sr = spec_trans * Float(self.spec_reflect_rate) / 2.0
            st = spec_trans * Float(self.spec_trans_rate) / 2.0
        else:
            sr = st = Float(0.0)
        dr_p = Float(self.diffuse_reflect_rate) * (1.0 - spec_trans) * (1.0 - diff_trans)
        dt_p = (Float(self.diffuse_trans_rate) * (1.0 - spec_trans) * diff_trans
                if self.has["diff_trans"] else Float(0.0))
        rcp_total = dr.rcp(sr + st + dr_p + dt_p)
        return sr * rcp_total, st * rcp_total, dr_p * rcp_total, dt_p * rcp_total

    # ---------------------------------------------------------------- eval, pdf

    def eval_pdf(self, si, wo, active=True):
        cos_i = si.wi.z
        active = Bool(active) & (cos_i != 0.0)  # perfectly grazing: nothing
        roughness = self.roughness.eval_1(si, active)
        spec_trans = self._value("spec_trans", si, active)
        diff_trans = self._value("diff_trans", si, active)
        eta = self.eta.eval_1(si, active)
        base_color = self.base_color.eval(si, active)

        # The sheet is the same from both sides: look from the upper one.
        wi, wo_t = dr.mulsign(si.wi, cos_i), dr.mulsign(wo, cos_i)
        cos_i, cos_o = dr.abs(cos_i), wo_t.z
        reflected, transmitted = cos_o > 0.0, cos_o < 0.0
        wo_r = Array3f(wo_t.x, wo_t.y, dr.abs(wo_t.z))  # transmission: reflected, then flipped
        h = dr.normalize(wi + wo_r)
        reflect_ok = compatible(h, wi, wo_t, wi.z, True)
        transmit_ok = compatible(h, wi, wo_t, wi.z, False)
        p_sr, p_st, p_dr, p_dt = self._probabilities(spec_trans, diff_trans)
        value, pdf = variant.spectrum_type()(0.0), Float(0.0)

        if self.has["spec_trans"]:
            f = fresnel(dr.dot(wi, h), eta)[0]
            distr, distr_t = self._distributions(si, active, roughness, eta)
            spec_tint = self._value("spec_tint", si, active)
            lum = luminance(base_color, si.wavelengths) if self.has["spec_tint"] else Float(1.0)
            f_thin = thin_fresnel(f, spec_tint, base_color, lum, dr.dot(wi, h), eta,
                                  self.has["spec_tint"])
            sr_on = active & (spec_trans > 0.0) & reflected & reflect_ok
            value += dr.select(sr_on, spec_trans * f_thin * distr.eval(h) *
                               distr.G(wi, wo_t, h) / (4.0 * cos_i), 0.0)
            st_on = active & transmitted & (spec_trans > 0.0) & transmit_ok
            value += dr.select(st_on, spec_trans * base_color * (1.0 - f) * distr_t.eval(h) *
                               distr_t.G(wi, wo_t, h) / (4.0 * cos_i), 0.0)
            dwh_dwo = dr.abs(dr.rcp(4.0 * dr.dot(wo_r, h)))
            pdf += dr.select(reflect_ok & reflected, p_sr * distr.pdf(wi, h) * dwh_dwo, 0.0)
            pdf += dr.select(transmit_ok & transmitted, p_st * distr_t.pdf(wi, h) * dwh_dwo,
                             0.0)

        # Diffuse with retro-reflection and fake subsurface, and sheen.
        diffuse_on = active & reflected & (spec_trans < 1.0) & (diff_trans < 1.0)
        cos_d = dr.dot(h, wo_t)
        lobe = burley_diffuse(schlick_weight(cos_i), schlick_weight(dr.abs(cos_o)), cos_d,
                              roughness, self._optional("flatness", si, active),
                              dr.abs(cos_o) + cos_i)
        weight = (1.0 - spec_trans) * (1.0 - diff_trans)
        diffuse = cos_o * base_color * (1.0 / dr.pi) * lobe
        if self.has["sheen"]:
            c_sheen = sheen_color(base_color, si.wavelengths, self._optional("sheen_tint", si, active))
            diffuse += self.sheen.eval_1(si, active) * schlick_weight(dr.abs(cos_d)) * \
                c_sheen * dr.abs(cos_o)
        value += dr.select(diffuse_on, weight * diffuse, 0.0)
        pdf += dr.select(reflected, p_dr * square_to_cosine_hemisphere_pdf(wo_t), 0.0)

        # Lambertian transmission.
        if self.has["diff_trans"]:
            dt_on = active & transmitted & (spec_trans < 1.0) & (diff_trans > 0.0)
            value += dr.select(dt_on, (1.0 - spec_trans) * diff_trans * base_color *
                               (1.0 / dr.pi) * dr.abs(cos_o), 0.0)
            pdf += dr.select(transmitted, p_dt * square_to_cosine_hemisphere_pdf(-wo_t), 0.0)
        return dr.select(active, value, 0.0), dr.select(active, pdf, 0.0)

    # ---------------------------------------------------------------- sampling

    def sample(self, si, u1, u2, active=True):
        cos_i = si.wi.z
        active = Bool(active) & (cos_i != 0.0)
        roughness = self.roughness.eval_1(si, active)
        spec_trans = self._value("spec_trans", si, active)
        diff_trans = self._value("diff_trans", si, active)
        wi = dr.mulsign(si.wi, cos_i)

        p_sr, p_st, p_dr, _ = self._probabilities(spec_trans, diff_trans)
        # u1 picks a lobe: [specular reflection | transmission | diffuse reflection |
        # diffuse transmission).
        pick_sr, pick_st, pick_dr, pick_dt = pick_lobes(u1, active, (p_sr, p_st, p_dr))
        if not self.has["diff_trans"]:
            pick_dt = Bool(False)

        wo = Array3f(0.0)
        ok = Bool(True)
        if self.has["spec_trans"]:
            eta = self.eta.eval_1(si, active)
            distr, distr_t = self._distributions(si, active, roughness, eta)
            m = distr.sample(wi, u2)[0]
            w = reflect(wi, m)
            wo = dr.select(pick_sr, w, wo)
            ok &= ~pick_sr | (compatible(m, wi, w, wi.z, True) & (w.z > 0.0))
            m = distr_t.sample(wi, u2)[0]
            w = reflect(wi, m)
            w = Array3f(w.x, w.y, -w.z)  # no bending through a thin sheet
            wo = dr.select(pick_st, w, wo)
            ok &= ~pick_st | (compatible(m, wi, w, wi.z, False) & (w.z < 0.0))
        w = square_to_cosine_hemisphere(u2)
        wo = dr.select(pick_dr, w, wo)
        wo = dr.select(pick_dt, -w, wo)
        wo = dr.mulsign(wo, cos_i)  # back to si.wi's side
        active &= ok

        value, pdf = self.eval_pdf(si, wo, active)
        active &= pdf > 0.0
        bs = BSDFSample(wo=wo, pdf=dr.select(active, pdf, 0.0), delta=Bool(False),
                        eta=Float(1.0), null=Bool(False))
        return bs, dr.select(active, value / pdf, 0.0)
