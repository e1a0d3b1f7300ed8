"""``sunsky``: radiance over the sphere, samples, weights, densities and light paths
against Mitsuba's emitter (turbidities, albedos, sun elevations, apertures, both sun
models, a rotation, dates and places), the sun's position from a date against
Mitsuba's, the density's χ² fit, the data tables, and errors."""
import warnings

import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate
from gptrace.errors import SceneError
from gptrace.lights import sunsky_model as model
from gptrace.lights.sunsky import SunskyEmitter
from gptrace.loader import load_dict, load_file, load_plugin

from ..adapters import (ALPHA, EmitterAdapter, array3, chi2_p_value, columns, emitter_samples_both, interaction_at,
                        intersect_both, load_both, mi_interaction, numpy3, random_directions,
                        uniform, unit)

ROTATION = (rotate([0, 1, 0], 30) @ rotate([1, 0, 0], -20)).matrix
RGB = {"type": "rgb", "value": [0.2, 0.5, 0.8]}
CASES = [
    {"sun_direction": [0.3, 0.5, 0.6], "turbidity": 3.7, "albedo": RGB},
    {"sun_direction": [0.3, 0.5, 0.1], "turbidity": 7.2, "complex_sun": True},
    {"sun_direction": [-0.2, 0.1, 0.9], "turbidity": 1.0, "albedo": 0.0,
     "sun_aperture": 3.0, "complex_sun": True, "to_world": ROTATION},
    {"hour": 10.5, "turbidity": 10.0, "albedo": 1.0, "sun_scale": 2.0, "sky_scale": 0.5},
    {"year": 2023, "month": 3, "day": 21, "hour": 17.25, "latitude": 48.85,
     "longitude": 2.35, "timezone": 1, "turbidity": 5.5, "complex_sun": True},
]
PLACES = [{}, {"hour": 10.5}, {"year": 1999, "month": 12, "day": 31, "hour": 12, "minute": 30,
                               "second": 15, "latitude": -33.9, "longitude": 18.4,
                               "timezone": 2},
          {"year": 2031, "month": 1, "day": 2, "hour": 13.75, "latitude": 64.1,
           "longitude": -21.9, "timezone": 0}]


def sunsky(**kw):
    return {"type": "sunsky", **kw}


def world_sun(em: SunskyEmitter) -> np.ndarray:
    return em.to_world.astype(np.float64) @ em.sun_dir


def towards_sun(em: SunskyEmitter, n: int, spread: float, seed: int) -> np.ndarray:
    """n directions scattered about the sun by ``spread`` times its half-aperture."""
    jitter = np.random.default_rng(seed).normal(size=(n, 3)) * em.half_aperture * spread
    return unit(world_sun(em) + jitter)


def off_limb(em: SunskyEmitter, d: np.ndarray) -> np.ndarray:
    """Directions not within 2% of the sun's rim: there a float32 ulp of the sun's
    direction (Mitsuba and gptrace differ by 1e-7) moves a direction in or out of the
    disk, and the limb darkening √(1 − sin²γ / sin²α) has an unbounded slope."""
    gamma = np.arccos(np.clip(d @ world_sun(em), -1, 1))
    return np.abs(gamma / em.half_aperture - 1) > 0.02


def test01_create():
    """An environment with Mitsuba's defaults: turbidity 3, albedo 0.3, scales 1, the
    real sun's aperture, the uniform disk, Tokyo at 15:00 on 10 July 2010."""
    em = load_plugin(sunsky(), "emitter")
    assert isinstance(em, SunskyEmitter) and em.environment and not em.delta
    assert (em.turbidity, em.sun_scale, em.sky_scale, em.complex_sun) == (3.0, 1.0, 1.0, False)
    assert np.allclose(em.albedo.constant, 0.3)
    assert em.half_aperture == pytest.approx(np.radians(0.5358 / 2), rel=1e-7)
    tokyo = model.sun_coordinates(2010, 7, 10, 15, 0, 0, 35.6894, 139.6917, 9)
    assert np.allclose(em.sun_dir, model.sun_direction_of(*tokyo), rtol=0, atol=1e-6)


def test02_tables_are_mitsubas_rgb_data():
    """The shipped tables have the shapes of Mitsuba's RGB datasets, in float32; the
    uniform sun's irradiance table is the limb-darkened sun's radiance integrated over
    its disk, to 0.5% at sun elevations 20°, 47° and 80° and turbidities 2 and 6
    (measured 0.1%: the two tables were fitted apart)."""
    t = model.tables()
    assert t["sky_params"].shape == (10, 2, 6, 3, 9) and t["sky_rad"].shape == (10, 2, 6, 3)
    assert t["sun_rad"].shape == (10, 45, 3, 4, 6)
    assert t["sampling_weights"].shape == (30, 10, 5)
    assert t["sun_irradiance_rgb"].shape == (10, 30, 3)
    assert all(v.dtype == np.float32 for v in t.values())
    assert np.all(t["sun_luminance"] >= 0) and np.all(t["sky_luminance"] > 0)
    alpha = model.SUN_HALF_APERTURE
    ng, na = 200, 32   # midpoint rule over γ ∈ [0, α] and the azimuth about the sun
    g, a = np.meshgrid((np.arange(ng) + 0.5) / ng * alpha, (np.arange(na) + 0.5) / na * 2 * np.pi,
                       indexing="ij")
    for turbidity in (2.0, 6.0):
        table = model.load_table(model.sun_table(turbidity))
        for node in (6, 15, 26):
            eta = np.radians(2.0 + 3.0 * node)
            sun = np.array([np.cos(eta), 0.0, np.sin(eta)])
            x = unit(np.cross([0.0, 0.0, 1.0], sun))
            y = np.cross(sun, x)
            d = (np.cos(g)[..., None] * sun + np.sin(g)[..., None]
                 * (np.cos(a)[..., None] * x + np.sin(a)[..., None] * y)).reshape(-1, 3)
            f32 = lambda v: Float(np.ascontiguousarray(v, np.float32))  # noqa: E731
            L = numpy3(model.eval_sun_complex(table, f32(d[:, 2]), f32(g.ravel()),
                                              np.sin(alpha), True))
            E = (L * (np.sin(g) * (alpha / ng) * (2 * np.pi / na)).reshape(-1, 1)).sum(axis=0)
            E_table = t["sun_irradiance_rgb"][int(turbidity) - 1, node]
            assert np.allclose(E, E_table, rtol=5e-3), (turbidity, node, E, E_table)


@pytest.mark.parametrize("case", range(len(CASES)))
def test03_radiance_matches_mitsuba(mi, case):
    """The radiance of 2·10^4 random directions and 6000 about the sun is Mitsuba's, to
    2e-5 relative (measured: at most 4.2e-6; 6e-5 on the sun's rim, which is left out:
    see off_limb); directions below the horizon are black in both."""
    ours, theirs = load_both(mi, {"env": sunsky(**CASES[case])})
    em = ours.emitters.emitters[0]
    d = np.concatenate([random_directions(20_000, case), towards_sun(em, 6000, 1.3, case)])
    si, si_ref = intersect_both(mi, ours, theirs, np.zeros_like(d), d)
    Le, Le_ref = numpy3(ours.eval_emitter(si)), columns(theirs.environment().eval(si_ref))
    keep = off_limb(em, d)
    floor = 1e-6 * np.abs(Le_ref).max()
    err = np.abs(Le - Le_ref)[keep] / np.maximum(np.abs(Le_ref[keep]), floor)
    assert err.max() < 2e-5, f"{err.max():.3g}"
    below = (em.to_local.astype(np.float64) @ d.T)[2] < -1e-6
    assert np.all(Le[below] == 0) and np.all(Le_ref[below] == 0)
    inside = keep & (d @ world_sun(em) > np.cos(em.half_aperture))
    assert inside.sum() > 1000 and np.all(Le[inside].max(axis=1) > 50 * np.median(Le.max(axis=1)))


@pytest.mark.parametrize("case", range(len(CASES)))
def test04_samples_and_densities_match_mitsuba(mi, case):
    """With the same u: Mitsuba's directions (to 3e-4; measured 7.7e-5, where near the
    zenith sin θ = √(1 − cos²θ) magnifies cos θ's last float32 bit), densities (2e-4;
    measured 5.0e-5), weights (5e-3 relative; measured 8.4e-4) and distances;
    gptrace's pdf_direction of Mitsuba's directions is Mitsuba's density (1e-5;
    measured 1.7e-6) off the sun's rim."""
    ours, theirs = load_both(mi, {"env": sunsky(**CASES[case])})
    em = ours.emitters.emitters[0]
    n = 20_000
    ref_p = np.random.default_rng(case).uniform(-1.5, 1.5, (n, 3))
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    d, d_ref = numpy3(ds.d), columns(ds_ref.d)
    pdf, pdf_ref = np.asarray(ds.pdf), np.asarray(ds_ref.pdf)
    valid = pdf_ref > 0
    assert valid.mean() > 0.95 and np.array_equal(pdf > 0, valid)
    assert np.abs(d - d_ref)[valid].max() < 3e-4
    assert np.allclose(pdf, pdf_ref, rtol=2e-4, atol=0)
    w, w_ref = numpy3(weight), columns(weight_ref)
    floor = 1e-6 * np.abs(w_ref).max()
    assert np.max(np.abs(w - w_ref) / np.maximum(np.abs(w_ref), floor)) < 5e-3
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    keep = valid & off_limb(em, d_ref)
    pdf_ref2 = np.asarray(theirs.environment().pdf_direction(mi_interaction(mi, ref_p), ds_ref))
    si, _ = intersect_both(mi, ours, theirs, ref_p, d_ref)
    pdf2 = np.asarray(ours.emitters.pdf_direction(interaction_at(ref_p), si))
    assert np.allclose(pdf2[keep], pdf_ref2[keep], rtol=1e-5, atol=0)


@pytest.mark.parametrize("case", [0, 2])
def test05_light_paths_match_mitsuba(mi, case):
    """sample_ray with the same u: Mitsuba's origins and directions (to 2e-4; measured
    5e-5, as test04's directions) and weights (1e-3 relative; measured 1e-5)."""
    ours, theirs = load_both(mi, {"env": sunsky(**CASES[case]),
                                  "ball": {"type": "sphere", "center": [1, 0, 0], "radius": 0.5}})
    n = 10_000
    u1, u_pos = uniform(n, 5)
    _, u_dir = uniform(n, 6)
    ray, weight = ours.emitters.sample_ray(u1 * 0, u_pos, u_dir)
    p2 = lambda u: mi.Point2f(np.asarray(u.x), np.asarray(u.y))  # noqa: E731
    ray_ref, weight_ref = theirs.emitters()[0].sample_ray(0.0, 0.5, p2(u_pos), p2(u_dir))
    assert np.abs(numpy3(ray.o) - columns(ray_ref.o)).max() < 2e-4
    assert np.abs(numpy3(ray.d) - columns(ray_ref.d)).max() < 2e-4
    w, w_ref = numpy3(weight), columns(weight_ref)
    floor = 1e-6 * np.abs(w_ref).max()
    assert np.max(np.abs(w - w_ref) / np.maximum(np.abs(w_ref), floor)) < 1e-3


@pytest.mark.parametrize("place", range(len(PLACES)))
def test06_sun_position_matches_mitsuba(mi, place):
    """The sun's direction from a date, time and place is Mitsuba's to 1e-6 (measured
    1.2e-7: the same float32 steps, Julian day included). Mitsuba's is read off the
    centre of its sun cone: the sample u = (w + (1 − w)/2, 1/2)."""
    kw = PLACES[place]
    em = load_plugin(sunsky(**kw), "emitter")
    theirs = mi.load_dict(sunsky(**kw))
    u = em.sky_w + 0.5 * (1 - em.sky_w)
    ds, _ = theirs.sample_direction(mi_interaction(mi, np.zeros((1, 3))), mi.Point2f(u, 0.5))
    assert np.abs(em.sun_dir - columns(ds.d)[0]).max() < 1e-6


@pytest.mark.parametrize("kw", [
    {"sun_direction": [0.5, -0.3, 0.6], "sun_aperture": 60.0, "complex_sun": True,
     "turbidity": 2.5},
    {"sun_direction": [0.5, -0.3, 0.12], "sun_scale": 0.0, "turbidity": 8.0,
     "to_world": ROTATION},
])
def test07_sampling_chi2(kw):
    """The sampled directions follow pdf_direction (χ², 2·10^5 samples): the sun's cone
    widened to 60° so that the grid resolves it, and the sky's mixture alone under a low
    sun; the same samples fail against the uniform hemisphere."""
    scene = load_dict({"type": "scene", "env": sunsky(**kw)})
    em = scene.emitters.emitters[0]
    adapter = EmitterAdapter(scene, [0, 0, 0], toward=world_sun(em))
    assert adapter.chi2(res=(32, 16)) > ALPHA
    d = adapter.sample(200_000)[2]
    up = em.to_world.astype(np.float64)[:, 2]
    hemisphere = lambda w: Float(np.where(numpy3(w) @ up >= 0, 1 / (2 * np.pi), 0.0))  # noqa: E731
    assert chi2_p_value(d, hemisphere, (32, 16), adapter.frame) < 1e-6


def test08_below_the_horizon_warns_and_is_black():
    """At 3:00 in Tokyo the sun is below the horizon: Mitsuba warns and its emitter is
    black; so is gptrace's, which warns naming the element and the elevation."""
    with pytest.warns(UserWarning, match=r"'env'.*below the horizon \(elevation -16"):
        scene = load_dict({"type": "scene", "env": sunsky(hour=3.0)})
    em = scene.emitters.emitters[0]
    n = 1000
    ds, weight = em.sample_direction(interaction_at(np.zeros((n, 3))), uniform(n, 1)[1])
    assert np.all(numpy3(weight) == 0) and np.all(np.asarray(ds.pdf) == 0)
    d = random_directions(n, 4)
    si = scene.ray_intersect(Ray(array3(np.zeros_like(d)), array3(d), dr.full(Float, dr.inf, n)))
    assert np.all(numpy3(scene.eval_emitter(si)) == 0)


BAD = [
    ('<float name="turbidity" value="11"/>', r"'turbidity' must lie in \[1, 10\] \(got 11\)"),
    ('<float name="turbidity" value="0.5"/>', r"'turbidity' must lie in \[1, 10\] \(got 0.5\)"),
    ('<rgb name="albedo" value="0.2, 1.5, 0.3"/>',
     r"'albedo' .*must lie in \[0, 1\] \(got \[0.2, 1.5, 0.3\]\)"),
    ('<float name="sun_scale" value="-1"/>', r"'sun_scale' must be non-negative \(got -1\)"),
    ('<float name="sky_scale" value="-2"/>', r"'sky_scale' must be non-negative \(got -2\)"),
    ('<float name="sun_aperture" value="0"/>', r"'sun_aperture' must lie in \]0, 180\[ .*got 0\)"),
    ('<float name="sun_aperture" value="200"/>', r"'sun_aperture' .*got 200\)"),
    ('<vector name="sun_direction" x="0" y="0" z="1"/><float name="hour" value="9"/>',
     r"either 'sun_direction' or the time and place \(hour\)"),
    ('<vector name="sun_direction" x="0" y="0" z="0"/>', r"'sun_direction' must not be zero"),
    ('<transform name="to_world"><scale value="2"/></transform>', r"'to_world' must be a rotation"),
    ('<texture type="checkerboard" name="albedo"/>', r"'albedo' cannot be spatially varying"),
]


@pytest.mark.parametrize("case", range(len(BAD)))
def test09_errors_name_file_element_and_value(tmp_path, case):
    """Mitsuba's errors (turbidity outside [1, 10], albedo outside [0, 1], negative
    scales, an aperture outside ]0°, 180°[, a sun direction with a time, a textured
    albedo) and gptrace's (a zero sun direction, a scaling to_world), each naming the
    file, the element and the value."""
    body, message = BAD[case]
    path = tmp_path / "sky.xml"
    path.write_text(f'<scene version="3.0.0"><emitter type="sunsky" id="sky">{body}'
                    '</emitter></scene>')
    with pytest.raises(SceneError, match=message) as info, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        load_file(path)
    assert "sky.xml" in str(info.value) and "sunsky" in str(info.value)
