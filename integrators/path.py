r"""``path``: unidirectional path tracing with next-event estimation and MIS.

Estimator for the rendering equation along one path x₀ (camera), x₁, x₂, …:

    L ≈ Σ_k  β_k [ w_bsdf Le(x_k)  +  w_em f(x_k) |cos θ| Le(y) / p_em(y) ]

with throughput ``β_k = Π_{j<k} f |cos θ| / p_bsdf`` (divided by the Russian-roulette
survival probabilities), one emitter sample ``y`` per non-delta vertex, and the power
heuristic (Veach 1997, §9.2) combining the two ways each light path can be found:

    w_em   = p_em²   / (p_em² + p_bsdf²)     at the emitter sample,
    w_bsdf = p_bsdf² / (p_bsdf² + p_em²)     when a BSDF-sampled ray hits an emitter,

both densities in solid angle, p_em including the uniform emitter-selection pmf. Delta
lights and delta BSDF lobes can be found one way only and get weight 1.

Parameters, with Mitsuba's meaning:
- ``max_depth`` (default -1, unbounded): the longest path, in segments. 1 shows only
  directly visible emitters, 2 adds direct illumination.
- ``rr_depth`` (default 5): Russian roulette starts once this many surface vertices
  have been reached; survival probability ``min(max(β) η², 0.95)``.
- ``hide_emitters`` (default false): camera rays pass through emitting shapes, and a
  directly seen environment is black.
- ``mis`` (default ``power``): the heuristic, ``power`` or ``balance`` (Veach 1997, eq.
  9.4, ``w = p / (p_em + p_bsdf)``), so that the two can be compared.
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.core.interaction import Interaction
from gptrace.registry import register

from .common import (HEURISTICS, Integrator, path_options, russian_roulette,
                     skip_area_emitters)


@register("integrator", "path")
class PathIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")
    def __init__(self, props):
        self.max_depth, self.rr_depth, self.hide_emitters = path_options(props)
        mis = props.string("mis", "power")
        if mis not in HEURISTICS:
            raise props.error(f"mis '{mis}' is not one of {', '.join(HEURISTICS)}")
        self.mis_weight = HEURISTICS[mis]

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        """Radiance arriving along ``ray``; returns (L, valid)."""
        Spectrum = variant.spectrum_type()   # RGB, or the path's four wavelengths
        if dr.hint(self.max_depth == 0, mode="scalar"):
            return Spectrum(0.0), Bool(False)
        n = dr.width(ray.o)

        # --------------------- Configure loop state ----------------------
        throughput = dr.full(Spectrum, 1.0, n)     # β: path weight so far
        result = dr.zeros(Spectrum, n)             # L: accumulated radiance
        eta = dr.full(Float, 1.0, n)               # η: relative IOR along the path
        depth = dr.zeros(UInt32, n)                # surface vertices reached
        prev_si = dr.zeros(Interaction, n)         # the vertex the ray left
        prev_bsdf_pdf = dr.full(Float, 1.0, n)     # its BSDF-sampling density
        prev_bsdf_delta = dr.full(Bool, True, n)   # ... a delta lobe (camera: yes)
        # Mitsuba's start: a ray that meets nothing counts only if an environment lights it.
        valid_ray = dr.full(Bool, not self.hide_emitters and scene.emitters.env >= 0, n)
        active = dr.full(Bool, True, n) & Bool(active)

        while dr.hint(active, label="path"):
            # -------------------- Next interaction --------------------
            # One closest-hit call site for camera and bounce rays: the traversal is
            # compiled into the kernel once, not twice.
            si = scene.ray_intersect(ray, active)
            if dr.hint(self.hide_emitters, mode="scalar"):
                si = skip_area_emitters(scene, ray, si, depth == 0)

            # ---------------------- Direct emission ----------------------
            # The ray from prev_si found an emitter (or escaped to the environment):
            # weigh it against the chance that emitter sampling at prev_si found it.
            em_pdf = scene.pdf_emitter_direction(prev_si, si, active & ~prev_bsdf_delta)
            em_pdf = dr.select(prev_bsdf_delta, 0.0, em_pdf)
            mis_bsdf = self.mis_weight(prev_bsdf_pdf, em_pdf)
            Le = scene.eval_emitter(si, active & (prev_bsdf_pdf > 0))
            result = dr.fma(throughput, Le * mis_bsdf, result)

            # Continue tracing the path at this point?
            active_next = active & (depth + 1 < self.max_depth) & si.valid

            # ---------------------- Emitter sampling ----------------------
            active_em = active_next & scene.bsdfs.has_smooth(si, active_next)
            ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), True,
                                                           active_em)
            active_em &= ds.pdf != 0
            wo = si.to_local(ds.d)

            # ------------------ BSDF evaluation and sampling ------------------
            bsdf_val, bsdf_pdf = scene.bsdfs.eval_pdf(si, wo, active_em)
            u1 = sampler.next_1d()
            u2 = sampler.next_2d()
            bs, bsdf_weight = scene.bsdfs.sample(si, u1, u2, active_next)

            # Emitter-sample contribution, MIS-weighted against BSDF sampling.
            mis_em = dr.select(ds.delta, 1.0, self.mis_weight(ds.pdf, bsdf_pdf))
            result = dr.select(active_em, dr.fma(throughput, bsdf_val * em_weight * mis_em,
                                                 result), result)

            # ---------------- Update loop variables ----------------
            ray = si.spawn_ray(si.to_world(bs.wo))
            throughput *= bsdf_weight
            eta *= bs.eta
            valid_ray |= active & si.valid & ~bs.null  # a null lobe shows what lies behind
            prev_si = Interaction(si.p, si.n, si.time, si.wavelengths)
            prev_bsdf_pdf = bs.pdf
            prev_bsdf_delta = bs.delta

            # -------------------- Stopping criterion --------------------
            # Russian roulette: survive with probability q and divide by it, which keeps
            # the estimator unbiased (q follows β η², the path's importance).
            depth = dr.select(si.valid, depth + 1, depth)
            throughput, survived = russian_roulette(throughput, sampler.next_1d(),
                                                    depth >= self.rr_depth, eta)
            active = active_next & survived

        return dr.select(valid_ray, result, 0.0), valid_ray

