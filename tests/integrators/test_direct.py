"""``direct``: its parameters, closed-form scenes at several sample counts, agreement with
``path`` limited to direct light, delta lights averaged over emitter samples like any
other light (unlike Mitsuba 3.9.1), and hidden emitters. Agreement with Mitsuba's ``direct`` is tested on the suite's
``direct*`` scenes (``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.integrators.direct import DirectIntegrator
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation import analytic
from gptrace.validation.compare import one_sample
from gptrace.validation.harness import GptraceSide, render_passes
from gptrace.validation.validate import validate
from gptrace.validation.suite import SCENES


def direct(**params):
    return load_plugin({"type": "direct", **params})


def test01_create():
    """Mitsuba's parameters: one sample of each strategy by default, ``shading_samples``
    sets both, each count alone; counts weight the MIS densities by n / (n_e + n_b)."""
    d = direct()
    assert isinstance(d, DirectIntegrator) and not d.hide_emitters
    assert (d.emitter_samples, d.bsdf_samples, d.frac_em, d.frac_bsdf) == (1, 1, 0.5, 0.5)
    d = direct(shading_samples=3)
    assert (d.emitter_samples, d.bsdf_samples) == (3, 3)
    d = direct(emitter_samples=3)
    assert (d.emitter_samples, d.bsdf_samples, d.frac_em, d.frac_bsdf) == (3, 1, 0.75, 0.25)
    d = direct(bsdf_samples=0, hide_emitters=True)
    assert (d.emitter_samples, d.bsdf_samples, d.frac_em) == (1, 0, 1.0) and d.hide_emitters

    with pytest.raises(SceneError, match="either 'shading_samples' or 'emitter_samples'"):
        direct(shading_samples=2, bsdf_samples=1)
    with pytest.raises(SceneError, match="at least one BSDF or emitter sample"):
        direct(emitter_samples=0, bsdf_samples=0)
    with pytest.raises(SceneError, match="emitter_samples must be >= 0"):
        direct(emitter_samples=-1)
    with pytest.raises(SceneError, match="unsupported parameter.*'max_depth'"):
        direct(max_depth=2)  # Mitsuba's direct has none


#: (emitter_samples, bsdf_samples): both strategies, uneven counts, each one alone.
COUNTS = [(1, 1), (2, 3), (1, 0), (0, 1)]


@pytest.mark.parametrize("counts", COUNTS, ids=lambda c: f"{c[0]}-{c[1]}")
@pytest.mark.parametrize("check", ["furnace-sphere", "closed-furnace-depth-2",
                                   "point-plane"])
def test02_closed_forms(check, counts):
    """Scenes of known pixel values (``gptrace.validation.analytic``) where direct light
    is all the light: a convex sphere in a uniform environment (its albedo), the inside
    of an emitting sphere (1 + albedo), a plane under a point light (ρ/π I cos θ / d²).
    Each combination of sample counts estimates them without bias, but for the point
    light without emitter samples: BSDF samples cannot find it."""
    scene, expected, _ = analytic.CHECKS[check]()
    n_e, n_b = counts
    if check == "point-plane" and n_e == 0:
        expected = expected * 0.0
    side = GptraceSide(scene, integrator=direct(emitter_samples=n_e, bsdf_samples=n_b))
    p = render_passes(side, passes=8, spp=8, seed=0)
    ok, rejected, max_t, rel = one_sample(p.images, expected)
    assert ok, f"{rejected} block(s) rejected, max|t| {max_t:.2f}, mean off by {rel:+.3%}"


def test03_equals_path_with_two_segments():
    """``direct`` and ``path`` with ``max_depth`` 2 (emitters seen directly or after one
    bounce) estimate the same image: the suite's direct scene in both, gptrace against
    itself with disjoint seeds."""
    v = validate(str(SCENES / "direct.xml"), integrator={"type": "direct"},
                 ref_integrator={"type": "path", "max_depth": 2}, renderer="gptrace",
                 reference="gptrace", res=24, spp=16, passes=8)
    c = v.comparison
    assert v.passed, f"p={c.p_value:.3g}, rel.diff {c.rel_diff:+.3%} ± {c.rel_ci99:.3%}"


def test04_delta_lights_are_averaged_over_emitter_samples():
    """The emitter samples are averaged, delta lights included (Mitsuba 3.9.1 adds a
    delta light once per sample instead). Under a lone point light every sample of a
    pixel sees the same light at the same point, so the image with 3 samples equals
    the image with 1, to float32 rounding."""
    scene, _, _ = analytic.point_plane(res=8)
    one = GptraceSide(scene, integrator=direct()).render(spp=4, seed=1)
    three = GptraceSide(scene, integrator=direct(emitter_samples=3)).render(spp=4, seed=1)
    assert one.max() > 0
    assert np.allclose(three, one, rtol=1e-5, atol=0)


def test05_hide_emitters():
    """Hidden emitters: the environment seen directly is black (0 exactly), the sphere
    it lights keeps its radiance; camera rays pass through an emitting shape, so from
    inside an emitting sphere nothing is hit at all."""
    scene, expected, _ = analytic.furnace_sphere(res=16)
    scene = dict(scene, integrator={"type": "direct", "hide_emitters": True},
                 sensor=dict(scene["sensor"], fov=60))  # the environment in the corners
    img = render(load_dict(scene), spp=64).image
    assert np.all(img[0, 0] == 0) and abs(img[8, 8, 0] - expected[8, 8, 0]) < 0.05
    shell, _, _ = analytic.closed_furnace(res=8)
    shell = dict(shell, integrator={"type": "direct", "hide_emitters": True})
    assert np.all(render(load_dict(shell), spp=4).image == 0)
