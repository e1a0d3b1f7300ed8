"""The JUnit XML report of verdicts (validation/junit.py) and exit statuses, from Python
and from ``gptrace validate --candidate ... --junit``."""
import json
import xml.etree.ElementTree as ET

from gptrace.validation import validate_renderer
from gptrace.validation.junit import write_junit

from .candidates import PARAMS, SCENE, InProcess, command


def cases(path):
    suite = ET.parse(path).getroot().find("testsuite")
    return suite, {c.get("name"): c for c in suite.findall("testcase")}


def test_junit_has_one_testcase_per_scene_with_the_figures(tmp_path):
    kw = dict(reference="gptrace", params=PARAMS, spp=16, passes=6, sequential=False)
    records = [validate_renderer(SCENE, InProcess(), name="good", **kw).record(),
               validate_renderer(SCENE, InProcess((1.1, 1.1, 1.1)), name="biased",
                                 **kw).record(),
               validate_renderer(SCENE, InProcess(), name="short", reference="gptrace",
                                 params=PARAMS, spp=2, passes=2, time_budget=0).record(),
               {"name": "missing", "skipped": "scene file not found: x.xml"}]
    suite, c = cases(write_junit(tmp_path / "j" / "report.xml", records))
    assert list(c) == ["good", "biased", "short", "missing"]
    assert (suite.get("tests"), suite.get("failures"), suite.get("skipped")) == ("4", "1", "2")
    assert all(x.get("classname") == "gptrace.validate" for x in c.values())
    assert c["good"].find("failure") is None and c["good"].find("skipped") is None
    f = c["biased"].find("failure")
    rel = records[1]["rel_diff"]
    assert 0.07 < rel < 0.13 and f.get("message").startswith(
        f"FAIL: relative difference of image means {rel:+.4%} ± ")
    assert '"p_value"' in f.text and "rejected blocks" in f.get("message")
    assert c["short"].find("skipped").get("message").startswith("INCONCLUSIVE (time budget")
    assert "scene file not found" in c["missing"].find("skipped").get("message")


def test_cli_candidate_against_a_stored_reference_writes_junit(tmp_path):
    """End to end from the command line: a stored reference written from gptrace, a
    command 5% too bright rejected with exit status 1 and a JUnit failure."""
    from gptrace.cli import main
    ref = tmp_path / "ref"
    assert main(["validate", SCENE, "--res", "16", "--reference", "gptrace", "--passes",
                 "32", "--spp", "16", "--write-reference", str(ref)]) == 0
    rc = main(["validate", SCENE, "-D", "res=16", "--candidate", command("--scale", "1.05"),
               "--reference", f"stored:{ref}", "--quick", "--passes", "5", "--spp", "16",
               "--junit", str(tmp_path / "junit.xml"), "-o", str(tmp_path / "out")])
    assert rc == 1
    suite, c = cases(tmp_path / "junit.xml")
    assert list(c) == ["point-light"] and suite.get("failures") == "1"
    rec = json.loads((tmp_path / "out" / "point-light" / "result.json").read_text())
    assert abs(rec["rel_diff"] - 0.05) < 0.015 and rec["verdict"] == "FAIL"
    assert rec["detectable"]["image_mean"] < 0.02
    assert f"{rec['rel_diff']:+.4%}" in c["point-light"].find("failure").get("message")
    assert (tmp_path / "out" / "point-light" / "b-stored-gptrace.exr").is_file()


def test_cli_suite_with_candidates(tmp_path, mi):
    """The suite with a candidate: a command that fails is an <error> for its scene (exit
    status 2) and an entry that sets its own integrator is skipped; a Mitsuba variant
    named as the candidate is validated with the entries' Mitsuba integrators."""
    from gptrace.cli import main
    out = tmp_path / "junit.xml"
    rc = main(["validate", "--quick", "--suite", "point-light", "ao", "--candidate",
               command("--fail", "4"), "--junit", str(out), "-o", str(tmp_path / "a")])
    suite, c = cases(out)
    assert rc == 2 and (suite.get("errors"), suite.get("skipped")) == ("1", "1")
    assert "exit status 4" in c["point-light"].find("error").get("message")
    assert "sets its integrator" in c["ao"].find("skipped").get("message")
    try:
        rc = main(["validate", "--quick", "--suite", "ao", "--candidate",
                   "mitsuba:scalar_rgb", "--res", "8", "--passes", "6", "--spp", "8",
                   "--junit", str(out), "-o", str(tmp_path / "b")])
    finally:
        mi.set_variant("llvm_ad_rgb")
    suite, c = cases(out)
    assert rc == 0 and list(c) == ["ao"] and suite.get("failures") == "0"
    rec = json.loads((tmp_path / "b" / "ao" / "result.json").read_text())
    assert rec["settings"]["renderer"] == "mitsuba:scalar_rgb"
    assert rec["settings"]["integrator"] is None       # Mitsuba's own, not gptrace's ao
