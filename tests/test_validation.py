"""The validation harness: its statistics, the suite's coverage, the quick suite against
Mitsuba, the closed-form checks, its power against wrong renderers, and the CLI."""
import json

import numpy as np
import pytest

from gptrace.validation import analytic, compare, suite


# --------------------------------------------------------------------------------------
# Statistics on synthetic data (no rendering)
# --------------------------------------------------------------------------------------

def _synthetic(rng, K=16, H=32, W=32, shift=0.0, scale=1.0):
    base = 1.0 + np.linspace(0, 1, H * W * 3).reshape(H, W, 3)
    noise = rng.gamma(2.0, 0.5, size=(K, H, W, 3))  # skewed, like pass images
    return (base * (noise + shift)) * scale


def test_block_edges_cover_the_image():
    assert compare.block_edges(32, 8).tolist() == [0, 8, 16, 24, 32]
    assert compare.block_edges(30, 8).tolist() == [0, 8, 16, 30]
    assert compare.block_edges(5, 8).tolist() == [0, 5]


def test_block_means_average_pixels_per_pass():
    img = np.arange(2 * 4 * 4 * 3, dtype=float).reshape(2, 4, 4, 3)
    bm = compare.block_means(img, 2)
    assert bm.shape == (2, 2, 2, 3)
    np.testing.assert_allclose(bm[1, 0, 1], img[1, 0:2, 2:4].mean(axis=(0, 1)))


@pytest.mark.slow
def test_false_rejection_rate_on_synthetic_null():
    """Same distribution on both sides: the scene p-value is (close to) uniform, so the
    rejection rate at α stays near α (at most twice it)."""
    rng = np.random.default_rng(1)
    ps = [compare.two_sample(_synthetic(rng), _synthetic(rng)).p_value for _ in range(300)]
    for a in (0.05, 0.1, 0.2):
        assert np.mean(np.asarray(ps) <= a) <= 2 * a + 0.03, a


def test_detects_a_two_percent_scale_and_reports_it():
    rng = np.random.default_rng(2)
    a, b = _synthetic(rng, K=32, scale=1.02), _synthetic(rng, K=32)
    c = compare.two_sample(a, b)
    assert not c.passed and c.p_value < 1e-3
    assert abs(c.rel_diff - 0.02) < c.rel_ci99 + 0.005
    assert c.summary()["tests"] == 48 and c.t_map.shape == (4, 4, 3)
    json.dumps(c.summary()), json.dumps(c.maps())


def test_zero_spread_blocks_compare_exactly_up_to_float32():
    const = np.ones((8, 16, 16, 3))
    assert compare.two_sample(const, const * (1 + 1e-7)).passed
    assert not compare.two_sample(const, const * (1 + 1e-4)).passed


def test_one_sample_against_known_expectation():
    rng = np.random.default_rng(3)
    imgs = 2.0 + rng.normal(0, 0.1, size=(16, 8, 8, 3))
    assert compare.one_sample(imgs, 2.0)[0]
    assert not compare.one_sample(imgs, 2.05)[0]


# --------------------------------------------------------------------------------------
# The suite
# --------------------------------------------------------------------------------------

def test_every_supported_plugin_is_covered():
    from gptrace import registry
    covered = set().union(*(e.covers for e in suite.SUITE if not e.scene.startswith("../")))
    missing = {t for ts in registry.supported().values() for t in ts} - covered
    assert not missing, f"plugins no validation scene covers: {sorted(missing)}"


def test_the_quick_suite_leaves_out_full_only_entries_unless_named():
    full_only = [e for e in suite.SUITE if e.full_only]
    assert full_only, "no entry is full-only: this test checks nothing"
    quick, full = suite.selected(mode="quick"), suite.selected(mode="full")
    assert full == suite.SUITE and not set(map(id, full_only)) & set(map(id, quick))
    assert len(quick) + len(full_only) == len(full)
    assert suite.selected([full_only[0].name], "quick") == [full_only[0]]


@pytest.mark.parametrize("entry", [e for e in suite.SUITE if e.available],
                         ids=lambda e: e.name)
def test_entry_contains_what_it_claims(entry):
    assert set(entry.covers) <= suite.plugins_in(entry)


def test_generated_meshes_are_up_to_date(tmp_path, monkeypatch):
    import importlib.util
    from gptrace.scenes import HERE
    spec = importlib.util.spec_from_file_location("make_meshes", HERE / "validation" / "make_meshes.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    monkeypatch.setattr(mod, "OUT", tmp_path)
    mod.main()
    for f in tmp_path.iterdir():
        assert f.read_bytes() == (HERE / "validation" / "meshes" / f.name).read_bytes(), f.name


def test_mitsuba_reads_the_serialized_meshes(mi):
    from gptrace.scenes import HERE
    from gptrace.readers.serialized import read_serialized
    for name, index in (("icosphere.serialized", 0), ("prism.serialized", 0),
                        ("prism.serialized", 1)):
        path = str(HERE / "validation" / "meshes" / name)
        m = mi.load_dict({"type": "serialized", "filename": path, "shape_index": index})
        ours = read_serialized(path, index)
        assert m.vertex_count() == len(ours.positions) and m.face_count() == len(ours.faces)
        np.testing.assert_allclose(np.asarray(m.vertex_positions_buffer()).reshape(-1, 3),
                                   ours.positions, rtol=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("entry", suite.SUITE, ids=lambda e: e.name)
def test_quick_suite_against_mitsuba(entry, mi):
    if not entry.available:
        pytest.skip(f"scene file not available: {entry.scene}")
    if entry.full_only:
        pytest.skip(f"validated with --full only: {entry.full_only}")
    v = suite.run_entry(entry, "quick")
    if entry.known_issue:
        if not v.passed:
            pytest.xfail(entry.known_issue)
    assert v.passed, (f"{entry.name}: p={v.comparison.p_value:.3g}, rel.diff "
                      f"{v.comparison.rel_diff:+.3%} ± {v.comparison.rel_ci99:.3%}, "
                      f"max|t| {v.comparison.max_abs_t:.2f} at {v.comparison.max_t_where}")


# --------------------------------------------------------------------------------------
# Film size: res pixels on the film's short side
# --------------------------------------------------------------------------------------

_FILMS = {
    "fixed": ("", '<integer name="width" value="24"/><integer name="height" value="16"/>'),
    "declared": ('<default name="width" value="24"/><default name="height" value="16"/>',
                 '<integer name="width" value="$width"/>'
                 '<integer name="height" value="$height"/>'),
    "res": ('<default name="res" value="16"/>',
            '<integer name="width" value="$res"/><integer name="height" value="$res"/>'),
}


def _film_scene(tmp_path, film="fixed", sampler="independent"):
    """A scene file whose film is 24 x 16 inside the file (``film="fixed"``), 24 x 16 by
    its parameters ``$width`` and ``$height`` ("declared") or ``$res`` x ``$res``
    ("res"), with a mirrored camera, clip planes, a fov on the smaller axis and a tent
    filter."""
    defaults, size = _FILMS[film]
    p = tmp_path / f"film-{film}-{sampler}.xml"
    p.write_text(f"""<scene version="3.0.0">
  {defaults}
  <integrator type="path"/>
  <sensor type="perspective">
    <string name="fov_axis" value="smaller"/><float name="fov" value="35"/>
    <float name="near_clip" value="0.5"/><float name="far_clip" value="40"/>
    <transform name="to_world"><scale x="-1"/>
      <lookat origin="1, 2, 9" target="0, 0.5, 0" up="0, 1, 0.2"/></transform>
    <sampler type="{sampler}"><integer name="sample_count" value="4"/></sampler>
    <film type="hdrfilm">{size}<rfilter type="tent"/></film>
  </sensor>
  <shape type="sphere"><float name="radius" value="1.5"/></shape>
  <emitter type="constant"/>
</scene>""")
    return str(p)


def _dict_scene(width=None, height=None) -> dict:
    """A dict scene for both renderers, its film ``width`` x ``height`` (hdrfilm's
    768 x 576 when None)."""
    film = {"type": "hdrfilm", "rfilter": {"type": "box"}}
    if width is not None:
        film.update(width=width, height=height)
    return {"type": "scene", "sensor": {"type": "perspective", "fov": 40, "film": film},
            "ball": {"type": "sphere", "center": [0, 0, 5]}, "light": {"type": "constant"}}


def test_fitted_size_keeps_the_aspect_ratio():
    from gptrace.validation.harness import fitted_size
    assert fitted_size((768, 512), 64) == (96, 64)
    assert fitted_size((960, 720), 64) == (85, 64)     # 85.33
    assert fitted_size((720, 960), 32) == (32, 43)     # 42.67, portrait
    assert fitted_size((30, 20), 3) == (5, 3)          # 4.5 rounds up
    assert fitted_size((64, 64), 16) == (16, 16)
    with pytest.raises(ValueError):
        fitted_size((64, 64), 0)


@pytest.mark.parametrize("scene,params,res,size", [
    ("fixed", None, 9, (14, 9)),                       # 24 x 16 -> 13.5 x 9
    ("declared", None, 9, (14, 9)),                    # not res into $width and $height
    ("declared", {"width": 10, "height": 30}, 5, (5, 15)),
    ("declared", None, None, (24, 16)),                # None: the scene's own film
    ("res", None, 8, (8, 8)),
    ("res", {"res": 20}, 8, (8, 8)),                   # the scene's own $res is its own
    ("dict", (30, 20), 10, (15, 10)),
    ("dict", (20, 30), 10, (10, 15)),
    ("dict", (None, None), 12, (16, 12)),              # hdrfilm's 768 x 576
], ids=lambda x: str(x))
def test_res_is_the_short_side_on_both_sides(tmp_path, mi, scene, params, res, size):
    """``res`` is the number of pixels on the film's short side and the long side follows
    the scene's aspect ratio, whatever sets the film (a file's fixed values, its
    parameters, a dict), on gptrace's side and Mitsuba's alike."""
    from gptrace.validation.harness import make_side
    if scene == "dict":
        src, params = _dict_scene(*params), None
    else:
        src = _film_scene(tmp_path, scene)
    ours, theirs = (make_side(r, src, params, None, res) for r in ("gptrace", "mitsuba"))
    assert ours.size == theirs.size == size
    assert tuple(ours.scene.film.size) == tuple(theirs.sensor.film().crop_size()) == size


@pytest.mark.parametrize("scene", ["fixed", "declared", "dict"])
def test_resized_sensors_cast_the_same_rays(tmp_path, mi, scene):
    """A resized film, on a file's fixed film, on one its parameters set and on a dict's:
    both sides keep the horizontal fov (not the fov along the smaller axis recomputed for
    the new shape), transform, clip planes, filter and sampler, and cast the same ray
    through every film position."""
    from gptrace.backend import Array2f
    from gptrace.validation.harness import make_side
    src = _dict_scene(30, 20) if scene == "dict" else _film_scene(tmp_path, scene)
    ours, theirs = make_side("gptrace", src, res=9), make_side("mitsuba", src, res=9)
    assert ours.size == theirs.size == (14, 9)          # 3:2 -> 13.5 x 9
    original = (mi.load_dict(src) if scene == "dict" else mi.load_file(src)).sensors()[0]
    x_fov = float(mi.traverse(original)["x_fov"][0])
    assert np.isclose(ours.scene.camera.fov_x, x_fov, rtol=1e-6)
    assert float(mi.traverse(theirs.sensor)["x_fov"][0]) == x_fov
    if scene != "dict":
        assert (ours.scene.camera.near_clip, ours.scene.camera.far_clip) == (0.5, 40.0)
        assert "TentFilter" in str(theirs.sensor.film().rfilter())
        assert type(ours.scene.film.rfilter).__name__ == "TentFilter"
    assert theirs.sensor.sampler().class_name() == "IndependentSampler"
    uv = np.random.default_rng(4).random((2, 4096))
    ray = ours.scene.camera.sample_ray(Array2f(*uv))
    ref, _ = theirs.sensor.sample_ray(0.0, 0.5, mi.Point2f(*uv), mi.Point2f(0.5, 0.5))
    for a, b in ((ray.o, ref.o), (ray.d, ref.d)):
        assert np.allclose(np.array(a), np.array(b), atol=2e-5)
    assert np.allclose(np.array(ray.maxt), np.array(ref.maxt), rtol=1e-4)
    # Samplers that span the image learn the new size.
    if scene == "fixed":
        halton = make_side("gptrace", _film_scene(tmp_path, "fixed", "halton"), res=9)
        assert halton.scene.sampler.width == 14 and halton.size == (14, 9)


def test_a_film_resized_at_its_aspect_ratio_renders_as_loaded_at_that_size(tmp_path, mi):
    """Resizing keeps everything but the film's size: at the file's own aspect ratio,
    Mitsuba's resized sensor renders what the file loaded at that size renders, up to
    the order of its threads' atomic film sums (a sensor inside a medium included), and
    gptrace's camera casts the same rays, bit for bit."""
    from gptrace.backend import Array2f
    from gptrace.loader import load_file
    from gptrace.scenes import HERE
    from gptrace.validation.harness import make_side
    path = _film_scene(tmp_path, "declared")
    medium = str(HERE / "validation" / "medium-sensor.xml")     # $res 32
    for src, res, native in ((path, 24, {"width": "36", "height": "24"}),
                             (medium, 16, {"res": "16"})):
        theirs = make_side("mitsuba", src, res=res)
        loaded = mi.load_file(src, **native)
        a, b = (np.asarray(mi.render(s, sensor=s.sensors()[0], spp=2, seed=1))
                for s in (theirs.scene, loaded))
        assert a.shape[:2] == tuple(reversed(theirs.size)), src
        np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-6, err_msg=src)
    ours, loaded = make_side("gptrace", path, res=24), load_file(path, width=36, height=24)
    assert ours.size == tuple(loaded.film.size) == (36, 24)
    uv = Array2f(*np.random.default_rng(5).random((2, 1024)))
    a, b = ours.scene.camera.sample_ray(uv), loaded.camera.sample_ray(uv)
    assert np.array_equal(np.array(a.d), np.array(b.d))
    assert np.array_equal(np.array(a.o), np.array(b.o))


def test_suite_films_at_both_settings():
    """The fov scenes keep fov.xml's 3:2 film, 48 x 32, at quick and full settings; a
    square scene gets res x res."""
    from gptrace.validation.harness import make_side
    for name, mode, size in (("fov-x", "quick", (48, 32)), ("fov-larger", "full", (48, 32)),
                             ("cbox", "quick", (32, 32)), ("cbox", "full", (64, 64))):
        e = suite.BY_NAME[name]
        s = e.settings(mode)
        assert make_side("gptrace", str(e.path), s["params"], None, s["res"]).size == size


def test_pointwise_errors_are_relative_above_the_floor():
    """The pointwise table's figures: relative error only where Mitsuba's value is at
    least REL_FLOOR, absolute everywhere, non-finite reference values left out."""
    from tests.pointwise import REL_FLOOR, Err, Row, table
    e = Err()
    e.add([1.0, 2e-4, 5.0, 1.0], [1.001, 1e-4, np.nan, np.inf])
    assert e.rel == pytest.approx(0.001 / 1.001) and e.abs == pytest.approx(1e-3)
    assert e.nonfinite == 2 and e.n == 2 and REL_FLOOR > 1e-4
    r = Row("conductor", "bsdf", cases=1, lanes=2)
    r.errs["eval"] = e
    lines = table([r], {"conductor": {"p_value": 0.5, "passed": True}}).splitlines()
    assert lines[2].startswith("| conductor | 1 | 2 | 1.0e-03 / 1.0e-03 | — |")
    assert lines[2].endswith("| conductor pass (p = 0.5) |")


# --------------------------------------------------------------------------------------
# Closed-form checks
# --------------------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("integrator", [name for name, _ in analytic.INTEGRATORS])
@pytest.mark.parametrize("check", list(analytic.CHECKS))
def test_closed_form(check, integrator):
    r = analytic.run_check(check, integrator)
    assert r["passed"], r


# --------------------------------------------------------------------------------------
# Power: wrong renderers are rejected, differently correct ones pass
# --------------------------------------------------------------------------------------

def _power_cases():
    from tests.biased import VARIANTS
    return [(k, v[1]) for k, v in VARIANTS.items() if v[1] != "measure"]


@pytest.mark.slow
@pytest.mark.parametrize("variant,expectation", _power_cases(), ids=lambda x: str(x))
def test_power_quick(variant, expectation, mi):
    from tests.biased import POWER_SCENE, VARIANTS
    from gptrace.validation.harness import make_side
    from gptrace.validation.validate import validate
    e = suite.BY_NAME[POWER_SCENE]
    s = e.settings("quick")
    side = make_side("gptrace", str(e.path), s["params"], None, s["res"])
    side.scene.integrator = VARIANTS[variant][0](side.scene.integrator)
    ref = make_side("mitsuba", str(e.path), s["params"], None, s["res"])
    v = validate(str(e.path), sides=(side, ref), spp=s["spp"], passes=s["passes"], seed=7)
    c = v.comparison
    msg = f"{variant}: p={c.p_value:.3g} rel.diff {c.rel_diff:+.3%} ± {c.rel_ci99:.3%}"
    assert v.passed == (expectation == "pass"), msg


# --------------------------------------------------------------------------------------
# Sequential: passes until the precision targets, verdicts, calibration
# --------------------------------------------------------------------------------------

class _NoiseSide:
    """A side whose pass ``seed`` is skewed noise around a fixed image times ``scale``,
    with a spread that falls as 1/sqrt(spp): passes of distinct seeds are independent."""

    def __init__(self, scale=1.0, size=(16, 16), name="noise"):
        W, H = size
        self.size, self.name, self.scale = size, name, scale
        self.base = 1.0 + np.linspace(0, 1, H * W * 3).reshape(H, W, 3)

    def render(self, spp, seed):
        k = 4.0 * spp        # gamma(k, 1/k): mean 1, relative deviation 1/sqrt(k)
        noise = np.random.default_rng(seed).gamma(k, 1.0 / k, size=self.base.shape)
        return self.base * noise * self.scale


_SEQ = dict(spp=1, first_passes=8, mean_target=0.02, block_target=0.04, max_passes=200)


def test_sequential_levels_and_rounds():
    from gptrace.validation import sequential as sq
    alpha = 0.01
    assert sum(sq.interim_level(r, alpha) for r in range(1, 60)) + sq.final_level(alpha) \
        <= alpha
    prec = compare.Precision(mean_ci99=0.01, block_ci99=0.01)   # the mean: 2x its target
    assert sq.next_passes(16, prec, 0.005, 0.01) == 64           # 4x predicted, capped at 4x
    assert sq.next_passes(16, compare.Precision(0.0051, 0.01), 0.005, 0.01) == 20  # 1.25x
    assert sq.next_passes(20, compare.Precision(0.0055, 0.0), 0.005, 0.01) == 27   # 1.1 x 1.21
    assert prec.met(0.01, 0.01) and not prec.met(0.0099, 0.01)


def test_sequential_stops_on_precision_and_verdicts():
    """Null pairs pass once the targets are met; a 10% bias fails at the first look, a 3%
    one later; a run out of time is INCONCLUSIVE, never PASS."""
    from gptrace.validation import sequential as sq
    out, c, a, b = sq.run_looks(_NoiseSide(), _NoiseSide(), seed=0, **_SEQ)
    assert out.verdict == sq.PASS and out.looks[-1].final and len(out.looks) >= 2
    assert c.mean_ci99 <= 0.02 and c.block_ci99 <= 0.04 and a.count == b.count
    assert a.seeds[0] == 0 and b.seeds[0] == 200          # disjoint seeds by default
    assert [x.passes for x in out.looks] == sorted({x.passes for x in out.looks})
    gross, *_ = sq.run_looks(_NoiseSide(1.10), _NoiseSide(), seed=0, **_SEQ)
    assert gross.verdict == sq.FAIL and "interim look 1" in gross.reason
    assert gross.looks[0].p_value <= gross.looks[0].level == sq.interim_level(1, 0.01)
    small, *_ = sq.run_looks(_NoiseSide(1.03), _NoiseSide(), seed=0, **_SEQ)
    assert small.verdict == sq.FAIL
    late, *_ = sq.run_looks(_NoiseSide(), _NoiseSide(), seed=0, time_budget=0.0, **_SEQ)
    assert late.verdict == sq.INCONCLUSIVE and len(late.looks) == 1
    assert "time budget" in late.reason and late.record()["looks"][0]["passes"] == 8


@pytest.mark.slow
def test_sequential_false_rejection_rate_on_synthetic_null():
    """300 null runs at α = 0.1 (interim looks included, stopped on precision after a
    varying number of rounds): the rejection rate stays within 3 binomial standard
    errors of α."""
    from gptrace.validation import calibrate, sequential as sq
    runs, stops = [], set()
    for t in range(300):
        out, *_ = sq.run_looks(_NoiseSide(), _NoiseSide(), seed=1000 * t,
                               ref_seed=1000 * t + 500, stop_early=False, **_SEQ)
        runs.append(out.record()["looks"])
        stops.add(out.looks[-1].passes)
        # The verdict at the run's own α = 0.01 is the one its p-values give.
        assert (out.verdict == sq.FAIL) == calibrate.rejected_at(runs[-1], 0.01)
    rate = np.mean([calibrate.rejected_at(looks, 0.1) for looks in runs])
    assert len(stops) >= 3 and rate <= 0.1 + 3 * np.sqrt(0.09 / 300), (rate, stops)


def test_planted_albedo_bias_fails_and_the_scene_passes_against_itself(mi):
    """The planted case, cheaper than ``gptrace validate`` (docs/validation.md): the
    ball's albedo 2% low (albedo-2pct.xml) against the reference scene fails, against
    itself passes, on a 48 x 32 film at 16 passes x 128 spp per side."""
    from gptrace.scenes import HERE
    from gptrace.validation import sequential as sq
    from gptrace.validation.harness import make_side
    low, ref = (str(HERE / "validation" / f"albedo-{n}.xml") for n in ("2pct", "ref"))
    ours = make_side("gptrace", low, res=32)
    assert ours.size == (48, 32)
    kw = dict(spp=128, first_passes=16, mean_target=0.01, block_target=0.012, seed=3)
    for reference, verdict in ((ref, sq.FAIL), (low, sq.PASS)):
        out, c, _, _ = sq.run_looks(ours, make_side("mitsuba", reference, res=32),
                                    **kw)
        assert out.verdict == verdict, (reference, out.reason, c.p_value, c.max_abs_t)
        assert (c.p_value <= out.looks[-1].level) == (verdict == sq.FAIL)


# --------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------

def test_cli_validate_one_scene_writes_the_report(tmp_path, mi):
    from gptrace.cli import main
    out = tmp_path / "report"
    rc = main(["validate", "max-depth-2", "--quick", "--passes", "8", "--spp", "8",
               "-o", str(out)])
    assert rc == 0
    scene = out / "max-depth-2"
    rec = json.loads((scene / "result.json").read_text())
    for key in ("rel_diff", "rel_ci99", "max_abs_t", "max_t_where", "rejected_blocks",
                "p_value", "passed"):
        assert key in rec
    for f in ("a-gptrace.exr", "b-mitsuba.exr", "a-mean.png", "b-mean.png",
              "difference.png", "t-map.png", "report.html"):
        assert (scene / f).is_file(), f
    from gptrace.readers.exr import read_exr
    assert set(read_exr(scene / "a-gptrace.exr")) >= {"R", "G", "B", "stderr.R"}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenes"][0]["name"] == "max-depth-2"


def test_cli_validate_scene_file_with_integrator(tmp_path, mi):
    from gptrace.cli import main
    from gptrace.scenes import HERE
    rc = main(["validate", str(HERE / "validation" / "rect-light.xml"), "--quick",
               "--passes", "8", "--spp", "8", "--integrator",
               '{"type": "path", "max_depth": 2}', "-o", str(tmp_path)])
    assert rc == 0
    rec = json.loads((tmp_path / "rect-light" / "result.json").read_text())
    assert rec["settings"]["integrator"] == {"type": "path", "max_depth": 2}


def test_cli_list(capsys):
    from gptrace.cli import main
    assert main(["validate", "--list"]) == 0
    assert "cbox" in capsys.readouterr().out


def test_cli_validate_default_is_inconclusive_when_time_runs_out(tmp_path, mi):
    """One scene without --quick/--full follows the precision; with no time left after
    the first round it says INCONCLUSIVE (exit status 3), never PASS, and the report and
    index say so, with the detectable biases and the figures."""
    from gptrace.cli import main
    rc = main(["validate", "max-depth-2", "--res", "16", "--spp", "2", "--passes", "4",
               "--time", "0", "-o", str(tmp_path)])
    assert rc == 3
    rec = json.loads((tmp_path / "max-depth-2" / "result.json").read_text())
    assert rec["verdict"] == "INCONCLUSIVE" and not rec["passed"]
    assert rec["settings"]["size"] == [16, 16] and rec["sequential"]["looks"][0]["passes"] == 4
    assert rec["detectable"]["median_block"] > 0.01
    for f in ("figure-images.png", "figure-t.png"):
        assert (tmp_path / "max-depth-2" / f).is_file(), f
    page = (tmp_path / "index.html").read_text()
    assert "INCONCLUSIVE" in page and "detectable: median block" in page
    assert "figure-t.png" in (tmp_path / "max-depth-2" / "report.html").read_text()
