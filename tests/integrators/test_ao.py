"""``ao``: its parameters; closed forms inside a sphere (every direction blocked, or
blocked within ``max_distance`` with a known cosine-weighted fraction) and on a convex
sphere (nothing blocked); the variance that ``shading_samples`` divides; both sides of
a surface; agreement with ``direct`` on white two-sided Lambertian surfaces under a
unit environment. Agreement with Mitsuba's ``direct`` on that scene is the suite's
``ao`` entry (``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.core.ray import LARGEST
from gptrace.errors import SceneError
from gptrace.integrators.ao import AOIntegrator
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation import analytic
from gptrace.validation.harness import GptraceSide, render_passes

from .ladder import assert_agrees, assert_closed_form


def ao(**params):
    return load_plugin({"type": "ao", **params})


def test01_create():
    """One occlusion ray and no distance limit by default; bad values name themselves."""
    a = ao()
    assert isinstance(a, AOIntegrator)
    assert (a.shading_samples, a.max_distance) == (1, LARGEST)
    a = ao(shading_samples=4, max_distance=0.5)
    assert (a.shading_samples, a.max_distance) == (4, 0.5)
    with pytest.raises(SceneError, match="shading_samples must be >= 1"):
        ao(shading_samples=0)
    with pytest.raises(SceneError, match="max_distance must be > 0"):
        ao(max_distance=0)
    with pytest.raises(SceneError, match="unsupported parameter.*'hide_emitters'"):
        ao(hide_emitters=True)


@pytest.mark.parametrize("max_distance", [None, 0.5, 1.0, 1.5])
def test02_inside_a_sphere(max_distance):
    """Inside a sphere of radius r every ray from the wall meets the wall again, at
    distance 2r cos θ: AO is 0 without a limit, and with max_distance D < 2r the rays
    with cos θ > D / 2r escape, a cosine-weighted fraction 1 - (D / 2r)² (cos² θ is
    uniform under that density)."""
    scene, _, _ = analytic.closed_furnace(res=8)
    integrator = {"type": "ao", "shading_samples": 2}
    expected = 0.0
    if max_distance is not None:
        integrator["max_distance"] = max_distance
        expected = 1.0 - (max_distance / 2.0) ** 2
    if expected == 0.0:
        img = render(load_dict(dict(scene, integrator=integrator)), spp=8).image
        assert np.all(img == 0)
    else:
        assert_closed_form(integrator, scene, np.full((8, 8, 3), expected))


def test03_convex_sphere_is_open_and_misses_are_invalid():
    """On a convex sphere alone no ray is blocked: AO is 1 exactly where the sphere
    covers the pixel; rays that miss it return 0 and are not valid."""
    scene, _, _ = analytic.furnace_sphere(res=16)
    scene = load_dict(dict(scene, sensor=dict(scene["sensor"], fov=60),
                           integrator={"type": "ao"}))
    img = render(scene, spp=4).image
    assert np.all(img[6:10, 6:10] == 1.0) and np.all(img[0, 0] == 0)
    from gptrace.backend import Array2f
    ray = scene.camera.sample_ray(Array2f([0.5, 0.01], [0.5, 0.01]))
    scene.sampler.start(0, np.zeros(2, np.uint32), np.zeros(2, np.uint32))
    _, valid = scene.integrator.sample(scene, scene.sampler, ray)
    assert np.asarray(valid).tolist() == [True, False]


def test04_shading_samples_divide_the_variance():
    """N occlusion rays per camera ray are averaged: the same expectation, and, for the
    independent rays of the sphere interior with D = r (a Bernoulli of p = 3/4), a
    per-pixel variance N times smaller."""
    scene, _, _ = analytic.closed_furnace(res=16)
    var = {}
    for n in (1, 4):
        p = render_passes(GptraceSide(scene, integrator={"type": "ao", "max_distance": 1.0,
                                                         "shading_samples": n}),
                          passes=16, spp=1, seed=20 * n)
        var[n] = p.images[..., 0].var(axis=0, ddof=1).mean()
    assert abs(var[1] - 0.75 * 0.25) < 0.02 and 3.2 < var[1] / var[4] < 4.8, var


def test05_both_sides_of_a_surface():
    """A lone rectangle seen from its back is as open as from its front: AO 1."""
    scene = {"type": "scene", "integrator": {"type": "ao"},
             "sensor": analytic._sensor((0, 0, -2), (0, 0, 0), 20, 8),
             "panel": {"type": "rectangle"}}
    img = render(load_dict(scene), spp=4).image
    assert np.all(img[2:6, 2:6] == 1.0)


def test06_equals_direct_on_white_surfaces():
    """The suite's AO scene, whose own integrator is ``direct`` on white two-sided
    Lambertian surfaces under a unit environment with hidden emitters, renders the same
    image in expectation with ``ao`` (gptrace against itself)."""
    assert_agrees("ao.xml", {"type": "ao"}, None, spp=16)
