"""``randomwalk``: its parameters, closed-form scenes with both direction densities,
agreement with ``path`` in expectation (diffuse and rough transmitting BSDFs), what it
makes of delta BSDFs and delta lights, and hidden emitters. Agreement with Mitsuba's
``path`` is tested on the suite's ``randomwalk*`` scenes (``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.integrators.randomwalk import SAMPLING, RandomWalkIntegrator
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation import analytic

from .ladder import (assert_agrees, assert_check, assert_hides_emitters,
                     assert_path_parameters)


def randomwalk(**params):
    return load_plugin({"type": "randomwalk", **params})


def test01_create():
    """``path``'s parameters but ``mis`` (Mitsuba's meaning), and pbrt's uniform density
    by default; a density it does not know is named."""
    r = randomwalk()
    assert isinstance(r, RandomWalkIntegrator) and r.sampling == "uniform"
    assert_path_parameters("randomwalk")
    assert randomwalk(sampling="cosine").sampling == "cosine"
    with pytest.raises(SceneError, match="sampling 'bsdf' is not one of uniform, cosine"):
        randomwalk(sampling="bsdf")


@pytest.mark.parametrize("sampling", SAMPLING)
@pytest.mark.parametrize("check", ["furnace-sphere", "closed-furnace-depth-1",
                                   "closed-furnace-depth-2", "closed-furnace-depth-3",
                                   "closed-furnace"])
def test02_closed_forms(check, sampling):
    """Scenes of known pixel values (``gptrace.validation.analytic``) lit by emitters a
    random walk can hit: a convex sphere in a uniform environment, the inside of an
    emitting sphere with paths of 1, 2, 3 and any number of segments; roulette from the
    first vertex on. Both densities estimate them without bias."""
    assert_check({"type": "randomwalk", "sampling": sampling, "rr_depth": 1}, check,
                 passes=8, spp=16)


def test03_delta_lights_and_lobes_give_nothing():
    """A point light is never hit: the plane under it is black, exactly. A smooth
    conductor has f = 0 in every sampled direction: a mirror sphere in a uniform
    environment is black where ``path`` shows the environment, and the environment
    seen directly keeps its radiance, 1."""
    scene, expected, _ = analytic.point_plane(res=8)
    assert expected.min() > 0
    img = render(load_dict(dict(scene, integrator={"type": "randomwalk"})), spp=16).image
    assert np.all(img == 0)
    scene, _, _ = analytic.furnace_sphere(res=16)
    scene = dict(scene, ball=dict(scene["ball"], bsdf={"type": "conductor"}),
                 sensor=dict(scene["sensor"], fov=60))  # the environment in the corners
    for integrator, centre in (("randomwalk", 0.0), ("path", None)):
        img = render(load_dict(dict(scene, integrator={"type": integrator})), spp=4).image
        assert np.all(img[0, 0] == 1.0)
        if centre is None:
            assert img[8, 8].min() > 0.5
        else:
            assert np.all(img[6:10, 6:10] == centre)


@pytest.mark.parametrize("sampling", SAMPLING)
def test04_agrees_with_path(sampling):
    """``randomwalk`` and ``path`` estimate the same image of a diffuse scene with an
    environment and a sphere light (gptrace against itself, disjoint seeds)."""
    assert_agrees("constant-env.xml", {"type": "randomwalk", "sampling": sampling},
                  {"type": "path"})


def test05_uniform_directions_find_rough_transmission():
    """Directions uniform on the sphere reach the far side of a rough dielectric too: a
    rough glass sphere (GGX, α = 1, wide enough lobes for random directions to sample
    them with moderate variance) in a uniform environment, paths of up to 6 segments,
    renders the same in expectation as with ``path``."""
    scene, _, _ = analytic.furnace_sphere(res=8)
    scene = dict(scene, ball=dict(scene["ball"], bsdf={
        "type": "roughdielectric", "distribution": "ggx", "alpha": 1.0}))
    assert_agrees(scene, {"type": "randomwalk", "max_depth": 6},
                  {"type": "path", "max_depth": 6}, res=None, spp=256)


def test06_hide_emitters():
    """Hidden emitters (see ``ladder.assert_hides_emitters``)."""
    assert_hides_emitters("randomwalk")
