"""Verdicts as a JUnit XML report, which CI systems (GitHub Actions, GitLab, Jenkins)
show natively: ``gptrace validate --junit FILE``.

One ``<testsuite name="gptrace.validate">``; one ``<testcase>`` per scene, ``classname``
``gptrace.validate``, ``name`` the scene's, ``time`` its seconds. A FAIL has a
``<failure>`` whose message gives the relative difference of the image means with its
99% interval, the p-value and the rejected blocks, and whose text gives every figure. An
INCONCLUSIVE scene is ``<skipped>``, with the reason and the biases the run could
detect: it has no verdict, and the exit status (3) still tells CI that it did not pass.
A suite entry skipped for a missing file is ``<skipped>`` too, and a FAIL of an entry
with a known issue is ``<skipped>`` with the issue, as it does not fail the suite's exit
status either. A scene a candidate could not render (a plugin it lacks) is an
``<error>`` with the message. Every verdict's figures are in its ``<system-out>``.
"""
from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

CLASSNAME = "gptrace.validate"


def _figures(r: dict) -> str:
    det = r.get("detectable", {})
    return (f"relative difference of image means {r['rel_diff']:+.4%} ± "
            f"{r['rel_ci99']:.4%} (99% CI), p = {r['p_value']:.4g}, rejected blocks "
            f"{r['rejected_blocks']} of {r['tests'] // 3}, max |t| {r['max_abs_t']:.3f}; "
            f"detectable bias: image mean ±{_pct(det.get('image_mean'))}, median block "
            f"±{_pct(det.get('median_block'))}")


def _pct(x) -> str:
    return f"{x:.3%}" if isinstance(x, (int, float)) else str(x)


def testcase(r: dict) -> tuple[ET.Element, str]:
    """The ``<testcase>`` of one scene record, and its outcome: passed, failure or
    skipped."""
    case = ET.Element("testcase", classname=CLASSNAME, name=str(r["name"]),
                      time=f"{r.get('seconds', {}).get('total', 0.0):.3f}")
    if r.get("skipped"):
        ET.SubElement(case, "skipped", message=f"skipped: {r['skipped']}")
        return case, "skipped"
    if r.get("error"):
        ET.SubElement(case, "error", type="error", message=r["error"])
        return case, "error"
    verdict = r.get("verdict") or ("PASS" if r["passed"] else "FAIL")
    figures = _figures(r)
    reason = (r.get("sequential") or {}).get("reason")
    why = f" ({reason})" if reason else ""
    outcome = "passed"
    if verdict == "FAIL" and r.get("known_issue"):
        ET.SubElement(case, "skipped", message=f"FAIL, a known issue: {r['known_issue']}; "
                                               f"{figures}")
        outcome = "skipped"
    elif verdict == "FAIL":
        f = ET.SubElement(case, "failure", type="FAIL", message=f"FAIL{why}: {figures}")
        f.text = json.dumps({k: v for k, v in r.items() if k not in ("maps", "files")},
                            indent=1)
        outcome = "failure"
    elif verdict == "INCONCLUSIVE":
        ET.SubElement(case, "skipped", message=f"INCONCLUSIVE{why}: {figures}")
        outcome = "skipped"
    ET.SubElement(case, "system-out").text = f"{verdict}{why}: {figures}"
    return case, outcome


def write_junit(path, records: list[dict], name: str = CLASSNAME) -> Path:
    """Write the scene ``records`` (``Validation.record``, or the suite's) as JUnit XML
    at ``path``; returns the path."""
    suite = ET.Element("testsuite", name=name)
    counts = {"failure": 0, "skipped": 0, "error": 0}
    total = 0.0
    for r in records:
        case, outcome = testcase(r)
        counts[outcome] = counts.get(outcome, 0) + 1
        total += float(case.get("time"))
        suite.append(case)
    suite.set("tests", str(len(records)))
    suite.set("failures", str(counts["failure"]))
    suite.set("errors", str(counts["error"]))
    suite.set("skipped", str(counts["skipped"]))
    suite.set("time", f"{total:.3f}")
    root = ET.Element("testsuites")
    root.append(suite)
    ET.indent(root)
    out = Path(path)
    if out.parent != Path(""):
        out.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(out, encoding="utf-8", xml_declaration=True)
    return out
