"""``volpath`` on scenes without media: ``path`` with Russian roulette one vertex later
(pinned against Mitsuba's variance), closed-form scenes, and the scenes it refuses
(media, null interfaces). Agreement with Mitsuba's ``volpath`` is tested on the suite's
``volpath*`` scenes (``tests/test_validation.py``)."""
from types import SimpleNamespace

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.integrators.common import UINT32_MAX
from gptrace.integrators.volpath import VolpathIntegrator, null_interfaces
from gptrace.loader import load_dict, load_file, load_plugin
from gptrace.render import render
from gptrace.validation import analytic
from gptrace.validation.compare import one_sample
from gptrace.validation.harness import GptraceSide, render_passes
from gptrace.validation.suite import SCENES

from ..adapters import mi_dict


def volpath(**params):
    return load_plugin({"type": "volpath", **params})


def closed_sphere(integrator: dict, res: int = 32) -> dict:
    """The camera inside a sphere that emits 1 inwards and reflects with albedo 0.5."""
    scene, _, _ = analytic.closed_furnace(res=res)
    return dict(scene, integrator=integrator)


def test01_create():
    """Mitsuba's parameters and defaults (those of ``path``); roulette is held as
    ``rr_depth + 1`` for the path loop. ``mis`` belongs to gptrace's ``path`` only."""
    v = volpath()
    assert isinstance(v, VolpathIntegrator)
    assert (v.max_depth, v.rr_depth, v.hide_emitters) == (UINT32_MAX, 6, False)
    v = volpath(max_depth=3, rr_depth=1, hide_emitters=True)
    assert (v.max_depth, v.rr_depth, v.hide_emitters) == (3, 2, True)
    with pytest.raises(SceneError, match="'mis' is a parameter of 'path' only"):
        volpath(mis="balance")
    with pytest.raises(SceneError, match="max_depth must be -1"):
        volpath(max_depth=-2)
    with pytest.raises(SceneError, match="rr_depth must be >= 1"):
        volpath(rr_depth=0)


def test02_path_where_roulette_does_not_apply():
    """Paths shorter than the roulette depth: the very image ``path`` renders (a scene
    with every kind of light: directional, environment, area)."""
    scene = str(SCENES / "directional.xml")
    a, b = (GptraceSide(scene, {"res": 16}, {"type": t, "max_depth": 4}).render(4, 3)
            for t in ("volpath", "path"))
    assert a.max() > 0 and np.array_equal(a, b)


def test03_roulette_one_vertex_later():
    """With roulette from rr_depth = 1, ``volpath`` renders what ``path`` renders with
    rr_depth = 2, sample for sample (and not what it renders with rr_depth = 1)."""
    a, b, c = (render(load_dict(closed_sphere(integrator, res=8)), spp=16, seed=2).image
               for integrator in ({"type": "volpath", "rr_depth": 1},
                                  {"type": "path", "rr_depth": 2},
                                  {"type": "path", "rr_depth": 1}))
    assert np.array_equal(a, b) and not np.array_equal(a, c)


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


MEDIUM_SCENE = """<scene version="3.0.0">
    <integrator type="volpath"/>
    <medium type="homogeneous" id="fog">
        <rgb name="albedo" value="0.5"/>
    </medium>
    <shape type="sphere"><ref name="interior" id="fog"/></shape>
</scene>
"""


def test06_media_are_an_error(tmp_path):
    """A scene that declares a medium does not load: the error names the medium, in a
    file and as a dict."""
    path = tmp_path / "fog.xml"
    path.write_text(MEDIUM_SCENE)
    with pytest.raises(SceneError, match=r"fog.xml:3 .*'homogeneous'"):
        load_file(path)
    with pytest.raises(SceneError, match="'heterogeneous'"):
        load_dict({"type": "scene", "integrator": {"type": "volpath"},
                   "fog": {"type": "heterogeneous"}, "ball": {"type": "sphere"}})


def test07_media_are_named_as_media(tmp_path):
    """The error names the plugin's kind, as for every Mitsuba plugin gptrace lacks."""
    path = tmp_path / "fog.xml"
    path.write_text(MEDIUM_SCENE)
    with pytest.raises(SceneError, match="medium 'homogeneous'"):
        load_file(path)
    with pytest.raises(SceneError, match="medium 'heterogeneous'"):
        load_dict({"type": "scene", "fog": {"type": "heterogeneous"}})


def test08_null_interfaces_are_refused():
    """Scenes with BSDFs that have a null lobe (which volpath lets shadow rays through),
    at the top or nested, are refused when rendering, naming them."""
    def bsdf(name, **nested):
        return SimpleNamespace(name=name, kind="bsdf", **nested)

    named = [bsdf(n) for n in ("diffuse", "thindielectric", "mask", "mask")]
    assert null_interfaces(named) == ["mask", "thindielectric"]
    assert null_interfaces([bsdf("diffuse"), bsdf("twosided", front=bsdf("diffuse"))]) == []
    assert null_interfaces([bsdf("blendbsdf", bsdf_0=bsdf("diffuse"),
                                 bsdf_1=bsdf("twosided", nested=bsdf("null")))]) == ["null"]
    scene = SimpleNamespace(source="glass.xml", bsdfs=SimpleNamespace(bsdfs=named))
    with pytest.raises(SceneError, match="glass.xml: volpath does not support null "
                                         r"interfaces yet \(BSDF mask, thindielectric\)"):
        volpath().sample(scene, None, None)
