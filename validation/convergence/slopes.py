r"""Slopes of log error on log budget, their standard errors, and Monte Carlo's rate.

A slope is the least-squares fit of ``log y = a + b log x`` over n points (budgets x:
spp or seconds; y: an error figure). Its standard error is the usual one of a
regression coefficient, ``se(b) = sqrt(s^2 / S_xx)`` with ``s^2 = Σ r_i^2 / (n - 2)``
the residual variance and ``S_xx = Σ (log x_i - mean log x)^2``; two points fit
exactly and leave no residual to estimate it from (None).

Independent Monte Carlo samples with finite variance give ``MSE ∝ 1/N``: slope -1 for
relMSE (a mean squared error), -1/2 for RMSE, against spp and against time alike,
once the error is in its asymptotic regime. A slope steeper than that by more than its
standard error is flagged: stratified and quasi-random samplers can do better than
independent samples, but with independent ones it means the renders are not yet
asymptotic (their error rests on rare bright samples or a few pixels), and an
extrapolation of such a curve promises too much.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: The log-log slope of each figure for independent samples with finite variance.
MONTE_CARLO_RATE = {"relmse": -1.0, "rmse": -0.5}
#: The figures' names in text.
METRIC_NAMES = {"relmse": "relMSE", "rmse": "RMSE"}


@dataclass(frozen=True)
class Slope:
    """A fitted log-log slope and its standard error (None from two points)."""

    value: float
    stderr: float | None
    points: int

    def steeper_than(self, rate: float) -> bool:
        """Steeper than ``rate`` by more than the standard error (never from two
        points)."""
        return self.stderr is not None and self.value < rate - self.stderr


def slope_text(value: float, stderr: float | None) -> str:
    """``-0.52 ± 0.03`` (``-0.985 ± 0.004`` for a standard error under 0.01), or ``-0.52``
    without a standard error."""
    if stderr is None:
        return f"{value:+.2f}"
    digits = 3 if stderr < 0.01 else 2
    return f"{value:+.{digits}f} ± {stderr:.{digits}f}"


def fit_slope(xs, ys) -> Slope | None:
    """Least-squares slope of log ``ys`` on log ``xs`` and its standard error, over the
    points with both positive (None with fewer than two distinct ``xs``)."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len({p[0] for p in pts}) < 2:
        return None
    lx, ly = np.array(pts).T
    dx = lx - lx.mean()
    sxx = float(dx @ dx)
    b = float(dx @ (ly - ly.mean())) / sxx
    n = len(pts)
    if n < 3:
        return Slope(b, None, n)
    r = ly - ly.mean() - b * dx
    return Slope(b, math.sqrt(float(r @ r) / (n - 2) / sxx), n)
