"""Any renderer validated as a candidate: command templates, Python callables, their
errors (validation/candidate.py, validate.validate_renderer)."""
import re

import numpy as np
import pytest

from gptrace.validation import validate_renderer
from gptrace.validation.candidate import CandidateError, Template

from .candidates import PARAMS, SCENE, InProcess, command


@pytest.mark.parametrize("template, says", [
    ("render {scene} --seed {seed}", "has no {out}"),
    ("render {scene} -o {out}", "has no {seed}"),
    ("render {scene} -o {out} --seed {sed}", "unknown placeholder {sed}"),
    ("render -o {out} --seed {seed} -p{params}", "must stand alone"),
    ("render -o {out} --seed {seed:04d}", "no format specification"),
    ("render -o {out} --seed {seed} 'open", "No closing quotation"),
])
def test_bad_templates_are_refused_by_name(template, says):
    with pytest.raises(CandidateError, match=re.escape(says)):
        Template(template)


def test_template_fills_arguments_without_a_shell():
    t = Template("r '{scene}' --seed={seed} -o {out} {params} {{x}}")
    argv = t.argv(scene="a b.xml", seed=3, spp=4, out="o.exr", res=None,
                  params={"res": "16", "k": "v w"})
    assert argv == ["r", "a b.xml", "--seed=3", "-o", "o.exr", "-D", "res=16", "-D",
                    "k=v w", "{x}"]
    with pytest.raises(CandidateError, match=r"\{res\}"):
        Template("r {res} -o {out} {seed}").argv(scene="s", seed=0, spp=1, out="o",
                                                 res=None, params={})


@pytest.mark.parametrize("flags, says", [
    (("--fail", "3"), r"(?s)failed with exit status 3.*failing as asked"),
    (("--no-file",), "exited with status 0 but wrote no file"),
])
def test_a_failing_command_is_named_with_its_status(flags, says):
    with pytest.raises(CandidateError, match=says) as e:
        validate_renderer(SCENE, command(*flags), reference="gptrace", params=PARAMS,
                          spp=1, passes=2, sequential=False)
    assert "candidate_renderer.py" in str(e.value) and "--seed 0" in str(e.value)


def test_cli_reports_candidate_errors_in_one_line(tmp_path, capsys):
    from gptrace.cli import main
    rc = main(["validate", SCENE, "-D", "res=16", "--candidate", command("--fail", "5"),
               "--quick", "-o", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 2 and "exit status 5" in err and "Traceback" not in err
    rc = main(["validate", SCENE, "--candidate", "render {scene}", "-o", str(tmp_path)])
    assert rc == 2 and "has no {out}" in capsys.readouterr().err


def test_nan_and_resized_images_are_refused():
    def nan(scene, seed, spp, params):
        img = np.ones((16, 16, 3))
        img[3, 5, 1] = np.nan
        return img

    with pytest.raises(CandidateError, match=r"1 pixels are NaN .* \(5, 3\)"):
        validate_renderer(SCENE, nan, reference="gptrace", spp=1, passes=2,
                          sequential=False)

    def grows(scene, seed, spp, params):
        return np.ones((16, 16 + seed, 3))

    with pytest.raises(CandidateError, match="wrote a 17x16 image, but its first pass was "
                                             "16x16"):
        validate_renderer(SCENE, grows, reference="gptrace", spp=1, passes=2,
                          sequential=False)
    with pytest.raises(ValueError, match="aspect ratio"):
        validate_renderer(SCENE, lambda *a: np.ones((16, 20, 3)), reference="gptrace",
                          spp=1, passes=2, sequential=False)


def test_command_candidate_passes():
    """gptrace in another process, run as a command, agrees with gptrace in this one,
    at a precision that rejects the same command 5% too bright (test_junit)."""
    v = validate_renderer(SCENE, command(), reference="gptrace", params=PARAMS, spp=16,
                          passes=5, sequential=False)
    assert v.verdict == "PASS" and v.comparison.passes_a == 5
    assert v.comparison.mean_ci99 < 0.02 and v.comparison.p_value > 0.01
    assert v.settings["size"] == [16, 16] and v.a.renderer == "candidate"
    assert set(v.a.seeds).isdisjoint(v.b.seeds)
    # gptrace's stated standard error layer, against the spread between passes.
    assert 0.5 < v.settings["candidate_variance_ratio"] < 2.0


def test_callable_candidate_against_mitsuba(mi):
    """A Python callable through the sequential procedure: unbiased passes, its red
    channel 5% high fails (at an interim look or the final one)."""
    kw = dict(reference="mitsuba", params=PARAMS, spp=16, passes=8, time_budget=3)
    v = validate_renderer(SCENE, InProcess(), **kw)
    assert v.verdict in ("PASS", "INCONCLUSIVE") and v.outcome is not None
    assert v.comparison.p_value > 0.01 and v.b.renderer == "mitsuba"
    bad = validate_renderer(SCENE, InProcess((1.05, 1.0, 1.0)), **kw)
    assert bad.verdict == "FAIL"
    assert bad.comparison.rel_diff_rgb[0] == pytest.approx(0.05, abs=0.02)


def test_a_stated_variance_is_reported_against_the_measured_spread():
    """A callable's (image, variance) pair: the variance it states is compared with the
    spread between its passes (a ratio near 1 when right, 4 when twice the standard
    error), and the verdict does not depend on it."""
    def noisy(stated):
        def render(scene, seed, spp, params):
            rng = np.random.default_rng(seed)
            return 0.5 + 0.1 * rng.standard_normal((16, 16, 3)), np.full((16, 16, 3), stated)
        return render

    kw = dict(reference="gptrace", params=PARAMS, spp=1, passes=8, sequential=False)
    right, wrong = (validate_renderer(SCENE, noisy(s), **kw) for s in (0.01, 0.04))
    assert right.settings["candidate_variance_ratio"] == pytest.approx(1.0, rel=0.15)
    assert wrong.settings["candidate_variance_ratio"] == pytest.approx(4.0, rel=0.15)
    assert right.comparison.p_value == wrong.comparison.p_value


def test_candidate_exr_channels_and_layers(tmp_path):
    """What a command's file may hold: R, G, B or Y alone (monochrome, repeated), a
    stderr layer (squared) or a variance layer; anything else is refused by name."""
    from gptrace.image_io import write_exr
    from gptrace.validation.candidate import read_candidate_exr
    a = np.arange(12, dtype=np.float32).reshape(3, 4)
    write_exr(tmp_path / "y.exr", {"Y": a, "stderr.Y": a / 10})
    img, var = read_candidate_exr(tmp_path / "y.exr", "c")
    assert img.shape == (3, 4, 1) and np.allclose(var[..., 0], (a / 10) ** 2)
    write_exr(tmp_path / "rgb.exr", {**{c: a for c in "RGB"},
                                     **{f"variance.{c}": a for c in "RGB"}})
    img, var = read_candidate_exr(tmp_path / "rgb.exr", "c")
    assert img.shape == (3, 4, 3) and np.array_equal(var, img)
    write_exr(tmp_path / "xyz.exr", {c: a for c in "XYZ"})
    with pytest.raises(CandidateError, match="holds X, Y, Z: write linear sRGB"):
        read_candidate_exr(tmp_path / "xyz.exr", "c")
    write_exr(tmp_path / "uv.exr", {c: a for c in "UV"})
    with pytest.raises(CandidateError, match=r"no R, G, B or Y channels \(it has U, V\)"):
        read_candidate_exr(tmp_path / "uv.exr", "c")
    (tmp_path / "bad.exr").write_bytes(b"not an image")
    with pytest.raises(CandidateError, match="c: cannot read its output: .*not an OpenEXR"):
        read_candidate_exr(tmp_path / "bad.exr", "c")
