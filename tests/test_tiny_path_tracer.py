"""The tutorial's renderer under test (docs/examples/tiny_path_tracer.py): on the built-in
Cornell box it agrees in expectation with gptrace and, through validate_renderer, with
Mitsuba; its two gross planted bugs do not."""
import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gptrace.loader import load
from gptrace.readers.exr import read_exr
from gptrace.render import render
from gptrace.scenes import default_scene_path
from gptrace.validation.compare import welch

EXAMPLE = Path(__file__).resolve().parents[1] / "docs" / "examples" / "tiny_path_tracer.py"
RES, SPP, PASSES = 16, 32, 12


def tiny():
    spec = importlib.util.spec_from_file_location("tiny_path_tracer", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def gptrace_means():
    """Image means per channel of PASSES independent gptrace passes: (PASSES, 3)."""
    scene = load(default_scene_path(), res=RES, spp=SPP)
    return np.stack([np.asarray(render(scene, spp=SPP, seed=s, min_passes=1).image)
                     .mean(axis=(0, 1)) for s in range(PASSES)])


def tiny_means(bug=None):
    t = tiny()
    scene = t.Scene(default_scene_path(), {"res": str(RES)})
    return np.stack([t.render(scene, SPP, 100 + s, bug).mean(axis=(0, 1))
                     for s in range(PASSES)])


def test_command_line_writes_the_film(tmp_path):
    out = tmp_path / "tiny.exr"
    subprocess.run([sys.executable, str(EXAMPLE), "--scene", str(default_scene_path()),
                    "--seed", "3", "--spp", "2", "--out", str(out), "-D", "res=12"],
                   check=True)
    channels = read_exr(out)
    assert sorted(channels) == ["B", "G", "R"]
    image = np.stack([channels[c] for c in "RGB"], axis=-1)
    assert image.shape == (12, 12, 3) and np.isfinite(image).all() and image.min() >= 0


def test_agrees_with_gptrace(gptrace_means):
    # Welch's t of the image means, per channel: |t| < 4.5 is a false alarm of about
    # 1e-4 per channel at these degrees of freedom (about 20). Measured |t| <= 0.4 at
    # 32 x 32 and 16 passes of 16 spp, and p = 0.68 against Mitsuba at 64 x 64.
    _, _, t, _, _ = welch(tiny_means(), gptrace_means)
    assert np.all(np.abs(t) < 4.5), t


@pytest.mark.parametrize("bug", ["missing-cosine", "wrong-pdf"])
def test_planted_bug_is_far_off(gptrace_means, bug):
    # Either bug brightens red by 35% (measured), about 18 standard errors of this
    # comparison (2% of the mean); green and blue by less (10% to 30%).
    diff, se, t, _, _ = welch(tiny_means(bug), gptrace_means)
    assert np.all(diff > 0) and t[0] > 8, t


def test_validate_renderer_passes_it_and_fails_its_bug(mi):
    # The tutorial's Python route, at a small fixed size against Mitsuba: 8 passes of
    # 32 spp per side at 16 x 16 (4 blocks). Measured: the renderer p = 1 (+0.4% +-
    # 8.7%); with the missing cosine p = 2e-20 (+33%, all 4 blocks rejected).
    from gptrace.validation import validate_renderer
    t = tiny()

    def candidate(bug):
        return lambda scene, seed, spp, params: t.render(t.Scene(scene, params), spp,
                                                         seed, bug)

    kw = dict(params={"res": RES}, sequential=False, passes=8, spp=32)
    assert validate_renderer(default_scene_path(), candidate(None), **kw).verdict == "PASS"
    v = validate_renderer(default_scene_path(), candidate("missing-cosine"), **kw)
    assert v.verdict == "FAIL" and v.comparison.p_value < 1e-6
