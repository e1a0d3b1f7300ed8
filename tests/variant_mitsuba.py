"""Mitsuba 3 in its ``llvm_ad_spectral`` and ``llvm_ad_mono`` variants, for pointwise
tests run in both: the module-scoped fixture ``mi_variant`` gives (mitsuba, variant
name) for each in turn and restores the variant set before it, so that the RGB tests
that follow in the same run keep theirs."""
import gptrace  # noqa: F401  (must precede any mitsuba import)
import pytest


@pytest.fixture(scope="module", params=["spectral", "mono"])
def mi_variant(request):
    """(Mitsuba in llvm_ad_VARIANT, the variant's name), restored after the module."""
    mitsuba = pytest.importorskip("mitsuba")
    previous = mitsuba.variant()
    mitsuba.set_variant(f"llvm_ad_{request.param}")
    yield mitsuba, request.param
    if previous is not None:
        mitsuba.set_variant(previous)
