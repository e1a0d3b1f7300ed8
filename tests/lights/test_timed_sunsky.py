"""``timed_sunsky``: radiance over the sphere at random times, samples, weights,
densities and light paths against Mitsuba's emitter (periods, windows, shutters, both sun
models, a rotation), the sun at a time against ``sunsky``'s at that date and hour, the
density's χ² fit at fixed times, and errors."""
import numpy as np
import pytest

from gptrace.backend import Bool, Float, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.transform import rotate
from gptrace.errors import SceneError
from gptrace.lights.timed_sunsky import TimedSunskyEmitter
from gptrace.loader import load_dict, load_file, load_plugin

from ..adapters import (ALPHA, EmitterAdapter, array3, chi2_p_value, columns, interaction_at,
                        load_both, mi_interaction, numpy3, random_directions, uniform)

ROTATION = (rotate([0, 1, 0], 30) @ rotate([1, 0, 0], -20)).matrix
CASES = [
    {},
    {"turbidity": 6.5, "complex_sun": True, "sun_aperture": 3.0, "sun_scale": 2.0,
     "to_world": ROTATION},
    {"start_year": 2023, "start_month": 6, "start_day": 10, "end_year": 2023,
     "end_month": 7, "latitude": 48.85, "longitude": 2.35, "timezone": 1,
     "window_start_time": 5, "window_end_time": 21, "shutter_open": 0.5,
     "shutter_close": 2.5, "albedo": {"type": "rgb", "value": [0.2, 0.5, 0.8]},
     "sky_scale": 0.5},
    {"start_year": 2024, "start_month": 2, "start_day": 27, "end_month": 3, "end_day": 4,
     "end_year": 2024, "latitude": -33.9, "longitude": 18.4, "timezone": 2,
     "turbidity": 1.5, "sun_scale": 0.0},
]


def timed(**kw):
    return {"type": "timed_sunsky", **kw}


def times(kw: dict, n: int, seed: int) -> np.ndarray:
    """n random times within the emitter's shutter."""
    lo, hi = kw.get("shutter_open", 0.0), kw.get("shutter_close", 1.0)
    return np.random.default_rng(seed).uniform(lo, hi, n).astype(np.float32)


def miss_interactions(mi, d: np.ndarray, t: np.ndarray):
    """gptrace's and Mitsuba's interactions of rays along d (N, 3) that escaped at the
    times t."""
    n = len(d)
    si = dr.zeros(SurfaceInteraction, n)
    si.wi, si.valid, si.time = array3(-d), dr.zeros(Bool, n), Float(t)
    ref = dr.zeros(mi.SurfaceInteraction3f, n)
    ref.wi, ref.time = mi.Vector3f(*np.float32(-d).T), mi.Float(t)
    return si, ref


def relative(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    floor = 1e-6 * max(np.abs(b).max(), 1e-30)
    return np.abs(a - b) / np.maximum(np.abs(b), floor)


def test01_create():
    """An environment with Mitsuba's defaults: 2025-01-01 to 2026-01-01 (365 days),
    7:00 to 19:00, the shutter from 0 to 1, Tokyo, and sunsky's sky parameters."""
    em = load_plugin(timed(), "emitter")
    assert isinstance(em, TimedSunskyEmitter) and em.environment and em.timed
    assert (em.start, em.window, em.days) == ([2025, 1, 1], [7.0, 19.0], 365)
    assert (em.shutter_open, em.inv_shutter) == (0.0, 1.0)
    assert (em.turbidity, em.sun_scale, em.sky_scale, em.complex_sun) == (3.0, 1.0, 1.0, False)
    assert em.location == [35.6894, 139.6917, 9.0]
    assert load_plugin(timed(end_year=2025, end_month=1, end_day=1), "emitter").days == 1


@pytest.mark.parametrize("day, fraction, date", [(0, 0.25, (2025, 1, 1)),
                                                  (40, 0.5, (2025, 2, 10)),
                                                  (364, 0.375, (2025, 12, 31))])
def test02_the_time_is_a_day_and_an_hour(day, fraction, date):
    """The time (day + f) / 365 is day ``day`` after the start (past January's end into
    February's days) at the hour 7 + 12 f: the sun is sunsky's at that date and hour,
    to 2e-6 (float32: the times' rounding moves the hour by a second or so)."""
    em = load_plugin(timed(), "emitter")
    theta, phi = em.sun_angles(Float(np.float32((day + fraction) / 365)))
    year, month, dom = date
    fixed = load_plugin({"type": "sunsky", "year": year, "month": month, "day": dom,
                         "hour": 7 + 12 * fraction}, "emitter")
    assert abs(float(theta[0]) - fixed.sun_theta) < 2e-6
    assert abs(float(phi[0]) - fixed.sun_phi) < 2e-6


@pytest.mark.parametrize("case", range(len(CASES)))
def test03_radiance_matches_mitsuba(mi, case):
    """The radiance of 2·10^4 random directions, each at a random time of the shutter,
    is Mitsuba's to 2e-5 relative (measured: at most 4.5e-6), the night's lanes black
    in both."""
    kw = CASES[case]
    ours, theirs = load_both(mi, {"env": timed(**kw)})
    d, t = random_directions(20_000, case), times(kw, 20_000, case)
    si, si_ref = miss_interactions(mi, d, t)
    Le = numpy3(ours.emitters.emitters[0].eval(si))
    Le_ref = columns(theirs.emitters()[0].eval(si_ref))
    assert relative(Le, Le_ref).max() < 2e-5
    dark = np.all(Le_ref == 0, axis=1)
    assert np.array_equal(np.all(Le == 0, axis=1), dark) and 0.3 < dark.mean() < 0.9


@pytest.mark.parametrize("case", range(len(CASES)))
def test04_samples_and_densities_match_mitsuba(mi, case):
    """With the same u and time: Mitsuba's directions (to 1e-4; measured 3.2e-5),
    densities (5e-5; measured 7.7e-6), weights (5e-3 relative; measured 1.2e-3, on the
    limb-darkened sun's rim) and distances; pdf_direction of random directions is
    Mitsuba's (1e-5; measured 1.9e-6), and both are 0 at night."""
    kw = CASES[case]
    ours, theirs = load_both(mi, {"env": timed(**kw)})
    em, em_ref = ours.emitters.emitters[0], theirs.emitters()[0]
    n = 20_000
    ref_p = np.random.default_rng(case).uniform(-1.5, 1.5, (n, 3))
    t = times(kw, n, case + 10)
    it, it_ref = interaction_at(ref_p), mi_interaction(mi, ref_p)
    it.time, it_ref.time = Float(t), mi.Float(t)
    _, u = uniform(n, 3)
    ds, weight = em.sample_direction(it, u)
    ds_ref, weight_ref = em_ref.sample_direction(it_ref, mi.Point2f(np.asarray(u.x),
                                                                    np.asarray(u.y)))
    pdf, pdf_ref = np.asarray(ds.pdf), np.asarray(ds_ref.pdf)
    valid = pdf_ref > 0
    assert valid.mean() > 0.3 and np.array_equal(pdf > 0, valid)
    assert np.abs(numpy3(ds.d) - columns(ds_ref.d))[valid].max() < 1e-4
    assert np.allclose(pdf, pdf_ref, rtol=5e-5, atol=0)
    assert relative(numpy3(weight), columns(weight_ref)).max() < 5e-3
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    d = random_directions(n, case + 20)
    si, _ = miss_interactions(mi, d, t)
    probe = dr.zeros(mi.DirectionSample3f, n)
    probe.d, probe.time = mi.Vector3f(*np.float32(d).T), mi.Float(t)
    p, p_ref = np.asarray(em.pdf_direction(it, si)), np.asarray(em_ref.pdf_direction(it_ref, probe))
    assert np.array_equal(p > 0, p_ref > 0)
    assert np.allclose(p, p_ref, rtol=1e-5, atol=0)


@pytest.mark.parametrize("case", [1, 2])
def test05_light_paths_match_mitsuba(mi, case):
    """sample_ray with the same u at random times (through the emitter table, which
    passes the time on): Mitsuba's origins and directions (to 2e-4) and weights (5e-3
    relative; measured 1.2e-3)."""
    kw = CASES[case]
    ours, theirs = load_both(mi, {"env": timed(**kw),
                                  "ball": {"type": "sphere", "center": [1, 0, 0], "radius": 0.5}})
    n = 10_000
    t = times(kw, n, case)
    u1, u_pos = uniform(n, 5)
    _, u_dir = uniform(n, 6)
    ray, weight = ours.emitters.sample_ray(u1 * 0, u_pos, u_dir, time=Float(t))
    p2 = lambda u: mi.Point2f(np.asarray(u.x), np.asarray(u.y))  # noqa: E731
    ray_ref, weight_ref = theirs.emitters()[0].sample_ray(mi.Float(t), 0.5, p2(u_pos),
                                                          p2(u_dir))
    w, w_ref = numpy3(weight), columns(weight_ref)
    lit = np.any(w_ref > 0, axis=1)
    assert 0.3 < lit.mean() < 1 and np.array_equal(np.any(w > 0, axis=1), lit)
    assert np.abs(numpy3(ray.o) - columns(ray_ref.o))[lit].max() < 2e-4
    assert np.abs(numpy3(ray.d) - columns(ray_ref.d))[lit].max() < 2e-4
    assert relative(w, w_ref).max() < 5e-3


#: The sun's cone as wide as cos α = 0.75, a bin edge of the χ² grid: the grid cannot
#: integrate a step across its cells to the 1% that the sun's 10^5 samples resolve.
WIDE_SUN = 2 * np.degrees(np.arccos(0.75))


@pytest.mark.parametrize("kw", [
    {"sun_aperture": WIDE_SUN, "complex_sun": True, "turbidity": 2.5, "start_month": 6,
     "end_year": 2025, "end_month": 6, "end_day": 2, "shutter_open": -5 / 12,
     "shutter_close": 7 / 12},
    {"turbidity": 8.0, "sun_scale": 0.0, "to_world": ROTATION, "shutter_open": -0.9,
     "shutter_close": 0.1},
])
def test06_sampling_chi2(kw):
    """At one time (the shutter moved so that time 0, the reference point's, falls on a
    day's noon or afternoon), the sampled directions follow pdf_direction (χ², 2·10^5
    samples): the sun's cone widened so that the grid resolves it and sampled 62% of
    the time, and the sky's mixture alone; the same samples fail against the density
    at time 0.125 (on the first's day, an hour and a half later)."""
    scene = load_dict({"type": "scene", "env": timed(**kw)})
    em = scene.emitters.emitters[0]
    sun = em.to_world.astype(np.float64) @ numpy3(em.sun_state(Float(0.0)).dir)[0]
    adapter = EmitterAdapter(scene, [0, 0, 0], toward=sun)
    assert adapter.chi2(res=(32, 16)) > ALPHA

    def later(w):
        si = adapter.trace(w)
        si.time = Float(0.125)
        return scene.emitters.pdf_direction(adapter.reference(dr.width(w)), si)
    d = adapter.sample(200_000)[2]
    assert chi2_p_value(d, later, (32, 16), adapter.frame) < 1e-6


BAD = [
    ('<float name="turbidity" value="11"/>', r"'turbidity' must lie in \[1, 10\] \(got 11\)"),
    ('<float name="sun_scale" value="-1"/>', r"'sun_scale' must be non-negative \(got -1\)"),
    ('<rgb name="albedo" value="0.2, 1.5, 0.3"/>', r"'albedo' .*must lie in \[0, 1\]"),
    ('<float name="sun_aperture" value="200"/>', r"'sun_aperture' .*got 200\)"),
    ('<float name="shutter_open" value="2"/>',
     r"'shutter_close' must not be less than 'shutter_open' \(got 2 to 1\)"),
    ('<float name="window_start_time" value="-1"/>',
     r"'window_start_time' must lie in \[0, 24\] hours \(got -1\)"),
    ('<float name="window_end_time" value="25"/>',
     r"'window_end_time' must lie in \[0, 24\] hours \(got 25\)"),
    ('<float name="window_start_time" value="20"/>',
     r"'window_start_time' must not be after 'window_end_time' \(got 20 and 19\)"),
    ('<integer name="end_year" value="2024"/>',
     r"start date 2025-1-1 is after the end date 2024-1-1"),
    ('<float name="hour" value="9"/>', r"hour"),
]


@pytest.mark.parametrize("case", range(len(BAD)))
def test07_errors_name_file_element_and_value(mi, tmp_path, case):
    """What Mitsuba refuses (a turbidity outside [1, 10], a negative scale, an albedo
    outside [0, 1], a bad aperture, a shutter that closes before it opens, window hours
    outside [0, 24] or reversed, a start after the end, sunsky's fixed-time parameters),
    each error naming the file, the element and the value."""
    body, message = BAD[case]
    xml = f'<scene version="3.0.0"><emitter type="timed_sunsky" id="sky">{body}</emitter></scene>'
    with pytest.raises(Exception):
        mi.load_string(xml)
    path = tmp_path / "sky.xml"
    path.write_text(xml)
    with pytest.raises(SceneError, match=message) as info:
        load_file(path)
    assert "sky.xml" in str(info.value) and "timed_sunsky" in str(info.value)


def test08_the_light_tracer_sees_the_sky_at_its_time():
    """The emitter table's points for a light tracer's camera (``sample_visible``) at
    random times are the emitter's own samples at those times, weighted by the squared
    distance: the time reaches the emitter, and the night's lanes are black."""
    scene = load_dict({"type": "scene", "env": timed()})
    em = scene.emitters.emitters[0]
    n = 4000
    t = times({}, n, 7)
    _, u = uniform(n, 8)
    p, _, weight, surface = scene.emitters.sample_visible(Float(np.zeros(n, np.float32)), u,
                                                          [0.0, 0.0, 0.0], time=Float(t))
    it = interaction_at(np.zeros((n, 3)))
    it.time = Float(t)
    ds, weight_ref = em.sample_direction(it, u)
    w = numpy3(weight)
    expected = numpy3(weight_ref) * np.asarray(ds.dist)[:, None] ** 2
    assert not np.any(np.asarray(surface)) and np.allclose(w, expected, rtol=1e-6)
    assert np.allclose(numpy3(p), numpy3(ds.p))
    assert 0.05 < np.mean(np.all(w == 0, axis=1)) < 0.5   # mornings and evenings of winter
