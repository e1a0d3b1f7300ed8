"""``point``: placement, the irradiance I / d² it delivers, and Mitsuba's samples."""
import numpy as np
import pytest

from gptrace.core.transform import translate
from gptrace.errors import SceneError
from gptrace.lights.point import PointLight
from gptrace.loader import load_plugin

from ..adapters import (columns, emitter_samples_both, interaction_at, intersect_both,
                        load_both, numpy3, random_directions, unit)

POSITION, INTENSITY = np.array([0.5, 1.0, -0.3]), [2.0, 3.0, 4.0]


def point(**placement):
    return {"type": "point", "intensity": {"type": "rgb", "value": INTENSITY}, **placement}


def test01_create():
    """Placed by ``position`` or by the origin of ``to_world``, not both; the default
    intensity is 1, as in Mitsuba."""
    light = load_plugin({"type": "point", "position": POSITION.tolist()})
    assert isinstance(light, PointLight) and light.delta and not light.environment
    assert np.array_equal(light.position, POSITION)
    assert np.array_equal(light.intensity.constant, [1, 1, 1])
    moved = load_plugin({"type": "point", "to_world": translate(POSITION)})
    assert np.array_equal(moved.position, POSITION)
    with pytest.raises(SceneError, match="either 'position' or 'to_world'"):
        load_plugin({"type": "point", "position": [0, 0, 0], "to_world": translate(POSITION)})


@pytest.mark.parametrize("placement", [{"position": POSITION.tolist()},
                                       {"to_world": translate(POSITION)}])
def test02_irradiance_and_mitsuba(mi, placement):
    """Seen from random points: the direction and distance to the light, pdf 1 (a delta
    sample), weight I / d²; all as Mitsuba's ``point`` samples them. No ray finds the
    light: its density and radiance are 0 everywhere."""
    ours, theirs = load_both(mi, {"light": point(**placement),
                                  "ball": {"type": "sphere", "radius": 0.2}})
    ref_p = random_directions(3000, 1) * np.random.default_rng(2).uniform(0.3, 3, (3000, 1))
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    to_light = POSITION - ref_p
    dist = np.linalg.norm(to_light, axis=1)
    # float32 differences and norms of O(1) values: a few ulp, 1e-6 relative is ~10.
    assert np.allclose(numpy3(ds.p), POSITION, rtol=0, atol=1e-6)
    assert np.allclose(np.asarray(ds.dist), dist, rtol=1e-6)
    assert np.allclose(numpy3(ds.d), to_light / dist[:, None], rtol=0, atol=1e-6)
    assert np.all(np.asarray(ds.pdf) == 1) and np.all(np.asarray(ds.delta))
    assert np.allclose(numpy3(weight), np.outer(1 / dist ** 2, INTENSITY), rtol=1e-5)

    assert np.allclose(numpy3(ds.d), columns(ds_ref.d), rtol=0, atol=1e-6)
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    assert np.allclose(numpy3(weight), columns(weight_ref), rtol=1e-5)
    assert np.all(np.asarray(ds_ref.pdf) == 1) and np.all(np.asarray(ds_ref.delta))

    # Rays towards the ball (the only thing a ray can find) see no point light.
    o = np.tile([0.0, 0.0, 2.0], (3000, 1))
    si, _ = intersect_both(mi, ours, theirs, o, unit(random_directions(3000, 3) * 0.2 - o))
    assert np.asarray(si.valid).any()
    assert np.all(np.asarray(ours.emitters.pdf_direction(interaction_at(o), si)) == 0)
    assert np.all(numpy3(ours.eval_emitter(si)) == 0)


def test03_textured_intensity_is_a_clear_error():
    """A point light has no surface to map a texture on: say so at load time."""
    with pytest.raises(SceneError, match="'intensity' must be uniform"):
        load_plugin({"type": "point", "intensity": {"type": "checkerboard"}})
