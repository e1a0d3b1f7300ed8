"""gptrace's BSDF in its spectral variant and Mitsuba's ``llvm_ad_spectral`` plugin on the
same inputs: random incident and outgoing directions (:func:`pairs.directions`), random
wavelengths in Mitsuba's range, the same uniform numbers.

:func:`compare` builds both from one dict and checks, lane by lane, eval and pdf, and
every sample (direction, weight, density, lobe flags) where both draw the same one, with
the outlier budget of :mod:`tests.agreement` for decisions flipped by an ulp. Colour
values take the sRGB model's fits (gptrace's own table against Mitsuba's: within ~5e-5
relative), so the default tolerance is looser than the RGB tests'.
"""
from __future__ import annotations

import numpy as np

from gptrace.core import variant
from gptrace.core.spectrum import CIE_MAX, CIE_MIN
from gptrace.loader import load_plugin

from ..agreement import DISCRETE, assert_agree
from .pairs import assert_samples_match, directions, eval_pdf_local, mi_load, sample_local

N = 4_000


def wavelengths(n: int, seed: int) -> np.ndarray:
    """n sets of four wavelengths (N, 4), uniform over Mitsuba's range (360..830 nm)."""
    return np.random.default_rng(seed).uniform(CIE_MIN, CIE_MAX, (n, 4)).astype(np.float32)


def both(mi, d):
    """(gptrace's BSDF in the spectral variant, Mitsuba's) of the plugin dict ``d``."""
    with variant.using("spectral"):
        ours = load_plugin(d)
    return ours, mi_load(mi, d)


def compare(mi, d, n: int = N, seed: int = 3, rtol: float = 2e-4, atol: float = 1e-5,
            uv=None, importance: bool = False, outliers: float = DISCRETE, min_ok=0.2,
            wi=None, upper_pdf: bool = False):
    """eval, pdf and samples of ``d`` in both renderers agree (module docstring) at n
    random (wi, wo) and wavelengths; returns gptrace's (value, samples) for further
    checks. ``upper_pdf``: the densities are compared where both directions lie above
    the surface, gptrace's being 0 elsewhere (roughplastic, whose density formula
    Mitsuba leaves unmasked there)."""
    ours, theirs = both(mi, d)
    wl = wavelengths(n, seed + 7)
    wi = directions(n, seed) if wi is None else wi
    wo = directions(n, seed + 1)
    with variant.using("spectral"):
        value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo, uv,
                                                        importance, wl)
        s, r = sample_local(mi, ours, theirs, wi, uv, seed + 5, importance, wl)
    what = d["type"]
    assert value.shape[1] == 4, f"{what}: a spectrum of four wavelengths"
    assert_agree(value, ref_value, rtol, atol, f"{what}: eval", outliers)
    if upper_pdf:
        up = (wi[:, 2] > 0) & (wo[:, 2] > 0)
        assert np.all(pdf[~up] == 0), f"{what}: pdf below the surface"
        pdf, ref_pdf = pdf[up], ref_pdf[up]
    assert_agree(pdf, ref_pdf, rtol, atol, f"{what}: pdf", outliers)
    for x in (s, r):
        x["weight"] = np.broadcast_to(x["weight"], (n, 4))
        x["wi_z"] = wi[:, 2]
        x["ok"] = np.any(x["weight"] != 0, axis=1) & np.all(np.isfinite(x["weight"]), axis=1)
    r["nan"] = ~np.all(np.isfinite(r["weight"]), axis=1)
    assert_samples_match(s, r, rtol, atol, what, outliers, min_ok)
    return value, s
