"""``spot``: placement, the cone and its linear falloff, the projected texture, per-lane
parameters, and Mitsuba's samples."""
import math

import numpy as np
import pytest

from gptrace.core.transform import look_at, scale
from gptrace.errors import SceneError
from gptrace.lights.spot import SpotLight
from gptrace.loader import load_dict, load_plugin

from ..adapters import (columns, emitter_samples_both, frame_towards, interaction_at,
                        intersect_both, load_both, mi_interaction, numpy3, random_directions,
                        uniform, unit)

ORIGIN, TARGET, UP = np.array([0.3, 1.5, -0.2]), np.array([0.0, 0.0, 0.1]), [0.0, 0.0, 1.0]
INTENSITY = [2.0, 3.0, 4.0]
BALL = {"type": "sphere", "center": [0.0, 0.0, 0.1], "radius": 0.2}
CHECKER = {"type": "checkerboard", "color0": {"type": "rgb", "value": [1.0, 0.8, 0.5]},
           "color1": {"type": "rgb", "value": [0.1, 0.2, 0.4]}}
#: (cutoff_angle, beam_width) in degrees; None: the default. Equal angles and a beam
#: wider than the cutoff both give a hard edge; a cutoff past 90 degrees lights a
#: cone wider than a hemisphere.
CONES = [(None, None), (35.0, 10.0), (30.0, 30.0), (20.0, 30.0), (120.0, 60.0)]


def spot(cutoff=None, beam=None, **params):
    d = {"type": "spot", "intensity": {"type": "rgb", "value": INTENSITY},
         "to_world": look_at(ORIGIN, TARGET, UP), **params}
    if cutoff is not None:
        d["cutoff_angle"] = cutoff
    if beam is not None:
        d["beam_width"] = beam
    return d


def load_pair(mi, light: dict, to_uv=None):
    """Both renderers' scenes of ``light`` and the ball; ``to_uv``: its texture's."""
    if to_uv is not None:
        light["texture"]["to_uv"] = to_uv
    return load_both(mi, {"light": light, "ball": BALL})


def reference_points(n: int, seed: int, spread: float = 1.0) -> np.ndarray:
    """Points around the light, at distances 0.2 to 3, more of them along its axis."""
    rng = np.random.default_rng(seed)
    axis = unit(TARGET - ORIGIN)
    d = unit(random_directions(n, seed) + spread * axis)
    return ORIGIN + d * rng.uniform(0.2, 3.0, (n, 1))


def assert_weights_match(ds, weight, weight_ref, peak: float = max(INTENSITY),
                         flips: float = 5e-4):
    """gptrace's weights are Mitsuba's, compared as ``w d²`` (the intensity towards
    the point, ``I falloff T``): to 2e-5 of the peak intensity. The ramp's angle comes
    from acos of a float32 cosine, ~5e-7 rad off near the cutoff, times a slope of at
    most 1/5 degrees: the largest difference seen is 6e-6. A fraction ``flips`` of the
    points, within float32 rounding of an edge (of the cone, or of a checker), may fall
    on either side in each renderer."""
    d2 = np.asarray(ds.dist, np.float64)[:, None] ** 2
    a, b = numpy3(weight) * d2, columns(weight_ref) * d2
    close = np.all(np.abs(a - b) <= 2e-5 * peak, axis=1)
    assert np.mean(~close) <= flips, (f"{np.mean(~close):.3%} of the weights differ, e.g. "
                                      f"{a[~close][0]} vs Mitsuba's {b[~close][0]}")


def test01_create():
    """Mitsuba's defaults: cutoff 20 degrees, beam width 3/4 of it, intensity 1, no
    texture; placed by to_world. Intensity must be uniform and a texture must vary."""
    light = load_plugin({"type": "spot"})
    assert isinstance(light, SpotLight) and light.delta and not light.environment
    assert np.array_equal(light.intensity.constant, [1, 1, 1])
    assert np.array_equal(light.texture.constant, [1, 1, 1])
    assert light.cutoff == np.float32(math.radians(20))
    assert light.cos_cutoff == np.float32(math.cos(math.radians(20)))
    assert light.cos_beam == np.float32(math.cos(math.radians(15)))
    assert np.array_equal(light.position, [0, 0, 0])
    moved = load_plugin(spot(cutoff=40))
    assert np.allclose(moved.position, ORIGIN)
    assert moved.cos_beam == np.float32(math.cos(math.radians(30)))
    # The local z row of the world-to-local map is the axis, towards the target.
    assert np.allclose(moved.local_z, unit(TARGET - ORIGIN), atol=1e-12)

    with pytest.raises(SceneError, match="'intensity' cannot be spatially varying"):
        load_plugin({"type": "spot", "intensity": CHECKER})
    with pytest.raises(SceneError, match="'texture' must be spatially varying"):
        load_plugin({"type": "spot", "texture": {"type": "rgb", "value": [1, 0, 0]}})
    with pytest.raises(SceneError, match="unsupported parameter.*'position'"):
        load_plugin({"type": "spot", "position": [0, 0, 0]})  # Mitsuba's spot has none


def falloff64(theta, cutoff_deg, beam_deg):
    """Mitsuba's falloff profile in float64, angles in radians."""
    cutoff, beam = math.radians(cutoff_deg), math.radians(beam_deg)
    ramp = (cutoff - theta) / (cutoff - beam) if cutoff != beam else np.ones_like(theta)
    inside = np.where(np.cos(theta) >= np.cos(beam), 1.0, ramp)
    return np.where(np.cos(theta) > np.cos(cutoff), inside, 0.0)


@pytest.mark.parametrize("cutoff,beam", CONES)
def test02_falloff_closed_form(cutoff, beam):
    """Towards points at known angles θ from the axis (random azimuths and distances):
    the weight is I falloff(θ) / d², the falloff linear in θ between beam width and
    cutoff; the sample is a delta sample (pdf 1) towards the light."""
    cutoff_deg = 20.0 if cutoff is None else cutoff
    beam_deg = cutoff_deg * 0.75 if beam is None else beam
    n = 20_000
    rng = np.random.default_rng(4)
    theta = rng.uniform(0, min(math.radians(cutoff_deg) * 1.3, math.pi), n)
    phi = rng.uniform(0, 2 * math.pi, n)
    local = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                      np.cos(theta)], axis=1)
    frame = frame_towards(TARGET - ORIGIN)  # rows: any frame about the axis
    dist = rng.uniform(0.3, 3.0, n)
    ref_p = ORIGIN + (local @ frame) * dist[:, None]
    scene = load_dict({"type": "scene", "light": spot(cutoff, beam), "ball": BALL})
    ds, weight = scene.emitters.sample_direction(interaction_at(ref_p), uniform(n, 1)[1])
    assert np.all(np.asarray(ds.pdf) == 1) and np.all(np.asarray(ds.delta))
    assert np.allclose(numpy3(ds.d), unit(ORIGIN - ref_p), rtol=0, atol=1e-6)
    got = numpy3(weight) * (dist ** 2)[:, None] / INTENSITY
    want = falloff64(theta, cutoff_deg, beam_deg)
    # Away from the two edges (where float32 angles may fall either side), the profile
    # agrees to 1e-5: acos in float32 errs by ~1e-7 rad, over a ramp >= 10 degrees.
    edges = np.radians([cutoff_deg, beam_deg])
    clear = np.min(np.abs(theta[:, None] - edges[None, :]), axis=1) > 1e-4
    assert clear.mean() > 0.99
    assert np.allclose(got[clear], want[clear, None], rtol=1e-5, atol=1e-5)
    assert 0 < np.mean(want == 0) < 1  # both lit and unlit points were tested


@pytest.mark.parametrize("cutoff,beam", CONES)
def test03_samples_match_mitsuba(mi, cutoff, beam):
    """From random points around the light, the same direction, distance, delta sample
    and weight as Mitsuba's ``spot``. No ray ever finds the light."""
    ours, theirs = load_pair(mi, spot(cutoff, beam))
    ref_p = reference_points(20_000, 5, spread=0.5)
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    lit = np.any(numpy3(weight) > 0, axis=1)
    assert 0.05 < lit.mean() < 0.95
    # Unit vectors and distances of O(1) in float32: a few ulp.
    assert np.allclose(numpy3(ds.d), columns(ds_ref.d), rtol=0, atol=1e-6)
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    assert np.all(np.asarray(ds_ref.pdf) == 1) and np.all(np.asarray(ds_ref.delta))
    assert np.all(np.asarray(ds.pdf) == 1) and np.all(np.asarray(ds.delta))
    assert_weights_match(ds, weight, weight_ref)

    o = np.tile(ORIGIN + [0.0, 0.0, 0.5], (2000, 1))
    si, _ = intersect_both(mi, ours, theirs, o, unit(ORIGIN - o + random_directions(2000)
                                                     * 0.3))
    assert np.all(np.asarray(ours.emitters.pdf_direction(interaction_at(o), si)) == 0)
    assert np.all(numpy3(ours.eval_emitter(si)) == 0)


def test04_projected_texture_matches_mitsuba(mi):
    """A checkerboard projected through the cone: the intensity seen from each point is
    the texture at ½ + ½ (x, y) / (z tan(cutoff)) of its local direction, as Mitsuba
    looks it up; both colours appear."""
    to_uv = scale([6.0, 6.0, 1.0]).matrix
    ours, theirs = load_pair(mi, spot(35.0, 10.0, texture=dict(CHECKER)), to_uv)
    ref_p = reference_points(20_000, 6, spread=2.0)
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    w = numpy3(weight)
    lit = np.any(w > 0, axis=1)
    tint = w[lit] / INTENSITY
    colours = np.round(tint / tint[:, :1], 4)  # the texture's channel ratios, falloff-free
    assert {tuple(c) for c in colours} == {(1.0, 0.8, 0.5), (1.0, 2.0, 4.0)}
    assert_weights_match(ds, weight, weight_ref, flips=1e-3)


def test05_two_spots_gathered_per_lane(mi):
    """Two spots of different cones and intensities in one scene share a kernel whose
    parameters are gathered per lane; with the same u each lane picks the same light as
    Mitsuba does (pmf 1/2) and gets its weight."""
    a = spot(35.0, 10.0)
    b = {"type": "spot", "intensity": 5.0, "cutoff_angle": 50.0,
         "to_world": look_at([-0.5, 1.0, 0.4], [0.2, 0.0, 0.0], [0, 1, 0])}
    ours, theirs = load_both(mi, {"a_light": a, "b_light": b, "ball": BALL})
    assert len(ours.emitters.table.groups) == 1 and ours.emitters.count == 2
    ref_p = reference_points(20_000, 7, spread=0.5)
    _, u = uniform(len(ref_p), 8)
    ds, weight = ours.emitters.sample_direction(interaction_at(ref_p), u)
    ds_ref, weight_ref = theirs.sample_emitter_direction(
        mi_interaction(mi, ref_p), mi.Point2f(np.asarray(u.x), np.asarray(u.y)), False)
    assert np.all(np.asarray(ds.pdf) == 0.5) and np.all(np.asarray(ds_ref.pdf) == 0.5)
    assert np.allclose(numpy3(ds.p), columns(ds_ref.p), rtol=0, atol=1e-6)
    w = numpy3(weight)
    lit = np.any(w > 0, axis=1)
    assert np.any(lit & (w[:, 0] != w[:, 2])) and np.any(lit & (w[:, 0] == w[:, 2]))  # a, b
    assert_weights_match(ds, weight, weight_ref, peak=5.0 / 0.5)  # I / pmf
