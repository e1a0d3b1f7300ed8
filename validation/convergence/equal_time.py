r"""A render at equal spp, and the search for the render that fills a time budget.

**Equal spp.** Each combination renders ``n`` spp in one :func:`gptrace.render.render`
call, with a sampler whose ``sample_count`` is ``n`` (stratified samplers stratify over
it, as Mitsuba's ``mi.render(spp=n)`` sets it).

**Equal time.** Kernel compilation is not counted. The render is one sample sequence,
as one :func:`gptrace.render.render` makes it: one seed, consecutive sample offsets,
the sampler's ``sample_count`` the whole count (stratified samplers stratify over it).
The count is the largest *whole set* whose render fits the budget: one the sampler
takes as it is, neither rounded (``multijitter``: to ``n_x n_y``) nor warned of
(``zsobol``: not a power of two), since samples short of or past a stratified set are
worth much less than its own (on ``mi-cbox``, 17 samples continuing a 272-sample
``multijitter`` set raise its RMSE by a third). It is found by bisection on measured
renders (untimed), the first pass of a count recorded as in the timed render
(``gptrace/render/frozen_pass.py``), because a sample's cost depends on the count
(``multijitter``'s permutations have as many rounds as it has bits); then the timed
render of that count. The time left below the next whole set is not spent.
"""
from __future__ import annotations

import warnings

from .bench import Bench

#: Samples per pixel of the passes whose rate bounds the equal-time search.
CALIBRATION_SPP = 16


def render_equal_spp(bench: Bench, integrator, sampler, spp: int, seed: int):
    """(image, seconds, spp, passes) of ``spp`` samples per pixel in one render
    (compilation excluded)."""
    bench.use(integrator, sampler, spp)
    bench.warm(spp)
    image, seconds = bench.render(spp, seed)
    return image, seconds, spp, 1


def complete_count(bench: Bench, integrator, sampler, spp: int) -> int:
    """The largest sample count of at most ``spp`` that the sampler takes as it is, one
    whole stratified set (``multijitter`` rounds a count up to ``n_x n_y``, ``zsobol``
    warns of one not a power of two); the bench then uses it."""
    def take(n):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            bench.use(integrator, sampler, n)
        return bench.scene.sampler.sample_count, bool(caught)

    # A rounding is monotonic and keeps a rounded count: bisect for the largest count
    # whose rounding is at most spp, then step down past the counts warned of.
    lo, hi = 1, max(1, int(spp))
    while lo < hi:
        mid = (lo + hi + 1) // 2
        lo, hi = (mid, hi) if take(mid)[0] <= spp else (lo, mid - 1)
    n, warned = take(lo)
    while warned and n > 1:
        n, warned = take(n - 1)
    return n


def render_equal_time(bench: Bench, integrator, sampler, budget: float, seed: int):
    """(image, seconds, spp, passes): one render of the largest whole sample set that
    fits ``budget`` seconds of the bench's clock (compilation excluded)."""
    from gptrace.render import plan_passes
    # A rough rate from replayed passes of CALIBRATION_SPP bounds the search.
    complete_count(bench, integrator, sampler, CALIBRATION_SPP)
    bench.warm(CALIBRATION_SPP)
    bench.trace(CALIBRATION_SPP, seed)
    per_spp = max(min(bench.trace(CALIBRATION_SPP, seed) for _ in range(2)), 1e-9) \
        / CALIBRATION_SPP
    seconds = {}   # whole count -> seconds of its first pass plan (recorded, not replayed)

    def fits(n):
        c = complete_count(bench, integrator, sampler, n)
        if c not in seconds:
            bench.warm(c)
            seconds[c] = bench.trace(c, seed)
        return seconds[c] <= budget

    # Measured, not extrapolated: a sample's cost depends on the count (multijitter's
    # permutations have as many rounds as the count has bits). Its render's time grows
    # with the count, so bisect for the largest that fits. The calibration's rate
    # includes a render's fixed cost, which can make twice its count fall short of
    # the budget: the bound is doubled until a count does not fit.
    lo, hi = 1, max(2, 2 * int(budget / per_spp))
    while fits(hi):
        lo, hi = hi, 2 * hi
    while lo < hi:
        mid = (lo + hi + 1) // 2
        lo, hi = (mid, hi) if fits(mid) else (lo, mid - 1)
    n = complete_count(bench, integrator, sampler, lo)
    bench.warm(n)
    image, spent = bench.render(n, seed)
    return image, spent, n, len(plan_passes(*bench.size, n, min_passes=1))
