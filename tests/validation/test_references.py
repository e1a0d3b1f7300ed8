"""The references a candidate is validated against: Mitsuba's variants and stored
references (validation/harness.py, validation/stored_reference.py)."""
import json

import numpy as np
import pytest

from gptrace.validation import validate_renderer
from gptrace.validation.validate import validate

from .candidates import PARAMS, SCENE, InProcess


@pytest.fixture
def variants(mi):
    """Mitsuba, set back to ``llvm_ad_rgb`` after a test that selects other variants."""
    yield mi
    mi.set_variant("llvm_ad_rgb")


def test_mitsuba_scalar_against_llvm(variants):
    """Mitsuba validated against itself across variants, with disjoint seeds (two
    variants draw the same samples from one seed)."""
    v = validate(SCENE, renderer="mitsuba:scalar_rgb", reference="mitsuba", res=16, spp=16,
                 passes=8)
    assert v.verdict == "PASS" and v.a.renderer == "mitsuba-scalar_rgb"
    assert set(v.a.seeds).isdisjoint(v.b.seeds) and v.comparison.mean_ci99 < 0.01


def test_unknown_variant_lists_the_installed_ones(capsys, tmp_path):
    from gptrace.cli import main
    rc = main(["validate", SCENE, "--reference", "mitsuba:rgb_llvm", "-o", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 2 and "no variant 'rgb_llvm'" in err and "llvm_ad_rgb" in err


def test_monochrome_reference_needs_a_monochrome_candidate(variants):
    from gptrace.validation.harness import MitsubaSide
    with pytest.raises(ValueError, match="must render monochrome"):
        validate_renderer(SCENE, InProcess(), reference="mitsuba:llvm_ad_mono",
                          params=PARAMS, spp=4, passes=2, sequential=False)
    sides = {}

    def mono(scene, seed, spp, params):     # one channel, (H, W)
        if not sides:
            sides["m"] = MitsubaSide(scene, params, variant="llvm_ad_mono")
        return sides["m"].render(spp, seed)[..., 0]

    v = validate_renderer(SCENE, mono, reference="mitsuba:llvm_ad_mono", params=PARAMS,
                          spp=16, passes=8, sequential=False)
    assert v.verdict == "PASS" and v.b.renderer == "mitsuba-llvm_ad_mono"
    assert np.array_equal(v.a.images[..., 0], v.a.images[..., 2])


def test_stored_reference_round_trip(tmp_path, capsys):
    """Written from gptrace, read back: the mean and per-sample variance are the passes',
    the candidate passes against it and the biased one fails; a reference too coarse
    for the targets ends INCONCLUSIVE at once, and one without its passes is refused."""
    from gptrace.cli import main
    from gptrace.readers.exr import read_exr
    from gptrace.validation.stored_reference import PASSES, read_reference
    ref = tmp_path / "ref"
    assert main(["validate", SCENE, "--res", "16", "--reference", "gptrace", "--passes",
                 "48", "--spp", "16", "--write-reference", str(ref)]) == 0
    meta = json.loads((ref / "reference.json").read_text())
    assert (meta["spp"], meta["passes"], meta["size"]) == (768, 48, [16, 16])
    passes, _ = read_reference(ref)
    var = np.stack([read_exr(ref / "ref_var.exr")[c] for c in "RGB"], -1)
    assert np.allclose(var, passes.images.var(0, ddof=1) * 16, rtol=1e-5, atol=1e-12)
    assert min(passes.seeds) >= 4096           # disjoint from a run's seeds
    kw = dict(reference=f"stored:{ref}", params=PARAMS, spp=16, passes=8,
              time_budget=5)
    v = validate_renderer(SCENE, InProcess(), **kw)
    assert v.verdict == "PASS" and v.comparison.passes_b == 48
    assert v.b.renderer == "stored-gptrace" and v.settings["stored"]["spp"] == 768
    bad = validate_renderer(SCENE, InProcess((1.0, 1.0, 1.04)), **kw)
    assert bad.verdict == "FAIL"

    coarse = tmp_path / "coarse"
    assert main(["validate", SCENE, "--res", "16", "--reference", "gptrace", "--passes",
                 "3", "--spp", "1", "--write-reference", str(coarse)]) == 0
    v = validate_renderer(SCENE, InProcess(), **{**kw, "reference": f"stored:{coarse}"})
    assert v.verdict == "INCONCLUSIVE" and "stored reference alone" in v.outcome.reason
    assert len(v.outcome.looks) == 1
    (coarse / PASSES).unlink()
    (coarse / "ref_var.exr").unlink()
    capsys.readouterr()
    assert main(["validate", SCENE, "--reference", f"stored:{coarse}"]) == 2
    assert "neither ref_passes.exr nor ref_var.exr" in capsys.readouterr().err


def test_bounding_passes_carry_the_stored_moments():
    """Pseudo-passes of a mean and a per-sample variance: the mean, each pixel's
    variance of the mean var / spp, and every block mean's variance the Cauchy–Schwarz
    bound (the mean of the pixels' standard errors, squared)."""
    from gptrace.validation.compare import block_means
    from gptrace.validation.stored_reference import bounding_passes
    rng = np.random.default_rng(1)
    mean, var = rng.uniform(0.1, 1, (8, 12, 3)), rng.uniform(0, 2, (8, 12, 3))
    p = bounding_passes(mean, var, 1000)
    assert p.count == 32 and np.allclose(p.mean, mean)
    assert np.allclose(p.images.var(0, ddof=1) / p.count, var / 1000)
    blocks = block_means(p.images, 4)
    bound = block_means(np.sqrt(var / 1000)[None], 4)[0] ** 2
    assert np.allclose(blocks.var(0, ddof=1) / p.count, bound)


def test_mean_and_variance_only_reference(tmp_path):
    """A reference of a mean, a variance and its count alone (as Mitsuba's render tests
    keep theirs): the candidate passes against it, and the biased one still fails."""
    from gptrace.cli import main
    from gptrace.validation.stored_reference import PASSES
    ref = tmp_path / "ref"
    assert main(["validate", SCENE, "--res", "16", "--reference", "gptrace", "--passes",
                 "16", "--spp", "256", "--write-reference", str(ref)]) == 0
    (ref / PASSES).unlink()
    kw = dict(reference=f"stored:{ref}", params=PARAMS, spp=16, passes=16,
              sequential=False)
    v = validate_renderer(SCENE, InProcess(), **kw)
    assert v.verdict == "PASS" and v.comparison.passes_b == 32
    assert validate_renderer(SCENE, InProcess((1.0, 1.0, 1.05)), **kw).verdict == "FAIL"
