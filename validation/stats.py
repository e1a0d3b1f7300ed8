"""The statistics the validation package rests on, written out (numpy only).

- Tail probabilities of the χ², Student t and normal distributions, from the regularized
  incomplete gamma and beta functions (series and Lentz continued fractions, Numerical
  Recipes 3rd ed. §6.2 and §6.4).
- Pearson's χ² goodness-of-fit test of a sampler against its density, with cells of
  expected count below 5 pooled (as Mitsuba's ``chi2.py`` does).
- Welch's unequal-variance t-test, and Holm's step-down control of the family-wise error.
"""
from __future__ import annotations

import math

import numpy as np

_EPS = 1e-15
_TINY = 1e-300


def _nonzero(x: float) -> float:
    """Lentz's guard: keep continued-fraction terms away from an exact zero."""
    return _TINY if abs(x) < _TINY else x


def _gamma_series(a: float, x: float) -> float:
    """P(a, x) by its power series; converges fast for x < a + 1."""
    term = total = 1.0 / a
    ap = a
    for _ in range(100000):
        ap += 1.0
        term *= x / ap
        total += term
        if abs(term) < abs(total) * _EPS:
            break
    return total * math.exp(-x + a * math.log(x) - math.lgamma(a))


def _gamma_cf(a: float, x: float) -> float:
    """Q(a, x) by its continued fraction (modified Lentz); for x >= a + 1."""
    b = x + 1.0 - a
    c = 1.0 / _TINY
    d = 1.0 / b
    h = d
    for i in range(1, 100000):
        an = -i * (i - a)
        b += 2.0
        d = 1.0 / _nonzero(an * d + b)
        c = _nonzero(b + an / c)
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < _EPS:
            break
    return math.exp(-x + a * math.log(x) - math.lgamma(a)) * h


def gammaincc(a: float, x: float) -> float:
    """Regularized upper incomplete gamma Q(a, x) = Γ(a, x) / Γ(a)."""
    if x <= 0:
        return 1.0
    if x < a + 1.0:
        return 1.0 - _gamma_series(a, x)
    return _gamma_cf(a, x)


def chi2_sf(x: float, dof: float) -> float:
    """P(χ²_dof > x)."""
    return gammaincc(0.5 * dof, 0.5 * x)


def _beta_cf(a: float, b: float, x: float) -> float:
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 / _nonzero(1.0 - qab * x / qap)
    h = d
    for m in range(1, 100000):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))    # even step
        d = 1.0 / _nonzero(1.0 + aa * d)
        c = _nonzero(1.0 + aa / c)
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))  # odd step
        d = 1.0 / _nonzero(1.0 + aa * d)
        c = _nonzero(1.0 + aa / c)
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < _EPS:
            break
    return h


def betainc(a: float, b: float, x: float) -> float:
    """Regularized incomplete beta I_x(a, b)."""
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    ln_front = (math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) +
                a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(ln_front) * _beta_cf(a, b, x) / a
    return 1.0 - math.exp(ln_front) * _beta_cf(b, a, 1.0 - x) / b


def t_sf2(t: float, dof: float) -> float:
    """Two-sided tail P(|T_dof| > |t|) of Student's t distribution."""
    if not math.isfinite(t):
        return 0.0
    return betainc(0.5 * dof, 0.5, dof / (dof + t * t))


def normal_sf2(z: float) -> float:
    """Two-sided tail P(|Z| > |z|) of the standard normal."""
    return math.erfc(abs(z) / math.sqrt(2.0))


def t_quantile2(p: float, dof: float) -> float:
    """|t| with two-sided tail probability p (bisection on ``t_sf2``)."""
    lo, hi = 0.0, 1.0
    while t_sf2(hi, dof) > p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_sf2(mid, dof) > p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# -------------------------------------------------------------------------------------


def chi2_test(observed: np.ndarray, expected: np.ndarray, min_expected: float = 5.0):
    """Pearson's χ² test of histogram ``observed`` against ``expected`` counts.

    Cells with expected count below ``min_expected`` are pooled into one (in increasing
    order of expectation, until the pool reaches the threshold). Returns
    (statistic, dof, p_value). A cell with samples where nothing was expected makes the
    test fail outright (p = 0)."""
    obs = np.asarray(observed, dtype=np.float64).ravel()
    exp = np.asarray(expected, dtype=np.float64).ravel()
    if np.any((exp == 0) & (obs > 0)):
        return math.inf, 0, 0.0
    order = np.argsort(exp)
    obs, exp = obs[order], exp[order]
    stat, dof = 0.0, -1
    pool_o = pool_e = 0.0
    for o, e in zip(obs, exp):
        if e < min_expected:
            pool_o, pool_e = pool_o + o, pool_e + e
            if pool_e >= min_expected:
                stat += (pool_o - pool_e) ** 2 / pool_e
                dof += 1
                pool_o = pool_e = 0.0
        else:
            stat += (o - e) ** 2 / e
            dof += 1
    if pool_e > 0:
        stat += (pool_o - pool_e) ** 2 / pool_e
        dof += 1
    if dof < 1:
        return stat, dof, 1.0
    return stat, dof, chi2_sf(stat, dof)


def welch_t(mean_a, var_a, n_a, mean_b, var_b, n_b):
    """Welch's t statistic and Welch–Satterthwaite degrees of freedom for two means,
    given each side's sample variance ``var`` over ``n`` independent replicates."""
    se2_a, se2_b = np.asarray(var_a) / n_a, np.asarray(var_b) / n_b
    se2 = se2_a + se2_b
    t = (np.asarray(mean_a) - np.asarray(mean_b)) / np.sqrt(np.where(se2 > 0, se2, np.inf))
    dof_den = se2_a ** 2 / max(n_a - 1, 1) + se2_b ** 2 / max(n_b - 1, 1)
    dof = np.where(dof_den > 0, se2 ** 2 / np.where(dof_den > 0, dof_den, 1.0),
                   float(n_a + n_b - 2))
    return t, dof


def holm_reject(p_values: np.ndarray, alpha: float) -> np.ndarray:
    """Holm's step-down procedure (Holm 1979): a boolean mask of rejected hypotheses whose
    family-wise error rate is at most ``alpha`` under any dependence."""
    p = np.asarray(p_values, dtype=np.float64).ravel()
    m = p.size
    order = np.argsort(p)
    reject = np.zeros(m, dtype=bool)
    for rank, i in enumerate(order):
        if p[i] <= alpha / (m - rank):
            reject[i] = True
        else:
            break
    return reject.reshape(np.shape(p_values))
