"""``directional``: its direction, the point it places beyond the scene, its irradiance
(a texture too), and Mitsuba's samples."""
import numpy as np
import pytest

from gptrace.core.ray import RAY_EPSILON
from gptrace.core.transform import look_at, rotate, scale
from gptrace.errors import SceneError
from gptrace.lights.directional import DirectionalLight
from gptrace.loader import load_plugin

from ..adapters import (columns, emitter_samples_both, interaction_at, intersect_both,
                        load_both, numpy3, random_directions, unit)

DIRECTION = np.array([1.0, -2.0, 0.5])
E = [1.0, 2.0, 3.0]
BALL = {"type": "sphere", "center": [1.0, 2.0, 0.0], "radius": 0.7}
BOX = {"type": "cube", "to_world": scale([0.5, 0.2, 0.3])}
#: Ways to aim the light, each with the direction of travel it gives.
PLACEMENTS = {
    "direction": ({"direction": DIRECTION.tolist()}, unit(DIRECTION)),
    "to_world": ({"to_world": look_at([0, 0, 0], DIRECTION, [0, 1, 0])}, unit(DIRECTION)),
    "rotation": ({"to_world": rotate([1, 0, 0], 90)}, np.array([0.0, -1.0, 0.0])),
    "default": ({}, np.array([0.0, 0.0, 1.0])),
}


def light(**params):
    return {"type": "directional", "irradiance": {"type": "rgb", "value": E}, **params}


def test01_create():
    """Mitsuba's defaults (irradiance 1, travelling along +z); ``direction`` is
    normalised; ``direction`` and ``to_world`` exclude each other; a zero direction, a
    ``to_world`` that scales it and a textured irradiance are errors."""
    d = load_plugin({"type": "directional"})
    assert isinstance(d, DirectionalLight) and d.delta and not d.environment
    assert np.array_equal(d.irradiance.constant, [1, 1, 1])
    assert np.array_equal(d.direction, [0, 0, 1])
    assert np.allclose(load_plugin(light(direction=[0, 0, -3])).direction, [0, 0, -1])
    with pytest.raises(SceneError, match="either 'direction' or 'to_world'"):
        load_plugin(light(direction=[0, 0, 1], to_world=rotate([1, 0, 0], 90)))
    with pytest.raises(SceneError, match="'direction' must not be zero"):
        load_plugin(light(direction=[0, 0, 0]))
    with pytest.raises(SceneError, match="must not scale the light's direction"):
        load_plugin(light(to_world=scale(2.0)))
    checker = {"type": "checkerboard"}
    with pytest.raises(SceneError, match="'irradiance' cannot be spatially varying"):
        load_plugin({"type": "directional", "irradiance": checker})  # as in Mitsuba


@pytest.mark.parametrize("placement", list(PLACEMENTS))
def test02_samples_match_mitsuba(mi, placement):
    """From points inside and outside the scene's bounding sphere: the direction against
    the travel, the point 2R back along it (R grown to reach the reference point), pdf 1
    (a delta sample) and weight E, all as Mitsuba's ``directional`` gives them."""
    params, travel = PLACEMENTS[placement]
    ours, theirs = load_both(mi, {"light": light(**params), "ball": BALL, "box": BOX})
    rng = np.random.default_rng(3)
    ref_p = BALL["center"] + random_directions(4000, 2) * rng.uniform(0, 6, (4000, 1))
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    assert np.allclose(numpy3(ds.d), -travel, rtol=0, atol=1e-7)
    assert np.allclose(numpy3(ds.d), columns(ds_ref.d), rtol=0, atol=1e-7)
    assert np.all(np.asarray(ds.pdf) == 1) and np.all(np.asarray(ds.delta))
    assert np.all(np.asarray(ds_ref.pdf) == 1) and np.all(np.asarray(ds_ref.delta))
    assert np.array_equal(numpy3(weight), np.broadcast_to(np.float32(E), (4000, 3)))
    assert np.allclose(numpy3(weight), columns(weight_ref), rtol=1e-7)
    # The bounding sphere in float64 here, in float32 in Mitsuba: a few ulp of O(10).
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    assert np.allclose(numpy3(ds.p), columns(ds_ref.p), rtol=0, atol=1e-5)
    # The point lies beyond every shape (the sphere of radius R about the centre holds
    # them), so a shadow ray towards it tests everything in the way.
    lo, hi = ours.shapes.bbox()
    R = np.linalg.norm(hi - lo) / 2
    assert np.all(np.linalg.norm(numpy3(ds.p) - (lo + hi) / 2, axis=1) >= R)


def test03_empty_scene(mi):
    """Without shapes the bounding sphere is the point at the origin, of radius
    RayEpsilon, as in Mitsuba: the light point lies 2 |p| back (2 RayEpsilon at 0)."""
    ours, theirs = load_both(mi, {"light": light(direction=DIRECTION.tolist())})
    ref_p = np.vstack([np.zeros(3), random_directions(999, 4) * 2.0])
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    want = 2 * np.maximum(np.linalg.norm(ref_p, axis=1), np.float32(RAY_EPSILON))
    assert np.allclose(np.asarray(ds.dist), want, rtol=1e-6)
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    assert np.allclose(numpy3(weight), columns(weight_ref), rtol=1e-7)


def test04_never_hit(mi):
    """No ray finds the light, including rays that escape along its direction: it is no
    environment (Mitsuba's scene has none either), its density and radiance are 0."""
    ours, theirs = load_both(mi, {"light": light(direction=DIRECTION.tolist()),
                                  "ball": BALL})
    assert theirs.environment() is None and ours.emitters.env < 0
    o = np.tile([1.0, 2.0, 3.0], (2000, 1))
    d = np.vstack([np.tile(-unit(DIRECTION), (1000, 1)), random_directions(1000, 6)])
    si, si_ref = intersect_both(mi, ours, theirs, o, d)
    assert 0 < np.asarray(si.valid).mean() < 1
    assert np.all(np.asarray(ours.emitters.pdf_direction(interaction_at(o), si)) == 0)
    assert np.all(numpy3(ours.eval_emitter(si)) == 0)
