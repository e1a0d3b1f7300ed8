"""The pieces of the Disney ("principled") BSDFs that are not generic microfacet theory,
as Mitsuba's ``src/bsdfs/principledhelpers.h`` defines them (after B. Burley,
"Physically Based Shading at Disney", SIGGRAPH 2012 course notes, and "Extending the
Disney BRDF to a BSDF with Integrated Subsurface Scattering", 2015):

- the GTR1 ("generalized Trowbridge-Reitz", γ = 1) distribution of the clearcoat,
  ``D(m) = (α² − 1) / (π ln α² (1 + (α² − 1) cos²θm))``, sampled by ``D(m) cos θm``
  (Burley 2012, appendix B), and the isotropic Smith GGX shadowing of its fixed
  roughness 0.25;
- Schlick's Fresnel weight ``(1 − cos θ)⁵`` and the Schlick approximation Mitsuba uses,
  which takes the cosine on the transmitted side when the light leaves a denser medium;
- the principled Fresnel blend of the dielectric, metallic and tinted responses;
- roughness and anisotropy to the GGX roughnesses ``αx, αy`` (Burley 2012, appendix B);
- the macro/micro-surface side test of the sampled lobes;
- which optional lobes a scene gives (Mitsuba's ``get_flag``), the kind of each
  textured parameter, and the parameter reading both plugins share
  (:class:`DisneyBSDF`).
"""
from __future__ import annotations

from functools import lru_cache

from gptrace import param
from gptrace.backend import Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.core import color, variant
from gptrace.core.spectrum import CIE_MAX, CIE_MIN, CIE_SAMPLES, cie1931_table

from .bsdf import BSDF



def present(props, name: str) -> bool:
    """Whether the scene gives the lobe parameter ``name`` (Mitsuba's ``get_flag``): any
    value but an absent one or a float equal to 0 (a texture, an rgb or an integer 0
    count as given). Where it is false Mitsuba leaves the lobe out of the code."""
    if not props.has(name):
        return False
    v = props.d[name]
    return not (isinstance(v, float) and v == 0.0)


def read_texture(props, name: str, default: float):
    """A parameter Mitsuba reads with ``props.texture``: a plain number (or a constant
    spectrum) is a uniform value that nothing bounds-checks; an rgb is a reflectance,
    in [0, 1]."""
    v = props.d.get(name, default)
    plain = isinstance(v, (int, float)) or (
        isinstance(v, dict) and v.get("type") == "spectrum" and isinstance(v.get("value"),
                                                                           (int, float)))
    return props.texture(name, default, "unbounded" if plain else "reflectance")


class DisneyBSDF(BSDF):
    """What the principled plugins share: texture parameters (``TEXTURES``: name ->
    Mitsuba's default), lobes that exist where the scene gives their parameter
    (``FLAGS``, the ``static_key``) and sampling rates (``RATES``: attribute, name).
    Each texture and rate is a declared parameter of the subclass (packed per lane)."""

    TEXTURES: dict[str, float] = {}
    FLAGS: tuple[str, ...] = ()
    RATES: tuple[tuple[str, str], ...] = ()
    #: Parameters used at half their value (Mitsuba's ``diff_trans``, 0 to 2).
    HALVED: tuple[str, ...] = ()

    def __init_subclass__(cls, **kwargs):
        # The textures and rates first, then the subclass's own parameters (eta): the
        # order in which a group packs them and its kernel reads them.
        own = {k: v for k, v in vars(cls).items() if isinstance(v, param.Param)}
        for name in own:
            delattr(cls, name)
        for name in cls.TEXTURES:
            setattr(cls, name, param.texture())
        for attr, _ in cls.RATES:
            setattr(cls, attr, param.float())
        for name, declared in own.items():
            setattr(cls, name, declared)
        super().__init_subclass__(**kwargs)

    def __init__(self, props):
        super().__init__(props)
        for name, default in self.TEXTURES.items():
            setattr(self, name, read_texture(props, name, default))
        self.has = {name: present(props, name) for name in self.FLAGS}
        for attr, name in self.RATES:
            rate = props.float(name, 1.0)
            if rate < 0:
                raise props.error(f"'{name}' must not be negative (got {rate})")
            setattr(self, attr, rate)

    def static_key(self):
        return tuple(self.has[name] for name in self.FLAGS)

    def _value(self, name: str, si, active) -> Float:
        """A lobe's scalar parameter at ``si``; 0 where the scene leaves the lobe out."""
        if name in self.has and not self.has[name]:
            return Float(0.0)
        value = getattr(self, name).eval_1(si, active)
        return value / 2.0 if name in self.HALVED else value

    def _optional(self, name: str, si, active):
        """A lobe's scalar parameter at ``si``, None where the scene leaves it out."""
        return getattr(self, name).eval_1(si, active) if self.has[name] else None


@lru_cache(maxsize=None)
def _cie_y() -> Float:
    """CIE 1931 ȳ at 360, 365, ..., 830 nm, a device array (float32)."""
    return device_array(Float, cie1931_table()[1])


def luminance(value, wavelengths) -> Float:
    """The luminance of a colour as Mitsuba's ``luminance(value, wavelengths)`` gives it
    (``core/spectrum.h``): Rec. 709's in rgb, the value in mono, and in spectral the mean
    of ``ȳ(λ) value(λ)`` over the path's wavelengths, ȳ interpolated linearly between
    its 5 nm entries (Mitsuba's ``cie1931_y``) and not normalised: a white spectrum has
    the luminance ȳ at its wavelengths, not 1, which Mitsuba's tints divide by."""
    if variant.is_mono():
        return value[0]
    if not variant.is_spectral():
        return color.luminance(value)
    total = Float(0.0)
    for k in range(len(value)):
        lam = wavelengths[k]
        t = (lam - CIE_MIN) * ((CIE_SAMPLES - 1) / (CIE_MAX - CIE_MIN))
        inside = (lam >= CIE_MIN) & (lam <= CIE_MAX)
        i0 = dr.clip(UInt32(dr.select(inside, t, 0.0)), 0, CIE_SAMPLES - 2)
        w1 = t - Float(i0)
        y = dr.fma(1.0 - w1, dr.gather(Float, _cie_y(), i0, inside),
                   w1 * dr.gather(Float, _cie_y(), i0 + 1, inside))
        total += dr.select(inside, y, 0.0) * value[k]
    return total * (1.0 / len(value))


def tint(base_color, lum: Float):
    """The base colour normalised to luminance 1 (white where it is black)."""
    return dr.select(lum > 0.0, base_color / lum, 1.0)


def schlick_weight(cos_theta: Float) -> Float:
    """``(1 − cos θ)⁵``, the argument clamped to [0, 1]."""
    m = dr.clip(1.0 - cos_theta, 0.0, 1.0)
    return dr.square(dr.square(m)) * m


def schlick_r0(eta) -> Float:
    """The normal-incidence reflectance ``((η − 1) / (η + 1))²``."""
    return dr.square((eta - 1.0) / (eta + 1.0))


def schlick(r0, cos_theta_i: Float, eta):
    """Schlick's ``R0 + (1 − R0)(1 − cos θ)⁵`` at the interface of relative index
    ``eta``: ``cos θ`` is the incident cosine where the light enters the denser side
    and the transmitted one where it leaves it (beyond the critical angle that cosine
    is 0, and the result 1)."""
    outside = cos_theta_i >= 0.0
    eta = Float(eta)
    rcp_eta = dr.rcp(eta)
    eta_it = dr.select(outside, eta, rcp_eta)
    eta_ti = dr.select(outside, rcp_eta, eta)
    cos_theta_t = dr.safe_sqrt(dr.fma(-dr.fma(-cos_theta_i, cos_theta_i, 1.0),
                                      dr.square(eta_ti), 1.0))
    w = dr.select(eta_it > 1.0, schlick_weight(dr.abs(cos_theta_i)), schlick_weight(cos_theta_t))
    return dr.lerp(w, 1.0, r0)


def thin_fresnel(f_dielectric, spec_tint, base_color, lum, cos_theta_i, eta,
                 has_spec_tint: bool):
    """The thin sheet's reflection Fresnel term: the dielectric reflectance blended by
    ``spec_tint`` towards Schlick's of the tinted R0 (towards 0 without a tint)."""
    spectrum = variant.spectrum_type()
    f_schlick = spectrum(0.0)
    if has_spec_tint:
        f_schlick = schlick(tint(base_color, lum) * schlick_r0(eta), cos_theta_i, eta)
    return dr.lerp(spectrum(f_dielectric), f_schlick, spec_tint)


def principled_fresnel(f_dielectric, metallic, spec_tint, base_color, lum, cos_theta_i,
                       front, bsdf, eta, has_metallic: bool, has_spec_tint: bool):
    """The main specular lobe's Fresnel term: seen from outside, the dielectric
    reflectance weighted by ``(1 − metallic)(1 − spec_tint)`` plus Schlick's of the base
    colour (metallic) and of the tinted dielectric R0 (``spec_tint``); from inside only
    the dielectric's, weighted by the transmission lobe's ``bsdf`` weight."""
    eta = Float(eta)
    eta_it = dr.select(cos_theta_i >= 0.0, eta, dr.rcp(eta))
    spectrum = variant.spectrum_type()
    f_schlick = spectrum(0.0)
    if has_metallic:
        f_schlick += metallic * schlick(base_color, cos_theta_i, eta)
    if has_spec_tint:
        r0 = tint(base_color, lum) * schlick_r0(eta_it)
        f_schlick += (1.0 - metallic) * spec_tint * schlick(r0, cos_theta_i, eta)
    f_front = (1.0 - metallic) * (1.0 - spec_tint) * f_dielectric + f_schlick
    return dr.select(front, f_front, spectrum(bsdf * f_dielectric))


def burley_diffuse(fi: Float, fo: Float, cos_d: Float, roughness, flatness=None,
                   cos_sum: Float | None = None) -> Float:
    """The diffuse lobe's shape, times π / base colour: Burley's diffuse with
    retro-reflection (2015), ``fi``, ``fo`` the Schlick weights of θi, θo and
    ``cos_d`` the cosine of wo with the half vector; with ``flatness``, lerped towards
    the Hanrahan-Krueger fake subsurface term (``cos_sum`` = |cos θi| + |cos θo|)."""
    f_diff = (1.0 - 0.5 * fi) * (1.0 - 0.5 * fo)
    rr = 2.0 * roughness * dr.square(cos_d)
    lobe = f_diff + rr * (fo + fi + fo * fi * (rr - 1.0))
    if flatness is None:
        return lobe
    fss90 = rr / 2.0
    fss = dr.lerp(1.0, fss90, fo) * dr.lerp(1.0, fss90, fi)
    f_ss = 1.25 * (fss * (1.0 / cos_sum - 0.5) + 0.5)
    return dr.lerp(lobe, f_ss, flatness)


def sheen_color(base_color, wavelengths, sheen_tint=None):
    """The sheen's colour: white, tinted by ``sheen_tint`` towards the base colour's hue."""
    if sheen_tint is None:
        return Float(1.0)
    return dr.lerp(1.0, tint(base_color, luminance(base_color, wavelengths)), sheen_tint)


def roughness_to_alpha(anisotropic, roughness, has_anisotropic: bool):
    """(αx, αy) of the main GGX lobe: ``r²``, stretched by ``aspect = sqrt(1 − 0.9
    anisotropic)`` along x and shrunk along y; at least 0.001."""
    r2 = dr.square(roughness)
    if not has_anisotropic:
        a = dr.maximum(0.001, r2)
        return a, a
    aspect = dr.sqrt(1.0 - 0.9 * anisotropic)
    return dr.maximum(0.001, r2 / aspect), dr.maximum(0.001, r2 * aspect)


def pick_lobes(u1: Float, active: Bool, probabilities) -> list:
    """Masks of the lobe ``u1`` falls in: consecutive intervals of the given (normalised)
    probabilities, in order, and a last lobe that takes the rest of [0, 1)."""
    masks, edge = [], None
    for p in probabilities:
        if edge is None:
            masks.append(active & (u1 < p))
            edge = p
        else:
            masks.append(active & (u1 >= edge) & (u1 < edge + p))
            edge = edge + p
    masks.append(active & (u1 >= edge))
    return masks


def compatible(m: Array3f, wi: Array3f, wo: Array3f, cos_theta_i: Float,
               reflection: bool) -> Bool:
    """Whether ``wi`` and ``wo`` lie on the sides of the microfacet ``m`` (turned to
    ``wi``'s hemisphere) that a reflection, or a refraction, through it requires."""
    m_i = dr.mulsign(m, cos_theta_i)
    m_o = m_i if reflection else -m_i
    return (dr.dot(wi, m_i) > 0.0) & (dr.dot(wo, m_o) > 0.0)


class GTR1:
    """The clearcoat's isotropic GTR1 distribution of roughness ``alpha`` (< 1)."""

    def __init__(self, alpha):
        self.alpha = Float(alpha)

    def eval(self, m: Array3f) -> Float:
        alpha2 = dr.square(self.alpha)
        result = (alpha2 - 1.0) / (dr.pi * dr.log(alpha2) *
                                   (1.0 + (alpha2 - 1.0) * dr.square(m.z)))
        return dr.select(result * m.z > 1e-20, result, 0.0)

    def pdf(self, m: Array3f) -> Float:
        return dr.select(m.z < 0.0, 0.0, m.z * self.eval(m))

    def sample(self, u) -> Array3f:
        """A normal of density :meth:`pdf`: ``u.x`` gives the azimuth, ``u.y`` the
        inverted CDF of cos²θ."""
        sin_phi, cos_phi = dr.sincos(2.0 * dr.pi * u.x)
        alpha2 = dr.square(self.alpha)
        cos2 = (1.0 - dr.power(alpha2, 1.0 - u.y)) / (1.0 - alpha2)
        sin_theta = dr.sqrt(dr.maximum(0.0, 1.0 - cos2))
        cos_theta = dr.sqrt(dr.maximum(0.0, cos2))
        return Array3f(cos_phi * sin_theta, sin_phi * sin_theta, cos_theta)


def smith_ggx1(v: Array3f, m: Array3f, alpha: float) -> Float:
    """Isotropic Smith GGX ``G1`` of the clearcoat (1 at normal incidence, 0 where ``v``
    sees the back of ``m``)."""
    cos2 = dr.square(dr.abs(v.z))
    tan2 = (1.0 - cos2) / cos2
    result = 2.0 * dr.rcp(1.0 + dr.sqrt(1.0 + alpha * alpha * tan2))
    result = dr.select(v.z == 1.0, 1.0, result)
    return dr.select(dr.dot(v, m) * v.z <= 0.0, 0.0, result)


def clearcoat_g(wi: Array3f, wo: Array3f, m: Array3f, alpha: float = 0.25) -> Float:
    """Separable shadowing-masking of the clearcoat."""
    return smith_ggx1(wi, m, alpha) * smith_ggx1(wo, m, alpha)
