"""Microfacet distributions: ``beckmann`` and ``ggx``, isotropic or anisotropic.

As Mitsuba defines them in ``include/mitsuba/render/microfacet.h`` (after Walter et
al., "Microfacet Models for Refraction through Rough Surfaces", EGSR 2007):

- ``D(m)``: Beckmann ``exp(-((mx/αu)² + (my/αv)²) / cos²θ) / (π αu αv cos⁴θ)``; GGX
  ``1 / (π αu αv ((mx/αu)² + (my/αv)² + mz²)²)``; set to 0 where ``D cos θ <= 1e-20``;
- Smith's *separable* shadowing-masking ``G = G1(wi, m) G1(wo, m)``, with GGX's exact
  ``G1 = 2 / (1 + sqrt(1 + tan²θα))`` and Beckmann's rational approximation (< 0.35 %
  error), ``G1 = 0`` where ``v`` sees the back of the microfacet;
- sampling of the visible normals (Heitz and d'Eon, "Importance Sampling Microfacet-
  Based BSDFs using the Distribution of Visible Normals", EGSR 2014), pdf
  ``D(m) G1(wi, m) |wi·m| / cos θi``: for GGX by Heitz's projected-disk method ("A
  Simpler and Exact Sampling Routine for the GGX Distribution of Visible Normals",
  2017), for Beckmann by Jakob's numerical inversion ("An Improved Visible Normal
  Sampling Routine for the Beckmann Distribution", 2014); or of ``D(m) cos θm``.
  Jakob's routine inverts the exact distribution of visible normals, so Beckmann's
  density takes the exact G1 of wi (:meth:`MicrofacetDistribution.visible_g1`) and the
  BSDFs' weights the ratio of the two (``visible_weight``), where Mitsuba 3.9.1 takes the
  approximation and biases its weights by up to 0.3% at grazing angles
  (docs/mitsuba-findings.md, finding 14).

Roughnesses below 1e-4 are clamped to 1e-4. ``αu`` is the roughness along the shading
frame's ``s`` (local x), ``αv`` along ``t`` (local y).
"""
from __future__ import annotations

import math
from contextlib import contextmanager

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.warp import square_to_uniform_disk_concentric

BECKMANN, GGX = "beckmann", "ggx"
INV_SQRT_PI = 1.0 / math.sqrt(math.pi)
#: Set by :func:`mitsuba_visible_density`.
_MITSUBA_DENSITY = False


@contextmanager
def mitsuba_visible_density():
    """Inside it, Beckmann's visible-normal densities and weights take Mitsuba 3.9.1's
    approximate G1 of wi (:meth:`MicrofacetDistribution.visible_g1`), which is not its
    samples' density: for comparing pdfs and weights with Mitsuba's plugins lane by lane.
    Read when a kernel is traced."""
    global _MITSUBA_DENSITY
    before, _MITSUBA_DENSITY = _MITSUBA_DENSITY, True
    try:
        yield
    finally:
        _MITSUBA_DENSITY = before


def read_distribution(props, default_alpha: float = 0.1, anisotropic: bool = True):
    """``(distribution, alpha_u, alpha_v, sample_visible)`` from a BSDF's properties,
    with Mitsuba's rules: ``alpha`` or both of ``alpha_u``/``alpha_v``, never both
    forms; the alphas may be textures (their channel average is used, as by Mitsuba's
    eval_1)."""
    dist = props.string("distribution", BECKMANN).lower()
    if dist not in (BECKMANN, GGX):
        raise props.error(f"distribution '{dist}' is not 'beckmann' or 'ggx'")
    has_u, has_v = props.has("alpha_u"), props.has("alpha_v")
    if props.has("alpha") and (has_u or has_v):
        raise props.error("give either 'alpha' or 'alpha_u'/'alpha_v', not both")
    if has_u != has_v:
        raise props.error("'alpha_u' and 'alpha_v' must be given together")
    if has_u and not anisotropic:
        raise props.error("this BSDF does not take anisotropic roughness (alpha_u, alpha_v)")
    if has_u:
        alpha_u = props.texture("alpha_u", default_alpha, "unbounded")
        alpha_v = props.texture("alpha_v", default_alpha, "unbounded")
    else:
        alpha_u = alpha_v = props.texture("alpha", default_alpha, "unbounded")
    for name, t in (("alpha", alpha_u), ("alpha", alpha_v)):
        if t.constant is not None and t.constant[0] < 0:
            raise props.error(f"'{name}' must be positive (got {t.constant[0]})")
    return dist, alpha_u, alpha_v, props.bool("sample_visible", True)


class MicrofacetDistribution:
    """One distribution at the lanes' roughnesses (Python floats or ``Float`` arrays)."""

    def __init__(self, kind: str, alpha_u, alpha_v=None, sample_visible: bool = True):
        if kind not in (BECKMANN, GGX):
            raise ValueError(f"unknown microfacet distribution {kind!r}")
        self.kind = kind
        self.alpha_u = dr.maximum(Float(alpha_u), 1e-4)
        self.alpha_v = self.alpha_u if alpha_v is None else dr.maximum(Float(alpha_v), 1e-4)
        self.sample_visible = bool(sample_visible)

    def eval(self, m: Array3f) -> Float:
        """The normal distribution ``D(m)``."""
        au, av = self.alpha_u, self.alpha_v
        cos2 = dr.square(m.z)
        if self.kind == BECKMANN:
            result = dr.exp(-(dr.square(m.x / au) + dr.square(m.y / av)) / cos2) / \
                (dr.pi * au * av * dr.square(cos2))
        else:
            result = dr.rcp(dr.pi * au * av * dr.square(
                dr.square(m.x / au) + dr.square(m.y / av) + dr.square(m.z)))
        # Avoids numerical trouble in later stages of the models (as Mitsuba).
        return dr.select(result * m.z > 1e-20, result, 0.0)

    def smith_g1(self, v: Array3f, m: Array3f) -> Float:
        """Smith's shadowing-masking for one direction ``v`` and microfacet normal ``m``."""
        xy_alpha_2 = dr.square(self.alpha_u * v.x) + dr.square(self.alpha_v * v.y)
        tan_theta_alpha_2 = xy_alpha_2 / dr.square(v.z)
        if self.kind == BECKMANN:
            a = dr.rsqrt(tan_theta_alpha_2)
            a2 = dr.square(a)
            result = dr.select(a >= 1.6, 1.0,
                               (3.535 * a + 2.181 * a2) / (1.0 + 2.276 * a + 2.577 * a2))
        else:
            result = 2.0 / (1.0 + dr.sqrt(1.0 + tan_theta_alpha_2))
        result = dr.select(xy_alpha_2 == 0, 1.0, result)        # normal incidence
        # The back of a microfacet is invisible from the front, and vice versa.
        return dr.select(dr.dot(v, m) * v.z <= 0, 0.0, result)

    def visible_g1(self, v: Array3f, m: Array3f) -> Float:
        """The G1 of the density of visible normals that :meth:`sample` draws,
        ``D(m) G1(v, m) |v·m| / cos θv``. For GGX it is :meth:`smith_g1`. For Beckmann
        it is the exact ``1 / (1 + Λ)``, ``Λ = (erf(a) - 1) / 2 + exp(-a²) / (2 a √π)``
        (Walter et al. 2007, eq. 25): Jakob's sampler inverts the exact distribution of
        visible normals, while :meth:`smith_g1` is Walter et al.'s rational
        approximation (eq. 27), 0.3% off at grazing angles. The BSDFs evaluate with the
        approximation (Mitsuba's value) and weigh their samples by this density, whose
        samples they are; Mitsuba 3.9.1 takes the approximation for both, which biases
        its sample weights by the ratio of the two, -0.28% at 70° to +0.29% at 80° for
        α = 0.3 (docs/mitsuba-findings.md, finding 14; :func:`mitsuba_visible_density`
        gives its density for the pointwise tests)."""
        if self.kind != BECKMANN or _MITSUBA_DENSITY:
            return self.smith_g1(v, m)
        xy_alpha_2 = dr.square(self.alpha_u * v.x) + dr.square(self.alpha_v * v.y)
        a = dr.rsqrt(xy_alpha_2 / dr.square(v.z))
        result = 2.0 / (1.0 + dr.erf(a) + dr.exp(-dr.square(a)) * INV_SQRT_PI / a)
        result = dr.select(xy_alpha_2 == 0, 1.0, result)        # normal incidence
        return dr.select(dr.dot(v, m) * v.z <= 0, 0.0, result)

    def visible_weight(self, wi: Array3f, m: Array3f) -> Float:
        """``smith_g1(wi, m) / visible_g1(wi, m)``: what is left of G1(wi) in the weight
        ``f |cos θo| / pdf`` of a visible-normal sample (1 for GGX)."""
        if self.kind != BECKMANN or _MITSUBA_DENSITY:
            return Float(1.0)
        return dr.select(dr.dot(wi, m) * wi.z <= 0, 0.0,
                         self.smith_g1(wi, m) / self.visible_g1(wi, m))

    def G(self, wi: Array3f, wo: Array3f, m: Array3f) -> Float:
        """Separable Smith shadowing-masking ``G1(wi, m) G1(wo, m)``."""
        return self.smith_g1(wi, m) * self.smith_g1(wo, m)

    def pdf(self, wi: Array3f, m: Array3f) -> Float:
        """The density of :meth:`sample` (per solid angle of ``m``)."""
        result = self.eval(m)
        if self.sample_visible:
            return result * self.visible_g1(wi, m) * dr.abs(dr.dot(wi, m)) / wi.z
        return result * m.z

    def sample(self, wi: Array3f, u: Array2f) -> tuple[Array3f, Float]:
        """A microfacet normal ``m`` and its density."""
        if not self.sample_visible:
            return self._sample_all(u)
        # Stretch wi to the unit-roughness configuration, sample its slopes there,
        # then rotate back and unstretch (Heitz and d'Eon 2014, §4).
        wi_p = dr.normalize(Array3f(self.alpha_u * wi.x, self.alpha_v * wi.y, wi.z))
        # Azimuth of wi_p from its x and y, not from 1 - z², which cancels near the
        # normal (Mitsuba's Frame::sincos_phi).
        sin2_theta = dr.fma(wi_p.x, wi_p.x, dr.square(wi_p.y))
        inv_sin = dr.rsqrt(sin2_theta)
        normal = sin2_theta <= 4.0 * 2.0 ** -24
        cos_phi = dr.select(normal, 1.0, dr.clip(wi_p.x * inv_sin, -1.0, 1.0))
        sin_phi = dr.select(normal, 0.0, dr.clip(wi_p.y * inv_sin, -1.0, 1.0))
        slope = self._sample_visible_11(wi_p.z, u)
        slope = Array2f(dr.fma(cos_phi, slope.x, -sin_phi * slope.y) * self.alpha_u,
                        dr.fma(sin_phi, slope.x, cos_phi * slope.y) * self.alpha_v)
        m = dr.normalize(Array3f(-slope.x, -slope.y, 1.0))
        return m, self.eval(m) * self.visible_g1(wi, m) * dr.abs(dr.dot(wi, m)) / wi.z

    def _sample_all(self, u: Array2f) -> tuple[Array3f, Float]:
        """``m`` with density ``D(m) cos θm`` (Walter et al. 2007, eqs. 28, 35)."""
        au, av = self.alpha_u, self.alpha_v
        if self.isotropic:
            sin_phi, cos_phi = dr.sincos(2.0 * dr.pi * u.y)
            alpha_2 = au * au
        else:
            tmp = (av / au) * dr.tan(2.0 * dr.pi * u.y)
            cos_phi = dr.mulsign(dr.rsqrt(dr.fma(tmp, tmp, 1.0)), dr.abs(u.y - 0.5) - 0.25)
            sin_phi = cos_phi * tmp
            alpha_2 = dr.rcp(dr.square(cos_phi / au) + dr.square(sin_phi / av))
        if self.kind == BECKMANN:
            cos_theta = dr.rsqrt(dr.fma(-alpha_2, dr.log(1.0 - u.x), 1.0))
            cos2 = dr.square(cos_theta)
            pdf = (1.0 - u.x) / (dr.pi * au * av * dr.maximum(cos2 * cos_theta, 1e-20))
        else:
            tan2 = alpha_2 * u.x / (1.0 - u.x)
            cos_theta = dr.rsqrt(1.0 + tan2)
            cos2 = dr.square(cos_theta)
            temp = 1.0 + tan2 / alpha_2
            pdf = dr.rcp(dr.pi * au * av * dr.maximum(cos2 * cos_theta, 1e-20) * dr.square(temp))
        sin_theta = dr.sqrt(1.0 - cos2)
        return Array3f(cos_phi * sin_theta, sin_phi * sin_theta, cos_theta), pdf

    @property
    def isotropic(self) -> bool:
        return self.alpha_u is self.alpha_v or (
            dr.width(self.alpha_u) == 1 and dr.width(self.alpha_v) == 1 and
            self.alpha_u[0] == self.alpha_v[0])

    def _sample_visible_11(self, cos_theta_i: Float, u: Array2f) -> Array2f:
        """Slopes of a visible normal of the unit-roughness distribution, seen from
        elevation ``cos_theta_i``."""
        if self.kind == BECKMANN:
            # Jakob 2014: Newton iterations on the CDF in the erf domain, from the
            # analytic solution at grazing incidence (the most nonlinear case).
            tan_theta_i = dr.safe_sqrt(dr.fma(-cos_theta_i, cos_theta_i, 1.0)) / cos_theta_i
            cot_theta_i = dr.rcp(tan_theta_i)
            maxval = dr.erf(cot_theta_i)
            u = dr.maximum(dr.minimum(u, 1.0 - 1e-6), 1e-6)
            x = maxval - (maxval + 1.0) * dr.erf(dr.sqrt(-dr.log(u.x)))
            ux = u.x * (1.0 + maxval + INV_SQRT_PI * tan_theta_i * dr.exp(-dr.square(cot_theta_i)))
            for _ in range(3):
                slope = dr.erfinv(x)
                value = 1.0 + x + INV_SQRT_PI * tan_theta_i * dr.exp(-dr.square(slope)) - ux
                derivative = 1.0 - slope * tan_theta_i
                x = x - value / derivative
            return Array2f(dr.erfinv(x), dr.erfinv(dr.fma(2.0, u.y, -1.0)))
        # Heitz 2017: a point on the disk, stretched onto the projection of the
        # visible hemisphere, lifted onto it and turned into slopes.
        p = square_to_uniform_disk_concentric(u)
        s = 0.5 * (1.0 + cos_theta_i)
        py = dr.lerp(dr.safe_sqrt(1.0 - dr.square(p.x)), p.y, s)
        px = p.x
        z = dr.safe_sqrt(1.0 - px * px - py * py)
        sin_theta_i = dr.safe_sqrt(1.0 - dr.square(cos_theta_i))
        norm = dr.rcp(dr.fma(sin_theta_i, py, cos_theta_i * z))
        return Array2f(dr.fma(cos_theta_i, py, -sin_theta_i * z), px) * norm
