"""Measured error rates of the validation test.

- **Calibration** (false rejections): a renderer against itself with disjoint seeds
  (Mitsuba vs Mitsuba, gptrace vs gptrace), where the null hypothesis holds exactly. The
  fraction of trials whose scene p-value is at most α estimates the false-rejection rate
  at α; with n trials its binomial standard error is sqrt(α(1-α)/n).
- **Power** (:func:`power`): deliberately wrong gptrace integrators against Mitsuba; the
  fraction of trials rejected. The wrong renderers live with the tests (``tests/biased.py``),
  not in the product.

- **Sequential calibration** (:func:`calibrate_sequential`): the precision-driven
  procedure of ``sequential`` on a renderer against itself. Every trial runs its rounds
  to the final look without stopping at interim rejections (the stopping round does not
  depend on them) and keeps every look's p-value, so one run gives the procedure's
  verdict at every α: rejected iff some interim look r has p_r ≤ α_r(α) or the final
  look has p ≤ α_F(α).

- **Candidate rates** (:func:`candidate_rates`): the path an external renderer takes,
  ``validate_renderer`` with a candidate, against the reference ``gptrace``. The
  candidate is gptrace in process (:class:`GptraceCandidate`), the reference's own
  estimator, so the null holds exactly; scaled by s it is biased by exactly s − 1.
  False rejections of the unbiased one, rejections of scaled ones beside the power the
  image-mean test alone predicts (:func:`mean_test_power`), and a few trials through a
  command template, ``gptrace render`` in another process, at the callable's seeds.

``python -m gptrace.validation.calibrate [--trials N] [--full] [-o FILE]`` runs the
fixed-settings calibration, ``--sequential`` the sequential one, ``--candidate-rates``
the candidate one, and writes the figures as JSON.
"""
from __future__ import annotations

import argparse
import json
import math
import shlex
import sys
import time
from pathlib import Path

from . import sequential as seq
from .compare import DEFAULT_ALPHA
from .harness import GptraceSide, make_side
from .report import machine
from .suite import BY_NAME
from .validate import validate, validate_renderer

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


#: The sequential calibration's settings: a 32 x 32 film (48 block tests), passes of
#: 4 spp and targets that a few dozen passes reach, so that trials stop after different
#: numbers of rounds within minutes.
SEQUENTIAL = {"scene": "max-depth-3", "res": 32, "spp": 4, "first_passes": 16,
              "mean_target": 0.025, "block_target": 0.04, "max_passes": 160}


def rejected_at(looks: list, alpha: float) -> bool:
    """Whether the sequential procedure at level ``alpha`` rejects, from the p-values of
    all looks of one run (``stop_early=False``)."""
    *interim, last = looks
    return (any(x["p_value"] <= seq.interim_level(r, alpha) for r, x in enumerate(interim, 1))
            or last["p_value"] <= seq.final_level(alpha))


def calibrate_sequential(renderer: str = "gptrace", trials: int = 200, settings=None,
                         log=None) -> dict:
    """False-rejection rates of the sequential procedure, ``renderer`` against itself on
    a suite scene, trials with disjoint seeds (``SEQUENTIAL`` by default)."""
    s = dict(SEQUENTIAL, **(settings or {}))
    e = BY_NAME[s["scene"]]
    side = make_side(renderer, str(e.path), e.settings("quick")["params"], None, s["res"])
    cap = s["max_passes"]
    if 2 * cap * trials > 1 << 16 and renderer == "gptrace":
        raise ValueError(f"{trials} trials of up to {cap} passes per side exceed gptrace's "
                         "2^16 pass seeds")
    runs, t0 = [], time.perf_counter()
    for t in range(trials):
        out, *_ = seq.run_looks(side, side, spp=s["spp"], first_passes=s["first_passes"],
                                seed=2 * cap * t, ref_seed=2 * cap * t + cap,
                                block=e.block, mean_target=s["mean_target"],
                                block_target=s["block_target"], time_budget=math.inf,
                                max_passes=cap, stop_early=False)
        rec = out.record()
        runs.append({"verdict": rec["verdict"], "looks": [
            {k: x[k] for k in ("passes", "p_value", "mean_ci99", "block_ci99")}
            for x in rec["looks"]]})
        if log and (t + 1) % 20 == 0:
            log(f"{renderer}: {t + 1}/{trials} trials, {time.perf_counter() - t0:.0f} s")
    n = len(runs)
    rates = {str(a): sum(rejected_at(r["looks"], a) for r in runs) / n for a in ALPHAS}
    stops: dict[str, int] = {}
    for r in runs:
        key = f"{len(r['looks'])} looks, {r['looks'][-1]['passes']} passes"
        stops[key] = stops.get(key, 0) + 1
    return {"renderer": renderer, "trials": n, "settings": s, "alphas": list(ALPHAS),
            "false_rejection": rates,
            "binomial_se": {str(a): math.sqrt(a * (1 - a) / n) for a in ALPHAS},
            "verdicts": {v: sum(r["verdict"] == v for r in runs)
                         for v in (seq.PASS, seq.FAIL, seq.INCONCLUSIVE)},
            "stops": dict(sorted(stops.items(), key=lambda kv: -kv[1])),
            "interim_rejections": sum(any(x["p_value"] <= seq.interim_level(i, DEFAULT_ALPHA)
                                          for i, x in enumerate(r["looks"][:-1], 1))
                                      for r in runs),
            "seconds": time.perf_counter() - t0, "machine": machine(),
            "date": time.strftime("%Y-%m-%d"), "runs": runs}


#: The candidate calibration's settings: ``point-light`` (smooth: one point light, a box
#: filter) at 16 x 16 pixels, each side 8 passes of 4 spp, the fixed-settings test.
CANDIDATE = {"scene": "point-light", "res": 16, "spp": 4, "passes": 8}
SCALES = (1.01, 1.02, 1.03)


class GptraceCandidate:
    """gptrace as a Python candidate ``(scene_path, seed, spp, params) -> image``, the
    image times ``scale``; the scene is loaded once per (path, parameters)."""

    def __init__(self, scale: float = 1.0):
        self.scale, self._sides = scale, {}

    def __call__(self, scene, seed, spp, params):
        key = (scene, tuple(sorted(params.items())))
        if key not in self._sides:
            self._sides[key] = GptraceSide(scene, params=params)
        return self._sides[key].render(spp, seed) * self.scale


def gptrace_render_template() -> str:
    """``gptrace render`` as a candidate command template: the ``gptrace`` beside this
    interpreter where there is one (a virtual environment), else the one on PATH."""
    exe = Path(sys.executable).with_name("gptrace")
    return (shlex.quote(str(exe)) if exe.is_file() else "gptrace") + \
        " render {scene} --seed {seed} --spp {spp} -o {out} {params} --no-png" \
        " --no-checkpoint -q"


def mean_test_power(bias: float, se: float, dof: float, alpha: float = DEFAULT_ALPHA) -> float:
    """Power of the image-mean test alone (two-sided at α/2, Student t with ``dof``)
    against a relative bias ``bias`` whose estimate has standard error ``se``: the
    noncentral t with noncentrality bias / se. The scene test also rejects on blocks, so
    its power is at least this."""
    from scipy.stats import nct, t
    crit = float(t.isf(alpha / 4, dof))
    nc = bias / se
    # The lower tail as the upper one of -T: scipy's nct.cdf is NaN far in the tail.
    return float(nct.sf(crit, dof, nc) + nct.sf(crit, dof, -nc))


def _candidate_trials(candidate, trials, s, path, params, alpha, timeout=None):
    """``trials`` fixed-settings validations of ``candidate`` against gptrace; trial t's
    candidate passes have seeds K t ... K t + K − 1, its reference passes MAX_PASSES more."""
    K, out = s["passes"], []
    for t in range(trials):
        v = validate_renderer(path, candidate, reference="gptrace", params=params,
                              res=s["res"], spp=s["spp"], passes=K, sequential=False,
                              alpha=alpha, seed=K * t, timeout=timeout)
        c = v.comparison
        out.append({"p_value": c.p_value, "passed": c.passed, "rel_diff": c.rel_diff,
                    "rel_ci99": c.rel_ci99, "dof_image": c.dof_image,
                    "stated_variance_ratio": v.settings["candidate_variance_ratio"]})
    return out


def candidate_rates(trials: int = 100, scales=SCALES, power_trials: int | None = None,
                    command_trials: int = 10, settings=None, alpha: float = DEFAULT_ALPHA,
                    log=None) -> dict:
    """Error rates of ``validate_renderer`` with a candidate (module docstring): the
    unbiased :class:`GptraceCandidate` in ``trials`` trials, each of ``scales`` in
    ``power_trials`` (default ``trials``), and ``gptrace render`` as a command in
    ``command_trials`` trials at the seeds of the unbiased one's first trials, all at
    ``CANDIDATE`` (``settings`` override it)."""
    from .stats import t_quantile2
    s = dict(CANDIDATE, **(settings or {}))
    power_trials = trials if power_trials is None else power_trials
    if s["passes"] * max(trials, power_trials) > seq.MAX_PASSES:
        raise ValueError(f"{max(trials, power_trials)} trials of {s['passes']} passes would "
                         f"reach the reference's seeds (from {seq.MAX_PASSES})")
    if command_trials > trials:
        raise ValueError(f"{command_trials} command trials need as many unbiased trials "
                         f"to compare with (there are {trials})")
    e = BY_NAME[s["scene"]]
    path, params = str(e.path), e.settings("quick")["params"]
    out = {"settings": s, "alpha": alpha, "alphas": list(ALPHAS), "machine": machine(),
           "date": time.strftime("%Y-%m-%d")}

    t0 = time.perf_counter()
    null = _candidate_trials(GptraceCandidate(), trials, s, path, params, alpha)
    out["null"] = {"trials": trials, "seconds": time.perf_counter() - t0,
                   "false_rejection": rates(null),
                   "binomial_se": {str(a): math.sqrt(a * (1 - a) / trials) for a in ALPHAS},
                   "p_values": [r["p_value"] for r in null]}
    if log:
        log(f"unbiased candidate, {trials} trials: false rejections " + ", ".join(
            f"α={a}: {v:.3f} (binomial s.e. at α {out['null']['binomial_se'][a]:.3f})"
            for a, v in out["null"]["false_rejection"].items())
            + f"  ({out['null']['seconds']:.0f} s)")

    out["power"] = {}
    for scale in scales:
        t0 = time.perf_counter()
        recs = _candidate_trials(GptraceCandidate(scale), power_trials, s, path, params,
                                 alpha)
        # The standard error of rel_diff from each trial's 99% half-width; pooled as a
        # root mean square, which averages the variance estimates without bias.
        se = math.sqrt(sum((r["rel_ci99"] / t_quantile2(0.01, r["dof_image"])) ** 2
                           for r in recs) / len(recs))
        dof = sum(r["dof_image"] for r in recs) / len(recs)
        rate = sum(not r["passed"] for r in recs) / power_trials
        out["power"][str(scale)] = {
            "trials": power_trials, "bias": scale - 1, "rejection_rate": rate,
            "binomial_se": math.sqrt(rate * (1 - rate) / power_trials),
            "predicted_by_mean_test": mean_test_power(scale - 1, se, dof, alpha),
            "rel_se": se, "dof_image": dof,
            "mean_rel_diff": sum(r["rel_diff"] for r in recs) / power_trials,
            "mean_rel_ci99": sum(r["rel_ci99"] for r in recs) / power_trials,
            "seconds": time.perf_counter() - t0}
        if log:
            p = out["power"][str(scale)]
            log(f"candidate x{scale}: rejected {rate:.2f} of {power_trials} trials at "
                f"α={alpha} (s.e. {p['binomial_se']:.2f}); the image-mean test alone "
                f"predicts {p['predicted_by_mean_test']:.2f} (rel.diff "
                f"{p['mean_rel_diff']:+.3%} ± {p['mean_rel_ci99']:.3%})  "
                f"({p['seconds']:.0f} s)")

    if command_trials:
        t0 = time.perf_counter()
        template = gptrace_render_template()
        cmd = _candidate_trials(template, command_trials, s, path, params, alpha,
                                timeout=300)
        same = sum(a["passed"] == b["passed"] for a, b in zip(cmd, null))
        dp = max(abs(a["p_value"] - b["p_value"]) for a, b in zip(cmd, null))
        ratios = [r["stated_variance_ratio"] for r in cmd
                  if r["stated_variance_ratio"] is not None]
        out["command"] = {
            "template": template, "trials": command_trials,
            "rejections": sum(not r["passed"] for r in cmd),
            "same_verdicts": same, "max_abs_p_difference": dp,
            "p_values": [r["p_value"] for r in cmd],
            "mean_stated_variance_ratio": sum(ratios) / len(ratios) if ratios else None,
            "seconds": time.perf_counter() - t0}
        if log:
            c = out["command"]
            log(f"command `{template}`, {command_trials} trials at the callable's seeds: "
                f"{c['rejections']} rejected, {same} of {command_trials} verdicts the "
                f"callable's, max |Δp| {dp:.2g}, stated/measured variance "
                f"{c['mean_stated_variance_ratio']:.3f}  ({c['seconds']:.0f} s)")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gptrace.validation.calibrate",
                                 description="Measure the false-rejection rate of the "
                                             "validation test (renderer vs itself).")
    ap.add_argument("--trials", type=int, default=40)
    ap.add_argument("--full", action="store_true", help="full instead of quick settings")
    ap.add_argument("--scenes", nargs="+", default=list(CALIBRATION_SCENES))
    ap.add_argument("--renderers", nargs="+", default=["mitsuba", "gptrace"])
    ap.add_argument("--sequential", action="store_true",
                    help="the precision-driven procedure (sequential.py) instead, with "
                         "the settings of calibrate.SEQUENTIAL")
    ap.add_argument("--candidate-rates", action="store_true",
                    help="validate_renderer with gptrace as a candidate against gptrace: "
                         "false rejections unbiased, rejections scaled by --scales, and "
                         "--command-trials trials through `gptrace render` as a command "
                         "(settings of calibrate.CANDIDATE)")
    ap.add_argument("--scales", nargs="+", type=float, default=list(SCALES))
    ap.add_argument("--power-trials", type=int, default=None,
                    help="trials per scale (default --trials)")
    ap.add_argument("--command-trials", type=int, default=10)
    ap.add_argument("-o", "--output", default="calibration.json")
    args = ap.parse_args(argv)
    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    if args.candidate_rates:
        res = candidate_rates(args.trials, args.scales, args.power_trials,
                              args.command_trials, log=log)
        with open(args.output, "w") as f:
            json.dump(res, f, indent=1)
        return 0
    if args.sequential:
        res = {"sequential": [calibrate_sequential(r, args.trials, log=log)
                              for r in args.renderers]}
        for r in res["sequential"]:
            log(f"{r['renderer']} vs itself, {r['trials']} trials: false rejections " +
                ", ".join(f"α={a}: {v:.3f}" for a, v in r["false_rejection"].items()) +
                f"; verdicts {r['verdicts']}; stops {r['stops']}")
        with open(args.output, "w") as f:
            json.dump(res, f, indent=1)
        return 0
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
