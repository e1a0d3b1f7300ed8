"""``volpath``: its parameters, Russian roulette one vertex later than ``path`` (pinned
against Mitsuba's variance, and its own), and the closed-form scenes without media.
Media are tested in ``tests/media/`` (closed forms) and agreement with Mitsuba's
``volpath`` on the suite's ``volpath*`` and ``medium-*`` scenes
(``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.integrators.common import UINT32_MAX
from gptrace.integrators.volpath import VolpathIntegrator
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation import analytic
from gptrace.validation.compare import one_sample
from gptrace.validation.harness import GptraceSide, render_passes

from ..adapters import mi_dict


def volpath(**params):
    return load_plugin({"type": "volpath", **params})


def closed_sphere(integrator: dict, res: int = 32) -> dict:
    """The camera inside a sphere that emits 1 inwards and reflects with albedo 0.5."""
    scene, _, _ = analytic.closed_furnace(res=res)
    return dict(scene, integrator=integrator)


def test01_create():
    """Mitsuba's parameters and defaults; ``mis`` belongs to gptrace's ``path`` only."""
    v = volpath()
    assert isinstance(v, VolpathIntegrator)
    assert (v.max_depth, v.rr_depth, v.hide_emitters) == (UINT32_MAX, 5, False)
    v = volpath(max_depth=3, rr_depth=1, hide_emitters=True)
    assert (v.max_depth, v.rr_depth, v.hide_emitters) == (3, 1, True)
    with pytest.raises(SceneError, match="unsupported parameter.*'mis'"):
        volpath(mis="balance")
    with pytest.raises(SceneError, match="max_depth must be -1"):
        volpath(max_depth=-2)
    with pytest.raises(SceneError, match="rr_depth must be >= 1"):
        volpath(rr_depth=0)


def pixel_variance(scene: dict, spp: int = 1, seed: int = 1) -> float:
    return float(np.var(render(load_dict(scene), spp=spp, seed=seed).image[..., 0]))


def test03_roulette_one_vertex_later():
    """gptrace's ``volpath`` with rr_depth = 1 has the per-sample variance of ``path``
    with rr_depth = 2, not 1 (the scene of test04)."""
    var = {name: pixel_variance(closed_sphere(dict(integrator, max_depth=3), 64))
           for name, integrator in (("volpath-1", {"type": "volpath", "rr_depth": 1}),
                                    ("path-1", {"type": "path", "rr_depth": 1}),
                                    ("path-2", {"type": "path", "rr_depth": 2}))}
    assert 0.85 < var["volpath-1"] / var["path-2"] < 1.15, var
    assert var["path-1"] > 3 * var["path-2"], var


def test04_mitsuba_roulette_one_vertex_later(mi):
    """Mitsuba's ``volpath`` with rr_depth = 1 has the per-sample variance of its
    ``path`` with rr_depth = 2, not 1 (paths of at most 3 segments inside the emitting
    sphere: roulette after the first vertex adds a variance of about 0.23, after the second
    none, since the path ends there). Over 4096 one-sample pixels the variances are
    known to a few per cent."""
    var = {}
    for name, integrator in (("volpath-1", {"type": "volpath", "rr_depth": 1}),
                             ("path-1", {"type": "path", "rr_depth": 1}),
                             ("path-2", {"type": "path", "rr_depth": 2})):
        scene = mi.load_dict(mi_dict(mi, closed_sphere(dict(integrator, max_depth=3), 64)))
        var[name] = float(np.var(np.asarray(mi.render(scene, spp=1, seed=1))[..., 0]))
    assert 0.85 < var["volpath-1"] / var["path-2"] < 1.15, var
    assert var["path-1"] > 3 * var["path-2"], var


@pytest.mark.parametrize("check", list(analytic.CHECKS))
def test05_closed_forms(check):
    """The closed-form scenes of ``gptrace.validation.analytic``, with roulette from the
    first vertex on (rr_depth 1) so that it is exercised."""
    scene, expected, max_depth = analytic.CHECKS[check]()
    side = GptraceSide(scene, integrator=volpath(max_depth=max_depth, rr_depth=1))
    p = render_passes(side, passes=8, spp=8, seed=0)
    ok, rejected, max_t, rel = one_sample(p.images, expected)
    assert ok, f"{rejected} block(s) rejected, max|t| {max_t:.2f}, mean off by {rel:+.3%}"
