r"""``direct_ris``: direct illumination by resampled importance sampling (RIS).

Draws M candidate light samples y_1 … y_M from emitter sampling (density p, without
testing visibility), keeps one, y, with probability proportional to its resampling
weight w_i = p̂(y_i) / p(y_i), and traces a single shadow ray to it (Talbot, Cline and
Egbert 2005, "Importance resampling for global illumination"; the streaming weighted
reservoir of Bitterli et al. 2020, "Spatiotemporal reservoir resampling for real-time
ray tracing with dynamic direct lighting", §3). Estimator for the radiance reflected at
the first surface point x a camera ray finds:

    L ≈ Le(x)  +  f(x, y) Le(y) V(x, y) · W,      W = (1 / p̂(y)) · (1/M) Σ_i w_i

with the target p̂(y) = luminance(f(x, y) |cos θ| Le(y)) (in the spectral variant the
mean over the path's four wavelengths), the unshadowed contribution
(the geometry term is already in p, a density per solid angle, so it does not appear).
W is the unbiased contribution weight: E[f V W] is the direct illumination whenever
p̂ > 0 wherever f Le > 0, which holds since luminance is positive for every non-zero RGB
(Rec. 709 weights, Mitsuba's ``luminance``). Delta lights are candidates like the rest:
their p is the selection pmf and Le the radiance that arrives, I / d², so each w_i is the
light sample's own f Le / p (its luminance), whatever the measure. With M = 1 the
estimator is plain emitter sampling, ``direct`` with ``emitter_samples = 1,
bsdf_samples = 0``; larger M spends shadow rays only on the candidate that matters.

There is no BSDF sampling: vertices without a smooth lobe (smooth conductors and
dielectrics) reflect no direct light, which is unbiased only for scenes whose BSDFs are
all smooth, as for ``direct`` without BSDF samples.

Parameters:
- ``M`` (default 8): candidates per shading point, >= 1.
- ``hide_emitters`` (default false): camera rays pass through emitting shapes and a
  directly seen environment is black; light reflected from emitters still counts.

A camera ray that hits nothing returns the environment's radiance (or 0), and is valid
only where it hit a surface, as in ``direct``.
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.lights.emitter import DirectionSample
from gptrace.core.color import luminance
from gptrace.registry import register

from .common import Integrator, skip_area_emitters


@register("integrator", "direct_ris")
class DirectRISIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        self.M = props.int("M", 8)
        if self.M < 1:
            raise props.error(f"M must be >= 1 (got {self.M})")
        self.hide_emitters = props.bool("hide_emitters", False)

    @staticmethod
    def target(f):
        """p̂ of a contribution ``f``: its luminance (in the mono variant, ``f`` itself), or
        in the spectral variant the mean over its wavelengths (positive for every non-zero
        spectrum too)."""
        if variant.is_mono():
            return f.x
        if not variant.is_spectral():
            return luminance(f)
        return (f.x + f.y + f.z + f.w) * 0.25

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        """Radiance arriving along ``ray``; returns (L, valid)."""
        n = dr.width(ray.o)
        active = dr.full(Bool, True, n) & Bool(active)
        si = scene.ray_intersect(ray, active)
        if dr.hint(self.hide_emitters, mode="scalar"):
            si = skip_area_emitters(scene, ray, si)
        valid = active & si.valid

        # ---------------------- Visible emitters ----------------------
        Spectrum = variant.spectrum_type()
        result = dr.zeros(Spectrum, n)            # L: accumulated radiance
        if dr.hint(not self.hide_emitters, mode="scalar"):
            result = scene.eval_emitter(si, active)
        active &= si.valid

        # ----------------- Candidates, streamed into a reservoir -----------------
        active_em = active & scene.bsdfs.has_smooth(si, active)
        w_sum = dr.zeros(Float, n)                # Σ w_i over the candidates so far
        chosen = dr.zeros(DirectionSample, n)     # y: the candidate kept
        chosen_f = dr.zeros(Spectrum, n)          # its f |cos θ| Le
        chosen_target = dr.zeros(Float, n)        # its p̂
        i = dr.zeros(UInt32, n)
        while dr.hint(i < self.M, label="direct_ris_candidates"):
            ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), False,
                                                           active_em)
            here = active_em & (ds.pdf != 0)
            bsdf_val, _ = scene.bsdfs.eval_pdf(si, si.to_local(ds.d), here)
            f = bsdf_val * em_weight * ds.pdf      # em_weight = Le / p
            target = self.target(f)                # p̂(y_i)
            w = dr.select(here, target / ds.pdf, 0.0)
            w_sum += w
            # Keep candidate i with probability w_i / Σ_{j<=i} w_j: after all M, each
            # one is the kept one with probability w_i / Σ w (one uniform a candidate).
            take = here & (sampler.next_1d() * w_sum < w)
            chosen = dr.select(take, ds, chosen)
            chosen_f = dr.select(take, f, chosen_f)
            chosen_target = dr.select(take, target, chosen_target)
            i += 1

        # ---------------- One shadow ray, to the candidate kept ----------------
        found = active_em & (w_sum > 0)
        blocked = scene.ray_test(si.spawn_ray_to(chosen.p), found)
        W = w_sum / (self.M * chosen_target)      # unbiased contribution weight
        result = dr.select(found & ~blocked, dr.fma(chosen_f, W, result), result)

        return result, valid
