"""``null``: its one lobe against Mitsuba's plugin, and what the path integrator makes of
it: an invisible surface that still counts as a path vertex and blocks shadow rays,
through which a camera ray alone does not become valid."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_plugin
from gptrace.materials.null import Null
from gptrace.render import render

from .pairs import directions, eval_pdf_both, interactions, sample_both

N = 10_000


def test01_create():
    """No parameters; no non-delta lobe (no emitter sampling at it); one-sided, as the
    lobe is the same from either side."""
    b = load_plugin({"type": "null"})
    assert isinstance(b, Null) and b.name == "null" and not b.smooth
    assert b.sides() == (b, None)
    with pytest.raises(SceneError, match=r"unsupported parameter\(s\) 'opacity'"):
        load_plugin({"type": "null", "opacity": 0.5})


def test02_matches_mitsuba(mi):
    """From every wi (both sides, grazing, in the tangent plane): wo = -wi exactly, pdf 1,
    weight 1, a delta lobe flagged null, eta 1, as Mitsuba's; eval and pdf are 0."""
    ours, theirs = load_plugin({"type": "null"}), mi.load_dict({"type": "null"})
    wi = directions(N, 1)
    s, r = sample_both(mi, ours, theirs, interactions(mi, wi))
    assert np.all(s["ok"]) and np.all(r["ok"])
    assert np.array_equal(s["wo"], -np.float32(wi)) and np.array_equal(s["wo"], r["wo"])
    for x in (s, r):
        assert np.all(x["weight"] == 1) and np.all(x["pdf"] == 1) and np.all(x["eta"] == 1)
        assert np.all(x["delta"]) and np.all(x["null"])
    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs, interactions(mi, wi),
                                                   directions(N, 2))
    assert np.all(value == 0) and np.all(pdf == 0)
    assert np.all(ref_value == 0) and np.all(ref_pdf == 0)


def veiled_ball(hide_emitters: bool) -> dict:
    """A diffuse ball (albedo 0.7) inside a null sphere, under a uniform environment of
    radiance 1: the ball covers the middle of the image, within 3 pixels of its centre,
    the null sphere a disk of 7 pixels' radius."""
    return {
        "type": "scene",
        "integrator": {"type": "path", "hide_emitters": hide_emitters},
        "sensor": {"type": "perspective", "fov": 30,
                   "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 5],
                                         [0, 0, 0, 1.0]]),
                   "film": {"type": "hdrfilm", "width": 16, "height": 16,
                            "rfilter": {"type": "box"}}},
        "env": {"type": "constant", "radiance": {"type": "rgb", "value": 1.0}},
        "ball": {"type": "sphere", "radius": 0.5, "bsdf": {"type": "diffuse",
                                             "reflectance": {"type": "rgb", "value": 0.7}}},
        "veil": {"type": "sphere", "radius": 1.2, "bsdf": {"type": "null"}},
    }


def test03_invisible_in_the_path_integrator():
    """Through the null sphere the environment is seen exactly (radiance 1) and the ball
    has its radiance 0.7: its emitter samples are blocked by the null sphere, as in
    Mitsuba, and its BSDF samples pass the null vertex (a delta lobe) with full weight.
    With hide_emitters, a pixel that sees only the null sphere and the environment is
    invalid (0), while the ball stays visible."""
    img = render(load_dict(veiled_ball(False)), spp=256).image[..., 0]
    assert img[0, 0] == 1.0 and img[8, 3] == 1.0   # outside, and through the veil
    assert abs(img[8, 8] - 0.7) < 0.03             # 256 samples: σ ≈ 0.01
    img = render(load_dict(veiled_ball(True)), spp=16).image[..., 0]
    assert img[0, 0] == 0.0 and img[8, 3] == 0.0 and img[8, 8] > 0.5
