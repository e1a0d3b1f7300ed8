"""``gptrace compare`` (validation/convergence.py): files, error figures, equal time."""
import csv
import json
import math

import numpy as np
import pytest

from gptrace.cli import main
from gptrace.validation.convergence import compare, fit_slope, parse_specs, relmse, rmse

BUDGET = 0.5  # seconds, equal time


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    record = compare("cornell-box", ["path", "path_bsdf"], ["independent"], spp=[4, 64],
                     seconds=[BUDGET], res=16, outdir=str(out), ref_spp=256)
    return out, record


def test01_writes_grid_plot_numbers_and_images(run):
    out, record = run
    for name in ("grid.png", "convergence.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(list((out / "images").glob("*.exr"))) == 2 * 3
    assert len(list(out.glob("reference-*.exr"))) == 1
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
        for k in ("budget", "spp", "seconds", "rmse", "relmse", "rmse_corrected"):
            assert float(b[k]) == pytest.approx(a[k], rel=1e-12)


def test03_rmse_falls_with_spp(run):
    # Independent samples: RMSE ~ spp^-1/2, so 16 times the spp is about 4 times less
    # error; a factor 2 leaves room for chance on a 16 x 16 image.
    _, record = run
    for integ in ("path", "path_bsdf"):
        r = {row["budget"]: row["rmse"] for row in record["rows"]
             if row["integrator"] == integ and row["mode"] == "spp"}
        assert r[64] < r[4] / 2, (integ, r)
        s = next(s["slope"] for s in record["slopes"]
                 if s["integrator"] == integ and s["mode"] == "spp")
        assert -0.8 < s < -0.3, (integ, s)
    # The reference has 4x the spp of the largest equal-spp render: its own error is
    # below that render's (equal-time renders may take more spp than the reference/4).
    assert record["reference"]["rmse"] < min(row["rmse"] for row in record["rows"]
                                             if row["mode"] == "spp")


def test04_equal_time_stops_near_its_budget(run):
    _, record = run
    for row in (r for r in record["rows"] if r["mode"] == "time"):
        # One render of the largest count that fits: up to the next count's cost (and
        # the noise of the renders that chose it) may be left unspent.
        assert 0.5 * BUDGET <= row["seconds"] <= 2 * BUDGET, row
        assert row["spp"] > 64 and row["passes"] >= 1


def test05_render_against_itself_has_zero_error(run, tmp_path):
    out, _ = run
    ref = out / "images" / "path-independent-spp64.exr"
    record = compare("cornell-box", ["path"], ["independent"], spp=[64], res=16,
                     outdir=str(tmp_path), reference=str(ref))
    assert record["rows"][0]["rmse"] == pytest.approx(0.0, abs=1e-6)  # float32 EXR
    assert record["rows"][0]["relmse"] == pytest.approx(0.0, abs=1e-10)


def test06_measures_and_slopes():
    x = np.array([[[1.0, 2.0, 3.0]]])
    ref = np.array([[[1.0, 1.0, 1.0]]])
    assert rmse(x, ref) == pytest.approx(math.sqrt(5 / 3))
    assert relmse(x, ref) == pytest.approx(5 / 3 / 1.01 ** 2)  # pbrt-v4: (ref + 0.01)^2
    assert fit_slope([16, 64, 256], [4.0, 2.0, 1.0]) == pytest.approx(-0.5)
    assert fit_slope([16], [1.0]) is None
    specs = parse_specs('path,{"type": "path", "mis": "balance", "max_depth": 3},ao',
                        "--integrators")
    assert specs == ["path", {"type": "path", "mis": "balance", "max_depth": 3}, "ao"]
    with pytest.raises(ValueError, match="not valid JSON"):
        parse_specs('{"type": path}', "--integrators")


def test07_command_line_errors_are_clear(capsys):
    assert main(["compare", "cornell-box", "--integrators", "path"]) == 2
    assert "give --spp, --seconds or both" in capsys.readouterr().err
    assert main(["compare", "cornell-box", "--integrators", "path", "--spp", "4,x"]) == 2
    assert "--spp: expected comma-separated numbers" in capsys.readouterr().err



def test08_equal_time_renders_one_whole_stratified_set():
    # The count fitting the budget is taken down to one that multijitter does not round
    # (n_x n_y with n_y = floor(sqrt n)), and rendered as one sample sequence of one seed:
    # the image of a plain render of that count.
    from gptrace.validation.convergence import Bench, complete_count, render_equal_time
    bench = Bench("cornell-box", res=16)
    assert complete_count(bench, "path", "multijitter", 79) == 72      # 8 x 9, not 8 x 10
    assert complete_count(bench, "path", "multijitter", 81) == 81      # 9 x 9
    assert complete_count(bench, "path", "zsobol", 100) == 64          # a power of two
    assert complete_count(bench, "path", "sobol", 100) == 100
    image, seconds, spp, passes = render_equal_time(bench, "path", "multijitter", BUDGET, 7)
    s = bench.scene.sampler
    assert spp == s.sample_count == s.nx * s.ny and s.ny == math.isqrt(spp) and passes == 1
    assert 0 < seconds <= 2 * BUDGET
    np.testing.assert_array_equal(image, bench.render(spp, 7)[0])
