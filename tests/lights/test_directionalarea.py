"""``directionalarea``: defaults and bad input, its samples, densities and radiance
against Mitsuba's (all zero), its share of the emitter selection, and images: every
integrator that samples emitters sees nothing of it."""
import numpy as np
import pytest

from gptrace.core.transform import look_at, rotate, scale, translate
from gptrace.lights.directionalarea import DirectionalAreaLight
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render

from ..adapters import (columns, emitter_samples_both, interaction_at, intersect_both,
                        load_both, mi_dict, mi_interaction, numpy3, random_rays, uniform)
from ..shapes.scene_files import assert_file_refused

LIGHT = {"type": "directionalarea", "radiance": {"type": "rgb", "value": [3.0, 2.0, 1.0]}}
SHAPES = {
    "rectangle": {"type": "rectangle",
                  "to_world": translate([0.2, 0.1, 0.0]) @ rotate([1, 0, 0], -60)
                  @ scale([1.5, 0.7, 1.0])},
    "sphere": {"type": "sphere", "center": [0.1, 0.2, 0.3], "radius": 0.7},
}


def on(shape: str) -> dict:
    return dict(SHAPES[shape], emitter=dict(LIGHT))


def test01_create():
    """Mitsuba's default radiance 1; a delta light that a shape carries."""
    light = load_plugin({"type": "directionalarea"})
    assert isinstance(light, DirectionalAreaLight) and light.delta and light.on_shape
    assert not light.environment
    assert np.array_equal(light.radiance.constant, [1, 1, 1])
    scene = load_dict({"type": "scene", "panel": on("rectangle")})
    assert scene.emitters.count == 1 and scene.emitters.emitters[0].shape == 0


@pytest.mark.parametrize("body, message", [
    ('<shape type="sphere">\n<emitter type="directionalarea">\n'
     '<transform name="to_world"><translate x="1"/></transform>\n</emitter>\n</shape>\n',
     r"lamps.xml:3 <emitter type=\"directionalarea\">.*it may not have a to_world"),
    ('<shape type="sphere">\n<emitter type="directionalarea">\n'
     '<rgb name="radiance" value="1, -2, 1"/>\n</emitter>\n</shape>\n',
     r"lamps.xml:3 <emitter type=\"directionalarea\">.*'radiance' must be non-negative "
     r"\(got \[1.0, -2.0, 1.0\]\)"),
    ('<emitter type="directionalarea" id="stray"/>\n',
     r"lamps.xml:2 <emitter type=\"directionalarea\".*the directionalarea emitter 'stray' "
     r"is not attached to any shape"),
])
def test02_bad_input_names_file_and_element(tmp_path, body, message):
    """A to_world (Mitsuba refuses it: the shape places the light), negative radiance
    (gptrace's rule for emitted light) and a light on no shape (Mitsuba loads it and it
    does nothing) are refused, naming the file, the line and the value."""
    assert_file_refused(tmp_path, body, message, "lamps.xml")


def test03_referenced_by_id():
    """Declared at the top level with an id, it sits on the shape that references it."""
    scene = load_dict({"type": "scene", "lamp": dict(LIGHT, id="lamp"),
                       "ball": dict(SHAPES["sphere"]),
                       "panel": dict(SHAPES["rectangle"], emitter={"type": "ref", "id": "lamp"})})
    assert scene.emitters.count == 1 and scene.emitters.emitters[0].shape == 1


@pytest.mark.parametrize("shape", list(SHAPES))
def test04_dark_as_in_mitsuba(mi, shape):
    """From random points, each sample fails (density 0, weight 0), and rays that hit the
    shape find radiance 0 and density 0, as Mitsuba's ``directionalarea`` gives them."""
    ours, theirs = load_both(mi, {"light": on(shape)})
    rng = np.random.default_rng(1)
    ref_p = rng.uniform(-3, 3, (4000, 3))
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    assert np.all(numpy3(weight) == 0) and np.all(columns(weight_ref) == 0)
    assert np.all(np.asarray(ds.pdf) == 0) and np.all(np.asarray(ds_ref.pdf) == 0)
    assert not np.any(np.asarray(ds.delta)) and not np.any(np.asarray(ds_ref.delta))

    lo, hi = ours.shapes.bbox()
    o, d = random_rays(4000, lo, hi)
    si, si_ref = intersect_both(mi, ours, theirs, o, d)
    hit = np.asarray(si.valid)
    assert hit.mean() > 0.3
    assert np.all(numpy3(ours.eval_emitter(si)) == 0)
    assert np.all(np.asarray(ours.emitters.pdf_direction(interaction_at(o), si)) == 0)
    emitter = theirs.emitters()[0]
    assert np.all(columns(emitter.eval(si_ref, si_ref.is_valid())) == 0)
    it = mi_interaction(mi, o)
    ds_hit = mi.DirectionSample3f(theirs, si_ref, it)
    assert np.all(np.asarray(emitter.pdf_direction(it, ds_hit)) == 0)


def test05_takes_its_share_of_the_selection(mi):
    """Beside a point light it is picked half the time, as in Mitsuba: with the same u
    each lane picks the same light; the point light's samples are weighed by 2, the
    directional area light's fail."""
    point = {"type": "point", "position": [0.0, 2.0, 1.0], "intensity": 5.0}
    scene = {"type": "scene", "a_light": point, "panel": on("rectangle")}
    ours, theirs = load_dict(scene), mi.load_dict(mi_dict(mi, scene))
    assert ours.emitters.pmf == 0.5
    rng = np.random.default_rng(2)
    ref_p = rng.uniform(-2, 2, (4000, 3))
    _, u = uniform(len(ref_p), 3)
    ds, weight = ours.emitters.sample_direction(interaction_at(ref_p), u)
    ds_ref, weight_ref = theirs.sample_emitter_direction(
        mi_interaction(mi, ref_p), mi.Point2f(np.asarray(u.x), np.asarray(u.y)), False)
    w, w_ref = numpy3(weight), columns(weight_ref)
    point_lanes = np.any(w > 0, axis=1)
    assert 0.45 < point_lanes.mean() < 0.55
    assert np.array_equal(point_lanes, np.any(w_ref > 0, axis=1))
    d2 = np.sum((ref_p - point["position"]) ** 2, axis=1)
    assert np.allclose(w[point_lanes], (2 * 5.0 / d2[point_lanes])[:, None], rtol=1e-5)
    assert np.allclose(w, w_ref, rtol=1e-5, atol=0)
    assert np.array_equal(np.asarray(ds.pdf), np.where(point_lanes, 0.5, 0.0))
    assert np.array_equal(np.asarray(ds_ref.pdf), np.where(point_lanes, 0.5, 0.0))


#: Every gptrace integrator that samples emitters or finds them with rays.
INTEGRATORS = ["path", "path_nee", "path_bsdf", "randomwalk", "direct", "direct_ris",
               "volpath", "volpathmis"]


@pytest.mark.slow
@pytest.mark.parametrize("integrator", INTEGRATORS)
def test06_no_integrator_sees_it(mi, integrator):
    """Lit only by directional area lights (one on a sphere with the default BSDF, one on a
    diffuse panel), the scene renders exactly black with every integrator, as with
    Mitsuba's path, direct, volpath and volpathmis; no sample is bad."""
    res = 8
    scene = {"type": "scene",
             "sensor": {"type": "perspective", "fov": 60.0,
                        "to_world": look_at([0.0, 0.5, 3.0], [0.0, 0.2, 0.0], [0, 1, 0]),
                        "film": {"type": "hdrfilm", "width": res, "height": res}},
             "ball": on("sphere"),
             "panel": dict(on("rectangle"), bsdf={"type": "diffuse"}),
             "floor": {"type": "rectangle", "to_world": translate([0, -0.6, 0])
                       @ rotate([1, 0, 0], -90) @ scale(3.0)}}
    ours = load_dict({**scene, "integrator": {"type": integrator}})
    r = render(ours, spp=16, seed=0, min_passes=1)
    assert r.bad_count == 0 and np.all(r.image == 0)
    if integrator in ("path", "direct", "volpath", "volpathmis"):
        theirs = mi.load_dict(mi_dict(mi, {**scene, "integrator": {"type": integrator}}))
        assert np.all(np.asarray(mi.render(theirs, spp=16, seed=0)) == 0)
