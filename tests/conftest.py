"""Shared fixtures. ``gptrace`` is imported first: it finds a working libLLVM before
Dr.Jit (used by Mitsuba too) initialises its LLVM backend."""
import gptrace  # noqa: F401  (must precede any mitsuba import)
import pytest
from pathlib import Path

SHARED_SCENES = Path(__file__).resolve().parents[1].parent / "shared" / "scenes"


@pytest.fixture(scope="session")
def mi():
    """Mitsuba 3 in its ``llvm_ad_rgb`` variant, the reference renderer."""
    mitsuba = pytest.importorskip("mitsuba")
    mitsuba.set_variant("llvm_ad_rgb")
    return mitsuba


@pytest.fixture(scope="session")
def shared_scenes():
    if not SHARED_SCENES.is_dir():
        pytest.skip("the shared scenes folder is not available")
    return SHARED_SCENES
