"""``constant``: the radiance of escaping rays, the uniform density 1 / 4π, its sampling
(χ²), and Mitsuba's samples."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.lights.constant import ConstantLight
from gptrace.loader import load_dict, load_plugin

from ..adapters import (ALPHA, EmitterAdapter, columns, emitter_samples_both, interaction_at,
                        intersect_both, load_both, numpy3, random_directions)

L = [0.5, 1.0, 1.5]
ENV = {"type": "constant", "radiance": {"type": "rgb", "value": L}}
BALL = {"type": "sphere", "center": [1.0, 0.0, 0.0], "radius": 0.5}


def test01_create():
    """An environment; the default radiance is 1, as in Mitsuba."""
    env = load_plugin({"type": "constant"})
    assert isinstance(env, ConstantLight) and env.environment and not env.delta
    assert np.array_equal(env.radiance.constant, [1, 1, 1])


def test02_eval_and_pdf(mi):
    """Escaping rays see L with density 1 / 4π; rays that hit the ball see neither; the
    radiance is Mitsuba's."""
    ours, theirs = load_both(mi, {"env": ENV, "ball": BALL})
    o = np.tile([1.0, 0.0, 1.2], (4000, 1))
    d = random_directions(4000, 1)
    si, si_ref = intersect_both(mi, ours, theirs, o, d)
    hit = np.asarray(si.valid)
    assert 0 < hit.mean() < 0.5 and np.array_equal(hit, np.asarray(si_ref.is_valid()))
    Le = numpy3(ours.eval_emitter(si))
    # Exact: a constant, or 0.
    assert np.array_equal(Le, np.where(hit[:, None], 0.0, np.float32(L)))
    Le_ref = np.broadcast_to(columns(theirs.environment().eval(si_ref)), Le.shape)
    assert np.allclose(Le[~hit], Le_ref[~hit], rtol=1e-7)
    pdf = np.asarray(ours.emitters.pdf_direction(interaction_at(o), si))
    assert np.all(pdf[hit] == 0)
    assert np.allclose(pdf[~hit], 1 / (4 * np.pi), rtol=1e-7)  # one float32 constant


def test03_sampling_chi2():
    """Sampled directions are uniform over the sphere (in a scene with nothing to hide
    the environment, so that every direction escapes)."""
    scene = load_dict({"type": "scene", "env": ENV})
    assert EmitterAdapter(scene, [0.3, -0.2, 0.1]).chi2() > ALPHA


def test04_samples_match_mitsuba(mi):
    """With the same u: Mitsuba's direction, density 1 / 4π and weight 4π L; the point
    beyond the scene's bounding sphere (grown to hold the reference point), as Mitsuba
    places it."""
    ours, theirs = load_both(mi, {"env": ENV, "ball": BALL})
    rng = np.random.default_rng(5)
    ref_p = [1.0, 0.0, 0.0] + random_directions(3000, 4) * rng.uniform(0, 4, (3000, 1))
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    # The same float32 warp on both sides: a few ulp of unit vectors.
    assert np.allclose(numpy3(ds.d), columns(ds_ref.d), rtol=0, atol=1e-6)
    assert np.allclose(np.asarray(ds.pdf), 1 / (4 * np.pi), rtol=1e-7)
    assert np.allclose(np.asarray(ds_ref.pdf), 1 / (4 * np.pi), rtol=1e-6)
    assert np.allclose(numpy3(weight), columns(weight_ref), rtol=1e-6)
    assert np.allclose(numpy3(weight), np.multiply(L, 4 * np.pi), rtol=1e-6)
    # Mitsuba pads its bounding radius by a relative 1 + 9e-5 (its RayEpsilon).
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=2e-4)
    assert not np.any(np.asarray(ds.delta))


def test05_textured_radiance_is_a_clear_error():
    """A textured environment is an envmap, not a constant one."""
    with pytest.raises(SceneError, match="'radiance' must be uniform"):
        load_plugin({"type": "constant", "radiance": {"type": "checkerboard"}})
