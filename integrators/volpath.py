r"""``volpath``: Mitsuba's volumetric path tracer (``src/integrators/volpath.cpp``).

It estimates the volume rendering equation: along a ray in a medium with extinction
``σt``, scattering ``σs`` and majorant ``σ̄ ≥ σt`` (``σn = σ̄ - σt``),

    L(x, ω) = ∫₀^d T̄(t) [σs L_s + σn L](x_t, ω) dt + T̄(d) L_surface(x_d, ω),
    T̄(t) = exp(-σ̄ t),     L_s(x, ω) = ∫ p(ω, ω') L(x, ω') dω',

whose every term the loop samples. One colour channel ``c`` is chosen per path (RGB
media may differ per channel; in the spectral variant ``c`` is the path's first
wavelength, as in Mitsuba); a tentative collision is drawn at ``t ~ σ̄[c] T̄[c](t)``:

- before the surface at ``d``, it is *real* with probability ``σt[c]/σ̄[c]`` (then a
  path vertex: the phase function scatters the path) or *null* (the ray goes on from
  there); otherwise the path reaches the surface, where it behaves as ``path``.
- the throughput β carries every ratio of what was sampled to its density, per channel
  (Mitsuba's spectral estimator, ``has_spectral_extinction``, the default):

      free flight to a collision   β ← β T̄ / (T̄[c] σ̄[c]),   to the surface  β T̄ / T̄[c]
      real collision               β ← β σs σ̄[c] / σt[c],   null  β σn σ̄[c] / σn[c]
      phase sampling               β ← β p / pdf (= 1 for isotropic and hg)

  so for a grey medium the ratios are σs/σt at each real collision and 1 otherwise
  (delta tracking, Woodcock et al. 1965); without the spectral estimator they are
  σs/σt at a real collision and 1 elsewhere.

At every real collision (if its medium's ``sample_emitters``) and at every surface
vertex with a smooth BSDF, one emitter sample ``y`` is taken (next-event estimation):

    β f Le(y) T(x → y) / p_em(y) · w_em,   w_em = p_em² / (p_em² + p_f²)

with ``f`` the phase function or BSDF value, ``p_f`` its sampling density towards y
and the transmittance ``T`` estimated by ratio tracking along the shadow ray through
media and null interfaces (``null``, ``mask``, ``thindielectric``; any other surface
blocks it): each tentative collision multiplies it by ``σn`` (× ``T̄/(T̄[c] σ̄[c])``, or
``1/σ̄`` without the spectral estimator), each null surface by the BSDF's null
transmission. An emitter found by a sampled direction gets the complementary weight
``w_f = p_f² / (p_f² + p_em²)``, measured from the last real scattering vertex (null
interfaces and null collisions are not vertices), and weight 1 on camera rays and
after delta lobes. Surfaces binding media (``interior``, ``exterior``) switch the
path's medium when a sampled direction crosses them; the sensor's medium is the one
camera rays start in.

Depth counts real collisions and non-null surface vertices. Parameters (Mitsuba's):
``max_depth`` (default -1, unbounded; 1: emitters seen directly, through media),
``rr_depth`` (default 5): Russian roulette, tested at the top of the loop once
``depth > rr_depth``, survival ``min(max(β) η², 0.95)``; ``hide_emitters`` (default
false): camera rays pass through area emitters, and a directly seen environment is
black with alpha 0.
"""
from __future__ import annotations

from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.core.interaction import Interaction, SurfaceInteraction
from gptrace.core.ray import LARGEST, Ray
from gptrace.media.medium import NO_MEDIUM, channel_of, transmittance_eval_pdf
from gptrace.registry import register

from .common import (Integrator, mis_weight, path_options, russian_roulette,
                     sample_channel, skip_area_emitters)


@register("integrator", "volpath")
class VolpathIntegrator(Integrator):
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
        # The colour channel that distances are sampled on, one per path.
        channel = sample_channel(sampler)
        throughput = dr.full(Spectrum, 1.0, n)     # β
        result = dr.zeros(Spectrum, n)             # L
        eta = dr.full(Float, 1.0, n)               # η: relative IOR along the path
        depth = dr.zeros(UInt32, n)                # real collisions + non-null surface vertices
        medium = dr.full(UInt32, media.camera, n)  # the medium the ray travels in
        si = dr.zeros(SurfaceInteraction, n)       # the surface ahead (once traced)
        needs_intersection = dr.full(Bool, True, n)
        last_scatter = dr.zeros(Interaction, n)    # the last real vertex (p, n; n = 0 in media)
        last_scatter_pdf = dr.full(Float, 1.0, n)  # its sampling density of the ray's direction
        specular_chain = dr.full(Bool, not self.hide_emitters, n)  # only delta vertices so far
        valid_ray = dr.full(Bool, not self.hide_emitters and scene.emitters.env >= 0, n)
        active = dr.full(Bool, True, n) & Bool(active)
        ray = Ray(ray.o, ray.d, dr.full(Float, 1.0, n) * ray.maxt, ray.time,
                  ray.wavelengths)

        while dr.hint(active, label="volpath"):
            # -------------------- Stopping criterion --------------------
            throughput, survived = russian_roulette(throughput, sampler.next_1d(),
                                                    depth > self.rr_depth, eta)
            active &= survived
            active &= depth < self.max_depth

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
                tr, free_flight_pdf = transmittance_eval_pdf(mei, si.t)
                tr_pdf = channel_of(free_flight_pdf, channel)
                throughput = dr.select(active_medium & spectral, throughput * dr.select(
                    tr_pdf > 0, tr / tr_pdf, 0.0), throughput)
                escaped_medium = active_medium & ~mei.valid
                active_medium &= mei.valid

                # ---------------- Real or null collision ----------------
                majorant_c = channel_of(mei.combined_extinction, channel)
                null_scatter = sampler.next_1d() >= channel_of(mei.sigma_t, channel) / majorant_c
                act_null = active_medium & null_scatter
                act_scatter = active_medium & ~null_scatter
                throughput = dr.select(act_null & spectral, throughput * mei.sigma_n * (
                    majorant_c / channel_of(mei.sigma_n, channel)), throughput)
                depth = dr.select(act_scatter, depth + 1, depth)
                vertex = Interaction(mei.p, Array3f(0.0), ray.time, ray.wavelengths)
                last_scatter = dr.select(act_scatter, vertex, last_scatter)
                active &= depth < self.max_depth
                act_scatter &= active
                ray.o = dr.select(act_null, mei.p, ray.o)
                si.t = dr.select(act_null, si.t - mei.t, si.t)

                # ------- Scattering: emitter sampling, phase sampling -------
                throughput = dr.select(act_scatter, throughput * dr.select(
                    spectral, mei.sigma_s * (majorant_c / channel_of(mei.sigma_t, channel)),
                    mei.sigma_s / mei.sigma_t), throughput)
                valid_ray |= act_scatter
                specular_chain &= ~act_scatter
                specular_chain |= act_scatter & ~sample_emitters
                active_em = act_scatter & sample_emitters
                emitted, ds = self.sample_emitter(scene, sampler, vertex, None, medium,
                                                  channel, active_em)
                phase_val, phase_pdf = media.phase_eval_pdf(medium, mei, ds.d, active_em)
                mis_em = mis_weight(ds.pdf, dr.select(ds.delta, 0.0, phase_pdf))
                result = dr.select(active_em, dr.fma(throughput, phase_val * emitted * mis_em,
                                                     result), result)

                wo, phase_weight, phase_pdf = media.phase_sample(
                    medium, mei, sampler.next_1d(), sampler.next_2d(), act_scatter)
                act_scatter &= phase_pdf > 0
                scattered = Ray(mei.p, wo, Float(LARGEST), ray.time, ray.wavelengths)
                ray = dr.select(act_scatter, scattered, ray)
                needs_intersection |= act_scatter
                last_scatter_pdf = dr.select(act_scatter, phase_pdf, last_scatter_pdf)
                throughput = dr.select(act_scatter, throughput * phase_weight, throughput)

            # ---------------------- Surface interactions ----------------------
            active_surface |= escaped_medium
            intersect = active_surface & needs_intersection
            si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)
            if dr.hint(self.hide_emitters, mode="scalar"):
                first = active_surface & (depth == 0)
                si = dr.select(first, skip_area_emitters(scene, ray, si), si)

            # The ray found an emitter (or escaped to the environment): weigh it against
            # the chance that emitter sampling at the last real vertex found it.
            count_direct = (depth == 0) | specular_chain
            active_le = active_surface & ~((depth == 0) & self.hide_emitters)
            em_pdf = scene.pdf_emitter_direction(last_scatter, si, active_le & ~count_direct)
            mis_f = dr.select(count_direct, 1.0, mis_weight(last_scatter_pdf, em_pdf))
            Le = scene.eval_emitter(si, active_le)
            result = dr.select(active_le, dr.fma(throughput, Le * mis_f, result), result)

            active_surface &= si.valid
            # ---------------------- Emitter sampling ----------------------
            active_em = (active_surface & scene.bsdfs.has_smooth(si, active_surface) &
                         (depth + 1 < self.max_depth))
            emitted, ds = self.sample_emitter(scene, sampler, si, si, medium, channel,
                                              active_em)
            bsdf_val, bsdf_pdf = scene.bsdfs.eval_pdf(si, si.to_local(ds.d), active_em)
            mis_em = mis_weight(ds.pdf, dr.select(ds.delta, 0.0, bsdf_pdf))
            result = dr.select(active_em, dr.fma(throughput, bsdf_val * emitted * mis_em,
                                                 result), result)

            # ------------------------ BSDF sampling ------------------------
            bs, bsdf_weight = scene.bsdfs.sample(si, sampler.next_1d(), sampler.next_2d(),
                                                 active_surface)
            throughput = dr.select(active_surface, throughput * bsdf_weight, throughput)
            eta = dr.select(active_surface, eta * bs.eta, eta)
            ray = dr.select(active_surface, si.spawn_ray(si.to_world(bs.wo)), ray)
            needs_intersection |= active_surface
            non_null = active_surface & ~bs.null
            depth = dr.select(non_null, depth + 1, depth)
            last_scatter = dr.select(non_null, Interaction(si.p, si.n, si.time,
                                                           si.wavelengths), last_scatter)
            last_scatter_pdf = dr.select(non_null, bs.pdf, last_scatter_pdf)
            valid_ray |= non_null
            specular_chain |= non_null & bs.delta
            specular_chain &= ~(active_surface & ~bs.delta)
            if dr.hint(has_media, mode="scalar"):
                crossing = active_surface & media.is_transition(si, active_surface)
                medium = dr.select(crossing, media.target(si, ray.d, crossing), medium)
            active &= active_surface | active_medium

        return dr.select(valid_ray, result, 0.0), valid_ray

    @dr.syntax
    def sample_emitter(self, scene, sampler, ref, si_ref, medium, channel, active):
        """(Le T / p_em, DirectionSample): one emitter sample from ``ref`` (``si_ref``: the
        same point as a surface interaction, None in a medium), its transmittance ``T``
        estimated by ratio tracking through media and null interfaces (the module
        docstring)."""
        media = scene.media
        n = dr.width(ref.p)
        ds, emitter_val = scene.emitters.sample_direction(ref, sampler.next_2d(), active)
        emitter_val = dr.select(ds.pdf == 0, 0.0, emitter_val)
        active = Bool(active) & (ds.pdf != 0)
        ray = ref.spawn_ray_to(ds.p)
        max_dist = Float(ray.maxt)
        medium = UInt32(medium)
        if dr.hint(si_ref is not None and media.count > 0, mode="scalar"):
            leaving = active & media.is_transition(si_ref, active)
            medium = dr.select(leaving, media.target(si_ref, ray.d, leaving), medium)
        total_dist = dr.zeros(Float, n)
        si = dr.zeros(SurfaceInteraction, n)
        needs_intersection = dr.full(Bool, True, n)
        transmittance = dr.full(variant.spectrum_type(), 1.0, n)
        active = dr.full(Bool, True, n) & active

        while dr.hint(active, label="volpath_transmittance"):
            remaining = max_dist - total_dist
            ray.maxt = remaining
            active &= remaining > 0
            active_medium = active & (medium != NO_MEDIUM)
            active_surface = active & ~active_medium
            escaped_medium = dr.zeros(Bool, n)

            if dr.hint(media.count > 0, mode="scalar"):
                # Ratio tracking: each tentative collision weighs by σn / σ̄.
                homogeneous, spectral, _ = media.flags(medium, active_medium)
                mei = media.sample_interaction(medium, ray, sampler.next_1d(), channel,
                                               active_medium)
                ray.maxt = dr.select(active_medium & homogeneous & mei.valid,
                                     dr.minimum(mei.t, remaining), ray.maxt)
                intersect = needs_intersection & active_medium
                si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)
                mei.t = dr.select(active_medium & (si.t < mei.t), dr.inf, mei.t)
                needs_intersection &= ~active_medium
                tr, free_flight_pdf = transmittance_eval_pdf(mei, si.t, remaining)
                tr_pdf = channel_of(free_flight_pdf, channel)
                transmittance = dr.select(active_medium & spectral, transmittance * dr.select(
                    tr_pdf > 0, tr / tr_pdf, 0.0), transmittance)
                # Past the emitter: done with this medium.
                past = active_medium & (mei.t > remaining)
                total_dist = dr.select(past & mei.valid, ds.dist, total_dist)
                mei.t = dr.select(past, dr.inf, mei.t)
                escaped_medium = active_medium & ~mei.valid
                active_medium &= mei.valid
                total_dist = dr.select(active_medium, total_dist + mei.t, total_dist)
                ray.o = dr.select(active_medium, mei.p, ray.o)
                si.t = dr.select(active_medium, si.t - mei.t, si.t)
                transmittance = dr.select(active_medium, transmittance * dr.select(
                    spectral, mei.sigma_n, mei.sigma_n / mei.combined_extinction),
                    transmittance)

            # Surfaces: null interfaces let the light through, weighted; others block it.
            intersect = active_surface & needs_intersection
            si = dr.select(intersect, scene.ray_intersect(ray, intersect), si)
            needs_intersection &= ~intersect
            active_surface |= escaped_medium
            total_dist = dr.select(active_surface, total_dist + si.t, total_dist)
            active_surface &= si.valid & active & ~active_medium
            transmittance = dr.select(active_surface, transmittance *
                                      scene.bsdfs.eval_null_transmission(si, active_surface),
                                      transmittance)
            ray = dr.select(active_surface, si.spawn_ray(ray.d), ray)
            ray.maxt = remaining
            needs_intersection |= active_surface
            active &= (active_medium | active_surface) & dr.any(transmittance != 0)
            if dr.hint(media.count > 0, mode="scalar"):
                crossing = active_surface & media.is_transition(si, active_surface)
                medium = dr.select(crossing, media.target(si, ray.d, crossing), medium)

        return transmittance * emitter_val, ds
