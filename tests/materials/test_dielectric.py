"""``dielectric``: defaults and named indices, samples lane by lane against Mitsuba's
(both sides, textured factors), Fresnel lobe probabilities, Snell's law, energy and
reversibility, per-lane parameters, and bad input."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Float, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.dielectric import Dielectric
from gptrace.materials.fresnel import fresnel

from ..adapters import BSDFAdapter, local_interaction, numpy3, random_directions
from .glass import (TEXTURED, TINTED, assert_delta_samples_match,
                    assert_table_matches_instances)

BK7_AIR = float(np.float32(np.float32(1.5046) / np.float32(1.000277)))

CASES = {
    "default": {"type": "dielectric"},
    "water-numbers": {"type": "dielectric", "int_ior": 1.33, "ext_ior": 1.0},
    "inverted": {"type": "dielectric", "int_ior": "air", "ext_ior": "diamond"},
    "tinted": {"type": "dielectric", **TINTED},
    "textured": {"type": "dielectric", **TEXTURED},
}


def test01_create_and_defaults():
    """bk7 inside, air outside: eta = 1.5046 / 1.000277 (in float32, as Mitsuba); names
    in any case or numbers; delta lobes only; one-sided binding (it handles wi.z < 0)."""
    bsdf = load_plugin({"type": "dielectric"})
    assert isinstance(bsdf, Dielectric) and not bsdf.smooth
    assert bsdf.eta == BK7_AIR and abs(bsdf.eta - 1.504183) < 1e-6
    assert np.array_equal(bsdf.specular_reflectance.constant, [1, 1, 1])
    assert np.array_equal(bsdf.specular_transmittance.constant, [1, 1, 1])
    assert bsdf.sides() == (bsdf, None)
    water = load_plugin({"type": "dielectric", "int_ior": "Water", "ext_ior": "vacuum"})
    assert water.eta == float(np.float32(1.333))
    assert load_plugin({"type": "dielectric", "int_ior": 1.0, "ext_ior": 2.0}).eta == 0.5
    table = BSDFTable([bsdf], [bsdf])
    si = local_interaction(np.array([[0.0, 0.0, 1.0]]))
    assert not np.any(np.asarray(table.has_smooth(si)))  # no emitter sampling on glass


@pytest.mark.parametrize("case", list(CASES))
def test02_samples_match_mitsuba(mi, case):
    """10⁴ directions on both sides (normal, grazing, either side of the critical angle),
    the same u1 in both: the same lobe, direction, weight, pdf (the lobe's probability),
    eta and type (delta, not null); eval and pdf 0. Tolerances in ``glass.py``; the
    largest errors seen are 0 (both compute bit for bit the same)."""
    assert_delta_samples_match(mi, CASES[case], seed=len(case))


def test03_lobe_probabilities_are_fresnel():
    """Reflection is chosen with probability F(cos θi): its frequency over 10⁵ samples
    lies within 5 binomial standard errors of F, its pdf is F and the refraction's 1 - F.
    From inside beyond the critical angle every sample reflects (F = 1)."""
    bsdf = load_plugin({"type": "dielectric"})
    for wi in ([0.6, 0.0, 0.8], [0.3, -0.2, -0.9], [0.99, 0.0, 0.1]):
        wo, weight, pdf = BSDFAdapter(bsdf, wi).sample(100_000, seed=2)
        F = float(fresnel(Float(wi[2] / np.linalg.norm(wi)), BK7_AIR)[0][0])
        reflected = np.sign(wo[:, 2]) == np.sign(wi[2])
        assert abs(reflected.mean() - F) < 5 * np.sqrt(F * (1 - F) / len(wo))
        assert np.allclose(pdf[reflected], F, rtol=1e-6)
        assert np.allclose(pdf[~reflected], 1 - F, rtol=1e-6)
    wi = [0.8, 0.0, -0.6]  # sin θ = 0.8 > 1 / 1.504
    wo, weight, pdf = BSDFAdapter(bsdf, wi).sample(1000)
    assert np.all(wo[:, 2] < 0) and np.all(pdf == 1) and np.all(weight == 1)


def _sample(bsdf, wi, u1):
    si = local_interaction(wi)
    bs, weight = bsdf.sample(si, Float(u1), Array2f(0.5, 0.5))
    dr.eval(bs, weight)
    return numpy3(bs.wo), numpy3(weight), np.broadcast_to(np.asarray(bs.eta), len(wi))


def test04_snell_energy_and_reversibility():
    """Refraction obeys Snell's law (η sin θt = sin θi in the plane of incidence,
    opposite side), reflection mirrors; with unit factors every sample's weight times
    bs.eta² (undoing radiance's 1/η² scaling) is 1 (F + (1 - F) = 1: no energy lost or
    made); and refracting the refracted direction back gives wi again with the inverse
    weight (the radiance scaling of the way back undoes that of the way in)."""
    bsdf = load_plugin({"type": "dielectric"})
    wi = random_directions(20_000, 3)
    wi = wi[np.abs(wi[:, 2]) > 1e-2]
    wo, weight, eta = _sample(bsdf, wi, np.full(len(wi), 0.9999, np.float32))
    crossed = np.sign(wo[:, 2]) != np.sign(wi[:, 2])
    sin_i = np.linalg.norm(wi[:, :2], axis=1)
    tir = (wi[:, 2] < 0) & (sin_i * BK7_AIR > 1)  # total internal reflection
    assert not np.any(crossed & tir) and crossed.mean() > 0.6  # u1 < F only near grazing
    sin_t = np.linalg.norm(wo[:, :2], axis=1)
    # float32 directions: 1e-5 is ~100 ulp of the products.
    assert np.allclose((eta * sin_t)[crossed], sin_i[crossed], atol=1e-5)
    in_plane = wi[:, 0] * wo[:, 1] - wi[:, 1] * wo[:, 0]
    assert np.allclose(in_plane[crossed], 0, atol=1e-5)
    assert np.allclose(np.linalg.norm(wo, axis=1), 1, atol=1e-5)
    assert np.allclose(wo[~crossed], wi[~crossed] * [-1, -1, 1], atol=1e-6)
    assert np.allclose(weight * eta[:, None] ** 2, 1, rtol=1e-5)
    u1 = np.full(crossed.sum(), 0.9999, np.float32)
    back, weight_back, _ = _sample(bsdf, wo[crossed], u1)
    assert np.allclose(back, wi[crossed], atol=1e-4)  # near grazing exits amplify rounding
    assert np.allclose(weight[crossed] * weight_back, 1, rtol=1e-5)
    _, weight, eta = _sample(bsdf, wi, np.zeros(len(wi), np.float32))
    assert np.all(weight == 1) and np.all(eta == 1)  # u1 = 0 <= F: all reflect


def test05_per_lane_parameters():
    """Two dielectrics of one table share a kernel; each lane refracts with its own
    instance's index and transmittance, as each instance alone does."""
    assert_table_matches_instances([
        load_plugin({"type": "dielectric", "int_ior": 1.33,
                     "specular_transmittance": {"type": "rgb", "value": [0.5, 0.6, 0.7]}}),
        load_plugin({"type": "dielectric", "int_ior": "diamond"})], groups=1)


@pytest.mark.parametrize("params, message", [
    ({"int_ior": "unobtainium"}, "unknown material 'unobtainium'"),
    ({"ext_ior": -1.0}, "'ext_ior' must be a positive number"),
    ({"int_ior": 0.0}, "'int_ior' must be a positive number"),
    ({"specular_reflectance": {"type": "rgb", "value": [1.5, 1, 1]}}, "reflectance and must lie in"),
    ({"eta": 1.5}, "unsupported parameter"),  # Mitsuba rejects it too: eta is derived
])
def test06_bad_input(params, message):
    with pytest.raises(SceneError, match=message):
        load_plugin({"type": "dielectric", **params})
