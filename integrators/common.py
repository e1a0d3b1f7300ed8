"""The integrator interface and the pieces the integrators share: MIS heuristics,
Russian roulette, the continuation of camera rays through emitters, the cosine-weighted
direction of the walks, the colour channel a volumetric path samples on, a nested
integrator's sample as an AOV layer's colour, and Mitsuba's depth parameters. The loops
stay in the integrators, so that each reads as its estimator."""
from __future__ import annotations

from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.core.warp import square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf
from gptrace.plugin import Plugin

UINT32_MAX = 2 ** 32 - 1


class Integrator(Plugin):
    """An integrator: ``sample(scene, sampler, ray)`` estimates the radiance along each
    ray and returns ``(L, valid)``."""

    kind = "integrator"
    variants = ("rgb",)   # each plugin lists those it renders in

    def sample(self, scene, sampler, ray, active=True):
        raise NotImplementedError


def sample_with_aovs(integrator, scene, sampler, ray, active=True):
    """(L, valid, channels) of ``integrator`` on ``ray``: its AOV channels (Floats, in
    its ``aov_names`` order) where it has them (``sample_aovs``), else none; for the
    integrators that nest others (``aov``, ``moment``)."""
    if hasattr(integrator, "sample_aovs"):
        return integrator.sample_aovs(scene, sampler, ray, active)
    L, valid = integrator.sample(scene, sampler, ray, active)
    return L, valid, []


def layer_rgb(L, wavelengths) -> Array3f:
    """A nested integrator's sample ``L`` as the linear sRGB of an AOV layer (``aov``,
    ``moment``): a spectral one weighted by its wavelengths' 1/pdf and through
    ``spectrum_to_srgb``, as Mitsuba's aov and moment do it themselves (the render loop
    weighs only the image's sample), a mono one as the grey ``(L, L, L)``."""
    if variant.is_spectral():
        from gptrace.core.wavelengths import pdf_rgb_spectrum, spectrum_to_srgb
        pdf = pdf_rgb_spectrum(wavelengths)
        return spectrum_to_srgb(L * dr.select(pdf != 0, dr.rcp(pdf), 0.0), wavelengths)
    if variant.is_mono():
        return Array3f(L.x, L.x, L.x)
    return Array3f(L)


def sample_channel(sampler) -> UInt32:
    """The channel a volumetric path samples its distances and collisions on (Mitsuba's
    volpath and volpathmis): one of RGB's three, uniformly; in the spectral and mono
    variants the first, drawing nothing (its wavelength is already a random one)."""
    if variant.variant() != "rgb":
        return UInt32(0)
    return UInt32(dr.minimum(sampler.next_1d() * 3.0, 2.0))


def mis_weight(pdf_a: Float, pdf_b: Float) -> Float:
    """Power heuristic with β = 2 (Veach 1997, eq. 9.13), for one sample per strategy:
    ``w_a = p_a² / (p_a² + p_b²)``; 0 where it is not finite (both densities zero)."""
    a2, b2 = pdf_a * pdf_a, pdf_b * pdf_b
    w = a2 / (a2 + b2)
    return dr.select(dr.isfinite(w), w, 0.0)


def balance_weight(pdf_a: Float, pdf_b: Float) -> Float:
    """Balance heuristic (Veach 1997, eq. 9.4): ``w_a = p_a / (p_a + p_b)``; 0 where it is
    not finite."""
    w = pdf_a / (pdf_a + pdf_b)
    return dr.select(dr.isfinite(w), w, 0.0)


#: The MIS heuristics by name, for integrators' ``mis`` parameter.
HEURISTICS = {"power": mis_weight, "balance": balance_weight}


def russian_roulette(throughput, u: Float, rr_active, eta=None):
    """Russian roulette (Arvo and Kirk 1990) on the lanes of ``rr_active``: the path
    survives with probability q = min(max(β) η², 0.95) (``u < q``) and β is divided by
    q, which keeps the estimator unbiased. η² undoes the 1/η² radiance scaling of
    refraction, so that q follows the path's importance rather than the units of its
    radiance (``eta`` None: no refraction, q = min(max(β), 0.95)). Returns (β', survived);
    a path whose β is 0 does not survive."""
    beta_max = dr.max(throughput)
    q = dr.minimum(beta_max if eta is None else beta_max * eta * eta, 0.95)
    survived = (~rr_active | (u < q)) & (beta_max != 0)
    return dr.select(rr_active, throughput / q, throughput), survived


@dr.syntax
def skip_area_emitters(scene, ray, si, active=True):
    """For ``hide_emitters``: continue camera rays (the lanes of ``active``) through
    emitting shapes, so they show what lies behind them (Mitsuba's
    ``Integrator::skip_area_emitters``)."""
    skip = scene.emitters.is_emitter(si) & Bool(active)
    while dr.hint(skip, label="skip_area_emitters"):
        ray = si.spawn_ray(ray.d)
        si = scene.ray_intersect(ray, skip)
        skip = scene.emitters.is_emitter(si)
    return si


def cosine_hemisphere_facing(si, u):
    """(ω, |cos θ|/π): a cosine-weighted direction in the local shading frame, on the
    side of the shading normal that ``si.wi`` is on (the side a reflecting BSDF, one- or
    two-sided, sends light to)."""
    wo = square_to_cosine_hemisphere(u)
    pdf = square_to_cosine_hemisphere_pdf(wo)
    return Array3f(wo.x, wo.y, dr.mulsign(wo.z, si.wi.z)), pdf


def path_options(props) -> tuple[int, int, bool]:
    """Mitsuba's parameters of a path tracer: (``max_depth``, default -1, unbounded;
    ``rr_depth``, default 5; ``hide_emitters``, default false)."""
    return (parse_depth(props, "max_depth", -1, 0), parse_depth(props, "rr_depth", 5, 1),
            props.bool("hide_emitters", False))


def parse_depth(props, name: str, default: int, minimum: int) -> int:
    """Mitsuba's depth parameters: -1 means unbounded (stored as 2³² - 1)."""
    value = props.int(name, default)
    if value == -1 and name == "max_depth":
        return UINT32_MAX
    if value < minimum:
        raise props.error(f"{name} must be -1 (unbounded) or >= {minimum} (got {value})"
                          if name == "max_depth" else
                          f"{name} must be >= {minimum} (got {value})")
    return value
