r"""``volpathmis``: Mitsuba's volumetric path tracer with spectral MIS
(``src/integrators/volpathmis.cpp``; Miller, Georgiev and Jarosz 2019, "A null-scattering
path integral formulation of light transport", sections 5 and 6).

It estimates the same volume rendering equation as ``volpath`` (see its docstring) by
the same random walk: one colour channel ``c`` is chosen per path and samples the free
flights and the real/null decisions, with the majorant ``σ̄[c]``. What differs is the
estimator. ``volpath`` divides by the density of channel ``c`` alone, so a channel whose
extinction differs much from ``c``'s gets large, rare weights. Here the path is weighed
as one sample of the *mixture* of the n channels' samplers (the one-sample balance
heuristic over channels, Veach 1997, section 9.2.4; n = 3 in RGB, and in the spectral
variant the path's 4 wavelengths, of which the first samples, as Mitsuba's):

    ⟨L⟩_i = f_i(x̄) / ((1/n) Σ_j p_j(x̄)),

for the contribution ``f_i`` of channel ``i`` and the density ``p_j`` with which channel
``j`` would have sampled the same path. The loop carries the ratios as a matrix,

    P[i][j] = p_j(x̄) / f_i(x̄),     mis(P)_i = n / Σ_j P[i][j],

updated at each sampled event by its density spectrum ``p`` and value spectrum ``f``
(:func:`update`: ``P[i][j] ← P[i][j] p[j] / f[i]``):

    free flight          p = T̄ σ̄ (collision) or T̄ (surface),   f = T̄ (delta tracking)
    real collision       p = σt/σ̄,     f = σs
    null collision       p = σn/σ̄,     f = σn
    phase or BSDF        p = pdf,       f = value (= weight · pdf)
    Russian roulette     p = q,         f = 1

(a medium without spectral extinction uses ``volpath``'s weights, as Mitsuba does).
Next-event estimation combines the emitter sample with the unidirectional strategy in
the same way, a second matrix ``P_nee`` holding the densities of the paths whose last
vertex was found by emitter sampling (reset at each real vertex, multiplied by the
emitter pdf where the path meets an emitter):

    emitter sample   ⟨L⟩_i += Le_i · n / Σ_j (P_nee + P_uni)[i][j],

the balance heuristic over 2n strategies (the power heuristic of ``volpath`` does not
apply to a matrix of densities). Shadow rays estimate the transmittance by ratio
tracking, weighting ``P_nee`` by ``1/σn`` and ``P_uni`` by ``(σn/σ̄)/σn`` per tentative
collision, and null interfaces by their transmission.

Parameters (Mitsuba's): ``max_depth`` (-1, unbounded), ``rr_depth`` (5; the roulette
uses ``max(mis(P)) η²`` and skips the vertex after a null collision), ``hide_emitters``
(false: camera rays see emitters; true: they contribute nothing where first seen).
"""
from __future__ import annotations

from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.core.interaction import Interaction, SurfaceInteraction
from gptrace.core.ray import LARGEST, Ray
from gptrace.media.medium import NO_MEDIUM, channel_of, transmittance_eval_pdf
from gptrace.registry import register

from .common import Integrator, path_options, sample_channel

def ones(n: int) -> tuple:
    """The matrix P of a path that has sampled nothing yet: n × n of the variant's
    channels (3 in RGB, the 4 wavelengths in the spectral variant)."""
    Spectrum = variant.spectrum_type()
    return tuple(dr.full(Spectrum, 1.0, n) for _ in range(variant.channels()))


def update(P: tuple, p, f, active) -> tuple:
    """``P[i][j] * p[j] / f[i]`` where ``active`` (``update_weights``); a ratio that is not
    finite (a zero value, a zero density) counts 0."""
    Spectrum = variant.spectrum_type()
    p, f = Spectrum(p), Spectrum(f)
    rows = []
    for i in range(len(P)):
        ratio = p / f[i]
        ratio = dr.select(dr.isfinite(ratio), ratio, 0.0) * P[i]
        rows.append(dr.select(Bool(active), dr.select(dr.isnan(ratio), 0.0, ratio), P[i]))
    return tuple(rows)


def select(mask, P: tuple, Q: tuple) -> tuple:
    return tuple(dr.select(mask, a, b) for a, b in zip(P, Q))


def mis(P: tuple, Q: tuple | None = None):
    """Per channel i: ``n / Σ_j P[i][j]``, or ``n / Σ_j (P + Q)[i][j]``; 0 where the sum is."""
    weight = []
    n = len(P)
    for i in range(n):
        s = dr.sum(P[i] if Q is None else P[i] + Q[i])
        weight.append(dr.select(s == 0, 0.0, n / s))
    return variant.spectrum_type()(*weight)


@register("integrator", "volpathmis")
class VolpathMisIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        self.max_depth, self.rr_depth, self.hide_emitters = path_options(props)

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        """Radiance arriving along ``ray``; returns (L, valid)."""
        Spectrum = variant.spectrum_type()   # RGB, or the path's four wavelengths
        if dr.hint(self.max_depth == 0, mode="scalar"):
            return Spectrum(0.0), Bool(False)
        n = dr.width(ray.o)
        media = scene.media
        has_media = media.count > 0

        # --------------------- Configure loop state ----------------------
        # The channel that samples distances and collisions, one per path.
        channel = sample_channel(sampler)
        p_over_f = ones(n)                         # P: densities over contributions
        p_over_f_nee = ones(n)                     # P_nee: the same, for emitter sampling
        result = dr.zeros(Spectrum, n)             # L
        eta = dr.full(Float, 1.0, n)               # η: relative IOR along the path
        depth = dr.zeros(UInt32, n)                # real collisions + non-null surface vertices
        medium = dr.full(UInt32, media.camera, n)  # the medium the ray travels in
        si = dr.zeros(SurfaceInteraction, n)       # the surface ahead (once traced)
        needs_intersection = dr.full(Bool, True, n)
        last_event_was_null = dr.zeros(Bool, n)
        last_scatter = dr.zeros(Interaction, n)    # the last real vertex (p, n; n = 0 in media)
        specular_chain = dr.full(Bool, not self.hide_emitters, n)
        valid_ray = dr.full(Bool, not self.hide_emitters and scene.emitters.env >= 0, n)
        active = dr.full(Bool, True, n) & Bool(active)
        ray = Ray(ray.o, ray.d, dr.full(Float, 1.0, n) * ray.maxt, ray.time,
                  ray.wavelengths)

        while dr.hint(active, label="volpathmis"):
            # -------------------- Stopping criterion --------------------
            q = dr.minimum(dr.max(mis(p_over_f)) * eta * eta, 0.95)
            perform_rr = active & ~last_event_was_null & (depth > self.rr_depth)
            active &= ~((sampler.next_1d() >= q) & perform_rr)
            p_over_f = update(p_over_f, q, 1.0, perform_rr)
            last_event_was_null = dr.zeros(Bool, n)
            active &= depth < self.max_depth
            active &= dr.any(mis(p_over_f) != 0)

            active_medium = active & (medium != NO_MEDIUM)
            active_surface = active & ~active_medium
            escaped_medium = dr.zeros(Bool, n)

            if dr.hint(has_media, mode="scalar"):
                # --------------------- Free flight ---------------------
                homogeneous, spectral, sample_emitters = media.flags(medium, active_medium)
                mei = media.sample_interaction(medium, ray, sampler.next_1d(), channel,
                                               active_medium)
                ray.maxt = dr.select(active_medium & homogeneous & mei.valid, mei.t, ray.maxt)
                intersect = needs_intersection & active_medium
                si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)
                needs_intersection &= ~active_medium
                mei.t = dr.select(active_medium & (si.t < mei.t), dr.inf, mei.t)
                is_spectral = active_medium & spectral
                tr, free_flight_pdf = transmittance_eval_pdf(mei, si.t)
                p_over_f = update(p_over_f, free_flight_pdf, tr, is_spectral)
                p_over_f_nee = update(p_over_f_nee, free_flight_pdf, tr, is_spectral)
                escaped_medium = active_medium & ~mei.valid
                active_medium &= mei.valid
                is_spectral &= active_medium
                not_spectral = active_medium & ~spectral

                # ---------------- Real or null collision ----------------
                null_scatter = sampler.next_1d() >= (channel_of(mei.sigma_t, channel) /
                                                     channel_of(mei.combined_extinction, channel))
                act_null = active_medium & null_scatter
                act_scatter = active_medium & ~null_scatter
                last_event_was_null = act_null
                depth = dr.select(act_scatter, depth + 1, depth)
                vertex = Interaction(mei.p, Array3f(0.0), ray.time, ray.wavelengths)
                last_scatter = dr.select(act_scatter, vertex, last_scatter)
                active &= depth < self.max_depth
                act_scatter &= active
                specular_chain &= ~act_scatter
                specular_chain |= act_scatter & ~sample_emitters

                sigma_n, majorant = mei.sigma_n, mei.combined_extinction
                p_over_f = update(p_over_f, sigma_n / majorant, sigma_n, act_null & is_spectral)
                p_over_f_nee = update(p_over_f_nee, 1.0, sigma_n, act_null & is_spectral)
                p_over_f = update(p_over_f, sigma_n, sigma_n, act_null & not_spectral)
                p_over_f_nee = update(p_over_f_nee, 1.0, sigma_n / majorant,
                                      act_null & not_spectral)
                ray.o = dr.select(act_null, mei.p, ray.o)
                si.t = dr.select(act_null, si.t - mei.t, si.t)

                # ------- Scattering: emitter sampling, phase sampling -------
                p_over_f = update(p_over_f, mei.sigma_t / majorant, mei.sigma_s,
                                  act_scatter & is_spectral)
                p_over_f = update(p_over_f, mei.sigma_t, mei.sigma_s, act_scatter & not_spectral)
                valid_ray |= act_scatter
                active_em = act_scatter & sample_emitters
                nee_end, uni_end, emitted, ds = self.sample_emitter(
                    scene, sampler, vertex, None, medium, p_over_f, channel, active_em)
                phase_val, phase_pdf = media.phase_eval_pdf(medium, mei, ds.d, active_em)
                nee_end = update(nee_end, 1.0, phase_val, active_em)
                uni_end = update(uni_end, dr.select(ds.delta, 0.0, phase_pdf), phase_val,
                                 active_em)
                result = dr.select(active_em, result + mis(nee_end, uni_end) * emitted, result)

                p_over_f_nee = select(act_scatter, p_over_f, p_over_f_nee)
                wo, phase_weight, phase_pdf = media.phase_sample(
                    medium, mei, sampler.next_1d(), sampler.next_2d(), act_scatter)
                scattered = Ray(mei.p, wo, Float(LARGEST), ray.time, ray.wavelengths)
                ray = dr.select(act_scatter, scattered, ray)
                needs_intersection |= act_scatter
                phase_val = phase_weight * phase_pdf
                p_over_f = update(p_over_f, phase_pdf, phase_val, act_scatter)
                p_over_f_nee = update(p_over_f_nee, 1.0, phase_val, act_scatter)

            # ---------------------- Surface interactions ----------------------
            active_surface |= escaped_medium
            intersect = active_surface & needs_intersection
            si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)

            # The ray found an emitter: the unidirectional strategy alone where emitter
            # sampling could not have found it, else combined with emitter sampling at
            # the last real vertex.
            count_direct = (depth == 0) | specular_chain
            active_le = (active_surface & scene.emitters.found(si) &
                         ~((depth == 0) & self.hide_emitters))
            em_pdf = scene.pdf_emitter_direction(last_scatter, si, active_le & ~count_direct)
            p_over_f_nee = update(p_over_f_nee, em_pdf, 1.0, active_le & ~count_direct)
            Le = scene.eval_emitter(si, active_le)
            weight = dr.select(count_direct, mis(p_over_f), mis(p_over_f, p_over_f_nee))
            result = dr.select(active_le, result + weight * Le, result)

            active_surface &= si.valid
            # ---------------------- Emitter sampling ----------------------
            active_em = (active_surface & scene.bsdfs.has_smooth(si, active_surface) &
                         (depth + 1 < self.max_depth))
            nee_end, uni_end, emitted, ds = self.sample_emitter(
                scene, sampler, si, si, medium, p_over_f, channel, active_em)
            bsdf_val, bsdf_pdf = scene.bsdfs.eval_pdf(si, si.to_local(ds.d), active_em)
            nee_end = update(nee_end, 1.0, bsdf_val, active_em)
            uni_end = update(uni_end, dr.select(ds.delta, 0.0, bsdf_pdf), bsdf_val, active_em)
            result = dr.select(active_em, result + mis(nee_end, uni_end) * emitted, result)

            # ------------------------ BSDF sampling ------------------------
            bs, bsdf_weight = scene.bsdfs.sample(si, sampler.next_1d(), sampler.next_2d(),
                                                 active_surface)
            invalid_sample = active_surface & (bs.pdf == 0)
            active_surface &= bs.pdf > 0
            eta = dr.select(active_surface, eta * bs.eta, eta)
            ray = dr.select(active_surface, si.spawn_ray(si.to_world(bs.wo)), ray)
            needs_intersection |= active_surface
            non_null = active_surface & ~bs.null
            valid_ray |= non_null | invalid_sample
            specular_chain |= non_null & bs.delta
            specular_chain &= ~(active_surface & ~bs.delta)
            depth = dr.select(non_null, depth + 1, depth)
            last_scatter = dr.select(non_null, Interaction(si.p, si.n, si.time,
                                                           si.wavelengths), last_scatter)
            # The emitter-sampling densities restart at every non-null vertex.
            p_over_f_nee = select(non_null, p_over_f, p_over_f_nee)
            bsdf_val = bsdf_weight * bs.pdf
            p_over_f = update(p_over_f, bs.pdf, bsdf_val, active_surface)
            p_over_f_nee = update(p_over_f_nee, 1.0, bsdf_val, non_null)
            if dr.hint(has_media, mode="scalar"):
                crossing = active_surface & media.is_transition(si, active_surface)
                medium = dr.select(crossing, media.target(si, ray.d, crossing), medium)
            active &= active_surface | active_medium

        return result, valid_ray

    @dr.syntax
    def sample_emitter(self, scene, sampler, ref, si_ref, medium, p_over_f, channel, active):
        """``(P_nee, P_uni, Le, ds)`` of one emitter sample from ``ref`` (``si_ref``: the same
        point as a surface interaction, None in a medium): the path's matrix extended by the
        emitter's density (``P_nee``) or by none (``P_uni``, for the unidirectional
        strategy's density), both through the transmittance of the shadow ray, estimated by
        ratio tracking through media and null interfaces."""
        media = scene.media
        n = dr.width(ref.p)
        ds, emitter_weight = scene.emitters.sample_direction(ref, sampler.next_2d(), active)
        emitted = dr.select(ds.pdf == 0, 0.0, emitter_weight * ds.pdf)
        active = Bool(active) & (ds.pdf != 0)
        p_over_f_nee = update(p_over_f, ds.pdf, 1.0, active)
        p_over_f_uni = tuple(variant.spectrum_type()(row) for row in p_over_f)
        ray = ref.spawn_ray_to(ds.p)
        max_dist = Float(ray.maxt)
        medium = UInt32(medium)
        if dr.hint(si_ref is not None and media.count > 0, mode="scalar"):
            leaving = active & media.is_transition(si_ref, active)
            medium = dr.select(leaving, media.target(si_ref, ray.d, leaving), medium)
        total_dist = dr.zeros(Float, n)
        si = dr.zeros(SurfaceInteraction, n)
        needs_intersection = dr.full(Bool, True, n)
        active = dr.full(Bool, True, n) & active

        while dr.hint(active, label="volpathmis_transmittance"):
            remaining = max_dist - total_dist
            ray.maxt = remaining
            active &= remaining > 0
            active_medium = active & (medium != NO_MEDIUM)
            active_surface = active & ~active_medium
            escaped_medium = dr.zeros(Bool, n)

            if dr.hint(media.count > 0, mode="scalar"):
                homogeneous, spectral, _ = media.flags(medium, active_medium)
                mei = media.sample_interaction(medium, ray, sampler.next_1d(), channel,
                                               active_medium)
                ray.maxt = dr.select(active_medium & homogeneous & mei.valid,
                                     dr.minimum(mei.t, remaining), ray.maxt)
                intersect = needs_intersection & active_medium
                si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)
                mei.t = dr.select(active_medium & (si.t < mei.t), dr.inf, mei.t)
                needs_intersection &= ~active_medium
                is_spectral = active_medium & spectral
                tr, free_flight_pdf = transmittance_eval_pdf(mei, si.t, remaining)
                p_over_f_nee = update(p_over_f_nee, free_flight_pdf, tr, is_spectral)
                p_over_f_uni = update(p_over_f_uni, free_flight_pdf, tr, is_spectral)
                # Past the emitter: done with this medium.
                past = active_medium & (mei.t > remaining)
                total_dist = dr.select(past & mei.valid, ds.dist, total_dist)
                mei.t = dr.select(past, dr.inf, mei.t)
                escaped_medium = active_medium & ~mei.valid
                active_medium &= mei.valid
                is_spectral &= active_medium
                not_spectral = active_medium & ~spectral
                total_dist = dr.select(active_medium, total_dist + mei.t, total_dist)
                ray.o = dr.select(active_medium, mei.p, ray.o)
                si.t = dr.select(active_medium, si.t - mei.t, si.t)
                sigma_n, majorant = mei.sigma_n, mei.combined_extinction
                p_over_f_nee = update(p_over_f_nee, 1.0, sigma_n, is_spectral)
                p_over_f_uni = update(p_over_f_uni, sigma_n / majorant, sigma_n, is_spectral)
                p_over_f_nee = update(p_over_f_nee, 1.0, sigma_n / majorant, not_spectral)
                p_over_f_uni = update(p_over_f_uni, sigma_n, sigma_n, not_spectral)

            # Surfaces: null interfaces let the light through, weighted; others block it.
            intersect = active_surface & needs_intersection
            si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)
            active_surface |= escaped_medium
            total_dist = dr.select(active_surface, total_dist + si.t, total_dist)
            active_surface &= si.valid & active & ~active_medium
            null_tr = scene.bsdfs.eval_null_transmission(si, active_surface)
            p_over_f_nee = update(p_over_f_nee, 1.0, null_tr, active_surface)
            p_over_f_uni = update(p_over_f_uni, 1.0, null_tr, active_surface)
            ray = dr.select(active_surface, si.spawn_ray(ray.d), ray)
            ray.maxt = remaining
            needs_intersection |= active_surface
            active &= (active_medium | active_surface) & dr.any(mis(p_over_f_uni) != 0)
            if dr.hint(media.count > 0, mode="scalar"):
                crossing = active_surface & media.is_transition(si, active_surface)
                medium = dr.select(crossing, media.target(si, ray.d, crossing), medium)

        return p_over_f_nee, p_over_f_uni, emitted, ds
