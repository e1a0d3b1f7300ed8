"""Shared fixtures. ``gptrace`` is imported first: it finds a working libLLVM before
Dr.Jit (used by Mitsuba too) initialises its LLVM backend, and applies
``GPTRACE_LLVM_TARGET`` (the code generation target, README "Tests"), which the header of
the run names."""
import os
import shutil
import tempfile

import gptrace  # noqa: F401  (must precede any mitsuba import)
import pytest
from pathlib import Path

from gptrace import backend

SHARED_SCENES = Path(__file__).resolve().parents[1].parent / "shared" / "scenes"

# The run's BVH cache (gptrace.accel.bvh_cache) is its own, empty at the start, and
# inherited by the commands the tests run; the user's cache is left alone.
_CACHE = tempfile.mkdtemp(prefix="gptrace-test-cache-")
os.environ["GPTRACE_CACHE_DIR"] = _CACHE


def pytest_unconfigure(config):
    shutil.rmtree(_CACHE, ignore_errors=True)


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


def pytest_report_header(config):
    """The CPU and the code Dr.Jit generates for it: a tolerance holds for both."""
    return f"gptrace: {backend.describe()}"
