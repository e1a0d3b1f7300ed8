r"""The medium interface, the medium interaction, and the per-lane table of a scene's media.

Conventions (Mitsuba's ``include/mitsuba/render/medium.h``, ``src/render/medium.cpp``):

- coefficients are per unit of scene length and the variant's spectra (linear RGB, or
  the values at the path's four wavelengths, which the interaction carries): extinction
  ``σt``, scattering ``σs = albedo σt``, and the *null* coefficient ``σn = σ̄ - σt``
  that tops the extinction up to the majorant ``σ̄`` (``combined_extinction``). A homogeneous
  medium has ``σ̄ = σt`` and ``σn = 0``; a heterogeneous one a constant ``σ̄ ≥ σt``
  everywhere (delta tracking, Woodcock et al. 1965).
- :meth:`Medium.sample_interaction` draws a tentative collision distance along a ray on
  one colour channel, the channel the path chose (in the spectral variant the first
  wavelength, integrators.common.sample_channel): ``t = mint - ln(1 - u) / σ̄[ch]``
  within the medium's box ``[mint, maxt]`` (clipped to the ray), or none (``t = ∞``).
  As in Mitsuba, the majorant is asked at an interaction whose ``wi`` is ``-ray.d`` and
  whose ``p`` is the origin ``(0, 0, 0)``, the coefficients at the collision point.
- with a microflake phase function (:attr:`gptrace.phase.phase.PhaseFunction.microflake`)
  a medium's ``σt`` is its density times the flakes' projected area towards ``wi``
  (:meth:`Medium.microflake_extinction`), as Mitsuba's homogeneous and heterogeneous
  media scale it.
- :meth:`Medium.transmittance_eval_pdf`: the transmittance ``exp(-σ̄ (t - mint))`` up to
  ``min(t, t_surface)`` and the density of having sampled that outcome: ``Tr σ̄`` for a
  collision, ``Tr`` for passing the surface.

Shapes bind an *interior* and an *exterior* medium; a ray crossing a shape that binds
either enters the one on the side it leaves to (:meth:`MediumTable.target`, by the
geometric normal, flip_normals included). A medium index of :data:`NO_MEDIUM` is vacuum.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gptrace import registry
from gptrace.backend import Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.core import variant
from gptrace.plugin import Plugin, PluginTable
from gptrace.properties import VALUE_TYPES

NO_MEDIUM = 2 ** 32 - 1


@variant.carries_wavelengths
@dataclass
class MediumInteraction:
    """A tentative collision inside a medium, the coefficients there (the variant's
    spectra: :func:`zeros_interaction` makes one) and the ray's wavelengths."""

    t: Float = field(default_factory=Float)          # distance along the ray (∞: none)
    p: Array3f = field(default_factory=Array3f)      # the point ray(t)
    wi: Array3f = field(default_factory=Array3f)     # -ray.d (world space)
    mint: Float = field(default_factory=Float)       # where the sampling began
    sigma_s: object = None
    sigma_n: object = None
    sigma_t: object = None
    combined_extinction: object = None               # the majorant σ̄
    wavelengths: object = field(default_factory=variant.no_wavelengths)
    DRJIT_STRUCT = {"t": Float, "p": Array3f, "wi": Array3f, "mint": Float,
                    "sigma_s": Array3f, "sigma_n": Array3f, "sigma_t": Array3f,
                    "combined_extinction": Array3f, "wavelengths": None}

    @property
    def valid(self) -> Bool:
        return self.t != dr.inf


#: The fields of a MediumInteraction that hold spectra.
SPECTRA = ("sigma_s", "sigma_n", "sigma_t", "combined_extinction")


def zeros_interaction(n: int) -> MediumInteraction:
    """``dr.zeros(MediumInteraction, n)`` with its coefficients of the current variant's
    Spectrum (the variant is read when a kernel is traced, so the structure's field
    types follow it here)."""
    MediumInteraction.DRJIT_STRUCT.update(dict.fromkeys(SPECTRA, variant.spectrum_type()))
    return dr.zeros(MediumInteraction, n)


def channel_of(v, channel: UInt32) -> Float:
    """``v[channel]`` per lane (Mitsuba's ``index_spectrum``), of a spectrum of any
    number of channels."""
    out = v[len(v) - 1]
    for k in reversed(range(len(v) - 1)):
        out = dr.select(channel == k, v[k], out)
    return out


class Medium(Plugin):
    """A medium plugin: its phase function and flags; subclasses give the coefficients."""

    kind = "medium"
    variants = ("rgb",)   # each plugin lists those it renders in
    #: Whether σt is the same everywhere (then the tentative collision is a real one).
    homogeneous = False

    def __init__(self, props):
        self.sample_emitters = props.bool("sample_emitters", True)
        # Mitsuba's switch between its spectral and its single-channel estimators.
        self.spectral = props.bool("has_spectral_extinction", True)
        self.scale = props.float("scale", 1.0)
        if self.scale < 0:
            raise props.error(f"scale must be non-negative (got {self.scale})")
        phase = None
        for key, child in props.children():
            if registry.kind_of(child.get("type")) == "phase":
                if phase is not None:
                    raise props.error("only one phase function can be given per medium")
                phase = props.ctx.build(child, "phase", key)
            elif (child.get("type") not in VALUE_TYPES
                  and registry.kind_of(child.get("type")) != "volume"):
                raise props.error(f"unexpected nested plugin '{child.get('type')}'")
        self.phase = phase or props.ctx.build({"type": "isotropic"}, "phase", "phase")

    def static_key(self):
        return (id(self),)  # its volumes and phase function are compiled in

    @staticmethod
    def check(props, name: str, volume, upper: float | None) -> None:
        """``volume`` (parameter ``name``) lies in [0, upper] (upper None: [0, ∞))."""
        lo, hi = volume.value_range()
        if lo < 0 or (upper is not None and hi > upper):
            bound = f"[0, {upper:g}]" if upper is not None else "[0, ∞)"
            raise props.error(f"'{name}' must lie in {bound} (got values in [{lo:g}, {hi:g}])")

    # --- what a medium plugin implements -----------------------------------------------
    def intersect_aabb(self, ray) -> tuple[Bool, Float, Float]:
        """(hit, mint, maxt): the ray's overlap with the region the medium fills."""
        n = dr.width(ray.o)
        return dr.full(Bool, True, n), dr.zeros(Float, n), dr.full(Float, dr.inf, n)

    def majorant(self, mei: MediumInteraction, active) -> Array3f:
        """σ̄, the extinction that tentative collisions are sampled with."""
        raise NotImplementedError

    def coefficients(self, mei: MediumInteraction,
                     active) -> tuple[Array3f, Array3f, Array3f]:
        """(σs, σn, σt) at ``mei.p`` for light along ``-mei.wi``."""
        raise NotImplementedError

    def microflake_extinction(self, sigma_t: Array3f, mei: MediumInteraction,
                              active) -> Array3f:
        """``sigma_t`` times the phase function's projected area towards ``mei.wi`` at
        ``mei.p`` where the phase function is a microflake one, else ``sigma_t``."""
        if not self.phase.microflake:
            return sigma_t
        return sigma_t * self.phase.projected_area(mei, active)

    # --- shared (Mitsuba's Medium::sample_interaction, transmittance_eval_pdf) ----------
    def sample_interaction(self, ray, u: Float, channel: UInt32, active) -> MediumInteraction:
        active = Bool(active)
        hit, mint, maxt = self.intersect_aabb(ray)
        active &= hit & (dr.isfinite(mint) | dr.isfinite(maxt))
        mint = dr.maximum(0.0, dr.select(active, mint, 0.0))
        maxt = dr.minimum(ray.maxt, dr.select(active, maxt, dr.inf))
        mei = zeros_interaction(dr.width(ray.o))
        mei.wi, mei.wavelengths = -ray.d, ray.wavelengths
        mei.combined_extinction = self.majorant(mei, active)
        t = mint - dr.log(1.0 - u) / channel_of(mei.combined_extinction, channel)
        valid = active & (t <= maxt)
        mei.t, mei.p, mei.mint = dr.select(valid, t, dr.inf), ray(t), mint
        mei.sigma_s, mei.sigma_n, mei.sigma_t = self.coefficients(mei, valid)
        return mei


def transmittance_eval_pdf(mei: MediumInteraction, si_t: Float,
                           max_t=dr.inf) -> tuple[Array3f, Array3f]:
    """(Tr, pdf) of the free flight of ``mei`` that ends at the collision, at the surface
    ``si_t`` away or (a shadow ray) at the emitter ``max_t`` away, whichever is nearest
    (see the module docstring): no collision before the surface or the emitter has the
    density Tr."""
    t = dr.minimum(dr.minimum(mei.t, si_t), max_t) - mei.mint
    tr = dr.exp(-t * mei.combined_extinction)
    passed = (si_t < mei.t) | (mei.t > max_t)
    return tr, dr.select(passed, tr, tr * mei.combined_extinction)


class MediumTable:
    """The media of a scene, the media each shape binds, and the sensor's medium."""

    def __init__(self, media: list[Medium], shape_media: list[tuple[int, int]],
                 camera: int = NO_MEDIUM):
        self.media = media
        self.count = len(media)
        self.table = PluginTable(media)
        self.camera = camera
        interior = [i for i, _ in shape_media] or [NO_MEDIUM]
        exterior = [e for _, e in shape_media] or [NO_MEDIUM]
        self.interior = device_array(UInt32, np.array(interior, np.uint32))
        self.exterior = device_array(UInt32, np.array(exterior, np.uint32))
        self.any_transition = any(i != NO_MEDIUM or e != NO_MEDIUM for i, e in shape_media)

    # --- boundaries ----------------------------------------------------------------------
    def is_transition(self, si, active=True) -> Bool:
        """Whether the hit shape binds a medium on either side."""
        if not self.any_transition:
            return dr.zeros(Bool, dr.width(si.valid))
        active = Bool(active) & si.valid
        return active & ((dr.gather(UInt32, self.interior, si.shape, active) != NO_MEDIUM) |
                         (dr.gather(UInt32, self.exterior, si.shape, active) != NO_MEDIUM))

    def target(self, si, d: Array3f, active=True) -> UInt32:
        """The medium a ray leaving ``si`` along ``d`` enters: the exterior where ``d``
        points along the geometric normal, else the interior."""
        active = Bool(active) & si.valid
        outside = dr.dot(si.n, d) > 0
        return dr.select(outside, dr.gather(UInt32, self.exterior, si.shape, active),
                         dr.gather(UInt32, self.interior, si.shape, active))

    # --- per-lane calls --------------------------------------------------------------------
    def _call(self, medium: UInt32, active, call, default):
        return self.table.dispatch(medium, active, call, default)

    def flags(self, medium: UInt32, active) -> tuple[Bool, Bool, Bool]:
        """(homogeneous, spectral, sample_emitters) of each lane's medium."""
        n = dr.width(medium)
        return self._call(medium, active,
                          lambda m, here: (dr.full(Bool, m.homogeneous, n),
                                           dr.full(Bool, m.spectral, n),
                                           dr.full(Bool, m.sample_emitters, n)),
                          (dr.zeros(Bool, n), dr.zeros(Bool, n), dr.zeros(Bool, n)))

    def sample_interaction(self, medium: UInt32, ray, u: Float, channel: UInt32,
                           active) -> MediumInteraction:
        n = dr.width(medium)
        none = zeros_interaction(n)
        none.t = dr.full(Float, dr.inf, n)
        return self._call(medium, active,
                          lambda m, here: m.sample_interaction(ray, u, channel, here), none)

    def phase_eval_pdf(self, medium: UInt32, mei: MediumInteraction, wo: Array3f, active):
        return self._call(medium, active, lambda m, here: m.phase.eval_pdf(mei, wo, here),
                          (Float(0.0), Float(0.0)))

    def phase_sample(self, medium: UInt32, mei: MediumInteraction, u1: Float, u2, active):
        return self._call(medium, active,
                          lambda m, here: m.phase.sample(mei, u1, u2, here),
                          (Array3f(0.0), Float(0.0), Float(0.0)))
