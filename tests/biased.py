"""Deliberately wrong (and differently correct) gptrace renderers, to measure the power
of the validation test. Test code only: none of this belongs in the product.

Every variant runs the product's own ``path`` integrator, unchanged: the wrong ones wrap
a plugin table of the scene it renders (the BSDFs or the emitters) or change one of the
integrator's parameters, so the "unchanged product passes" control tests the product
itself. :data:`VARIANTS` maps a name to ``(factory(scene integrator) -> integrator,
expectation)``.

``python -m tests.biased [--full] [--trials N] [-o FILE]`` measures the rejection rates.
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import json
import sys

import gptrace  # noqa: F401  (before mitsuba)
from gptrace.backend import dr
from gptrace.integrators.common import balance_weight


class Wrapped:
    """A plugin table that forwards everything it does not override to ``inner``."""

    def __init__(self, inner):
        self.inner = inner

    def __getattr__(self, name):
        return getattr(self.inner, name)


class ScaledEmitterDensity(Wrapped):
    """Emitter sampling reports its density ``c_sample`` times too high (its weight
    ``Le / pdf`` follows), and the density of emitters hit by BSDF-sampled rays is
    ``c_hit`` times too high (0: BSDF hits are not weighed against emitter sampling)."""

    def __init__(self, inner, c_sample=1.0, c_hit=1.0):
        super().__init__(inner)
        self.c_sample, self.c_hit = c_sample, c_hit

    def sample_direction(self, ref, u, active=True):
        ds, weight = self.inner.sample_direction(ref, u, active)
        ds.pdf = ds.pdf * self.c_sample
        return ds, weight / self.c_sample

    def pdf_direction(self, ref, si, active=True):
        return self.inner.pdf_direction(ref, si, active) * self.c_hit


class NoEmitterSampling(Wrapped):
    """No emitter samples: emitters are found by BSDF sampling alone, with weight 1."""

    def sample_direction(self, ref, u, active=True):
        ds, weight = self.inner.sample_direction(ref, u, active)
        ds.pdf = dr.zeros(type(ds.pdf), dr.width(ds.pdf))
        return ds, weight * 0.0

    def pdf_direction(self, ref, si, active=True):
        return self.inner.pdf_direction(ref, si, active) * 0.0


class DroppedCosine(Wrapped):
    """BSDF evaluation (used by emitter sampling) forgets the cosine ``|cos θo|``."""

    def eval_pdf(self, si, wo, active=True):
        value, pdf = self.inner.eval_pdf(si, wo, active)
        return value / dr.maximum(dr.abs(wo.z), 1e-4), pdf


class ScaledAlbedo(Wrapped):
    """The BSDF of shape ``shape`` reflects ``scale`` times what it should."""

    def __init__(self, inner, shape: int, scale: float):
        super().__init__(inner)
        self.shape, self.scale = shape, scale

    def _factor(self, si):
        return dr.select(si.shape == self.shape, self.scale, 1.0)

    def eval_pdf(self, si, wo, active=True):
        value, pdf = self.inner.eval_pdf(si, wo, active)
        return value * self._factor(si), pdf

    def sample(self, si, u1, u2, active=True):
        bs, weight = self.inner.sample(si, u1, u2, active)
        return bs, weight * self._factor(si)


class OnWrappedScene:
    """The integrator ``base``, run on the scene with its tables wrapped."""

    def __init__(self, base, bsdfs=None, emitters=None):
        self.base, self.wrap_bsdfs, self.wrap_emitters = base, bsdfs, emitters

    def sample(self, scene, sampler, ray, active=True):
        changes = {}
        if self.wrap_bsdfs is not None:
            changes["bsdfs"] = self.wrap_bsdfs(scene.bsdfs)
        if self.wrap_emitters is not None:
            changes["emitters"] = self.wrap_emitters(scene.emitters)
        return self.base.sample(dataclasses.replace(scene, **changes), sampler, ray, active)


def with_params(base, **params):
    """A copy of the integrator ``base`` with some attributes changed."""
    integrator = copy.copy(base)
    for name, value in params.items():
        setattr(integrator, name, value)
    return integrator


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
    # Rejected in about 86% of quick trials (docs/validation.md): measured, not asserted.
    "scale+1%": (lambda b: Scaled(b, 0.01), "measure"),
    "scale+2%": (lambda b: Scaled(b, 0.02), "reject"),
    "floor-albedo+2%": (lambda b: OnWrappedScene(
        b, bsdfs=lambda t: ScaledAlbedo(t, FLOOR, 1.02)), "reject"),
    "mis-bsdf-hits-unweighted": (lambda b: OnWrappedScene(
        b, emitters=lambda t: ScaledEmitterDensity(t, c_hit=0.0)), "reject"),
    "mis-hit-pdf-x0.5": (lambda b: OnWrappedScene(
        b, emitters=lambda t: ScaledEmitterDensity(t, c_hit=0.5)), "measure"),
    "missing-cosine": (lambda b: OnWrappedScene(b, bsdfs=DroppedCosine), "reject"),
    "light-pdf-x1.05": (lambda b: OnWrappedScene(
        b, emitters=lambda t: ScaledEmitterDensity(t, c_sample=1.05, c_hit=1.05)), "reject"),
    "one-bounce-early": (lambda b: with_params(b, max_depth=b.max_depth - 1), "reject"),
    "balance-heuristic": (lambda b: with_params(b, mis_weight=balance_weight), "pass"),
    "bsdf-sampling-only": (lambda b: OnWrappedScene(b, emitters=NoEmitterSampling), "pass"),
    "unchanged-product": (lambda b: b, "pass"),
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
