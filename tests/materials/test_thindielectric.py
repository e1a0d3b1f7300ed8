"""``thindielectric``: defaults, samples lane by lane against Mitsuba's (both sides,
textured factors), the pane's reflectance 2R / (1 + R) and its null transmission,
energy, per-lane parameters, and bad input."""
import numpy as np
import pytest

from gptrace.backend import Float
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.fresnel import fresnel
from gptrace.materials.thindielectric import ThinDielectric

from ..adapters import BSDFAdapter, numpy3, uniform
from .glass import (TEXTURED, TINTED, assert_delta_samples_match,
                    assert_table_matches_instances)

CASES = {
    "default": {"type": "thindielectric"},
    "diamond": {"type": "thindielectric", "int_ior": "diamond", "ext_ior": 1.0},
    "tinted": {"type": "thindielectric", **TINTED},
    "textured": {"type": "thindielectric", **TEXTURED},
}


def test01_create_and_defaults():
    """Mitsuba's defaults (bk7 in air); delta lobes only; one-sided binding."""
    bsdf = load_plugin({"type": "thindielectric"})
    assert isinstance(bsdf, ThinDielectric) and not bsdf.smooth
    assert bsdf.eta == float(np.float32(np.float32(1.5046) / np.float32(1.000277)))
    assert np.array_equal(bsdf.specular_transmittance.constant, [1, 1, 1])
    assert bsdf.sides() == (bsdf, None)


@pytest.mark.parametrize("case", list(CASES))
def test02_samples_match_mitsuba(mi, case):
    """10⁴ directions on both sides, the same u1 in both: the same lobe, direction,
    weight, pdf, eta and type (reflection delta; transmission delta and null); eval and
    pdf 0. Tolerances in ``glass.py``; the largest errors seen are 0."""
    assert_delta_samples_match(mi, CASES[case], seed=len(case) + 100)


def test03_reflectance_and_null_transmission():
    """Reflection (probability R' = 2R / (1 + R), R the single interface's Fresnel
    reflectance, the same from either side) mirrors wi; transmission (1 - R') passes
    straight through, wo = -wi, as a null lobe with eta 1. Unit weights: each sample's
    weight is 1, so the expected throughput R' + T' is exactly 1."""
    bsdf = load_plugin({"type": "thindielectric"})
    for wi in ([0.6, 0.0, 0.8], [0.3, -0.2, -0.9], [0.99, 0.0, -0.1]):
        wi = np.array(wi) / np.linalg.norm(wi)
        R = float(fresnel(Float(abs(wi[2])), bsdf.eta)[0][0])
        R2 = 2 * R / (1 + R)
        adapter = BSDFAdapter(bsdf, wi)
        u1, u2 = uniform(100_000, 2)
        bs, weight = bsdf.sample(adapter.interaction(100_000), u1, u2)
        wo, pdf, null = numpy3(bs.wo), np.asarray(bs.pdf), np.asarray(bs.null)
        reflected = ~null
        assert abs(reflected.mean() - R2) < 5 * np.sqrt(R2 * (1 - R2) / len(wo))
        assert np.allclose(pdf[reflected], R2, rtol=1e-6)
        assert np.allclose(pdf[null], 1 - R2, rtol=1e-6)
        assert np.allclose(wo[reflected], wi * [-1, -1, 1], atol=1e-7)
        assert np.allclose(wo[null], -wi, atol=0)
        assert np.all(numpy3(weight) == 1) and np.all(np.asarray(bs.eta) == 1)
        assert np.all(np.asarray(bs.delta))


def test04_per_lane_parameters():
    """Two panes of one table share a kernel; each lane reflects with its own index and
    factors, as each instance alone does."""
    assert_table_matches_instances([
        load_plugin({"type": "thindielectric", "int_ior": 1.33}),
        load_plugin({"type": "thindielectric", "int_ior": "diamond",
                     "specular_reflectance": {"type": "rgb", "value": [0.5, 0.6, 0.7]}})],
        groups=1)


@pytest.mark.parametrize("params, message", [
    ({"int_ior": "unobtainium"}, "unknown material 'unobtainium'"),
    ({"ext_ior": -1.0}, "'ext_ior' must be a positive number"),
    ({"specular_transmittance": {"type": "rgb", "value": [1.2, 0.5, 0.5]}},
     "reflectance and must lie in"),
])
def test05_bad_input(params, message):
    with pytest.raises(SceneError, match=message):
        load_plugin({"type": "thindielectric", **params})
