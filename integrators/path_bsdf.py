r"""``path_bsdf``: unidirectional path tracing with BSDF importance sampling only.

The rung between ``randomwalk`` and ``path_nee``: each direction is drawn from the BSDF,
so the throughput stays bounded, and light is found only where a path hits it.
Estimator for the rendering equation along one path x₀ (camera), x₁, x₂, …:

    L ≈ Σ_k  β_k Le(x_k),      β_k = Π_{j<k} f(x_j) |cos θ_j| / p_bsdf(ω_j)

(divided by the Russian-roulette survival probabilities), every emitter hit counted with
weight 1 (Kajiya 1986, "The rendering equation"). Unbiased for every BSDF, delta lobes
included, but it never finds delta lights (point, spot, directional), and small bright
emitters make it noisy; ``path_nee`` samples the emitters as well.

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


@register("integrator", "path_bsdf")
class PathBSDFIntegrator(Integrator):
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
        # Mitsuba's start: a ray that meets nothing counts only if an environment lights it.
        valid_ray = dr.full(Bool, not self.hide_emitters and scene.emitters.env >= 0, n)
        active = dr.full(Bool, True, n) & Bool(active)

        while dr.hint(active, label="path_bsdf"):
            # -------------------- Next interaction --------------------
            # One closest-hit call site for camera and bounce rays: the traversal is
            # compiled into the kernel once, not twice.
            si = scene.ray_intersect(ray, active)
            if dr.hint(self.hide_emitters, mode="scalar"):
                si = skip_area_emitters(scene, ray, si, depth == 0)

            # ---------------------- Direct emission ----------------------
            # The ray found an emitter (or escaped to the environment). Hitting it is the
            # only way this estimator finds light, so it counts in full.
            Le = scene.eval_emitter(si, active)
            result = dr.fma(throughput, Le, result)

            # Continue tracing the path at this point?
            active_next = active & (depth + 1 < self.max_depth) & si.valid

            # ------------------------ BSDF sampling ------------------------
            u1 = sampler.next_1d()
            u2 = sampler.next_2d()
            bs, bsdf_weight = scene.bsdfs.sample(si, u1, u2, active_next)

            # ---------------- Update loop variables ----------------
            ray = si.spawn_ray(si.to_world(bs.wo))
            throughput *= bsdf_weight
            eta *= bs.eta
            valid_ray |= active & si.valid & ~bs.null  # a null lobe shows what lies behind

            # -------------------- Stopping criterion --------------------
            # Russian roulette: survive with probability q and divide by it, which keeps
            # the estimator unbiased (q follows β η², the path's importance).
            depth = dr.select(si.valid, depth + 1, depth)
            throughput, survived = russian_roulette(throughput, sampler.next_1d(),
                                                    depth >= self.rr_depth, eta)
            active = active_next & survived

        return dr.select(valid_ray, result, 0.0), valid_ray
