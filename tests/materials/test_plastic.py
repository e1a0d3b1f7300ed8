"""``plastic``: eval, pdf and sample pointwise against Mitsuba's plugin (textured
parameters too), the diffuse lobe's sampling (χ²), its albedo (white furnace) and
reciprocity, per-lane parameters, and the errors for bad input."""
import numpy as np
import pytest

from gptrace.backend import Float
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.fresnel import fresnel, fresnel_diffuse_reflectance
from gptrace.materials.plastic import Plastic

from ..adapters import ALPHA, BSDFAdapter, chi2_p_value, unit
from .plastics import (CHECKER, RGB, albedo, assert_matches_mitsuba, assert_per_lane,
                       assert_reciprocal, both, sample_with_lobes)


def test01_create_and_defaults():
    """Mitsuba's defaults: polypropylene (1.49) in air (1.000277), ρ 0.5, specular 1,
    linear; the specular weight from the textures' means."""
    b = load_plugin({"type": "plastic"})
    assert isinstance(b, Plastic) and b.smooth and b.sides() == (b, None)
    assert b.eta == pytest.approx(1.49 / 1.000277, rel=1e-7)
    assert np.array_equal(b.diffuse_reflectance.constant, [0.5] * 3)
    assert np.array_equal(b.specular_reflectance.constant, [1.0] * 3)
    assert not b.nonlinear and b.static_key() == (False,)
    assert b.specular_weight == pytest.approx(1 / 1.5)
    assert b.fdr_int == pytest.approx(fresnel_diffuse_reflectance(1 / b.eta), rel=1e-6)
    t = load_plugin({"type": "plastic", "diffuse_reflectance": CHECKER, "int_ior": "diamond"})
    assert t.eta == pytest.approx(2.419 / 1.000277, rel=1e-7)
    d_mean = (np.mean([0.8, 0.5, 0.1]) + 0.05) / 2  # the checkerboard's mean
    assert t.specular_weight == pytest.approx(1 / (d_mean + 1))


def test02_eta_matches_mitsuba(mi):
    for d in ({"type": "plastic"}, {"type": "plastic", "int_ior": 1.9, "ext_ior": "water"}):
        ours, theirs = both(mi, d)
        assert ours.eta == mi.traverse(theirs)["eta"]


CASES = [
    {"type": "plastic"},
    {"type": "plastic", "diffuse_reflectance": RGB, "int_ior": 1.9, "nonlinear": True},
    {"type": "plastic", "diffuse_reflectance": 0.8, "specular_reflectance": 0.3,
     "int_ior": 1.0, "ext_ior": 1.5},                   # η < 1: light enters a denser medium
    {"type": "plastic", "diffuse_reflectance": 0.0},     # specular only
    {"type": "plastic", "diffuse_reflectance": CHECKER, "nonlinear": True,
     "specular_reflectance": {"type": "checkerboard", "color0": 0.9, "color1": 0.4}},
]


@pytest.mark.parametrize("case", range(len(CASES)))
def test03_matches_mitsuba(mi, case):
    """eval, pdf and samples (wo, weight, pdf, delta, eta) equal Mitsuba's on 10⁴ random
    (wi, wo, uv), grazing, below the horizon and on both sides; textured parameters are
    evaluated at the same uv. Both evaluate the same float32 formulas, contracted and
    ordered differently: the largest differences seen are 3e-7 relative in values and
    weights, and 3e-8 absolute in densities (Mitsuba's eval_pdf takes pd / (ps + pd) where
    its sample takes 1 − ps); the tolerance is 2e-5 relative and 1e-7 absolute."""
    ours = assert_matches_mitsuba(mi, CASES[case], rtol=2e-5, atol=1e-7)
    if case == 3:
        # ρ = 0: only the mirror is sampled, with probability 1.
        _, delta = sample_with_lobes(ours, [0.3, 0.0, 0.9], n=1000)
        assert delta.all()


def test04_diffuse_sampling_chi2():
    """The diffuse lobe's samples follow its density (χ², delta samples counted as
    failed); the share of delta samples is the specular probability F w / (F w + (1 −
    F)(1 − w)) (binomial, 5 standard errors)."""
    for d, wi in (({"type": "plastic"}, [0.6, -0.3, 0.74]),
                  ({"type": "plastic", "diffuse_reflectance": RGB, "int_ior": 1.9},
                   [0.995, 0.0, 0.0999])):
        bsdf = load_plugin(d)
        wo, delta = sample_with_lobes(bsdf, wi)
        assert chi2_p_value(wo, BSDFAdapter(bsdf, wi).pdf, what="diffuse samples") > ALPHA
        f = float(np.asarray(fresnel(Float(unit(wi)[2]), bsdf.eta)[0])[0])
        w = bsdf.specular_weight
        ps = f * w / (f * w + (1 - f) * (1 - w))
        assert abs(delta.mean() - ps) < 5 * np.sqrt(ps * (1 - ps) / len(delta))


def test05_white_furnace():
    """The albedo is F(cos θi) + ρ (1 − F(cos θi)) (1 − Fdr_ext) / (η² (1 − Fdr_int))
    (5 standard errors), Fdr_ext the exact hemispherical average of F. Mitsuba's fit of
    Fdr_int (Egan and Hilgeman) is 0.08 % above the exact value, so at ρ = 1 the albedo
    exceeds 1, by at most 0.12 % (with the default indices); the nonlinear model is
    darker."""
    mu = (np.arange(200_000) + 0.5) / 200_000
    for rho in (1.0, 0.6):
        bsdf = load_plugin({"type": "plastic", "diffuse_reflectance": rho})
        F = lambda c: np.asarray(fresnel(Float(c), bsdf.eta)[0], np.float64)  # noqa: E731
        fdr_ext = 2 * np.mean(F(mu) * mu)
        dark = load_plugin({"type": "plastic", "diffuse_reflectance": rho, "nonlinear": True})
        for cos_theta in (1.0, 0.5, 0.1, 0.01):
            f_i = float(F(np.array([cos_theta]))[0])
            expected = f_i + rho * (1 - f_i) * (1 - fdr_ext) / (
                bsdf.eta ** 2 * (1 - bsdf.fdr_int))
            mean, err = albedo(bsdf, cos_theta)
            assert abs(mean - expected) < 5 * err + 1e-6
            assert mean <= 1.0012 + 5 * err
            dark_mean, dark_err = albedo(dark, cos_theta)
            assert dark_mean <= mean + 5 * (err + dark_err)


def test06_reciprocal():
    """The diffuse lobe is symmetric in wi and wo: f(wi, wo) = f(wo, wi)."""
    for d in CASES[:3]:
        assert_reciprocal(load_plugin(d), rtol=1e-5)


def test07_per_lane_parameters():
    """Plastics that differ in indices and reflectances share one kernel (nonlinear
    ones have their own); each lane gets the values of its own instance."""
    ds = [{"type": "plastic", "diffuse_reflectance": RGB},
          {"type": "plastic", "int_ior": 2.0, "specular_reflectance": 0.5},
          {"type": "plastic", "diffuse_reflectance": CHECKER, "nonlinear": True},
          {"type": "plastic", "int_ior": 1.2, "nonlinear": True}]
    assert_per_lane(ds, groups=2)


@pytest.mark.parametrize("d,message", [
    ({"int_ior": "unobtainium"}, "unknown material"),
    ({"ext_ior": -1.0}, "positive"),
    ({"diffuse_reflectance": {"type": "rgb", "value": [1.5, 0.5, 0.5]}}, "reflectance"),
    ({"specular_reflectance": {"type": "rgb", "value": [0.5, -0.1, 0.2]}}, "reflectance"),
    ({"nonlinear": "maybe"}, "boolean"),
    ({"alpha": 0.1}, "unsupported parameter"),
])
def test08_bad_input(d, message):
    with pytest.raises(SceneError, match=message):
        load_plugin({"type": "plastic", **d})
