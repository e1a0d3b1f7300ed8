"""``hair`` in the spectral and mono variants against Mitsuba 3.9.1's ``llvm_ad_spectral``
and ``llvm_ad_mono`` plugins: eval, pdf and samples at random (wi, wo) and wavelengths
(pigments, sigma_a as an rgb, above 1, a float, a sampled spectrum, a checkerboard),
the pigments refused in mono.

Measured (an AVX-512 Xeon): eval and pdf within 5e-4 relative (test_hair's tolerance:
the libraries' atan2, acos and exp, I0's series), sample weights and densities 2e-3,
on every lane but the outlier budget's and Mitsuba's p = 3 samples (test_hair).
"""
import re

import numpy as np
import pytest

from gptrace.core import variant
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from tests.variant_mitsuba import mi_variant  # noqa: F401  (fixture)

from ..agreement import DISCRETE, assert_agree, assert_same
from .pairs import (directions, eval_pdf_local, mi_load, p3_samples, same_sample,
                    sample_local, uv_points)
from .spectral_pairs import wavelengths

N = 4_000
RGB = {"type": "rgb", "value": [0.2, 0.25, 0.7]}
CASES = {
    "default": {},
    "blonde": {"eumelanin": 0.2, "pheomelanin": 0.4, "longitudinal_roughness": 0.2},
    "sigma-rgb": {"sigma_a": RGB, "scale": 2.0, "scale_tilt": 5.0},
    "sigma-above-1": {"sigma_a": {"type": "rgb", "value": [1.2, 0.25, 0.7]}},
    "sigma-float": {"sigma_a": 0.5, "azimuthal_roughness": 0.6},
    "sigma-sampled": {"sigma_a": {"type": "spectrum", "value": [[400, 0.3], [700, 2.0]]}},
    "sigma-checkerboard": {"sigma_a": {"type": "checkerboard", "color0": 0.1,
                                       "color1": RGB}, "scale": 3.0},
}


@pytest.mark.parametrize("case", list(CASES))
def test01_matches_mitsuba(mi_variant, case):
    mi, name = mi_variant
    if name == "mono" and case in ("default", "blonde"):
        pytest.skip("refused in mono (test02)")
    d = {"type": "hair", **CASES[case]}
    with variant.using(name):
        ours = load_plugin(d)
    theirs = mi_load(mi, d)
    wl = wavelengths(N, 9) if name == "spectral" else None
    uv = uv_points(N, 6)
    with variant.using(name):
        value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, directions(N, 1),
                                                        directions(N, 2), uv, False, wl)
        s, r = sample_local(mi, ours, theirs, directions(N, 3), uv, 5, False, wl)
    assert value.shape[1] == {"spectral": 4, "mono": 1}[name]
    assert_same(pdf > 0, ref_pdf > 0, "support")   # 0 at grazing wi in both
    assert np.count_nonzero(pdf) > 0.98 * N
    assert_agree(value, ref_value, 5e-4, 1e-7, "eval", DISCRETE)
    assert_agree(pdf, ref_pdf, 5e-4, 1e-7, "pdf", DISCRETE)
    assert_samples_agree(s, r)


def assert_samples_agree(s, r):
    """Samples of both renderers (:func:`.pairs.sample_local`) but Mitsuba's p = 3 ones,
    which lie in the cross section, fail alike and, where they draw the same direction,
    agree in weight and density (test_hair's tolerances)."""
    keep = ~p3_samples(r)
    assert keep.mean() > 0.95
    assert_same(s["ok"][keep], r["ok"][keep], "failures", DISCRETE)
    s, r = ({k: v[keep] for k, v in x.items()} for x in (s, r))
    same = same_sample(s, r, 1e-4, "samples", 5 * DISCRETE)
    assert same.mean() > 0.95
    for what in ("weight", "pdf"):
        assert_agree(s[what][same], r[what][same], 2e-3, 1e-6, what, DISCRETE)


@pytest.mark.parametrize("d", [{}, {"eumelanin": 0.5}])
def test02_pigments_refused_in_mono(mi_variant, d):
    """Mitsuba's mono hair fails on pigments when evaluated; gptrace refuses them when
    loading."""
    mi, name = mi_variant
    if name != "mono":
        pytest.skip("spectral: test01")
    with variant.using("mono"), pytest.raises(SceneError, match=re.escape("'sigma_a'")):
        load_plugin({"type": "hair", **d})


def test03_negative_sigma_a_refused(mi_variant):
    with variant.using(mi_variant[1]), \
            pytest.raises(SceneError, match="'sigma_a' must be non-negative"):
        load_plugin({"type": "hair", "sigma_a": {"type": "rgb", "value": [0.5, -0.2, 1.0]}})
