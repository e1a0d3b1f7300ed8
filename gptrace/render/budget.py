"""When a render stops, and how many samples per pixel its next pass traces.

A render has a *budget*: a number of samples per pixel, a time in seconds, a target
relative error, or several of them (it stops at the first one reached).

- **spp only**: the passes are planned up front (:func:`gptrace.render.plan_passes`), so
  the same spp, ``max_lanes`` and ``min_passes`` always give the same passes.
- **seconds**: passes are sized from the measured rate (samples per pixel per second,
  over the passes merged after the first, which holds kernel compilation) so that the
  samples still in flight plus the next pass fill the time left; the render stops when
  less than half a sample per pixel would fit. The pass in flight always finishes, so the
  run ends within about half a sample per pixel of the budget (plus one pass's overhead).
- **target error** ``E``: the render stops once both the relative standard error of the
  image mean and the median pixel's relative standard error are at most ``E``
  (:meth:`gptrace.render.Accumulator.errors`), judged after at least ``min_passes``
  passes. The standard error falls as 1/sqrt(spp), so the next pass is sized to reach
  ``spp · (error / E)²`` in total.

Adaptive passes start at 1 spp and at most double the samples per pixel rendered so far,
and never exceed the lane budget (``max_lanes`` paths). Until ``min_passes`` passes are
done, a time budget is split so that at least that many fit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class BudgetState:
    """What the render loop knows when it asks the budget."""

    spp: int = 0               # samples per pixel merged
    passes: int = 0            # passes merged
    elapsed: float = 0.0       # seconds, including earlier runs of a resumed render
    rate: float = 0.0          # samples per pixel per second (0: not measured yet)
    error_mean: float = math.nan     # relative standard error of the image mean
    error_median: float = math.nan   # median pixel's relative standard error
    in_flight_spp: int = 0     # samples per pixel submitted but not merged
    in_flight_passes: int = 0

    @property
    def error(self) -> float:
        return max(self.error_mean, self.error_median)


@dataclass(frozen=True)
class Budget:
    """The stopping rule of a render (see the module docstring): at most ``spp`` samples
    per pixel, ``seconds`` of rendering, a relative ``target_error``. A render does not
    change it: :meth:`start` gives the render its own :class:`BudgetRun`."""

    spp: int | None = None
    seconds: float | None = None
    target_error: float | None = None

    def __post_init__(self):
        if self.spp is not None and self.spp < 1:
            raise ValueError(f"spp must be >= 1 (got {self.spp})")
        if self.seconds is not None and not self.seconds > 0:
            raise ValueError(f"the time budget must be > 0 seconds (got {self.seconds})")
        if self.target_error is not None and not self.target_error > 0:
            raise ValueError(f"the target error must be > 0 (got {self.target_error})")
        if self.spp is None and self.seconds is None and self.target_error is None:
            raise ValueError("a budget needs spp, seconds or a target error")

    @property
    def adaptive(self) -> bool:
        return self.seconds is not None or self.target_error is not None

    def settings(self) -> dict:
        """The budget's parameters, as a checkpoint records them."""
        return {"spp": self.spp, "seconds": self.seconds, "target_error": self.target_error}

    def start(self, plan: list[int] | None, per_pass: int, min_passes: int) -> BudgetRun:
        """The budget bound to one render: its fixed plan (spp only) or its pass cap."""
        return BudgetRun(self, plan, per_pass, min_passes)

    def describe(self, s: BudgetState) -> str:
        """The budget and how much of it ``s`` has used, for the progress line."""
        parts = []
        if self.seconds is not None:
            parts.append(f"time {s.elapsed:.1f}/{self.seconds:g} s")
        if self.target_error is not None:
            err = f"{s.error:.3g}" if math.isfinite(s.error) else "?"
            parts.append(f"error {err}/{self.target_error:g}")
        if self.spp is not None and self.adaptive:
            parts.append(f"cap {self.spp} spp")
        return "  ".join(parts)


class BudgetRun:
    """A :class:`Budget` applied to one render: when it stops, how large its passes are."""

    def __init__(self, budget: Budget, plan: list[int] | None, per_pass: int,
                 min_passes: int):
        self.spp, self.seconds = budget.spp, budget.seconds
        self.target_error = budget.target_error
        self.plan = None if budget.adaptive else list(plan)
        self.per_pass, self.min_passes = max(1, per_pass), max(1, min_passes)

    # -- stopping ---------------------------------------------------------------

    def stop_reason(self, s: BudgetState) -> str | None:
        """Why the render is complete after the passes merged so far, or None."""
        if self.plan is not None:
            return "all samples rendered" if s.passes >= len(self.plan) else None
        if self.spp is not None and s.spp >= self.spp:
            return f"{self.spp} spp rendered"
        if self.target_error is not None and s.passes >= max(2, self.min_passes) \
                and s.error <= self.target_error:
            return f"target error {self.target_error:g} reached"
        if self.seconds is not None:
            left = self.seconds - s.elapsed
            if left <= 0:
                return f"time budget of {self.seconds:g} s spent"
            if s.rate > 0 and s.in_flight_spp == 0 and s.rate * left < 0.5:
                return f"time budget of {self.seconds:g} s spent (no further sample fits)"
        return None

    # -- pass sizes ---------------------------------------------------------------

    def next_pass(self, s: BudgetState) -> int:
        """Samples per pixel of the next pass to submit; 0 for none now."""
        if self.plan is not None:
            k = s.passes + s.in_flight_passes
            return self.plan[k] if k < len(self.plan) else 0
        submitted = s.spp + s.in_flight_spp
        n = min(self.per_pass, max(1, submitted))          # at most double, lane budget
        if self.spp is not None:
            n = min(n, self.spp - submitted)
        if self.seconds is not None and s.rate > 0:
            fits = s.rate * (self.seconds - s.elapsed) - s.in_flight_spp
            if fits < 0.5:
                return 0
            passes_left = max(1, self.min_passes - s.passes - s.in_flight_passes)
            n = min(n, max(1, math.floor(fits / passes_left)))
        elif self.seconds is not None and s.in_flight_passes:
            return 0                  # the rate is unknown until a pass is merged
        if self.target_error is not None and s.passes >= max(2, self.min_passes) \
                and math.isfinite(s.error):
            need = math.ceil(s.spp * (s.error / self.target_error) ** 2) - submitted
            if need <= 0:
                if s.in_flight_passes:
                    return 0          # what is in flight is projected to be enough
                need = 1
            n = min(n, need)
        return max(0, n)

    def projected_spp(self, s: BudgetState) -> int:
        """The samples per pixel the render is expected to reach, for progress display."""
        if self.plan is not None:
            return sum(self.plan)
        guesses = []
        if self.spp is not None:
            guesses.append(self.spp)
        if self.seconds is not None and s.rate > 0:
            guesses.append(s.spp + s.rate * max(self.seconds - s.elapsed, 0.0))
        if self.target_error is not None and math.isfinite(s.error) and s.spp:
            guesses.append(s.spp * max(s.error / self.target_error, 1.0) ** 2)
        return max(s.spp, math.ceil(min(guesses))) if guesses else max(s.spp, 1)
