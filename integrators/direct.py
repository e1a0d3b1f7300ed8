r"""``direct``: direct illumination only, with several samples of each strategy and MIS.

Estimator for the radiance reflected at the first surface point x a camera ray finds,
from light that reaches x straight from an emitter, with n_e emitter samples y_i and
n_b BSDF samples ω_j:

    L ≈ Le(x)  +  1/n_e Σ_i  w_em  f(x) |cos θ| Le(y_i) / p_em(y_i)
               +  1/n_b Σ_j  w_bsdf  f(x) |cos θ| Le(ω_j) / p_bsdf(ω_j)

with the power heuristic (Veach 1997, §9.2) on the densities weighted by the sample
counts, c_e = n_e / (n_e + n_b) and c_b = n_b / (n_e + n_b):

    w_em   = (c_e p_em)² / ((c_e p_em)² + (c_b p_bsdf)²),
    w_bsdf = (c_b p_bsdf)² / ((c_b p_bsdf)² + (c_e p_em)²),

both densities in solid angle, p_em including the uniform emitter-selection pmf
(Mitsuba's ``src/integrators/direct.cpp``). Emitter samples are drawn only where the
BSDF has a smooth lobe; BSDF samples always, and a delta lobe's sample gets weight 1.
In a scene whose emitters no ray can find (delta lights only) the BSDF samples add
exactly 0 and are not drawn.

Delta lights are found by emitter sampling only, so their samples have MIS weight 1 and
count 1/n_e like every other emitter sample. (Mitsuba 3.9.1 leaves out that 1/n_e for
delta lights, which adds their light n_e times; gptrace does not copy it: with more than
one emitter sample the two renderers differ on scenes with point, spot or directional
lights, see docs/validation.md.)

Parameters, with Mitsuba's meaning:
- ``shading_samples`` (default 1): sets both sample counts; it may not be given
  together with either of them.
- ``emitter_samples``, ``bsdf_samples`` (default ``shading_samples``): n_e and n_b, not
  both 0.
- ``hide_emitters`` (default false): camera rays pass through emitting shapes and a
  directly seen environment is black; light reflected from emitters still counts.

A camera ray that hits nothing returns the environment's radiance (or 0), and is valid
only where it hit a surface, as in Mitsuba.
"""
from __future__ import annotations

from gptrace.backend import Bool, UInt32, dr
from gptrace.core import variant
from gptrace.core.interaction import Interaction
from gptrace.registry import register

from .common import Integrator, mis_weight, skip_area_emitters


@register("integrator", "direct")
class DirectIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        if props.has("shading_samples") and (props.has("emitter_samples")
                                             or props.has("bsdf_samples")):
            raise props.error("give either 'shading_samples' or 'emitter_samples' and/or "
                              "'bsdf_samples', not both")
        shading = self._count(props, "shading_samples", 1)
        self.emitter_samples = self._count(props, "emitter_samples", shading)
        self.bsdf_samples = self._count(props, "bsdf_samples", shading)
        total = self.emitter_samples + self.bsdf_samples
        if total == 0:
            raise props.error("needs at least one BSDF or emitter sample")
        self.frac_em = self.emitter_samples / total      # c_e
        self.frac_bsdf = self.bsdf_samples / total       # c_b
        # 1/n per sample; a strategy without samples has a loop that never runs.
        self.weight_em = 1.0 / self.emitter_samples if self.emitter_samples else 0.0
        self.weight_bsdf = 1.0 / self.bsdf_samples if self.bsdf_samples else 0.0
        self.hide_emitters = props.bool("hide_emitters", False)

    @staticmethod
    def _count(props, name: str, default: int) -> int:
        value = props.int(name, default)
        if value < 0:
            raise props.error(f"{name} must be >= 0 (got {value})")
        return value

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        """Radiance arriving along ``ray``; returns (L, valid)."""
        Spectrum = variant.spectrum_type()   # RGB, or the path's four wavelengths
        n = dr.width(ray.o)
        active = dr.full(Bool, True, n) & Bool(active)
        si = scene.ray_intersect(ray, active)
        if dr.hint(self.hide_emitters, mode="scalar"):
            si = skip_area_emitters(scene, ray, si)
        valid = active & si.valid

        # ---------------------- Visible emitters ----------------------
        result = dr.zeros(Spectrum, n)            # L: accumulated radiance
        if dr.hint(not self.hide_emitters, mode="scalar"):
            result = scene.eval_emitter(si, active)
        active &= si.valid
        # The shading point, as emitters see it.
        x = Interaction(si.p, si.n, si.time, si.wavelengths)

        # ---------------------- Emitter sampling ----------------------
        if dr.hint(self.emitter_samples > 0, mode="scalar"):  # no loop of zero iterations
            active_em = active & scene.bsdfs.has_smooth(si, active)
            i = dr.zeros(UInt32, n)
            while dr.hint(i < self.emitter_samples, label="direct_emitter_samples"):
                ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), True,
                                                               active_em)
                here = active_em & (ds.pdf != 0)
                bsdf_val, bsdf_pdf = scene.bsdfs.eval_pdf(si, si.to_local(ds.d), here)
                mis_em = dr.select(ds.delta, 1.0,
                                   mis_weight(ds.pdf * self.frac_em, bsdf_pdf * self.frac_bsdf))
                mis_em = mis_em * self.weight_em  # the 1/n_e of the emitter-sample average
                result = dr.select(here, dr.fma(bsdf_val * em_weight, mis_em, result), result)
                i += 1

        # ---------------------- BSDF sampling ----------------------
        # With delta lights only, no BSDF-sampled ray finds an emitter: the strategy adds
        # exactly 0, and its rays (a third of the kernel's work) are left out.
        if dr.hint(self.bsdf_samples > 0 and scene.emitters.found_by_rays, mode="scalar"):
            j = dr.zeros(UInt32, n)
            while dr.hint(j < self.bsdf_samples, label="direct_bsdf_samples"):
                u1 = sampler.next_1d()
                u2 = sampler.next_2d()
                bs, bsdf_weight = scene.bsdfs.sample(si, u1, u2, active)
                here = active & dr.any(bsdf_weight != 0)
                si_bsdf = scene.ray_intersect(si.spawn_ray(si.to_world(bs.wo)), here)
                # The ray found an emitter (or escaped to the environment): weigh it against
                # the chance that emitter sampling at x found it.
                Le = scene.eval_emitter(si_bsdf, here)
                em_pdf = scene.pdf_emitter_direction(x, si_bsdf, here & ~bs.delta)
                em_pdf = dr.select(bs.delta, 0.0, em_pdf)
                mis_bsdf = mis_weight(bs.pdf * self.frac_bsdf, em_pdf * self.frac_em) \
                    * self.weight_bsdf
                result = dr.select(here, dr.fma(bsdf_weight * Le, mis_bsdf, result), result)
                j += 1

        return result, valid
