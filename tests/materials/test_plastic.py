"""``plastic``: eval, pdf and sample pointwise against Mitsuba's plugin (textured
parameters too), the diffuse lobe's sampling (χ²), its albedo (white furnace) and
reciprocity, per-lane parameters, and the errors for bad input.

The assertions that compare a BSDF with Mitsuba's on the same inputs (built on
``test_conductor``'s helpers) serve ``test_roughplastic.py`` as well."""
import numpy as np
import pytest

from gptrace.backend import Float, UInt32, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.fresnel import fresnel, fresnel_diffuse_reflectance
from gptrace.materials.plastic import Plastic

from ..adapters import (ALPHA, BSDFAdapter, array3, chi2_p_value, local_interaction, numpy3,
                        uniform, unit)
from ..agreement import DISCRETE, agreeing, assert_agree, assert_same
from .pairs import directions, eval_pdf_local, local_at, mi_load, sample_local, uv_points

N = 10_000
RGB = {"type": "rgb", "value": [0.9, 0.3, 0.1]}
CHECKER = {"type": "checkerboard", "color0": {"type": "rgb", "value": [0.8, 0.5, 0.1]},
           "color1": 0.05}


# --- Comparing a BSDF with Mitsuba's --------------------------------------------------

def both(mi, d: dict):
    """(gptrace's plugin, Mitsuba's) of the BSDF dict ``d``."""
    return load_plugin(d), mi_load(mi, d)


def assert_matches_mitsuba(mi, d: dict, rtol: float, atol: float, n: int = N, seed: int = 0):
    """eval, pdf and sample of ``d`` against Mitsuba's on n random (wi, wo, uv).

    Where ``wo`` lies below the surface gptrace's density is 0 (Mitsuba's eval_pdf and
    sample leave roughplastic's density formula unmasked there); the value, and the sample
    weight, are 0 in both."""
    ours, theirs = both(mi, d)
    wi, wo, uv = directions(n, seed), directions(n, seed + 1), uv_points(n, seed + 2)
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo, uv)
    pdf, ref_pdf = pdf[:, 0], ref_pdf[:, 0]
    assert_agree(value, ref_value, rtol, atol, "eval")
    up = (wi[:, 2] > 0) & (wo[:, 2] > 0)
    assert np.all(value[~up] == 0) and np.all(pdf[~up] == 0)
    assert_agree(pdf[up], ref_pdf[up], rtol, atol, "pdf")

    got, ref = sample_local(mi, ours, theirs, wi, uv, seed + 3)
    front = wi[:, 2] > 0
    assert np.all(got["pdf"][~front] == 0) and np.all(got["weight"][~front] == 0)
    assert_same(got["delta"][front], ref["delta"][front], "lobe", DISCRETE)
    assert np.all(got["eta"] == 1) and np.all(ref["eta"] == 1)
    # The same lobe, chosen with the same u1, and the same direction, up to the
    # rounding of the microfacet sampling (float32, contracted differently); u1 within an
    # ulp of the lobe threshold may choose the other lobe.
    assert_agree(got["wo"][front], ref["wo"][front], 0, 1e-4, "sampled wo", DISCRETE)
    same = ~front | agreeing(got["wo"], ref["wo"], 0, 1e-4) & (got["delta"] == ref["delta"])
    assert_agree(got["weight"][same], ref["weight"][same], 10 * rtol, atol, "sample weight")
    kept = same & front & (ref["wo"][:, 2] > 0)
    assert_agree(got["pdf"][kept], ref["pdf"][kept], 10 * rtol, atol, "sample pdf")
    return ours


def assert_reciprocal(bsdf, n: int = 4000, seed: int = 11, rtol: float = 1e-4):
    """f(wi, wo) = f(wo, wi) on the upper hemisphere (eval is f |cos θo|)."""
    wi, wo = directions(n, seed), directions(n, seed + 1)
    wi[:, 2], wo[:, 2] = np.abs(wi[:, 2]), np.abs(wo[:, 2])
    ok = (wi[:, 2] > 1e-3) & (wo[:, 2] > 1e-3)  # f itself, divided by cos, stays accurate
    wi, wo = wi[ok], wo[ok]
    f_io = numpy3(bsdf.eval(local_interaction(wi), array3(wo))) / wo[:, 2:]
    f_oi = numpy3(bsdf.eval(local_interaction(wo), array3(wi))) / wi[:, 2:]
    assert np.allclose(f_io, f_oi, rtol=rtol, atol=1e-6)


def albedo(bsdf, cos_theta: float, n: int = 200_000, seed: int = 2):
    """(mean, standard error) of the sample weight from wi at ``cos_theta``: the
    directional albedo, averaged over the channels."""
    wi = [np.sqrt(1 - cos_theta ** 2), 0.0, cos_theta]
    _, weight, _ = BSDFAdapter(bsdf, wi).sample(n, seed)
    w = weight.mean(axis=1)
    return w.mean(), w.std() / np.sqrt(n)


def sample_with_lobes(bsdf, wi, n: int = 200_000, seed: int = 1):
    """(wo (n, 3), delta (n,)): directions sampled from ``wi``; delta samples and failed
    ones have NaN wo."""
    u1, u2 = uniform(n, seed)
    bs, _ = bsdf.sample(BSDFAdapter(bsdf, wi).interaction(n), u1, u2)
    dr.eval(bs)
    wo = numpy3(bs.wo)
    delta = np.broadcast_to(np.asarray(bs.delta), (n,))
    wo[delta | ~(np.asarray(bs.pdf) > 0)] = np.nan
    return wo, delta


# --- plastic ----------------------------------------------------------------------------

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


def assert_per_lane(ds: list[dict], groups: int, n: int = 4096):
    """Instances of ``ds`` in one BSDF table, lanes alternating between them: eval_pdf
    and sample on each lane equal the instance's own (same formulas, gathered instead
    of literal parameters: 1e-5 relative)."""
    bsdfs = [load_plugin(d) for d in ds]
    table = BSDFTable(bsdfs, bsdfs)
    assert len(table.table.groups) == groups
    wi, wo, uv = directions(n, 21), directions(n, 22), uv_points(n, 23)
    si = local_at(wi, uv)
    si.shape = dr.arange(UInt32, n) % len(bsdfs)
    value, pdf = table.eval_pdf(si, array3(wo))
    u1, u2 = uniform(n, 24)
    bs, weight = table.sample(si, u1, u2)
    dr.eval(value, pdf, bs, weight)  # one kernel, not one per array read
    lane = np.arange(n) % len(bsdfs)
    for k, b in enumerate(bsdfs):
        v_k, p_k = b.eval_pdf(local_at(wi, uv), array3(wo))
        bs_k, w_k = b.sample(local_at(wi, uv), u1, u2)
        dr.eval(v_k, p_k, bs_k, w_k)
        here = lane == k
        sampled = here & (np.asarray(bs_k.pdf) > 0)  # elsewhere wo is arbitrary
        for got, ref, lanes in ((numpy3(value), numpy3(v_k), here),
                                (np.asarray(pdf), np.asarray(p_k), here),
                                (numpy3(weight), numpy3(w_k), here),
                                (numpy3(bs.wo), numpy3(bs_k.wo), sampled)):
            assert np.allclose(got[lanes], ref[lanes], rtol=1e-5, atol=1e-6), b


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
