"""``aov``: Mitsuba's channel names, its parameter errors, the values of every supported
AOV type pointwise equal to Mitsuba's ``aov`` integrator on random rays through every
kind of shape, and a nested integrator rendered through it unchanged. The nested
integrator's image is compared with Mitsuba's on the suite's ``aov`` entry
(``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, translate
from gptrace.errors import SceneError
from gptrace.integrators.aov import AOV_TYPES, UNSUPPORTED
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation.suite import SCENES

from ..adapters import load_both, random_rays
from .ladder import SHAPES, sample_both

ALL = ",".join(f"{t}_:{t}" for t in AOV_TYPES)   # one AOV of each type, named after it


def aov(**params):
    return load_plugin({"type": "aov", **params})


def test01_channel_names_are_mitsubas(mi):
    """One AOV of each type and a nested integrator: the channel names are Mitsuba's,
    in its order."""
    spec = {"type": "aov", "aovs": ALL, "image": {"type": "path"}}
    assert aov(aovs=ALL, image={"type": "path"}).aov_names() == \
        mi.load_dict(spec).aov_names()


def test02_errors():
    """``aovs`` is required; each item is a ``<name>:<type>`` pair of a known type; the
    Mitsuba types gptrace cannot compute say why; a nested plugin must be an
    integrator."""
    with pytest.raises(SceneError, match="missing required parameter 'aovs'"):
        aov()
    for bad in ("depth", ":depth", "dd:", "a:depth:b"):
        with pytest.raises(SceneError, match=f"invalid AOV specification '{bad}'"):
            aov(aovs=bad)
    with pytest.raises(SceneError, match="invalid AOV type 'normal'"):
        aov(aovs="dd:depth,nn:normal")
    for kind, why in UNSUPPORTED.items():
        with pytest.raises(SceneError,
                           match=f"AOV type '{kind}' is not supported \\({why}"):
            aov(aovs=f"x:{kind}")
    with pytest.raises(SceneError, match="no AOVs and no nested integrator"):
        aov(aovs="")
    with pytest.raises(SceneError, match="unsupported integrator plugin 'diffuse'"):
        aov(aovs="dd:depth", nested={"type": "diffuse"})


def test03_values_equal_mitsubas(mi):
    """On 10⁴ random rays (many missing every shape) each channel agrees with Mitsuba's
    where both hit: lengths and directions to 2e-4 (relative to the scene's size 1;
    both trace in float32, and ``tests/adapters.py`` bounds the interactions' fields
    so), triangle indices within each mesh exactly (but on the rectangle, which
    Mitsuba 3.9.1 splits along the other diagonal: there gptrace's index is its second
    triangle's half, v > u). Shape indices are numbered
    differently (Mitsuba writes its registry's ids), so the pixels of each gptrace
    shape must carry one Mitsuba index, a different one for each shape. Every channel
    is 0 where the ray hits nothing."""
    ours, theirs = load_both(mi, {**SHAPES, "integrator": {"type": "aov", "aovs": ALL}})
    o, d = random_rays(10_000, [-1, -0.5, -1], [1, 1, 1], seed=5)
    (_, _, ch), (_, _, ch_ref) = sample_both(mi, ours, theirs, o, d)
    ch = np.array([np.asarray(c) for c in ch])
    ch_ref = np.array([np.asarray(c) for c in ch_ref])
    names = ours.integrator.aov_names()
    shape = names.index("shape_index_.I")
    hit, hit_ref = ch[shape] > 0, ch_ref[shape] > 0
    assert np.mean(hit == hit_ref) > 0.999 and hit.sum() > 3000
    assert np.all(ch[:, ~hit] == 0)
    both = hit & hit_ref
    for k, name in enumerate(names):
        a, b = ch[k, both], ch_ref[k, both]
        if name == "shape_index_.I":
            pairs = set(zip(a.tolist(), b.tolist()))
            assert len(pairs) == len(SHAPES) == len({x for x, _ in pairs}) \
                == len({y for _, y in pairs}), pairs
        elif name == "prim_index_.I":
            rectangle = ch[shape, both] == 1 + list(SHAPES).index("floor")
            u, v = (ch[names.index(f"uv_.{c}"), both][rectangle] for c in "UV")
            assert np.array_equal(a[~rectangle], b[~rectangle]) and a.max() > 0
            assert np.array_equal(a[rectangle], v > u)
        else:
            err = np.abs(a - b)
            assert err.max() <= 2e-4, (name, err.max(), np.mean(err > 2e-4))


def test04_nested_integrator_renders_unchanged():
    """The AOVs take no samples: rendering through ``aov`` gives the nested ``path``'s
    very image, and its R, G, B, A channels are that integrator's result and validity."""
    scene = load_dict({"type": "scene", "integrator": {
        "type": "aov", "aovs": "dd:depth", "image": {"type": "path"}},
        **{k: v for k, v in SHAPES.items() if k != "floor"},
        "env": {"type": "constant"}, "sensor": {"type": "perspective", "film": {
            "type": "hdrfilm", "width": 16, "height": 16, "rfilter": {"type": "box"}},
            "to_world": translate([0, 0, 4]) @ rotate([0, 1, 0], 180)}})
    through_aov = render(scene, spp=4, seed=3).image
    scene.integrator = scene.integrator.integrators[0][1]
    assert through_aov.max() > 0 and np.array_equal(through_aov, render(scene, spp=4,
                                                                        seed=3).image)


def test05_suite_scene_loads():
    """The suite's ``aov`` entry renders ``point-light.xml`` through ``aov``."""
    from gptrace.validation.harness import GptraceSide
    side = GptraceSide(str(SCENES / "point-light.xml"), {"res": 8},
                       {"type": "aov", "aovs": "dd:depth,nn:sh_normal",
                        "image": {"type": "path"}})
    assert side.render(2, 0).max() > 0
