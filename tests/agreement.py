"""Lane-by-lane agreement of gptrace's values with a reference's, with an outlier budget.

Two kinds of quantity are compared, and they are held to different standards:

- *Smooth* quantities (``eval`` and ``pdf`` at fixed inputs away from grazing angles,
  sample weights of the same sample) change by about an ulp when the code generation
  changes. They must agree on every lane: ``outliers=0``, the default.
- *Discrete* outcomes (sampled directions, lobe choices, support masks, whether a sample
  failed) are decisions. Dr.Jit's LLVM backend compiles for the host CPU, and its
  reciprocal and square root differ in the last bit between AVX-512 and AVX2
  (``gptrace/backend.py``), so a lane whose input lies within an ulp of a threshold may
  take the other branch there, and then differs by far more than an ulp. These get a
  small, stated budget ``outliers``: a fraction of the lanes that may disagree. Every
  outlier within the budget is still reported, as an :class:`Outliers` warning (pytest
  lists them in its warnings summary), and a failure shows the worst lanes.

Beside each tolerance its test states the largest difference measured and where: the CPU
(an AVX-512 Intel Xeon, an AVX2 AMD EPYC) or the forced code generation
(``GPTRACE_LLVM_TARGET=avx2``, see the README).
"""
from __future__ import annotations

import warnings

import numpy as np

#: Outlier budget of the discrete outcomes of one comparison (a fraction of the lanes).
#: Largest seen: 0.015% of 10,000 lanes (bumpmap's sampled wo, AMD EPYC, AVX2).
DISCRETE = 1e-3


class Outliers(UserWarning):
    """Lanes that disagree within an outlier budget."""


def _rows(x) -> np.ndarray:
    x = np.asarray(x, np.float64)
    return x.reshape(len(x), -1) if x.ndim > 1 else x.reshape(-1, 1)


def agreeing(ours, ref, rtol=0.0, atol=0.0) -> np.ndarray:
    """Whether each lane (row) has ``|ours - ref| <= atol + rtol |ref|`` in every entry;
    ``rtol`` and ``atol`` may be per lane. Equal non-finite entries agree."""
    a, b = _rows(ours), _rows(ref)
    rtol, atol = (np.asarray(t, np.float64) for t in (rtol, atol))
    rtol = rtol.reshape(-1, 1) if rtol.ndim == 1 else rtol
    atol = atol.reshape(-1, 1) if atol.ndim == 1 else atol
    with np.errstate(invalid="ignore"):
        bad = ~(np.abs(a - b) <= atol + rtol * np.abs(b))
    bad &= ~((a == b) | (np.isnan(a) & np.isnan(b)))
    return ~bad.any(axis=1)


def outlier_lanes(ours, ref, rtol=0.0, atol=0.0) -> np.ndarray:
    """Indices of the lanes that do not agree (:func:`agreeing`)."""
    return np.flatnonzero(~agreeing(ours, ref, rtol, atol))


def describe(ours, ref, lanes, n: int = 3) -> str:
    """The first ``n`` of ``lanes`` as 'lane k: ours vs ref'."""
    a, b = _rows(ours), _rows(ref)
    return "; ".join(f"lane {k}: {np.array2string(a[k], precision=8)} vs "
                     f"{np.array2string(b[k], precision=8)}" for k in lanes[:n])


def assert_agree(ours, ref, rtol=0.0, atol=0.0, what: str = "values",
                 outliers: float = 0.0, against: str = "Mitsuba") -> np.ndarray:
    """``ours`` agrees with ``ref`` row by row within ``atol + rtol |ref|``, except on at
    most ``outliers`` (a fraction) of the rows, each of which is reported. Returns the
    indices of those rows."""
    a, b = _rows(ours), _rows(ref)
    assert a.shape == b.shape, f"{what}: shapes {a.shape} and {b.shape}"
    bad = outlier_lanes(a, b, rtol, atol)
    if len(bad) == 0:
        return bad
    share = len(bad) / len(a)
    text = (f"{what}: {len(bad)} of {len(a)} lanes ({share:.3%}) differ from {against} "
            f"(budget {outliers:.3%}); {describe(a, b, bad)}")
    assert share <= outliers, text
    warnings.warn(Outliers(text), stacklevel=2)
    return bad


def assert_same(ours, ref, what: str = "mask", outliers: float = 0.0,
                against: str = "Mitsuba") -> np.ndarray:
    """Discrete per-lane outcomes (booleans, lobe indices) are equal, except on at most
    ``outliers`` of the lanes, each of which is reported (their indices are returned)."""
    return assert_agree(ours, ref, 0.0, 0.0, what, outliers, against)
