"""The suite in a variant (``gptrace validate --suite NAME --variant spectral``): gptrace
in that variant against Mitsuba's ``llvm_ad_VARIANT`` for every entry, and an entry with
a plugin gptrace does not render in the variant yet skipped with the loader's words."""
import json

import pytest

from gptrace import registry
from gptrace.cli import main


def _records(out):
    return {r["name"]: r for r in json.loads((out / "summary.json").read_text())["scenes"]}


def test_suite_entries_render_in_the_variant_against_mitsubas(tmp_path, mi):
    """cbox (diffuse, area, path: spectral) agrees with llvm_ad_spectral at a tiny size."""
    rc = main(["validate", "--suite", "cbox", "--variant", "spectral", "--quick",
               "--res", "8", "--passes", "6", "--spp", "16", "-o", str(tmp_path)])
    rec = _records(tmp_path)["cbox"]
    assert rc == 0 and rec["passed"], rec
    assert rec["settings"]["renderer"] == "gptrace:spectral"
    assert rec["settings"]["reference"] == "mitsuba:llvm_ad_spectral"


def test_an_entry_not_in_the_variant_is_skipped_with_the_loaders_error(tmp_path,
                                                                       monkeypatch):
    """A plugin whose ``variants`` leave the variant out skips the entry (not a failure,
    not an error: the exit status is 0), before anything renders."""
    monkeypatch.setattr(registry.plugin_class("bsdf", "diffuse"), "variants", ("rgb",))
    rc = main(["validate", "--suite", "cbox", "--variant", "spectral", "--quick",
               "-o", str(tmp_path)])
    rec = _records(tmp_path)["cbox"]
    assert rc == 0 and "passed" not in rec and "error" not in rec
    assert "bsdf 'diffuse' is not available in gptrace's spectral variant" in rec["skipped"]


@pytest.mark.parametrize("variant", ["spectral", "mono"])
def test_the_variant_picks_the_reference_unless_one_is_given(variant):
    from gptrace.validation.cli import _variant_sides

    class Args:
        reference, candidate = None, None
    a = Args()
    a.variant = variant
    _variant_sides(a)
    assert (a.candidate, a.reference) == (f"gptrace:{variant}", f"mitsuba:llvm_ad_{variant}")
    a.reference, a.candidate = "gptrace", None
    _variant_sides(a)
    assert a.reference == "gptrace"


def test_an_entry_neither_renderer_renders_in_the_variant_is_skipped(tmp_path):
    """``Entry.not_in_variants`` (textures-raw: a rawconstant 3-vector reflectance, which
    Mitsuba's spectral and mono variants cannot evaluate) skips it there with its reason,
    and keeps it in RGB."""
    from gptrace.validation import suite
    assert "rgb" not in suite.BY_NAME["textures-raw"].not_in_variants
    rc = main(["validate", "--suite", "textures-raw", "--variant", "mono", "--quick",
               "-o", str(tmp_path)])
    rec = _records(tmp_path)["textures-raw"]
    assert rc == 0 and "3 channels" in rec["skipped"]
