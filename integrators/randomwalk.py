r"""``randomwalk``: path tracing with directions drawn without regard to the BSDF.

The first rung of the ladder (pbrt-v4's ``RandomWalkIntegrator``,
``src/pbrt/cpu/integrators.cpp``; Pharr, Jakob, Humphreys, *Physically Based Rendering*,
4th ed., §1.3.6). Each bounce draws a direction ω from a fixed density p, evaluates the
BSDF there, and counts the light a path hits. Estimator along one path x₀ (camera),
x₁, x₂, …:

    L ≈ Σ_k  β_k Le(x_k),      β_k = Π_{j<k} f(x_j) |cos θ_j| / p(ω_j)

(divided by the Russian-roulette survival probabilities), with

- ``sampling = uniform`` (default, as pbrt): ω uniform on the sphere, p = 1/(4π), which
  covers reflection and transmission alike;
- ``sampling = cosine``: ω cosine-weighted on the hemisphere of the shading normal on
  the side of the incoming ray, p = |cos θ|/π. It never samples transmission, so it is
  unbiased for reflecting BSDFs only.

Delta lobes (smooth conductors and dielectrics, ``null``) have f = 0 in every direction
a density can produce, so a random walk reflects no light from them and the path ends
there, as in pbrt; only their own emission is seen. Delta lights are never hit and add
nothing. Both are what the next rung, ``path_bsdf``, fixes by sampling the BSDF.

Parameters, with Mitsuba's meaning where ``path`` has them:
- ``max_depth`` (default -1, unbounded): the longest path, in segments; 1 shows only
  directly visible emitters, 2 adds direct illumination. pbrt's ``maxdepth`` (default 5)
  counts bounces: it is ``max_depth - 1``.
- ``rr_depth`` (default 5): Russian roulette starts once this many surface vertices
  have been reached (pbrt's random walk has none, which an unbounded depth needs);
  survival probability ``min(max(β), 0.95)``. Without a sampled lobe the relative IOR
  along the path is unknown, so the η² of ``path``'s rule is left out.
- ``hide_emitters`` (default false): camera rays pass through emitting shapes, and a
  directly seen environment is black.
- ``sampling`` (default ``uniform``): the direction density, ``uniform`` or ``cosine``.
"""
from __future__ import annotations

from gptrace.backend import Bool, UInt32, dr
from gptrace.core.warp import square_to_uniform_sphere, square_to_uniform_sphere_pdf
from gptrace.core import variant
from gptrace.registry import register

from .common import (Integrator, cosine_hemisphere_facing, path_options, russian_roulette,
                     skip_area_emitters)

SAMPLING = ("uniform", "cosine")


@register("integrator", "randomwalk")
class RandomWalkIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        self.max_depth, self.rr_depth, self.hide_emitters = path_options(props)
        self.sampling = props.string("sampling", "uniform")
        if self.sampling not in SAMPLING:
            raise props.error(f"sampling '{self.sampling}' is not one of "
                              f"{', '.join(SAMPLING)}")

    def sample_direction(self, si, u):
        """(ω in the local shading frame, its density p(ω)) for the walk at ``si``."""
        if self.sampling == "cosine":
            return cosine_hemisphere_facing(si, u)
        wo = square_to_uniform_sphere(u)
        return wo, square_to_uniform_sphere_pdf(wo)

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
        depth = dr.zeros(UInt32, n)                # surface vertices reached
        # Mitsuba's start: a ray that meets nothing counts only if an environment lights it.
        valid_ray = dr.full(Bool, not self.hide_emitters and scene.emitters.env >= 0, n)
        active = dr.full(Bool, True, n) & Bool(active)

        while dr.hint(active, label="randomwalk"):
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

            # ---------------- Random direction, BSDF evaluation ----------------
            # The direction ignores the BSDF; the BSDF only weighs it (f |cos θ| / p).
            wo, pdf = self.sample_direction(si, sampler.next_2d())
            bsdf_val, _ = scene.bsdfs.eval_pdf(si, wo, active_next)
            bsdf_weight = dr.select(active_next & (pdf > 0), bsdf_val / pdf, 0.0)

            # ---------------- Update loop variables ----------------
            ray = si.spawn_ray(si.to_world(wo))
            throughput *= bsdf_weight
            valid_ray |= active & si.valid

            # -------------------- Stopping criterion --------------------
            # Russian roulette: survive with probability q and divide by it, which keeps
            # the estimator unbiased.
            depth = dr.select(si.valid, depth + 1, depth)
            throughput, survived = russian_roulette(throughput, sampler.next_1d(),
                                                    depth >= self.rr_depth)
            active = active_next & survived

        return dr.select(valid_ray, result, 0.0), valid_ray
