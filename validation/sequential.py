r"""Validation whose budget follows the precision it reaches.

``validate_to_precision`` renders both sides in rounds of passes (n spp each, the same n
throughout, so all passes of a side are independent and identically distributed) until
the comparison can resolve small biases: the 99% CI half-width of the image mean within
``mean_target`` (0.5%) and that of the median block test within ``block_target`` (1%),
both relative (``compare.Precision``), or until the time budget is spent.

**Looks and levels.** After every round the scene is tested (``compare.two_sample``, its
scene p-value p_r). The family-wise error α (0.01) is split in advance:

* interim looks: round r < final rejects when p_r ≤ α_r = α_I 2^{-r}, with α_I = α/10,
  so Σ_r α_r ≤ α/10 however many rounds there are. This is a Haybittle–Peto boundary
  (Haybittle 1971; Peto et al. 1976): only gross disagreement stops a run early;
* the final look tests at α_F = α − α_I = 0.9 α.

The final look is the round at which the precision targets are met, or the budget is
spent (time, or ``max_passes``). Verdicts: FAIL if a look rejects; else PASS if the
targets were met; else INCONCLUSIVE (never PASS).

**Why the error rate holds.** By the Bonferroni inequality, P(any rejection) ≤
Σ_r P(p_r ≤ α_r) + P(p_N ≤ α_F) ≤ α_I + P(p_N ≤ α_F), N the final round. Each fixed-round
p_r is a valid p-value, so only the last term needs care. Which round is final depends
on the variances of the pass values of each side, on the sum of the two sides' means
(the denominators of the relative precision), and on the clock, but never on the
difference of the means. For normal pass values the per-side sample variances are
location invariant, hence ancillary for the means, and by Basu's theorem (Basu 1955)
independent of the sample means; with the sum of the means, the stopping round is
independent of the difference (exactly so when both sides have the same spread, as two
renderers of one estimator have). Conditional on N = n the difference of the means is
distributed as in a fixed-size test of n passes (the argument of Stein 1945 for a sample
size chosen from a variance estimate). What remains is the test's own variance
estimate, which the stopping rule selected: runs that stop when their variance estimate
dips low see it too low, which is the small anti-conservative effect of fixed-width
sequential intervals (Chow & Robbins 1965), vanishing as the degrees of freedom grow. It
is measured, not assumed: ``calibrate.py --sequential`` runs the procedure on null pairs
(a renderer against itself, disjoint seeds); docs/validation.md gives the rates.

**Rounds.** The first has ``first_passes`` (16) passes per side; each later one aims at
1.1 times the passes the last look's precision predicts for the targets (precision
scales as 1/sqrt(K)), at least 1.25 and at most 4 times the passes so far, cut to what
the remaining time allows (the pass times measured so far). The first round is always
rendered whole.

Basu, D. (1955). On statistics independent of a complete sufficient statistic. Sankhyā
15(4), 377–380.
Chow, Y. S., Robbins, H. (1965). On the asymptotic theory of fixed-width sequential
confidence intervals for the mean. Annals of Mathematical Statistics 36(2), 457–462.
Haybittle, J. L. (1971). Repeated assessment of results in clinical trials of cancer
treatment. British Journal of Radiology 44, 793–797.
Peto, R. et al. (1976). Design and analysis of randomized clinical trials requiring
prolonged observation of each patient. British Journal of Cancer 34, 585–612.
Stein, C. (1945). A two-sample test for a linear hypothesis whose power is independent
of the variance. Annals of Mathematical Statistics 16(3), 243–258.
"""
from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from . import compare as cmp
from .harness import render_passes, same_renderer

MEAN_TARGET = 0.005
BLOCK_TARGET = 0.01
RES = 64                   # pixels on the film's short side
SPP = 32
FIRST_PASSES = 16
TIME = 120.0
MAX_PASSES = 4096          # per side; keeps gptrace's pass seeds below 2^16
INTERIM_SHARE = 0.1        # α_I / α

PASS, FAIL, INCONCLUSIVE = "PASS", "FAIL", "INCONCLUSIVE"
#: ``gptrace validate`` exit codes by verdict (2 is a usage or scene error).
EXIT_CODES = {PASS: 0, FAIL: 1, INCONCLUSIVE: 3}


def interim_level(look: int, alpha: float) -> float:
    """α_r of interim look ``look`` (1, 2, ...): α_I 2^{-r}."""
    return INTERIM_SHARE * alpha * 2.0 ** -look


def final_level(alpha: float) -> float:
    """α_F = α − α_I: the level of the final look."""
    return (1.0 - INTERIM_SHARE) * alpha


def next_passes(count: int, prec: cmp.Precision, mean_target: float,
                block_target: float) -> int:
    """Passes per side the next round aims at (module docstring, **Rounds**)."""
    ratio = max(1.0, (prec.mean_ci99 / mean_target) ** 2,
                (prec.block_ci99 / block_target) ** 2)
    want = math.ceil(1.1 * count * ratio) if math.isfinite(ratio) else 4 * count
    return int(min(max(want, math.ceil(1.25 * count)), 4 * count))


@dataclass
class Look:
    """One look: passes per side so far, the precision, the scene p-value and the level
    it was tested at."""

    passes: int
    mean_ci99: float
    block_ci99: float
    p_value: float
    level: float
    final: bool
    seconds: float


@dataclass
class Outcome:
    """The verdict of a sequential run and how it got there."""

    verdict: str
    reason: str
    alpha: float
    mean_target: float
    block_target: float
    time_budget: float
    looks: list

    def record(self) -> dict:
        d = asdict(self)
        d["looks"] = [asdict(x) for x in self.looks]
        return cmp._jsonable(d)

    @property
    def detectable(self) -> dict:
        """The relative biases the last look could resolve (99% CI half-widths)."""
        last = self.looks[-1]
        return {"image_mean": last.mean_ci99, "median_block": last.block_ci99}


def run_looks(side_a, side_b, *, spp: int = SPP, first_passes: int = FIRST_PASSES,
              seed: int = 0, ref_seed: int | None = None, block: int = cmp.DEFAULT_BLOCK,
              alpha: float = cmp.DEFAULT_ALPHA, mean_target: float = MEAN_TARGET,
              block_target: float = BLOCK_TARGET, time_budget: float = TIME,
              max_passes: int = MAX_PASSES, stop_early: bool = True, log=None,
              clock=time.perf_counter):
    """Render rounds on two loaded sides until the final look; returns (Outcome, the
    last Comparison, passes a, passes b). ``stop_early=False`` records every interim
    look's p-value without stopping at it (the calibration uses this to evaluate the
    procedure at several α from one run; the stopping round does not depend on it)."""
    if first_passes < 2:
        raise ValueError(f"the first round needs at least 2 passes (got {first_passes})")
    if ref_seed is None:
        ref_seed = seed + max_passes if same_renderer(side_a.name, side_b.name) else seed
    start = clock()
    a = render_passes(side_a, first_passes, spp, seed)
    fixed = getattr(side_b, "fixed", False)      # a stored reference: its passes as kept
    b = side_b.passes if fixed else render_passes(side_b, first_passes, spp, ref_seed)
    # What a fixed reference alone allows: the precision as the candidate's passes grow
    # without end (its spread vanishing), from its own spread and its pass count.
    floor = (cmp.precision(np.repeat(b.mean[None], 2, axis=0), b.images, block)
             if fixed else None)
    looks, rejected_early = [], False
    while True:
        k = a.count
        # The scene p-value does not depend on the level; the comparison's rejection
        # maps do, and are those of the final level unless an interim look rejects.
        c = cmp.two_sample(a.images, b.images, block=block, alpha=final_level(alpha),
                           spp=(spp, b.spp))
        prec = cmp.Precision(c.mean_ci99, c.block_ci99)
        elapsed = clock() - start
        met = prec.met(mean_target, block_target)
        # Seconds per pair of passes, from the passes after each side's first (which
        # holds kernel compilation).
        per_pair = sum(_typical(p.pass_seconds) for p in ((a,) if fixed else (a, b)))
        room = max_passes - k
        if math.isfinite(time_budget):
            room = min(room, max(0, int((time_budget - elapsed) // max(per_pair, 1e-9))))
        target = next_passes(k, prec, mean_target, block_target)
        unreachable = floor is not None and not floor.met(mean_target, block_target)
        final = met or room < 1 or unreachable
        level = final_level(alpha) if final else interim_level(len(looks) + 1, alpha)
        rejected = c.p_value <= level     # compare's verdict at that level
        if rejected and not final:
            c = cmp.two_sample(a.images, b.images, block=block, alpha=level,
                               spp=(spp, b.spp))
        looks.append(Look(k, prec.mean_ci99, prec.block_ci99, c.p_value, level, final,
                          elapsed))
        if log:
            per = f"against the {b.count} stored" if fixed else "per side"
            log(f"  look {len(looks)}: {k} passes {per}, image mean ±{prec.mean_ci99:.3%}, "
                f"median block ±{prec.block_ci99:.3%}, p = {c.p_value:.3g} (level "
                f"{level:.2g}), {elapsed:.0f} s")
        if rejected and not final:
            rejected_early = True
            if stop_early:
                break
        if final:
            break
        more = min(target - k, room)
        a = a.extended(render_passes(side_a, more, spp, seed + k, minimum=1))
        if not fixed:
            b = b.extended(render_passes(side_b, more, spp, ref_seed + k, minimum=1))
    last = looks[-1]
    if rejected_early and stop_early:
        verdict, reason = FAIL, f"rejected at interim look {len(looks)}"
    elif rejected or rejected_early:
        verdict = FAIL
        reason = "rejected at the final look" if rejected else "rejected at an interim look"
    elif met:
        verdict, reason = PASS, "precision targets met"
    elif unreachable:
        verdict = INCONCLUSIVE
        reason = (f"the stored reference alone resolves only ±{floor.mean_ci99:.2%} (image "
                  f"mean) and ±{floor.block_ci99:.2%} (median block), short of the targets")
    else:
        verdict = INCONCLUSIVE
        reason = ("pass limit reached" if last.passes >= max_passes else
                  "time budget spent") + " before the precision targets were met"
    out = Outcome(verdict, reason, alpha, mean_target, block_target, time_budget, looks)
    return out, c, a, b


def _typical(seconds: list) -> float:
    """A pass's render time: the mean over the passes after the first."""
    rest = seconds[1:] or seconds
    return sum(rest) / len(rest)


def validate_to_precision(scene, *, integrator=None, ref_integrator="same", ref_scene=None,
                          params: dict | None = None, ref_params: dict | None = None,
                          res: int = RES, spp: int = SPP,
                          first_passes: int = FIRST_PASSES, block: int = cmp.DEFAULT_BLOCK,
                          alpha: float = cmp.DEFAULT_ALPHA, time_budget: float = TIME,
                          mean_target: float = MEAN_TARGET, block_target: float = BLOCK_TARGET,
                          seed: int = 0, ref_seed: int | None = None,
                          renderer: str = "gptrace", reference: str = "mitsuba",
                          name: str | None = None, log=None, sides=None):
    """:func:`run_looks` on ``scene`` (arguments as ``validate.validate``: the film gets
    ``res`` pixels on its short side, at the scene's aspect ratio; ``sides`` two loaded
    sides). Returns a ``validate.Validation`` whose ``outcome`` holds the verdict."""
    from .stored_reference import stored_about
    from .validate import Validation, describe, make_sides, scene_name
    t0 = time.perf_counter()
    if ref_integrator == "same":
        ref_integrator = integrator if isinstance(integrator, (str, dict)) else None
    if sides is None:
        sides = make_sides(scene, ref_scene, renderer, reference, params, ref_params,
                           integrator, ref_integrator, res)
    side_a, side_b = sides
    about = stored_about(side_b, scene)
    if ref_seed is None:
        ref_seed = seed + MAX_PASSES if same_renderer(renderer, reference) else seed
    outcome, c, a, b = run_looks(side_a, side_b, spp=spp, first_passes=first_passes,
                                 seed=seed, ref_seed=ref_seed, block=block, alpha=alpha,
                                 mean_target=mean_target, block_target=block_target,
                                 time_budget=time_budget, log=log)
    settings = describe(scene, ref_scene, renderer, reference, integrator, ref_integrator,
                        params, ref_params, mode="precision", res=res,
                        size=list(side_a.size), spp=spp, passes=a.count, ref_spp=b.spp,
                        ref_passes=b.count, block=block, alpha=alpha, seed=seed,
                        ref_seed=ref_seed, time=time_budget, **about)
    return Validation(scene_name(scene, name), settings, c, a, b, time.perf_counter() - t0,
                      outcome)
