"""Mitsuba 3 in its ``llvm_ad_spectral`` variant, for the spectral variant's pointwise tests.

The fixture sets the variant for one test module and restores the one set before it, so
that the RGB tests that follow in the same run (the session's ``mi`` fixture) keep theirs.
"""
import contextlib

import gptrace  # noqa: F401  (must precede any mitsuba import)
import pytest


@pytest.fixture(scope="module")
def mi_spectral():
    mitsuba = pytest.importorskip("mitsuba")
    previous = mitsuba.variant()
    mitsuba.set_variant("llvm_ad_spectral")
    yield mitsuba
    if previous is not None:
        mitsuba.set_variant(previous)


@contextlib.contextmanager
def mitsuba_in(variant: str):
    """Mitsuba in ``llvm_ad_<variant>`` for the block, the variant set before restored."""
    mitsuba = pytest.importorskip("mitsuba")
    previous = mitsuba.variant()
    mitsuba.set_variant(f"llvm_ad_{variant}")
    try:
        yield mitsuba
    finally:
        if previous is not None:
            mitsuba.set_variant(previous)


def spectral_si(mi, wavelengths):
    """A zero ``SurfaceInteraction3f`` carrying ``wavelengths`` (N, 4)."""
    import drjit as dr
    import numpy as np

    si = dr.zeros(mi.SurfaceInteraction3f)
    w = np.asarray(wavelengths, np.float32).reshape(-1, 4)
    si.wavelengths = mi.Spectrum(*(mi.Float(np.ascontiguousarray(w[:, i])) for i in range(4)))
    return si
