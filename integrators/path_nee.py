r"""``path_nee``: unidirectional path tracing with next-event estimation, without MIS.

The rung between ``path_bsdf`` and ``path``: at every vertex with a smooth lobe one
emitter sample connects the path to a light (next-event estimation), and the BSDF
sample only continues the path. Estimator for the rendering equation along one path
x₀ (camera), x₁, x₂, …:

    L ≈ Σ_k  β_k [ [δ_{k-1}] Le(x_k)  +  f(x_k) |cos θ| Le(y) V(x_k, y) / p_em(y) ]

with throughput ``β_k = Π_{j<k} f |cos θ| / p_bsdf`` (divided by the Russian-roulette
survival probabilities), one emitter sample ``y`` per vertex with a non-delta lobe, and
``[δ_{k-1}]`` 1 where x_k was reached by the camera ray or through a delta lobe, else 0.
Each light path is counted by one strategy only: emitter sampling where the last bounce
is smooth, the BSDF-sampled ray where emitter sampling cannot find the light (the camera
ray, a delta lobe). This is the weight-0-or-1 partition that multiple importance sampling
(Veach 1997, ch. 9) replaces with smooth weights, as ``path`` does.

Parameters, with Mitsuba's meaning (those of ``path``):
- ``max_depth`` (default -1, unbounded): the longest path, in segments. 1 shows only
  directly visible emitters, 2 adds direct illumination.
- ``rr_depth`` (default 5): Russian roulette starts once this many surface vertices
  have been reached; survival probability ``min(max(β) η², 0.95)``.
- ``hide_emitters`` (default false): camera rays pass through emitting shapes, and a
  directly seen environment is black.
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.registry import register

from .common import Integrator, path_options, russian_roulette, skip_area_emitters


@register("integrator", "path_nee")
class PathNEEIntegrator(Integrator):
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

        # --------------------- Configure loop state ----------------------
        throughput = dr.full(Spectrum, 1.0, n)     # β: path weight so far
        result = dr.zeros(Spectrum, n)             # L: accumulated radiance
        eta = dr.full(Float, 1.0, n)               # η: relative IOR along the path
        depth = dr.zeros(UInt32, n)                # surface vertices reached
        prev_bsdf_delta = dr.full(Bool, True, n)   # the ray left a delta lobe (camera: yes)
        # Mitsuba's start: a ray that meets nothing counts only if an environment lights it.
        valid_ray = dr.full(Bool, not self.hide_emitters and scene.emitters.env >= 0, n)
        active = dr.full(Bool, True, n) & Bool(active)

        while dr.hint(active, label="path_nee"):
            # -------------------- Next interaction --------------------
            # One closest-hit call site for camera and bounce rays: the traversal is
            # compiled into the kernel once, not twice.
            si = scene.ray_intersect(ray, active)
            if dr.hint(self.hide_emitters, mode="scalar"):
                si = skip_area_emitters(scene, ray, si, depth == 0)

            # ---------------------- Direct emission ----------------------
            # The ray found an emitter (or escaped to the environment). Emitter sampling
            # at the previous vertex already counted this light, unless that vertex was
            # the camera or the ray left a delta lobe, which emitter sampling cannot
            # follow: only then does the hit count.
            Le = scene.eval_emitter(si, active & prev_bsdf_delta)
            result = dr.fma(throughput, Le, result)

            # Continue tracing the path at this point?
            active_next = active & (depth + 1 < self.max_depth) & si.valid

            # ---------------------- Emitter sampling ----------------------
            active_em = active_next & scene.bsdfs.has_smooth(si, active_next)
            ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), True,
                                                           active_em)
            active_em &= ds.pdf != 0
            wo = si.to_local(ds.d)

            # ------------------ BSDF evaluation and sampling ------------------
            bsdf_val, _ = scene.bsdfs.eval_pdf(si, wo, active_em)
            u1 = sampler.next_1d()
            u2 = sampler.next_2d()
            bs, bsdf_weight = scene.bsdfs.sample(si, u1, u2, active_next)

            # Emitter-sample contribution, in full: the BSDF sample does not count it.
            result = dr.select(active_em, dr.fma(throughput, bsdf_val * em_weight, result),
                               result)

            # ---------------- Update loop variables ----------------
            ray = si.spawn_ray(si.to_world(bs.wo))
            throughput *= bsdf_weight
            eta *= bs.eta
            valid_ray |= active & si.valid & ~bs.null  # a null lobe shows what lies behind
            prev_bsdf_delta = bs.delta

            # -------------------- Stopping criterion --------------------
            # Russian roulette: survive with probability q and divide by it, which keeps
            # the estimator unbiased (q follows β η², the path's importance).
            depth = dr.select(si.valid, depth + 1, depth)
            throughput, survived = russian_roulette(throughput, sampler.next_1d(),
                                                    depth >= self.rr_depth, eta)
            active = active_next & survived

        return dr.select(valid_ray, result, 0.0), valid_ray
