"""``gptrace compare`` (validation/convergence/): files, error figures, slopes, equal time.

Equal time is tested on an injected clock that advances only as lanes are traced, as
the budget tests of ``test_render.py`` do: no test here asserts elapsed time.
"""
import csv
import json
import math

import numpy as np
import pytest
from gptrace.validation.convergence.bench import Bench
from gptrace.validation.convergence.equal_time import complete_count, render_equal_time
from gptrace.validation.convergence.slopes import fit_slope
from gptrace.validation.convergence.specs import parse_specs
from gptrace.validation.convergence.study import compare_estimators, fit_slopes

from gptrace.cli import main

RES = 16              # cornell-box is square: 16 x 16 pixels
PER_LANE = 1e-6       # seconds of the injected clock per lane traced
PER_SPP = RES * RES * PER_LANE


class Clock:
    """Seconds that advance only as :class:`Timed` traces lanes."""

    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


class Timed:
    """``path``'s radiance, costing ``per_lane`` seconds of ``clock`` per lane and
    ``per_call`` per pass. Its clock changes as it traces, so its passes are traced,
    never replayed (``gptrace/render/frozen_pass.py``): every pass is charged."""

    def __init__(self, clock, per_lane=PER_LANE, per_call=0.0):
        from gptrace.loader import load_plugin
        self.clock, self.per_lane, self.per_call = clock, per_lane, per_call
        self.inner = load_plugin({"type": "path"}, "integrator")

    def sample(self, scene, sampler, ray, active=True):
        from gptrace.backend import dr
        self.clock.t += self.per_call + self.per_lane * dr.width(ray.o.x)
        return self.inner.sample(scene, sampler, ray, active)


def budget(n):
    """Seconds between the cost of ``n`` spp and that of ``n + 1``."""
    return (n + 0.5) * PER_SPP


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    record = compare_estimators("cornell-box", ["path", "path_bsdf"], ["independent"],
                                spp=[4, 16, 64], res=RES, outdir=str(out), ref_spp=256)
    return out, record


@pytest.fixture(scope="module")
def timed(tmp_path_factory):
    out = tmp_path_factory.mktemp("timed")
    clock = Clock()
    record = compare_estimators("cornell-box", [Timed(clock)], ["independent"], spp=[16],
                                seconds=[budget(n) for n in (40, 80, 160)], res=RES,
                                outdir=str(out), ref_spp=256, clock=clock, metric="rmse")
    return out, record


def test01_writes_grid_plot_numbers_and_images(run):
    out, record = run
    for name in ("grid.png", "convergence.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(list((out / "images").glob("*.exr"))) == 2 * 3
    assert len(list(out.glob("reference-*.exr"))) == 1
    assert record["size"] == [RES, RES] and record["metric"] == "relmse"
    # Per combination and mode, one slope of each figure.
    assert len(record["rows"]) == 2 * 3 and len(record["slopes"]) == 2 * 2


def test02_csv_and_json_agree(run):
    out, record = run
    rows = json.loads((out / "numbers.json").read_text())["rows"]
    with open(out / "numbers.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == len(rows) == len(record["rows"])
    for a, b in zip(rows, table):
        assert (a["integrator"], a["sampler"], a["mode"]) == \
            (b["integrator"], b["sampler"], b["mode"])
        for k in ("budget", "spp", "seconds", "rmse", "relmse", "rmse_corrected",
                  "relmse_corrected"):
            assert float(b[k]) == pytest.approx(a[k], rel=1e-12)


def test03_errors_fall_with_spp(run):
    # Independent samples: RMSE ~ spp^-1/2, so 16 times the spp is about 4 times less
    # error; a factor 2 leaves room for chance on a 16 x 16 image.
    _, record = run
    for integ in ("path", "path_bsdf"):
        r = {row["budget"]: row for row in record["rows"] if row["integrator"] == integ}
        assert r[64]["rmse"] < r[4]["rmse"] / 2, (integ, r)
        assert r[64]["relmse"] < r[4]["relmse"] / 4, (integ, r)
        s = {s["metric"]: s for s in record["slopes"] if s["integrator"] == integ}
        assert -0.8 < s["rmse"]["slope"] < -0.3, (integ, s)
        assert -1.6 < s["relmse"]["slope"] < -0.6, (integ, s)
        assert s["rmse"]["points"] == 3 and s["rmse"]["stderr"] > 0
    # The reference has 4x the spp of the largest render: its own error is below that
    # render's, which holds the reference's too.
    ref = record["reference"]
    for m in ("rmse", "relmse"):
        assert 0 < ref[m] < min(row[m] for row in record["rows"])


def test04_equal_time_renders_the_largest_count_that_fits(timed):
    # On the injected clock a render of n spp costs n * PER_SPP exactly: each budget
    # gets the count whose cost is below it and the next count's above.
    _, record = timed
    rows = [r for r in record["rows"] if r["mode"] == "time"]
    assert [r["spp"] for r in rows] == [40, 80, 160]
    for row in rows:
        assert row["seconds"] == pytest.approx(row["spp"] * PER_SPP, rel=1e-9)
        assert row["seconds"] <= row["budget"] and row["passes"] == 1
    spp_row = next(r for r in record["rows"] if r["mode"] == "spp")
    assert spp_row["seconds"] == pytest.approx(16 * PER_SPP, rel=1e-9)
    assert record["clock"] == "Clock" and record["metric"] == "rmse"
    s = next(s for s in record["slopes"] if s["mode"] == "time" and s["metric"] == "rmse")
    assert s["points"] == 3 and s["stderr"] is not None


def test05_render_against_itself_has_zero_error(run, tmp_path):
    out, _ = run
    ref = out / "images" / "path-independent-spp64.exr"
    record = compare_estimators("cornell-box", ["path"], ["independent"], spp=[64], res=RES,
                                outdir=str(tmp_path), reference=str(ref))
    assert record["rows"][0]["rmse"] == pytest.approx(0.0, abs=1e-6)  # float32 EXR
    assert record["rows"][0]["relmse"] == pytest.approx(0.0, abs=1e-10)
    assert record["rows"][0]["relmse_corrected"] is None


def test06_slopes_and_their_standard_errors():
    from scipy import stats
    s = fit_slope([16, 64, 256], [4.0, 2.0, 1.0])
    assert s.value == pytest.approx(-0.5) and s.stderr == pytest.approx(0.0, abs=1e-12)
    xs, ys = [4, 16, 64, 256, 1024], [1.0, 0.6, 0.2, 0.12, 0.05]
    fit, ref = fit_slope(xs, ys), stats.linregress(np.log(xs), np.log(ys))
    assert fit.value == pytest.approx(ref.slope) and fit.stderr == pytest.approx(ref.stderr)
    assert fit_slope([16, 64], [2.0, 1.0]).stderr is None     # two points: no residual
    assert fit_slope([16], [1.0]) is None
    assert fit_slope([16, 64], [0.0, 1.0]) is None            # log of zero left out


def test07_slopes_steeper_than_monte_carlo_are_flagged():
    # RMSE -0.75 +- 0.03 against spp: steeper than -1/2 by more than its standard error;
    # relMSE -1.5 +- 0.05: steeper than -1. Two points never are (no standard error).
    rows = [{"integrator": "i", "sampler": "s", "mode": "spp", "budget": n, "spp": n,
             "seconds": 1.0, "rmse": n ** -0.75 * (1.05 if n == 64 else 1.0),
             "relmse": (n ** -0.75 * (1.05 if n == 64 else 1.0)) ** 2}
            for n in (16, 64, 256)]
    rows += [dict(rows[0], mode="time", seconds=1.0), dict(rows[2], mode="time", seconds=2.0)]
    slopes = {(s["mode"], s["metric"]): s for s in fit_slopes(rows)}
    assert slopes["spp", "rmse"]["steep"] and slopes["spp", "relmse"]["steep"]
    assert not slopes["time", "rmse"]["steep"] and slopes["time", "rmse"]["stderr"] is None
    flat = [dict(r, rmse=r["spp"] ** -0.5, relmse=1.0 / r["spp"]) for r in rows[:3]]
    assert not any(s["steep"] for s in fit_slopes(flat))


def test08_specs_parse_and_errors_are_clear(capsys):
    specs = parse_specs('path,{"type": "path", "mis": "balance", "max_depth": 3},ao',
                        "--integrators")
    assert specs == ["path", {"type": "path", "mis": "balance", "max_depth": 3}, "ao"]
    with pytest.raises(ValueError, match="not valid JSON"):
        parse_specs('{"type": path}', "--integrators")
    assert main(["compare", "cornell-box", "--integrators", "path"]) == 2
    assert "give --spp, --seconds or both" in capsys.readouterr().err
    assert main(["compare", "cornell-box", "--integrators", "path", "--spp", "4,x"]) == 2
    assert "--spp: expected comma-separated numbers" in capsys.readouterr().err


def test09_equal_time_renders_one_whole_stratified_set():
    # The count fitting the budget is taken down to one that multijitter does not round
    # (n_x n_y with n_y = floor(sqrt n)), and rendered as one sample sequence of one seed:
    # the image of a plain render of that count.
    clock = Clock()
    bench = Bench("cornell-box", res=RES, clock=clock)
    assert complete_count(bench, "path", "multijitter", 79) == 72      # 8 x 9, not 8 x 10
    assert complete_count(bench, "path", "multijitter", 81) == 81      # 9 x 9
    assert complete_count(bench, "path", "zsobol", 100) == 64          # a power of two
    assert complete_count(bench, "path", "sobol", 100) == 100
    integ = Timed(clock)
    image, seconds, spp, passes = render_equal_time(bench, integ, "multijitter", budget(79), 7)
    s = bench.scene.sampler
    assert spp == s.sample_count == s.nx * s.ny == 72 and s.ny == math.isqrt(spp)
    assert seconds == pytest.approx(72 * PER_SPP, rel=1e-9) and passes == 1
    np.testing.assert_array_equal(image, bench.render(spp, 7)[0])


def test10_equal_time_search_passes_its_first_bound():
    # A fixed cost per pass makes the calibration (16 spp) overstate a sample's cost 11
    # times, so twice its estimate is 2 / 11 of the count that fits: the bound is raised
    # until a count does not fit.
    from gptrace.render import plan_passes
    clock = Clock()
    bench = Bench("cornell-box", res=RES, clock=clock)
    per_call = 160 * PER_SPP
    integ = Timed(clock, per_call=per_call)

    def cost(n):
        return len(plan_passes(RES, RES, n, min_passes=1)) * per_call + n * PER_SPP

    b = cost(600) + 0.5 * PER_SPP
    _, seconds, spp, _ = render_equal_time(bench, integ, "independent", b, 0)
    assert spp == 600 and seconds == pytest.approx(cost(600), rel=1e-9)
