"""Deliberately wrong (and differently correct) gptrace integrators, to measure the power
of the validation test. Test code only: none of this belongs in the product.

:class:`VariantPath` is ``integrators/path.py``'s loop with switches, each off by default
(then it is the product's estimator). :data:`VARIANTS` maps a name to
``(factory(scene integrator) -> integrator, expectation)``.

``python -m tests.biased [--full] [--trials N] [-o FILE]`` measures the rejection rates.
"""
from __future__ import annotations

import argparse
import json
import sys

import gptrace  # noqa: F401  (before mitsuba)
from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.integrators.common import mis_weight
from gptrace.integrators.path import PathIntegrator, skip_area_emitters
from gptrace.interaction import SurfaceInteraction


def balance_weight(pdf_a, pdf_b):
    """Balance heuristic ``p_a / (p_a + p_b)`` (Veach 1997, eq. 9.4); 0 if not finite."""
    w = pdf_a / (pdf_a + pdf_b)
    return dr.select(dr.isfinite(w), w, 0.0)


class VariantPath(PathIntegrator):
    """The path integrator with optional changes:

    - ``mis="balance"``: the balance instead of the power heuristic (correct);
    - ``nee=False``: BSDF sampling only, emitters found by chance get weight 1 (correct);
    - ``hit_pdf_scale``: the emitter pdf used to weigh BSDF-sampled hits is scaled, so the
      two MIS weights of a light path no longer sum to one (wrong);
    - ``light_pdf_scale``: the emitter sampling density is off by this factor everywhere
      (the NEE weight Le/pdf and both MIS weights) (wrong);
    - ``drop_cosine``: NEE forgets the cosine at the shading point (wrong);
    - ``depth_offset=-1``: paths stop one bounce early (wrong);
    - ``albedo_shape``/``albedo_scale``: shape ``albedo_shape``'s BSDF is scaled (wrong).
    """

    def __init__(self, base: PathIntegrator, mis="power", nee=True, hit_pdf_scale=1.0,
                 light_pdf_scale=1.0, drop_cosine=False, depth_offset=0, albedo_shape=-1,
                 albedo_scale=1.0):
        super().__init__(-1, base.rr_depth, base.hide_emitters)
        self.max_depth = base.max_depth + depth_offset if depth_offset else base.max_depth
        self.mis, self.nee = mis, nee
        self.hit_pdf_scale, self.light_pdf_scale = hit_pdf_scale, light_pdf_scale
        self.drop_cosine = drop_cosine
        self.albedo_shape, self.albedo_scale = albedo_shape, albedo_scale

    def weight(self, a, b):
        return balance_weight(a, b) if self.mis == "balance" else mis_weight(a, b)

    def albedo(self, si):
        if self.albedo_shape < 0:
            return Float(1.0)
        return dr.select(si.shape == self.albedo_shape, self.albedo_scale, 1.0)

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        if dr.hint(self.max_depth == 0, mode="scalar"):
            return Array3f(0.0), Bool(False)
        n = dr.width(ray.o)
        c_light = self.light_pdf_scale
        throughput = dr.full(Array3f, 1.0, n)
        result = dr.zeros(Array3f, n)
        eta = dr.full(Float, 1.0, n)
        depth = dr.zeros(UInt32, n)
        prev_si = dr.zeros(SurfaceInteraction, n)
        prev_bsdf_pdf = dr.full(Float, 1.0, n)
        prev_bsdf_delta = dr.full(Bool, True, n)
        valid_ray = dr.full(Bool, not self.hide_emitters, n)
        active = dr.full(Bool, True, n) & Bool(active)

        si = scene.ray_intersect(ray, active)
        if dr.hint(self.hide_emitters, mode="scalar"):
            si = skip_area_emitters(scene, ray, si)

        while dr.hint(active, label="variant_path"):
            em_pdf = scene.pdf_emitter_direction(prev_si, si, active & ~prev_bsdf_delta)
            em_pdf = dr.select(prev_bsdf_delta | (not self.nee), 0.0,
                               em_pdf * (c_light * self.hit_pdf_scale))
            mis_bsdf = self.weight(prev_bsdf_pdf, em_pdf)
            Le = scene.eval_emitter(si, active & (prev_bsdf_pdf > 0))
            result = dr.fma(throughput, Le * mis_bsdf, result)

            active_next = active & (depth + 1 < self.max_depth) & si.valid

            active_em = active_next & scene.bsdfs.has_smooth(si.shape, si.wi, active_next)
            active_em &= Bool(self.nee)
            ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), True,
                                                           active_em)
            active_em &= ds.pdf != 0
            wo = si.to_local(ds.d)
            bsdf_val, bsdf_pdf = scene.bsdfs.eval_pdf(si.shape, si.wi, wo, active_em)
            if dr.hint(self.drop_cosine, mode="scalar"):
                bsdf_val = bsdf_val / dr.maximum(dr.abs(wo.z), 1e-4)
            bsdf_val *= self.albedo(si)
            u1 = sampler.next_1d()
            u2 = sampler.next_2d()
            bs, bsdf_weight = scene.bsdfs.sample(si.shape, si.wi, u1, u2, active_next)

            mis_em = dr.select(ds.delta, 1.0, self.weight(ds.pdf * c_light, bsdf_pdf))
            result = dr.select(active_em, dr.fma(throughput, bsdf_val * em_weight *
                                                 (mis_em / c_light), result), result)

            ray = si.spawn_ray(si.to_world(bs.wo))
            throughput *= bsdf_weight * self.albedo(si)
            eta *= bs.eta
            valid_ray |= active & si.valid
            prev_si = SurfaceInteraction(si.valid, si.t, si.p, si.n, si.sh_frame, si.wi,
                                         si.shape)
            prev_bsdf_pdf = bs.pdf
            prev_bsdf_delta = bs.delta

            depth = dr.select(si.valid, depth + 1, depth)
            throughput_max = dr.max(throughput)
            rr_prob = dr.minimum(throughput_max * eta * eta, 0.95)
            rr_active = depth >= self.rr_depth
            rr_continue = sampler.next_1d() < rr_prob
            throughput = dr.select(rr_active, throughput / rr_prob, throughput)
            active = active_next & (~rr_active | rr_continue) & (throughput_max != 0)

            si = scene.ray_intersect(ray, active)

        return dr.select(valid_ray, result, 0.0), valid_ray


class Scaled:
    """A renderer whose whole image is ``1 + eps`` times too bright."""

    def __init__(self, base, eps: float):
        self.base, self.eps = base, eps

    def sample(self, scene, sampler, ray, active=True):
        L, valid = self.base.sample(scene, sampler, ray, active)
        return L * (1.0 + self.eps), valid


#: The scene the power experiments use (a suite entry): an open room under a small
#: rectangular light, paths of at most 3 segments (direct light and one bounce).
POWER_SCENE = "max-depth-3"
FLOOR = 0  # shape index of the floor in rect-light.xml

# name -> (factory(scene integrator) -> integrator, expectation): "reject" must be
# rejected at quick settings, "pass" must pass, "measure" is only measured (too small an
# effect for the quick settings).
VARIANTS = {
    "scale+0.5%": (lambda b: Scaled(b, 0.005), "measure"),
    "scale+1%": (lambda b: Scaled(b, 0.01), "reject"),
    "scale+2%": (lambda b: Scaled(b, 0.02), "reject"),
    "floor-albedo+2%": (lambda b: VariantPath(b, albedo_shape=FLOOR, albedo_scale=1.02), "reject"),
    "mis-bsdf-hits-unweighted": (lambda b: VariantPath(b, hit_pdf_scale=0.0), "reject"),
    "mis-hit-pdf-x0.5": (lambda b: VariantPath(b, hit_pdf_scale=0.5), "measure"),
    "missing-cosine": (lambda b: VariantPath(b, drop_cosine=True), "reject"),
    "light-pdf-x1.05": (lambda b: VariantPath(b, light_pdf_scale=1.05), "reject"),
    "one-bounce-early": (lambda b: VariantPath(b, depth_offset=-1), "reject"),
    "balance-heuristic": (lambda b: VariantPath(b, mis="balance"), "pass"),
    "bsdf-sampling-only": (lambda b: VariantPath(b, nee=False), "pass"),
    "copy-of-path": (lambda b: VariantPath(b), "pass"),
}


def main(argv=None) -> int:
    from gptrace.validation.calibrate import power
    ap = argparse.ArgumentParser(prog="python -m tests.biased",
                                 description="Rejection rates of wrong renderers.")
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--scene", default=POWER_SCENE)
    ap.add_argument("--only", nargs="+", default=None, help="variant names")
    ap.add_argument("-o", "--output", default="power.json")
    args = ap.parse_args(argv)
    chosen = {k: v[0] for k, v in VARIANTS.items() if not args.only or k in args.only}
    res = power(chosen, args.scene, args.trials, "full" if args.full else "quick",
                log=lambda s: print(s, file=sys.stderr, flush=True))
    for k, v in res["variants"].items():
        v["expectation"] = VARIANTS[k][1]
    with open(args.output, "w") as f:
        json.dump(res, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
