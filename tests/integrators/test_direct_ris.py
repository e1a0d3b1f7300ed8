"""``direct_ris``: its parameters; with one candidate, plain emitter sampling sample for
sample; closed-form scenes at several candidate counts; agreement with ``direct``'s
emitter sampling in expectation; the variance resampling removes; hidden emitters.
Agreement with Mitsuba's ``direct`` (emitter samples only) is tested on the suite's
``direct-ris*`` scenes (``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.integrators.direct_ris import DirectRISIntegrator
from gptrace.loader import load_plugin
from gptrace.validation import analytic
from gptrace.validation.harness import GptraceSide, render_passes
from gptrace.validation.suite import SCENES

from .ladder import assert_agrees, assert_closed_form, assert_hides_emitters

EMITTER_SAMPLING = {"type": "direct", "emitter_samples": 1, "bsdf_samples": 0}


def direct_ris(**params):
    return load_plugin({"type": "direct_ris", **params})


def test01_create():
    """M candidates (8 by default, at least 1) and ``hide_emitters``."""
    d = direct_ris()
    assert isinstance(d, DirectRISIntegrator) and (d.M, d.hide_emitters) == (8, False)
    d = direct_ris(M=1, hide_emitters=True)
    assert (d.M, d.hide_emitters) == (1, True)
    with pytest.raises(SceneError, match="M must be >= 1"):
        direct_ris(M=0)
    with pytest.raises(SceneError, match="parameter 'M' must be an integer"):
        direct_ris(M=2.5)
    with pytest.raises(SceneError, match="unsupported parameter.*'bsdf_samples'"):
        direct_ris(bsdf_samples=1)


def test02_one_candidate_is_emitter_sampling():
    """With M = 1 the one candidate is kept and W = 1/p: ``direct`` with one emitter
    sample and no BSDF sample, drawing the same 2D sample, renders the same image up to
    float32 rounding (f/p̂ · p̂/p against f/p)."""
    scene = str(SCENES / "direct.xml")
    a = GptraceSide(scene, {"res": 16}, {"type": "direct_ris", "M": 1}).render(4, 5)
    b = GptraceSide(scene, {"res": 16}, EMITTER_SAMPLING).render(4, 5)
    assert a.max() > 0 and np.allclose(a, b, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("M", [1, 3, 8])
@pytest.mark.parametrize("check", ["furnace-sphere", "closed-furnace-depth-2",
                                   "point-plane"])
def test03_closed_forms(check, M):
    """Scenes of known pixel values where direct light is all the light
    (``gptrace.validation.analytic``): a sphere in a uniform environment, the inside of
    an emitting sphere, a plane under a point light (a delta light among the
    candidates)."""
    scene, expected, _ = analytic.CHECKS[check]()
    assert_closed_form({"type": "direct_ris", "M": M}, scene, expected)


def test04_agrees_with_emitter_sampling():
    """``direct_ris`` and ``direct`` without BSDF samples estimate the same image of a
    diffuse scene with four lights of every kind (gptrace against itself)."""
    assert_agrees("direct.xml", {"type": "direct_ris"}, EMITTER_SAMPLING, spp=8)


def test05_resampling_lowers_the_variance():
    """Eight candidates per shadow ray pick the light that matters: on the scene of
    test04 (four lights, picked uniformly by emitter sampling) the per-pixel variance is
    lower than with one candidate, by a median factor of 0.2 over the lit pixels
    (measured over 64 passes; here under 0.4 over 16)."""
    scene = str(SCENES / "direct.xml")
    var = {}
    for M in (1, 8):
        p = render_passes(GptraceSide(scene, {"res": 16}, {"type": "direct_ris", "M": M}),
                          passes=16, spp=4, seed=11 * M)
        var[M] = p.images.var(axis=0, ddof=1)
    lit = var[1] > 0
    ratio = np.median(var[8][lit] / var[1][lit])
    assert ratio < 0.4, ratio


def test06_hide_emitters():
    """Hidden emitters (see ``ladder.assert_hides_emitters``)."""
    assert_hides_emitters("direct_ris")
