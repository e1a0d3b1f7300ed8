"""BSDFs as ``ptracer`` evaluates them, for importance (``materials.bsdf.
importance_transport``), against Mitsuba's in ``TransportMode::Importance`` on random
directions of both sides: eval, pdf and sample weights of the BSDFs that refract (their
radiance scale η² dropped) and of some that do not (importance equal to radiance)."""
import numpy as np
import pytest

from gptrace.loader import load_plugin

from ..agreement import DISCRETE, assert_agree, assert_same
from ..materials.pairs import (assert_samples_match, directions, eval_pdf_local, mi_load,
                               sample_local)

N = 10_000
#: |cos θ| below which 1 / cos θ and G amplify the inputs' rounding (as the BSDFs' own
#: tests: rtol 1e-2 there, 5e-4 elsewhere).
GRAZING = 1e-2

BSDFS = {
    "dielectric": {"type": "dielectric", "int_ior": 1.6},
    "roughdielectric": {"type": "roughdielectric", "alpha": 0.3, "int_ior": 1.45},
    "roughdielectric-beckmann": {"type": "roughdielectric", "distribution": "beckmann",
                                 "alpha": 0.2, "int_ior": 1.33},
    "principled": {"type": "principled", "spec_trans": 0.7, "roughness": 0.4,
                   "base_color": {"type": "rgb", "value": [0.8, 0.5, 0.3]}, "eta": 1.4},
    "thindielectric": {"type": "thindielectric"},
    "roughconductor": {"type": "roughconductor", "alpha": 0.25},
    "plastic": {"type": "plastic"},
}


def rtol(grazing):
    return np.where(grazing, 1e-2, 5e-4)


@pytest.mark.parametrize("name", list(BSDFS))
def test01_eval_pdf_for_importance_equal_mitsubas(mi, name):
    """eval and pdf at 10⁴ random (wi, wo) pairs on both sides; for the glass BSDFs the
    refracted value is η² that of radiance (checked against radiance mode too)."""
    d = BSDFS[name]
    ours, theirs = load_plugin(d, "bsdf"), mi_load(mi, d)
    wi, wo = directions(N, 3), directions(N, 4)
    value, pdf, value_m, pdf_m = eval_pdf_local(mi, ours, theirs, wi, wo, importance=True)
    # Mitsuba's NaN for wi in the tangent plane (none of these BSDFs): gptrace's 0.
    ok = np.isfinite(pdf_m[:, 0]) & (np.abs(wi[:, 2]) > 0)
    wi, wo, value, pdf, value_m, pdf_m = (x[ok] for x in (wi, wo, value, pdf, value_m,
                                                            pdf_m))
    grazing = (np.abs(wi[:, 2]) < GRAZING) | (np.abs(wo[:, 2]) < GRAZING)
    assert_agree(pdf[:, 0], pdf_m[:, 0], rtol(grazing), 1e-7, f"{name}: pdf")
    assert_agree(value, value_m, rtol(grazing), 1e-7, f"{name}: eval")
    assert_same(pdf[:, 0] > 0, pdf_m[:, 0] > 0, f"{name}: support", DISCRETE)
    if name.startswith("rough") and "dielectric" in name:
        radiance = eval_pdf_local(mi, ours, theirs, wi, wo)[0]
        crossed = (wi[:, 2] * wo[:, 2] < 0) & (value[:, 0] > 1e-3) & ~grazing
        eta = np.where(wi[:, 2] > 0, ours.eta, 1 / ours.eta)
        assert crossed.sum() > 100
        assert np.allclose(value[crossed, 0], radiance[crossed, 0] * eta[crossed] ** 2,
                           rtol=1e-5)


@pytest.mark.parametrize("name", list(BSDFS))
def test02_sample_weights_for_importance_equal_mitsubas(mi, name):
    """Samples from 10⁴ incident directions (but grazing ones) with the same uniform
    numbers: the same directions, densities, η and weights (refracted: without
    radiance's η_ti²), to 2e-3 relative (wo may graze)."""
    d = BSDFS[name]
    ours, theirs = load_plugin(d, "bsdf"), mi_load(mi, d)
    wi = directions(N, 5)
    wi = wi[np.abs(wi[:, 2]) > GRAZING]
    s, r = sample_local(mi, ours, theirs, wi, importance=True)
    r["wi_z"], r["nan"] = wi[:, 2], np.zeros(len(wi), bool)
    assert_samples_match(s, r, 2e-3, 1e-6, name)
    refracted = s["ok"] & (s["eta"] != 1)
    grazing = np.abs(s["wo"][:, 2]) < GRAZING
    if name in ("dielectric", "roughdielectric"):
        # Radiance's weight is η_ti² = 1 / eta² times importance's on the same samples.
        s_rad, _ = sample_local(mi, ours, theirs, wi)
        same = refracted & s_rad["ok"] & ~grazing
        assert same.sum() > 1000
        assert np.allclose(s_rad["weight"][same, 0],
                           s["weight"][same, 0] / s["eta"][same] ** 2, rtol=1e-5)
