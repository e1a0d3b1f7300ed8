"""``roughplastic``: the coating's transmittance table and internal reflectance against
Mitsuba's, eval, pdf and sample pointwise against Mitsuba's plugin (textured parameters
too), sampling (χ²), the white-furnace bound, reciprocity, per-lane parameters and the
errors for bad input."""
import numpy as np
import pytest

from gptrace.backend import Float
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.microfacet_albedo import TABLE_SIZE, rough_interface, table_cosines
from gptrace.materials.roughplastic import RoughPlastic

from ..adapters import ALPHA, BSDFAdapter, array3, chi2_p_value, numpy3
from .pairs import eval_pdf_local
from .plastics import (CHECKER, RGB, albedo, assert_matches_mitsuba, assert_per_lane,
                       assert_reciprocal, both)

GGX = {"type": "roughplastic", "distribution": "ggx"}


def test01_create_and_defaults():
    """Mitsuba's defaults: Beckmann, α 0.1, visible normals, polypropylene in air, ρ 0.5;
    instances with one (distribution, α, η) have one table."""
    b = load_plugin({"type": "roughplastic"})
    assert isinstance(b, RoughPlastic) and b.smooth and b.sides() == (b, None)
    assert (b.distribution, b.alpha, b.sample_visible, b.nonlinear) == ("beckmann",
                                                                        pytest.approx(0.1),
                                                                        True, False)
    assert b.eta == pytest.approx(1.49 / 1.000277, rel=1e-7)
    assert b.static_key() == ("beckmann", True, False)

    def table(p):
        return np.asarray(p.transmittance.columns["t"])

    again = load_plugin({"type": "roughplastic", "diffuse_reflectance": 0.2})
    assert np.array_equal(table(again), table(b))
    assert again.internal_reflectance == b.internal_reflectance
    other = load_plugin({"type": "roughplastic", "alpha": 0.2})
    assert not np.array_equal(table(other), table(b))
    assert b.transmittance.rows == TABLE_SIZE
    # Equal alpha_u and alpha_v are isotropic, and accepted (as by Mitsuba).
    iso = load_plugin({"type": "roughplastic", "alpha_u": 0.2, "alpha_v": 0.2})
    assert np.array_equal(table(iso), table(other))


def mitsuba_tables(mi, d: dict, mu: np.ndarray):
    """Mitsuba's ``t(μ)`` at the cosines ``mu`` and its ``R_int``, read from its eval:
    with ``specular_reflectance`` 0 and ``wo`` the normal, eval is ``ρ / (1 − R) t(μ)
    t(1) / (π η²)`` (``ρ / (1 − ρ R) ...`` with ``nonlinear``). The ratio of the two
    models gives ``R``, the value at ``μ = 1`` then ``t(1)``, and the others ``t(μ)``."""
    rho = 0.5
    mu = np.append(mu, 1.0)
    wi = np.stack([np.sqrt(1 - mu ** 2), np.zeros_like(mu), mu], axis=1)
    wo = np.broadcast_to([0.0, 0.0, 1.0], wi.shape)
    uv = np.zeros((len(mu), 2))
    values = []
    for nonlinear in (False, True):
        ours, theirs = both(mi, {**d, "diffuse_reflectance": rho, "specular_reflectance": 0.0,
                                 "nonlinear": nonlinear})
        values.append(eval_pdf_local(mi, ours, theirs, wi, wo, uv)[2][:, 0])
    r = values[0] / values[1]
    r_int = float(np.median((1 - r) / (rho - r)))
    eta = float(mi.traverse(theirs)["eta"][0])
    t_t1 = values[0] * (1 - r_int) * np.pi * eta ** 2 / rho
    t1 = np.sqrt(t_t1[-1])
    return t_t1[:-1] / t1, r_int


TABLE_CASES = [{**GGX, "alpha": 0.3}, {"type": "roughplastic"},
               {"type": "roughplastic", "alpha": 0.6, "int_ior": 2.4},
               {**GGX, "alpha": 0.02, "int_ior": 1.0, "ext_ior": 1.33},   # η < 1
               {**GGX, "alpha": 0.0}]                                     # clamped to 1e-4


@pytest.mark.parametrize("case", [0, 1, 3] + [pytest.param(k, marks=pytest.mark.slow)
                                              for k in (2, 4)])
def test02_tables_match_mitsuba(mi, case):
    """t(μ), interpolated, at the table's cosines, between them and at random cosines,
    and R_int equal Mitsuba's. Both integrate float32 values of the same integrand with
    the same Gauss–Legendre rule, Mitsuba summing in float32 (up to 16384 terms): the
    largest difference seen is 4e-6 (t) and 1.3e-6 (R_int), reading Mitsuba's through
    its eval included. Tolerance 1e-5."""
    d = TABLE_CASES[case]
    bsdf = load_plugin(d)
    nodes = table_cosines()
    mu = np.concatenate([nodes, (nodes[1:] + nodes[:-1]) / 2,
                         np.random.default_rng(case).uniform(1e-4, 1, 200)])
    t_ref, r_ref = mitsuba_tables(mi, d, mu)
    t = np.asarray(bsdf._transmittance(Float(mu), True), np.float64)
    assert np.allclose(t, t_ref, rtol=0, atol=1e-5)
    assert bsdf.internal_reflectance == pytest.approx(r_ref, abs=1e-5)
    table, r_int = rough_interface(bsdf.distribution, bsdf.alpha, bsdf.eta)
    assert np.all((table >= 0) & (table <= 1)) and 0 < r_int < 1


def test03_tables_verified_values():
    """The values read from Mitsuba for GGX, α = 0.3 (mitsuba-semantics.md, §3)."""
    b = load_plugin({**GGX, "alpha": 0.3})
    t = np.asarray(b._transmittance(Float([1.0, 0.3, 0.6]), True))
    assert np.allclose(t, [0.95454, 0.8190, 0.9111], atol=1e-4)
    assert b.internal_reflectance == pytest.approx(0.40876, abs=1e-5)


CASES = [
    {"type": "roughplastic"},
    {"type": "roughplastic", "alpha": 0.4, "sample_visible": False, "nonlinear": True,
     "diffuse_reflectance": RGB},
    {**GGX, "alpha": 0.3, "nonlinear": True, "diffuse_reflectance": RGB},
    {**GGX, "alpha": 0.05, "sample_visible": False, "specular_reflectance": 0.4},
    {"type": "roughplastic", "alpha": 0.25, "int_ior": 1.0, "ext_ior": 1.33},   # η < 1
    {**GGX, "alpha": 0.2, "diffuse_reflectance": CHECKER,
     "specular_reflectance": {"type": "checkerboard", "color0": 0.9, "color1": 0.3}},
]


@pytest.mark.parametrize("case", range(len(CASES)))
def test04_matches_mitsuba(mi, case):
    """eval, pdf and samples (wo, weight, pdf, delta, eta) equal Mitsuba's on 10⁴ random
    (wi, wo, uv), grazing, below the horizon and on both sides; textured parameters at
    the same uv. float32 on both sides: the half vector's rounding, amplified by the
    slope of a narrow lobe, and the table's (≤ 4e-6, test02) give differences up to 9e-6
    relative in values and 3e-5 in sample weights and densities (whose directions carry
    the microfacet sampling's rounding too); tolerance 1e-4 relative and 1e-6 absolute,
    10 times that for samples."""
    assert_matches_mitsuba(mi, CASES[case], rtol=1e-4, atol=1e-6)


# A dark base (ρ 0.05) makes the two lobes about equally likely.
CHI2_CASES = [({"type": "roughplastic", "alpha": 0.3, "diffuse_reflectance": 0.05},
               [0.48, -0.3, 0.82]),
              ({**GGX, "alpha": 0.3, "diffuse_reflectance": 0.05}, [0.48, -0.3, 0.82]),
              ({"type": "roughplastic", "alpha": 0.5, "sample_visible": False}, [0.9, 0.1, 0.3]),
              ({**GGX, "alpha": 0.3, "sample_visible": False, "diffuse_reflectance": 0.05},
               [0.2, 0.0, 0.98])]


@pytest.mark.parametrize("case", [0, 1] + [pytest.param(k, marks=pytest.mark.slow)
                                           for k in range(2, len(CHI2_CASES))])
def test05_sampling_chi2(case):
    """Samples follow the density (χ²; samples reflected below the surface fail, as the
    density's integral says). Lobes narrower than α 0.3 need a finer grid than the test
    integrates accurately; there the sampler is shown equal to Mitsuba's (test04)."""
    d, wi = CHI2_CASES[case]
    adapter = BSDFAdapter(load_plugin(d), wi)
    # Level 0.01 over the cases (Šidák), at least ALPHA per case.
    assert adapter.chi2(res=(32, 64)) > min(ALPHA, 1 - 0.99 ** (1 / len(CHI2_CASES)))
    wo, weight, pdf = adapter.sample(20_000)
    ok = pdf > 0
    value, pdf_eval = adapter.eval_pdf(array3(wo[ok]))
    # The sample's density and weight are eval_pdf's at its direction (same formulas).
    assert np.allclose(np.asarray(pdf_eval), pdf[ok], rtol=1e-5)
    assert np.allclose(numpy3(value) / pdf[ok, None], weight[ok], rtol=1e-5, atol=1e-7)


def test06_chi2_has_power():
    """The test rejects a roughness off by 10 %: α 0.3 samples against α 0.33's density."""
    d, wi = CHI2_CASES[0]
    wo = BSDFAdapter(load_plugin(d), wi).sample(200_000)[0]
    wrong = BSDFAdapter(load_plugin({**d, "alpha": 0.33}), wi)
    assert chi2_p_value(wo, wrong.pdf, res=(32, 64)) < 1e-6


def test07_white_furnace():
    """A white base (ρ = 1) reflects at most all of the light, at every angle, for both
    distributions, rough and nearly smooth (5 standard errors of the estimate)."""
    for d in ({"type": "roughplastic", "alpha": 0.05}, {**GGX, "alpha": 0.8, "int_ior": 2.4},
              {**GGX, "alpha": 0.3, "nonlinear": True}):
        bsdf = load_plugin({**d, "diffuse_reflectance": 1.0})
        for cos_theta in (1.0, 0.5, 0.02):
            mean, err = albedo(bsdf, cos_theta, n=50_000)
            assert mean <= 1 + 5 * err


def test08_reciprocal():
    """Both lobes are symmetric in wi and wo: f(wi, wo) = f(wo, wi)."""
    for d in (CASES[0], CASES[2], CASES[4]):
        assert_reciprocal(load_plugin(d))


def test09_per_lane_parameters():
    """Instances that differ in α, η and the textures share one kernel, each lane reading
    its own transmittance table; other distributions and sampling methods have kernels
    of their own."""
    assert_per_lane([{"type": "roughplastic", "alpha": 0.05, "diffuse_reflectance": RGB},
                     {"type": "roughplastic", "alpha": 0.4, "int_ior": 2.0,
                      "diffuse_reflectance": CHECKER},
                     {**GGX, "alpha": 0.3},
                     {"type": "roughplastic", "alpha": 0.3, "sample_visible": False},
                     {"type": "roughplastic", "alpha": 0.1, "sample_visible": False,
                      "int_ior": 1.3}], groups=3)


@pytest.mark.parametrize("d,message", [
    ({"alpha": -0.1}, "positive"),
    ({"distribution": "phong"}, "distribution"),
    ({"alpha_u": 0.1, "alpha_v": 0.2}, "anisotropic"),
    ({"alpha": 0.1, "alpha_u": 0.1, "alpha_v": 0.1}, "either"),
    ({"alpha_u": 0.1}, "together"),
    ({"alpha": CHECKER}, "number"),
    ({"int_ior": 1.5, "ext_ior": 1.5}, "differ"),
    ({"int_ior": "unobtainium"}, "unknown material"),
    ({"diffuse_reflectance": {"type": "rgb", "value": [2.0, 0.5, 0.5]}}, "reflectance"),
    ({"sample_visible": 1.5}, "boolean"),
])
def test10_bad_input(d, message):
    with pytest.raises(SceneError, match=message):
        load_plugin({"type": "roughplastic", **d})
