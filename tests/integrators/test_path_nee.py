"""``path_nee``: its parameters, closed-form scenes, agreement with ``path`` in
expectation (every kind of light; delta BSDFs, whose emitter hits it must count), the
image ``path`` renders where MIS has nothing to weigh, and hidden emitters. Agreement
with Mitsuba's ``path`` is tested on the suite's ``path-nee*`` scenes
(``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.integrators.path_nee import PathNEEIntegrator
from gptrace.loader import load_plugin
from gptrace.validation import analytic
from gptrace.validation.harness import GptraceSide
from gptrace.validation.suite import SCENES

from .ladder import (assert_agrees, assert_check, assert_hides_emitters,
                     assert_path_parameters)


def path_nee(**params):
    return load_plugin({"type": "path_nee", **params})


def test01_create():
    """``path``'s parameters, with Mitsuba's meaning, but for ``mis``."""
    assert isinstance(path_nee(), PathNEEIntegrator)
    assert_path_parameters("path_nee")


@pytest.mark.parametrize("check", list(analytic.CHECKS))
def test02_closed_forms(check):
    """Every closed-form scene of ``gptrace.validation.analytic`` (inside the emitting
    sphere, a hit after a smooth bounce must not count: 1 + a with two segments, not
    1 + 2a), with roulette from the first vertex on."""
    assert_check({"type": "path_nee", "rr_depth": 1}, check)


@pytest.mark.parametrize("scene,params", [("direct.xml", {}),
                                          ("dielectric.xml", {"max_depth": 10})],
                         ids=["lights", "dielectric"])
def test03_agrees_with_path(scene, params):
    """``path_nee`` and ``path`` estimate the same image: diffuse surfaces under an
    environment, a point light and area lights (one-sided rectangle, sphere); a glass
    sphere, through which only BSDF-sampled rays reach lights (gptrace against itself,
    disjoint seeds)."""
    assert_agrees(scene, {"type": "path_nee", "max_depth": 3, **params},
                  {"type": "path", "max_depth": 3, **params}, spp=32)


def test04_path_where_mis_has_nothing_to_weigh():
    """Under a point light alone no ray can hit an emitter, and emitter samples of a
    delta light have MIS weight 1: ``path_nee`` renders the very image ``path`` does."""
    scene = str(SCENES / "point-light.xml")
    a, b = (GptraceSide(scene, {"res": 16}, {"type": t}).render(4, 3)
            for t in ("path_nee", "path"))
    assert a.max() > 0 and np.array_equal(a, b)


def test05_hide_emitters():
    """Hidden emitters (see ``ladder.assert_hides_emitters``)."""
    assert_hides_emitters("path_nee")
