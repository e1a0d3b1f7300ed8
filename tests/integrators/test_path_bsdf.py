"""``path_bsdf``: its parameters, closed-form scenes, agreement with ``path`` in
expectation on diffuse and delta BSDFs, delta lights it cannot find, and hidden
emitters. Agreement with Mitsuba's ``path`` is tested on the suite's ``path-bsdf*``
scenes (``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.integrators.path_bsdf import PathBSDFIntegrator
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation import analytic

from .ladder import (assert_agrees, assert_check, assert_hides_emitters,
                     assert_path_parameters)


def path_bsdf(**params):
    return load_plugin({"type": "path_bsdf", **params})


def test01_create():
    """``path``'s parameters, with Mitsuba's meaning, but for ``mis``."""
    assert isinstance(path_bsdf(), PathBSDFIntegrator)
    assert_path_parameters("path_bsdf")


@pytest.mark.parametrize("check", [c for c in analytic.CHECKS if c != "point-plane"])
def test02_closed_forms(check):
    """The closed-form scenes of ``gptrace.validation.analytic`` lit by emitters a path
    can hit, with roulette from the first vertex on."""
    assert_check({"type": "path_bsdf", "rr_depth": 1}, check)


def test03_delta_lights_are_not_found():
    """A point light can only be sampled, never hit: the plane under it is black."""
    scene, expected, _ = analytic.point_plane(res=8)
    assert expected.min() > 0
    img = render(load_dict(dict(scene, integrator={"type": "path_bsdf"})), spp=16).image
    assert np.all(img == 0)


@pytest.mark.parametrize("scene,params", [("rect-light.xml", {}),
                                          ("dielectric.xml", {"max_depth": 10})],
                         ids=["diffuse", "dielectric"])
def test04_agrees_with_path(scene, params):
    """``path_bsdf`` and ``path`` estimate the same image: a diffuse room under an area
    light, and a glass sphere (delta lobes, refracted and reflected lights, a caustic),
    gptrace against itself with disjoint seeds."""
    assert_agrees(scene, {"type": "path_bsdf", **params}, {"type": "path", **params},
                  spp=32)


def test05_hide_emitters():
    """Hidden emitters (see ``ladder.assert_hides_emitters``)."""
    assert_hides_emitters("path_bsdf", spp=16, tol=1e-5)
