"""Measured error rates of the validation test.

- **Calibration** (false rejections): a renderer against itself with disjoint seeds
  (Mitsuba vs Mitsuba, gptrace vs gptrace), where the null hypothesis holds exactly. The
  fraction of trials whose scene p-value is at most α estimates the false-rejection rate
  at α; with n trials its binomial standard error is sqrt(α(1-α)/n).
- **Power** (:func:`power`): deliberately wrong gptrace integrators against Mitsuba; the
  fraction of trials rejected. The wrong renderers live with the tests (``tests/biased.py``),
  not in the product.

``python -m gptrace.validation.calibrate [--trials N] [--full] [-o FILE]`` runs the
calibration and writes its figures as JSON.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time

from .compare import DEFAULT_ALPHA
from .harness import make_side
from .report import machine
from .run import validate
from .suite import BY_NAME

ALPHAS = (0.01, 0.05, 0.1, 0.2)
CALIBRATION_SCENES = ("cbox", "max-depth-unbounded", "filter-gaussian")


def _trials(entry, mode, renderer, reference, trials, integrator=None, seed0=0,
            alpha=DEFAULT_ALPHA):
    """Run ``trials`` validations of suite entry ``entry``; seeds of all passes of all
    trials are disjoint. Returns the list of records (without maps)."""
    s = entry.settings(mode)
    path = str(entry.path)
    a = make_side(renderer, path, s["params"], integrator, s["res"])
    b = a if (renderer == reference and integrator is None) else \
        make_side(reference, path, s["params"], None, s["res"])
    K = s["passes"]
    out = []
    for t in range(trials):
        seed = seed0 + 2 * K * t
        v = validate(path, sides=(a, b), spp=s["spp"], passes=K, block=entry.block,
                     alpha=alpha, seed=seed, ref_seed=seed + K, renderer=renderer,
                     reference=reference, name=entry.name)
        r = v.comparison.summary()
        out.append({k: r[k] for k in ("p_value", "p_image", "min_p_block", "passed",
                                      "rel_diff", "rel_ci99", "max_abs_t", "rejected_blocks")})
    return out


def rates(records, alphas=ALPHAS) -> dict:
    """Fraction of trials with scene p-value <= alpha, for each alpha."""
    n = len(records)
    return {str(a): sum(r["p_value"] <= a for r in records) / n for a in alphas}


def calibrate(scenes=CALIBRATION_SCENES, trials: int = 40, mode: str = "quick",
              renderers=("mitsuba", "gptrace"), log=None) -> dict:
    """False-rejection rates of each renderer against itself on each scene."""
    result = {"mode": mode, "trials": trials, "alphas": list(ALPHAS), "machine": machine(),
              "date": time.strftime("%Y-%m-%d"), "scenes": {}}
    for name in scenes:
        e = BY_NAME[name]
        if not e.available:
            continue
        result["scenes"][name] = {"settings": e.settings(mode)}
        for r in renderers:
            t0 = time.perf_counter()
            recs = _trials(e, mode, r, r, trials)
            fr = rates(recs)
            result["scenes"][name][f"{r}-vs-{r}"] = {
                "false_rejection": fr, "seconds": time.perf_counter() - t0,
                "p_values": [x["p_value"] for x in recs],
                "p_image": [x["p_image"] for x in recs]}
            if log:
                log(f"{name:22s} {r}-vs-{r}: false rejections " +
                    ", ".join(f"α={a}: {v:.3f}" for a, v in fr.items()) +
                    f"  ({time.perf_counter() - t0:.0f} s)")
    # Pooled over scenes and renderers.
    pooled = {}
    for a in ALPHAS:
        num = den = 0
        for sc in result["scenes"].values():
            for k, v in sc.items():
                if k.endswith("-vs-" + k.split("-vs-")[0]) and isinstance(v, dict) and "p_values" in v:
                    num += sum(p <= a for p in v["p_values"])
                    den += len(v["p_values"])
        pooled[str(a)] = {"rate": num / den if den else math.nan, "trials": den,
                          "binomial_se": math.sqrt(a * (1 - a) / den) if den else math.nan}
    result["pooled"] = pooled
    return result


def power(variants: dict, scene: str, trials: int = 10, mode: str = "quick",
          alpha: float = DEFAULT_ALPHA, log=None) -> dict:
    """Rejection rates of wrong (or differently correct) gptrace integrators against
    Mitsuba on suite entry ``scene``. ``variants``: name -> factory(scene's own gptrace
    integrator) -> integrator."""
    e = BY_NAME[scene]
    s = e.settings(mode)
    path = str(e.path)
    ref = make_side("mitsuba", path, s["params"], None, s["res"])
    out = {"scene": scene, "mode": mode, "trials": trials, "alpha": alpha,
           "settings": s, "machine": machine(), "date": time.strftime("%Y-%m-%d"),
           "variants": {}}
    K = s["passes"]
    for name, factory in variants.items():
        t0 = time.perf_counter()
        side = make_side("gptrace", path, s["params"], None, s["res"])
        side.scene.integrator = factory(side.scene.integrator)
        recs = []
        for t in range(trials):
            v = validate(path, sides=(side, ref), spp=s["spp"], passes=K, block=e.block,
                         alpha=alpha, seed=2 * K * t, ref_seed=2 * K * t + K, name=scene)
            r = v.comparison.summary()
            recs.append({k: r[k] for k in ("p_value", "passed", "rel_diff", "rel_ci99",
                                           "rejected_blocks", "max_abs_t")})
        rate = sum(not r["passed"] for r in recs) / trials
        out["variants"][name] = {
            "rejection_rate": rate,
            "mean_rel_diff": sum(r["rel_diff"] for r in recs) / trials,
            "mean_rel_ci99": sum(r["rel_ci99"] for r in recs) / trials,
            "median_p": sorted(r["p_value"] for r in recs)[trials // 2],
            "seconds": time.perf_counter() - t0}
        if log:
            log(f"{scene} {mode} {name:28s} rejected {rate:.0%}  rel.diff "
                f"{out['variants'][name]['mean_rel_diff']:+.3%} ± "
                f"{out['variants'][name]['mean_rel_ci99']:.3%}")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gptrace.validation.calibrate",
                                 description="Measure the false-rejection rate of the "
                                             "validation test (renderer vs itself).")
    ap.add_argument("--trials", type=int, default=40)
    ap.add_argument("--full", action="store_true", help="full instead of quick settings")
    ap.add_argument("--scenes", nargs="+", default=list(CALIBRATION_SCENES))
    ap.add_argument("--renderers", nargs="+", default=["mitsuba", "gptrace"])
    ap.add_argument("-o", "--output", default="calibration.json")
    args = ap.parse_args(argv)
    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    res = calibrate(args.scenes, args.trials, "full" if args.full else "quick",
                    args.renderers, log=log)
    for a, v in res["pooled"].items():
        log(f"pooled α={a}: false-rejection rate {v['rate']:.3f} over {v['trials']} trials "
            f"(binomial s.e. {v['binomial_se']:.3f})")
    with open(args.output, "w") as f:
        json.dump(res, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
