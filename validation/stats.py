"""The statistics the validation package rests on.

- Tail probabilities and quantiles of the Student t, normal and χ² distributions, from
  ``scipy.stats``; the functions here take arrays or scalars and fix the two-sided
  convention the tests use.
- Pearson's χ² goodness-of-fit test of a sampler against its density, with cells of
  expected count below 5 pooled (as Mitsuba's ``chi2.py`` does).
- Welch's unequal-variance t-test, and Holm's step-down control of the family-wise error.
"""
from __future__ import annotations

import math

import numpy as np


def _dist():
    """``scipy.stats``, imported on first use: it costs about 1 s, which every
    ``gptrace`` command would otherwise pay when the validation commands are registered."""
    from scipy import stats

    return stats


def _out(x):
    """A float for a 0-d result, else the array."""
    x = np.asarray(x, np.float64)
    return float(x) if x.ndim == 0 else x


def chi2_sf(x, dof):
    """P(χ²_dof > x)."""
    return _out(_dist().chi2.sf(x, dof))


def t_sf2(t, dof):
    """Two-sided tail P(|T_dof| > |t|) of Student's t distribution (0 for infinite t)."""
    return _out(2.0 * _dist().t.sf(np.abs(np.asarray(t, np.float64)), dof))


def normal_sf2(z):
    """Two-sided tail P(|Z| > |z|) of the standard normal."""
    return _out(2.0 * _dist().norm.sf(np.abs(np.asarray(z, np.float64))))


def t_quantile2(p, dof):
    """|t| with two-sided tail probability ``p``: P(|T_dof| > |t|) = p."""
    return _out(_dist().t.isf(np.asarray(p, np.float64) / 2.0, dof))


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
