"""``hair``: a hair fibre, the near-field model of Chiang et al., "A Practical and
Controllable Hair and Fur Model for Production Path Tracing" (EGSR 2016), with the
parameters of Mitsuba's ``src/bsdfs/hair.cpp``.

Frame: the fibre's tangent is the local +y axis (the shading frame's ``t``, along
∂p/∂v: the axis of a ``cylinder``); the cross section is the x-z plane, +z the normal.
A direction ``w`` has the longitudinal angle θ (``sin θ = w.y``, from the cross section)
and the azimuth ``φ = atan2(w.z, w.x)``. The offset across the fibre is not read from
the interaction: ``h = sin γi``, with γi the angle between ``wi`` projected into the
cross section and the normal, as on a real cylinder. One interaction is the whole walk
through the fibre, entering and leaving at the same point; the model is the same on
both sides of the surface.

With lobes p = 0 (R), 1 (TT), 2 (TRT) and the rest (p = 3)::

    f |cos θo| = Σ_{p<3} Mp(θi', θo; v_p) 2π Ap Np(Δφ) + M(θi, θo; v_3) A3

- ``Mp``: d'Eon et al. 2011's longitudinal lobe (eq. 6; in the log form of Jakob's
  note for κ = 1/v > 10) as a density over solid angle, uniform in φ; v from
  ``longitudinal_roughness`` β_m by Chiang's eq. 7, v_TT = v / 4, v_TRT = v_3 = 4 v
  (§4.1); θi' is θi tilted by the scales, by −2α, α and 4α (Chiang §4.3, α =
  ``scale_tilt``).
- ``Ap``: the attenuations of Chiang's eqs. 3-4: ``A0 = F``, ``A1 = (1 - F)² T``,
  ``A2 = A1 T F``, ``A3 = A2 F T / (1 - T F)``, with F the dielectric Fresnel
  reflectance at ``cos θi cos γi`` and T = exp(−σa 2 cos γt / cos θt) the transmittance
  of one crossing (γt by Bravais' index η' = √(η² − sin² θi) / cos θi, eq. 2).
- ``Np``: the trimmed logistic on [−π, π] (eq. 11) of scale s (``azimuthal_roughness``
  β_n by eq. 8) about the perfect deflection ``Φ = 2p γt − 2 γi + p π`` (eq. 10).

The density is the same sum with ``Ap`` replaced by its share of the luminances of all
four (Chiang §4.4), so with σa = 0 the value equals the density and the weight is 1.
:meth:`Hair.sample` picks p with ``u1`` (reused, rescaled, for Np), θo by d'Eon's
sampling of Mp (pbrt-v3's ``SampleMp``) and Δφ by inverting the trimmed logistic (p = 3:
uniform). Mitsuba 3.9.1 leaves the tilted angle of p = 3 at zero when it samples, so its
p = 3 samples all lie in the cross section (sin θo = 0) while its density says they
follow M(θi, θo; v_3); gptrace samples that lobe from the untilted θi, as its density
says (docs/validation.md).

Parameters (Mitsuba's names and defaults): ``eumelanin`` (1.3) and ``pheomelanin`` (0.2),
pigment concentrations, σa = eumelanin (0.419, 0.697, 1.37) + pheomelanin (0.187, 0.4,
1.05) (d'Eon et al. 2011), or instead ``sigma_a`` (a float, an rgb or a texture; not
with a pigment) times ``scale`` (1), in inverse fibre radii; ``int_ior`` (amber) and
``ext_ior`` (air), numbers or names, whose quotient is η; ``longitudinal_roughness`` and
``azimuthal_roughness`` (0.3 each, in [0, 1]; at 0 the lobes are deltas, and the value,
density and samples are 0, as in Mitsuba); ``scale_tilt`` (2, degrees). Negative
absorption, concentrations or scale, which Mitsuba accepts, are refused.

In the spectral variant, as Mitsuba 3.9.1's: the pigments absorb
``eumelanin R_eu(λ) + pheomelanin R_pheo(λ)``, R the sRGB model's spectra of the two
pigments' colours above (clamped to [0, 1] by its fetch, so eumelanin's blue 1.37 counts
as 1); ``sigma_a`` is a spectrum of any value (an ``rgb`` the model's spectrum of the
colour clamped to [0, 1], not an emitter's; a sampled spectrum itself); the lobes' shares weigh the attenuations by
Mitsuba's spectral luminance, the mean of ȳ(λ) A(λ) at the path's wavelengths. In mono
``sigma_a`` is its luminance (a sampled spectrum's of its RGB as a reflectance's,
unclipped), each share the attenuation itself; the pigments are
refused there, as Mitsuba fails on them ("srgb_model_eval(): invoked for a non-spectral
color type").
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from gptrace import param
from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.core import spectral_value, variant
from gptrace.core.srgb_model import srgb_model_eval
from gptrace.errors import VariantError
from gptrace.registry import register
from gptrace.textures.texture import ConstantTexture

from .bsdf import BSDF, BSDFSample
from .fresnel import fresnel
from .ior import dielectric_ior
from .principled_lobes import luminance

#: σa per unit concentration of each pigment, relative to the fibre radius (d'Eon et al.
#: 2011, as Mitsuba's constants).
EUMELANIN_SIGMA_A = (0.419, 0.697, 1.37)
PHEOMELANIN_SIGMA_A = (0.187, 0.4, 1.05)
#: The lobes with their own Mp and Np: R, TT, TRT; the remainder is p = P_MAX.
P_MAX = 3

f32 = np.float32


def _circ(x):
    """√(1 − x²), the cosine of an angle whose sine is x."""
    return dr.safe_sqrt(dr.fma(-x, x, 1.0))


def _i0(x):
    """The modified Bessel function I0 by the first eleven terms of its series."""
    result, x2 = Float(1.0), x * x
    xi, denom = x2, 4.0
    for i in range(1, 11):
        result = result + xi / denom
        xi = xi * x2                     # not in place: xi starts as x2 itself
        denom *= 4.0 * (i + 1.0) ** 2
    return result


def _log_i0(x):
    """log I0(x), by its asymptotic expansion above 12."""
    large = x + 0.5 * (dr.log(dr.rcp(2.0 * math.pi * x)) + dr.rcp(8.0 * x))
    return dr.select(x > 12.0, large, dr.log(_i0(x)))


def longitudinal(sin_theta_i, sin_theta_o, v):
    """Mp (d'Eon et al. 2011, eq. 6) / 2π: with κ = 1 / v, a density over solid angle
    ``exp(−κ sin θi sin θo) I0(κ cos θi cos θo) κ / (2 sinh κ) / 2π``, in the log form
    for κ > 10 (2 sinh κ ≈ e^κ)."""
    kappa = dr.rcp(v)
    c = _circ(sin_theta_i) * _circ(sin_theta_o) * kappa
    s = sin_theta_i * sin_theta_o * kappa
    log_form = dr.exp(-s + _log_i0(c) - kappa + 0.6931 + dr.log(0.5 * kappa))
    direct = dr.exp(-s) * _i0(c) * kappa / (2.0 * dr.sinh(kappa))
    return dr.select(kappa > 10.0, log_form, direct) * (1.0 / (2.0 * math.pi))


def _logistic(x, s):
    x = dr.abs(x)
    e = dr.exp(-x / s)
    return e / (s * dr.square(1.0 + e))


def _logistic_cdf(x, s):
    return dr.rcp(1.0 + dr.exp(-x / s))


def azimuthal(delta_phi, p: int, s, gamma_i, gamma_t):
    """Np: the logistic of scale s trimmed to [−π, π] (Chiang eq. 11) at Δφ − Φ (eq. 10),
    wrapped into [−π, π]."""
    phi = delta_phi - (2.0 * p * gamma_t - 2.0 * gamma_i + p * math.pi)
    two_pi = 2.0 * math.pi
    phi = phi - two_pi * dr.trunc(phi / two_pi)            # C's fmod
    phi = dr.select(phi < -math.pi, phi + two_pi, phi)
    phi = dr.select(phi > math.pi, phi - two_pi, phi)
    return _logistic(phi, s) / (_logistic_cdf(math.pi, s) - _logistic_cdf(-math.pi, s))


def _sample_trimmed_logistic(u, s):
    """The inverse of the trimmed logistic's distribution function at u."""
    lo = _logistic_cdf(-math.pi, s)
    k = _logistic_cdf(math.pi, s) - lo
    x = -s * dr.log(dr.rcp(u * k + lo) - 1.0)
    return dr.clip(x, -math.pi, math.pi)


@lru_cache(maxsize=1)
def _pigment_rows() -> tuple:
    c = spectral_value.texel_coefficients(np.array([EUMELANIN_SIGMA_A, PHEOMELANIN_SIGMA_A],
                                                   np.float32))
    return tuple(tuple(float(x) for x in row) for row in c)


def _pigment_coefficients():
    """The sRGB model's coefficients of the two pigments' σa colours, clamped to [0, 1]
    (Mitsuba's ``EUMELANIN_SRGB_COEFFS``, ``PHEOMELANIN_SRGB_COEFFS``), as literals."""
    return [Array3f(*row) for row in _pigment_rows()]


@register("bsdf", "hair")
class Hair(BSDF):
    variants = ("rgb", "spectral", "mono")
    sigma_a = param.texture()    # absorption per fibre radius (before ``scale``)
    scale = param.float()
    # The spectral variant's pigment concentrations (0 where sigma_a is given, which is
    # then 0 where they are: one kernel for both).
    eumelanin, pheomelanin = param.float(), param.float()
    eta = param.float()          # int_ior / ext_ior
    s = param.float()            # the azimuthal logistic's scale (eq. 8)
    v = param.float()            # the R lobe's longitudinal variance (eq. 7)
    # sin and cos of 2^k α, k = 0, 1, 2: the scales' tilts.
    sin_a, sin_2a, sin_4a = param.float(), param.float(), param.float()
    cos_a, cos_2a, cos_4a = param.float(), param.float(), param.float()

    def __init__(self, props):
        super().__init__(props)
        beta_m = props.float("longitudinal_roughness", 0.3)
        beta_n = props.float("azimuthal_roughness", 0.3)
        alpha = props.float("scale_tilt", 2.0)
        for name, b in (("longitudinal_roughness", beta_m), ("azimuthal_roughness", beta_n)):
            if not 0 <= b <= 1:
                raise props.error(f"'{name}' must lie in [0, 1] (got {b:g})")
        if not math.isfinite(alpha):
            raise props.error(f"'scale_tilt' must be finite (got {alpha!r})")
        int_ior = f32(dielectric_ior(props, "int_ior", "amber"))
        ext_ior = f32(dielectric_ior(props, "ext_ior", "air"))
        if int_ior == ext_ior:
            raise props.error(f"'int_ior' and 'ext_ior' must differ (both {float(int_ior):g})")
        self.eta = float(f32(int_ior / ext_ior))
        self._read_absorption(props)

        # Mitsuba's update(), in float32: the scale angles by the double-angle formulas.
        sin_k = [f32(math.sin(f32(math.radians(alpha))))]
        cos_k = [f32(math.sqrt(max(0.0, 1 - sin_k[0] ** 2)))]
        for _ in range(2):
            sin_k.append(f32(2 * cos_k[-1] * sin_k[-1]))
            cos_k.append(f32(cos_k[-1] ** 2 - sin_k[-2] ** 2))
        self.sin_a, self.sin_2a, self.sin_4a = (float(x) for x in sin_k)
        self.cos_a, self.cos_2a, self.cos_4a = (float(x) for x in cos_k)
        bm, bn = f32(beta_m), f32(beta_n)
        self.s = float(f32(math.sqrt(math.pi / 8)) *
                       f32(0.265 * bn + 1.194 * bn ** 2 + 5.372 * bn ** 22))
        self.v = float(f32(0.726 * bm + 0.812 * bm ** 2 + 3.7 * bm ** 20) ** 2)

    def _read_absorption(self, props):
        """σa from ``sigma_a`` and ``scale``, or from the two pigments."""
        pigments = props.has("eumelanin") or props.has("pheomelanin")
        if props.has("sigma_a") and pigments:
            raise props.error("give either 'sigma_a' or the pigments 'eumelanin'/"
                              "'pheomelanin', not both")
        self.eumelanin = self.pheomelanin = 0.0
        if props.has("sigma_a"):
            # Not a reflectance: unbounded, and refused below 0 as an emission is. In
            # spectral and mono as Mitsuba reads it there (a BSDF's texture: an rgb is an
            # srgb spectrum, not an emitter's D65 one; a sampled spectrum's mono value is
            # the luminance of its unbounded reflectance RGB).
            if variant.variant() != "rgb":
                self.sigma_a = props.texture("sigma_a", None, "unbounded")
                if self.sigma_a.constant is not None and np.any(self.sigma_a.constant < 0):
                    raise props.error("parameter 'sigma_a' must be non-negative (got "
                                      f"{np.round(self.sigma_a.constant, 6).tolist()})")
            else:
                self.sigma_a = props.texture("sigma_a", None, "emission")
            self.scale = props.float("scale", 1.0)
            if not self.scale >= 0:
                raise props.error(f"'scale' must be non-negative (got {self.scale:g})")
            return
        eu, pheo = props.float("eumelanin", 1.3), props.float("pheomelanin", 0.2)
        for name, c in (("eumelanin", eu), ("pheomelanin", pheo)):
            if not c >= 0:
                raise props.error(f"'{name}' must be a non-negative concentration (got {c:g})")
        if props.has("scale"):
            raise props.error("'scale' scales 'sigma_a', which is not given")
        if variant.is_mono():
            raise props.error("the pigments 'eumelanin'/'pheomelanin' have no absorption in "
                              "the mono variant (Mitsuba's hair fails on them there: give "
                              "'sigma_a')", VariantError)
        self.sigma_a = ConstantTexture(
            f32(eu) * f32(EUMELANIN_SIGMA_A) + f32(pheo) * f32(PHEOMELANIN_SIGMA_A))
        self.scale = 1.0
        if variant.is_spectral():
            self.sigma_a.set_spectral(spectral_value.uniform_record(0.0))
            self.eumelanin, self.pheomelanin = float(f32(eu)), float(f32(pheo))

    def _absorption(self, si, active):
        """σa at ``si``: the texture times ``scale``; in spectral plus the pigments'."""
        sigma_a = self.sigma_a.eval(si, active) * self.scale
        if variant.is_spectral():
            eu, pheo = _pigment_coefficients()
            sigma_a = sigma_a + (srgb_model_eval(eu, si.wavelengths) * self.eumelanin
                                 + srgb_model_eval(pheo, si.wavelengths) * self.pheomelanin)
        return sigma_a

    # --- The model's terms --------------------------------------------------------------

    def _variances(self):
        # As Float, so that what follows is float32 arithmetic both on a literal and on
        # a value gathered per lane (Python would fold literals in float64).
        v = Float(self.v)
        return (v, 0.25 * v, 4.0 * v, 4.0 * v)

    def _tilted(self, sin_theta_i, cos_theta_i, p: int):
        """(sin, |cos|) of θi tilted by the scales for lobe p: −2α, α, 4α (Chiang §4.3)."""
        if p == 0:
            s = sin_theta_i * self.cos_2a - cos_theta_i * self.sin_2a
            c = cos_theta_i * self.cos_2a + sin_theta_i * self.sin_2a
        else:
            sk, ck = (self.sin_a, self.cos_a) if p == 1 else (self.sin_4a, self.cos_4a)
            s = sin_theta_i * ck + cos_theta_i * sk
            c = cos_theta_i * ck - sin_theta_i * sk
        return s, dr.abs(c)

    def _incident(self, si, active):
        """What every method derives from ``wi``: γi, sin θi, cos θi, φi, γt and the
        attenuations Ap (Chiang eqs. 3-4)."""
        wi = si.wi
        proj = dr.safe_sqrt(dr.square(wi.x) + dr.square(wi.z))
        gamma = dr.select(proj == 0, 0.0, dr.safe_acos(wi.z / proj))
        gamma_i = dr.select(wi.x < 0, gamma, -gamma)
        h = dr.sin(gamma_i)
        sin_theta_i = wi.y
        cos_theta_i = _circ(sin_theta_i)
        phi_i = dr.atan2(wi.z, wi.x)
        eta = Float(self.eta)
        cos_theta_t = _circ(sin_theta_i / eta)
        eta_p = dr.safe_sqrt(eta * eta - dr.square(sin_theta_i)) / cos_theta_i  # eq. 2
        sin_gamma_t = h / eta_p
        gamma_t = dr.safe_asin(sin_gamma_t)
        sigma_a = self._absorption(si, active)
        T = dr.exp(-sigma_a * (2.0 * _circ(sin_gamma_t) / cos_theta_t))
        F = fresnel(cos_theta_i * _circ(h), eta)[0]
        a = [variant.spectrum_type()(F)]
        a.append(dr.square(1.0 - F) * T)
        a.append(a[1] * T * F)
        a.append(a[2] * F * T / (1.0 - T * F))
        return gamma_i, sin_theta_i, cos_theta_i, phi_i, gamma_t, a

    @staticmethod
    def _lobe_pdf(a, wavelengths=None):
        """Each lobe's share of the attenuations' luminance (Chiang §4.4; Mitsuba's
        luminance in each variant; the wavelengths only the spectral variant's reads)."""
        lum = [luminance(x, wavelengths) for x in a]
        total = lum[0] + lum[1] + lum[2] + lum[3]
        return [x / total for x in lum]

    def _sum(self, inc, sin_theta_o, delta_phi, weights):
        """Σ_{p<3} Mp 2π w_p Np + M_3 w_3 for the lobe weights w (attenuations or their
        shares)."""
        gamma_i, sin_theta_i, cos_theta_i, _, gamma_t, _ = inc
        v, s = self._variances(), Float(self.s)
        total = 0.0
        for p in range(P_MAX):
            sin_ip, _ = self._tilted(sin_theta_i, cos_theta_i, p)
            m = longitudinal(sin_ip, sin_theta_o, v[p]) * (2.0 * math.pi)
            total = total + m * azimuthal(delta_phi, p, s, gamma_i, gamma_t) * weights[p]
        return total + longitudinal(sin_theta_i, sin_theta_o, v[P_MAX]) * weights[P_MAX]

    def eval_pdf(self, si, wo, active=True):
        active = Bool(active)
        inc = self._incident(si, active)
        delta_phi = dr.atan2(wo.z, wo.x) - inc[3]
        value = self._sum(inc, wo.y, delta_phi, inc[5])
        pdf = self._sum(inc, wo.y, delta_phi, self._lobe_pdf(inc[5], si.wavelengths))
        # 0 where the sums are not finite (a grazing wi, a roughness of 0), as Mitsuba.
        value = dr.select(dr.isfinite(value) & active, value, 0.0)
        return value, dr.select(dr.isfinite(pdf) & active, pdf, 0.0)

    def sample(self, si, u1, u2, active=True):
        active = Bool(active)
        inc = self._incident(si, active)
        gamma_i, sin_theta_i, cos_theta_i, phi_i, gamma_t, a = inc
        lobe_pdf = self._lobe_pdf(a, si.wavelengths)

        # Choose the lobe p with u1, and rescale u1 to the chosen lobe's interval.
        p, u, u_phi = UInt32(0), Float(u1), u1 / lobe_pdf[0]
        for i in range(P_MAX):
            beyond = lobe_pdf[i] < u
            u = u - lobe_pdf[i]
            p = dr.select(beyond, i + 1, p)
            u_phi = dr.select(beyond, u / lobe_pdf[i + 1], u_phi)

        # θo from d'Eon's sampling of Mp about the (tilted) θi.
        v = self._variances()
        sin_ip, cos_ip, var = sin_theta_i, cos_theta_i, Float(v[P_MAX])
        for i in range(P_MAX):
            s_i, c_i = self._tilted(sin_theta_i, cos_theta_i, i)
            sin_ip, cos_ip = dr.select(p == i, s_i, sin_ip), dr.select(p == i, c_i, cos_ip)
            var = dr.select(p == i, v[i], var)
        cos_theta = 1.0 + var * dr.log(u2.x + (1.0 - u2.x) * dr.exp(-2.0 / var))
        sin_theta = _circ(cos_theta)
        cos_phi = dr.cos(2.0 * math.pi * u2.y)
        sin_theta_o = -cos_theta * sin_ip + sin_theta * cos_phi * cos_ip
        cos_theta_o = _circ(sin_theta_o)

        # Δφ about the perfect deflection Φ(p) (eq. 10); the remainder is uniform.
        perfect = 2.0 * Float(p) * gamma_t - 2.0 * gamma_i + Float(p) * math.pi
        logistic = _sample_trimmed_logistic(u_phi, Float(self.s))
        delta_phi = dr.select(p < P_MAX, perfect + logistic, 2.0 * math.pi * u_phi)
        sin_phi_o, cos_phi_o = dr.sincos(phi_i + delta_phi)
        wo = dr.normalize(Array3f(cos_theta_o * cos_phi_o, sin_theta_o,
                                  cos_theta_o * sin_phi_o))

        pdf = self._sum(inc, sin_theta_o, delta_phi, lobe_pdf)
        pdf = dr.select(dr.isfinite(pdf) & active, pdf, 0.0)
        value, _ = self.eval_pdf(si, wo, active)
        ok = active & (pdf > 0)
        weight = dr.select(ok, value / pdf, 0.0)
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(False),
                        eta=Float(1.0), null=Bool(False))
        return bs, weight
