"""``envmap``: radiance, samples and densities against Mitsuba's emitter (with a rotation,
with MIS compensation, from EXR, RGBE and PNG files), its hierarchical warp against
Mitsuba's, the density's χ² fit and integral, orientation, and errors."""
import warnings

import numpy as np
import pytest
from PIL import Image as PILImage

from gptrace.backend import Array2f, Float, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.transform import rotate, scale
from gptrace.errors import SceneError
from gptrace.image_io import write_exr, write_rgbe
from gptrace.lights.envmap import EnvironmentMap, Hierarchical2D
from gptrace.loader import load_dict, load_plugin

from ..adapters import (ALPHA, EmitterAdapter, array3, chi2_p_value, columns, emitter_samples_both,
                        interaction_at, intersect_both, load_both, mi_interaction, numpy3,
                        random_directions, uniform)

RNG = np.random.default_rng(21)
ROTATION = (rotate([0, 1, 0], 30) @ rotate([1, 0, 0], -20)).matrix
BALL = {"type": "sphere", "center": [1.0, 0.0, 0.0], "radius": 0.5}


@pytest.fixture(scope="module")
def maps(tmp_path_factory):
    """Environment maps by name: a random float EXR with a bright spot, its RGBE copy,
    an 8-bit PNG, a grey EXR."""
    return make_maps(tmp_path_factory.mktemp("envmaps"))


def make_maps(d) -> dict:
    """Write the test maps into the folder ``d``; their paths by name (the pointwise
    error table of ``tests/pointwise.py`` reads the same maps)."""
    rgb = (RNG.uniform(0, 1, (9, 16, 3)) ** 2 * 2).astype(np.float32)
    rgb[3, 5] = [40.0, 30.0, 20.0]
    write_exr(d / "env.exr", {c: rgb[..., k] for k, c in enumerate("RGB")})
    write_rgbe(d / "env.hdr", rgb)
    PILImage.fromarray(RNG.integers(0, 256, (6, 10, 3), dtype=np.uint8)).save(d / "env.png")
    write_exr(d / "grey.exr", {"Y": rgb[..., 1]})
    write_exr(d / "black.exr", {c: np.zeros((4, 4)) for c in "RGB"})
    return {f.name: str(f) for f in d.iterdir()}


def envmap(filename, **kw):
    return {"type": "envmap", "filename": filename, **kw}


def test01_create(maps):
    """An environment (not a delta light), scale 1 and no rotation by default."""
    env = load_plugin(envmap(maps["env.exr"]), "emitter")
    assert isinstance(env, EnvironmentMap) and env.environment and not env.delta
    assert env.scale == 1.0 and np.array_equal(env.to_world, np.eye(3))
    assert env.res == (16, 9)


CASES = [("env.exr", {}), ("env.exr", {"to_world": ROTATION, "scale": 1.7}),
         ("env.exr", {"mis_compensation": True}), ("env.hdr", {"to_world": ROTATION}),
         ("grey.exr", {})]


@pytest.mark.parametrize("case", range(len(CASES)))
def test02_eval_matches_mitsuba(mi, maps, case):
    """The radiance of 2·10^4 escaping rays in random directions is Mitsuba's, bit for bit
    (the same texture lookup at the same float32 direction, to_world⁻¹ computed alike);
    rays that hit the ball see none of it."""
    name, kw = CASES[case]
    ours, theirs = load_both(mi, {"env": envmap(maps[name], **kw), "ball": BALL})
    n = 20_000
    o, d = np.tile([0.2, 0.1, 0.3], (n, 1)), random_directions(n, case)
    si, si_ref = intersect_both(mi, ours, theirs, o, d)
    hit = np.asarray(si.valid)
    assert 0 < hit.mean() < 0.2 and np.array_equal(hit, np.asarray(si_ref.is_valid()))
    Le = numpy3(ours.eval_emitter(si))
    Le_ref = columns(theirs.environment().eval(si_ref))
    assert np.array_equal(Le[~hit], Le_ref[~hit]) and np.all(Le[hit] == 0)


@pytest.mark.parametrize("case", range(len(CASES)))
def test03_samples_and_densities_match_mitsuba(mi, maps, case):
    """With the same u, Mitsuba's direction, density, weight and distance, bit for bit
    (its hierarchical warp, test05, then the same float32 steps); gptrace's
    pdf_direction of Mitsuba's sampled directions is Mitsuba's density."""
    name, kw = CASES[case]
    ours, theirs = load_both(mi, {"env": envmap(maps[name], **kw), "ball": BALL})
    n = 20_000
    ref_p = RNG.uniform(-1.5, 1.5, (n, 3))
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    assert np.array_equal(numpy3(ds.d), columns(ds_ref.d))
    assert np.array_equal(np.asarray(ds.pdf), np.asarray(ds_ref.pdf))
    assert np.array_equal(numpy3(weight), columns(weight_ref))
    # The bounding sphere's radius: float64 here, float32 in Mitsuba.
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    assert not np.any(np.asarray(ds.delta))
    # Densities of Mitsuba's directions, from rays that escape in both renderers.
    d = columns(ds_ref.d)
    pdf_ref = np.asarray(theirs.environment().pdf_direction(mi_interaction(mi, ref_p), ds_ref))
    si, _ = intersect_both(mi, ours, theirs, ref_p, d)
    miss = ~np.asarray(si.valid)
    pdf = np.asarray(ours.emitters.pdf_direction(interaction_at(ref_p), si))
    assert miss.mean() > 0.8 and np.array_equal(pdf[miss], pdf_ref[miss])
    assert np.all(pdf[~miss] == 0)


def test04_png_map_matches_mitsuba_within_its_srgb_curve(mi, maps):
    """An 8-bit map is decoded to float32 once, by the exact sRGB curve here and by
    Mitsuba's own float32 approximation there (which differ by a few 1e-6 relative, most
    at dark texels): radiances agree to 1e-5 relative, densities to 1e-4."""
    ours, theirs = load_both(mi, {"env": envmap(maps["env.png"], to_world=ROTATION)})
    n = 10_000
    o, d = np.zeros((n, 3)), random_directions(n, 9)
    si, si_ref = intersect_both(mi, ours, theirs, o, d)
    Le, Le_ref = numpy3(ours.eval_emitter(si)), columns(theirs.environment().eval(si_ref))
    assert np.allclose(Le, Le_ref, rtol=1e-5, atol=1e-9)  # measured: 7e-6
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, o)
    # The warp moves a sample by the densities' relative difference times its extent
    # (1e-5 here), except where u falls that close to a boundary between two blocks.
    close = np.all(np.abs(numpy3(ds.d) - columns(ds_ref.d)) < 1e-5, axis=1)
    assert close.mean() > 0.999
    assert np.allclose(np.asarray(ds.pdf)[close], np.asarray(ds_ref.pdf)[close], rtol=1e-4)


def test05_hierarchical_warp_matches_mitsuba(mi):
    """Hierarchical2D samples and densities are Mitsuba's, bit for bit, on grids of many
    shapes (odd, even, power-of-two patch counts, a single patch, zero rows)."""
    for h, w in ((2, 2), (3, 3), (5, 9), (17, 33), (6, 2), (4, 100), (65, 3)):
        grid = (RNG.uniform(0, 1, (h, w)) ** 3).astype(np.float32)
        grid[0] = 0
        ours, theirs = Hierarchical2D(grid), mi.Hierarchical2D0(grid)
        _, u = uniform(10_000, h * w)
        p, pdf = ours.sample(u)
        p_ref, pdf_ref = theirs.sample(mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
        assert np.array_equal(np.asarray(p), np.asarray(p_ref)), (h, w)
        assert np.array_equal(np.asarray(pdf), np.asarray(pdf_ref)), (h, w)
        q = RNG.uniform(0, 1, (2, 10_000))
        assert np.array_equal(np.asarray(ours.eval(Array2f(*q))),
                              np.asarray(theirs.eval(mi.Point2f(*q)))), (h, w)


@pytest.mark.parametrize("kw", [{"to_world": ROTATION}, {"mis_compensation": True}])
def test06_sampling_chi2(maps, kw):
    """Sampled directions follow pdf_direction (χ²; in a scene with nothing to hide the
    environment)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scene = load_dict({"type": "scene", "env": envmap(maps["env.exr"], **kw)})
    adapter = EmitterAdapter(scene, [0.3, -0.2, 0.1])
    assert adapter.chi2(res=(32, 16)) > ALPHA
    # The test has power: the same samples against the uniform density fail it.
    d = adapter.sample(100_000)[2]
    assert chi2_p_value(d, lambda w: dr.full(Float, 1 / (4 * np.pi), dr.width(w))) < 1e-6


def test07_density_integrates_to_one(maps):
    """∫ pdf dω = 1 over the sphere (a midpoint rule on 1024 x 1024 cells of (φ, cos θ),
    where dω = dφ d cos θ): the density is normalised, and zero nowhere it should not be."""
    env = load_plugin(envmap(maps["env.exr"], to_world=ROTATION), "emitter")
    n = 1024
    phi, z = np.meshgrid((np.arange(n) + 0.5) / n * 2 * np.pi, (np.arange(n) + 0.5) / n * 2 - 1)
    r = np.sqrt(1 - z ** 2)
    d = np.stack([r * np.cos(phi), r * np.sin(phi), z], -1).reshape(-1, 3)
    si = dr.zeros(SurfaceInteraction, len(d))
    si.wi = array3(-d)
    pdf = np.asarray(env.pdf_direction(interaction_at(np.zeros((len(d), 3))), si))
    assert np.all(pdf > 0)
    # The bilinear density over cells of 1/1024 of the map's texels: 1e-4 error.
    assert abs(pdf.mean() * 4 * np.pi - 1) < 1e-3


def test08_orientation(tmp_path):
    """Mitsuba's lat-long convention: +y is the top row, −z the seam, +x a quarter from
    the left, +z the centre column; to_world turns it (here +90° about y: +x goes to −z)."""
    h, w = 5, 8
    img = np.zeros((h, w, 3), np.float32)
    img[0] = [1, 0, 0]             # top row: +y
    img[h // 2, w // 4] = [0, 1, 0]  # quarter: +x
    img[h // 2, w // 2] = [0, 0, 1]  # centre: +z
    write_exr(tmp_path / "axes.exr", {c: img[..., k] for k, c in enumerate("RGB")})

    def radiance(env, d):
        si = dr.zeros(SurfaceInteraction, 1)
        si.wi = array3(-np.asarray(d, float))
        return numpy3(env.eval(si))[0]

    env = load_plugin(envmap(str(tmp_path / "axes.exr")), "emitter")
    # Columns are centred at (i + ½)/W: +x lies half a texel left of column W/4's centre.
    assert np.allclose(radiance(env, [0, 1, 0]), [1, 0, 0])
    assert radiance(env, [1, 0, 0])[1] == pytest.approx(0.5, abs=1e-6)
    assert radiance(env, [0, 0, 1])[2] == pytest.approx(0.5, abs=1e-6)
    turned = load_plugin(envmap(str(tmp_path / "axes.exr"), to_world=rotate([0, 1, 0], 90).matrix),
                         "emitter")
    assert radiance(turned, [0, 0, -1])[1] == pytest.approx(0.5, abs=1e-6)


def test09_black_map_samples_nothing(maps):
    """An all-black map: every sample fails (density and weight 0), densities are 0,
    nothing is NaN."""
    scene = load_dict({"type": "scene", "env": envmap(maps["black.exr"])})
    ds, weight, _ = EmitterAdapter(scene, [0, 0, 0]).sample(1000)
    assert np.all(np.asarray(ds.pdf) == 0) and np.all(numpy3(weight) == 0)
    pdf = np.asarray(EmitterAdapter(scene, [0, 0, 0]).pdf(array3(random_directions(100))))
    assert np.all(pdf == 0)


def test10_bad_input_is_a_clear_error(tmp_path, maps):
    with pytest.raises(SceneError, match="missing required parameter 'filename'"):
        load_plugin({"type": "envmap"}, "emitter")
    with pytest.raises(SceneError, match="envmap.*nowhere.exr"):
        load_plugin(envmap(str(tmp_path / "nowhere.exr")), "emitter")
    write_exr(tmp_path / "small.exr", {c: np.ones((2, 4)) for c in "RGB"})
    with pytest.raises(SceneError, match="at least 2x3 pixels"):
        load_plugin(envmap(str(tmp_path / "small.exr")), "emitter")
    with pytest.raises(SceneError, match="'to_world' must be a rotation"):
        load_plugin(envmap(maps["env.exr"], to_world=scale([2, 2, 2]).matrix), "emitter")
    with pytest.raises(SceneError, match="only one environment"):
        load_dict({"type": "scene", "a": envmap(maps["env.exr"]), "b": {"type": "constant"}})
