"""``roughconductor``: defaults, eval, pdf and samples against Mitsuba's plugin on the same
inputs (both distributions, isotropic and anisotropic, visible-normal sampling or not,
textured parameters), χ² of its sampling, energy and reciprocity, per-lane parameters and
bad input."""
import re

import numpy as np
import pytest

from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.ior import CONDUCTORS
from gptrace.materials.microfacet import mitsuba_visible_density
from gptrace.materials.roughconductor import RoughConductor

from ..adapters import ALPHA, BSDFAdapter, array3, numpy3, uniform, unit
from ..agreement import DISCRETE, assert_agree, assert_same
from .pairs import (directions, eval_pdf_local, local_at, mi_load, same_sample, sample_local,
                    uv_points)

N = 10_000

CASES = {
    "default": {},
    "beckmann-Au": {"material": "Au", "alpha": 0.3},
    "ggx-Cu": {"distribution": "ggx", "material": "Cu", "alpha": 0.2},
    "beckmann-aniso": {"alpha_u": 0.05, "alpha_v": 0.4, "material": "Al"},
    "ggx-aniso": {"distribution": "ggx", "alpha_u": 0.5, "alpha_v": 0.08,
                  "eta": {"type": "rgb", "value": [0.3, 1.2, 2.0]}, "k": 2.5},
    "beckmann-all-normals": {"alpha": 0.4, "sample_visible": False, "material": "Ag"},
    "ggx-aniso-all-normals": {"distribution": "ggx", "alpha_u": 0.1, "alpha_v": 0.6,
                              "sample_visible": False},
    "specular-reflectance": {"distribution": "ggx", "alpha": 0.15,
                             "specular_reflectance": {"type": "rgb", "value": [0.9, 0.4, 0.6]}},
    "rgb-alpha": {"alpha": {"type": "rgb", "value": [0.1, 0.2, 0.6]}},  # its channel average
    "tiny-alpha": {"distribution": "ggx", "alpha": 1e-3, "material": "Cr"},
}


def rough(**kw):
    return load_plugin({"type": "roughconductor", **kw})


def test01_create_and_defaults():
    """Mitsuba's defaults: Beckmann, alpha 0.1 (one texture for both directions), visible
    normals, the ideal mirror's index (eta 0, k 1) and specular_reflectance 1."""
    bsdf = rough()
    assert isinstance(bsdf, RoughConductor) and bsdf.name == "roughconductor" and bsdf.smooth
    assert bsdf.sides() == (bsdf, None)
    assert bsdf.distribution == "beckmann" and bsdf.sample_visible and bsdf.isotropic
    assert np.array_equal(bsdf.alpha_u.constant, [0.1] * 3)
    assert np.array_equal(bsdf.eta.constant, [0] * 3) and np.array_equal(bsdf.k.constant, [1] * 3)
    assert np.array_equal(bsdf.specular_reflectance.constant, [1] * 3)
    assert np.allclose(rough(material="Au").eta.constant, CONDUCTORS["Au"][0])
    aniso = rough(alpha_u=0.1, alpha_v=0.3, distribution="GGX")  # case-insensitive, as Mitsuba
    assert not aniso.isotropic and aniso.distribution == "ggx"
    assert aniso.static_key() != bsdf.static_key()


@pytest.mark.parametrize("case", list(CASES))
def test02_matches_mitsuba(mi, case):
    """eval and pdf on random (wi, wo), both sides, grazing and normal directions included;
    samples from random wi with the same uniform numbers: wo, weight, pdf, lobe flags."""
    d = {"type": "roughconductor", **CASES[case]}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo = directions(N, 1), directions(N, 2)
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo)
    # Zero on the same lanes (one-sided; wo must see the front of the half vector).
    assert np.array_equal(pdf[:, 0] > 0, ref_pdf[:, 0] > 0)
    assert np.array_equal(value > 0, ref_value > 0)
    # The same float32 formulas, contracted into FMAs differently: the largest relative
    # difference seen is 3e-6 (exp and erf of both renderers' libraries agree to ~1e-6).
    assert_agree(value, ref_value, 2e-5, 1e-7, "eval")
    assert_agree(pdf, ref_pdf, 2e-5, 1e-7, "pdf")

    wi = directions(N, 3)
    s, r = sample_local(mi, ours, theirs, wi)
    assert np.all(~s["ok"][wi[:, 2] <= 0])                  # nothing from behind
    assert_same(s["ok"], r["ok"], "failures", DISCRETE)
    ok = s["ok"] & r["ok"]
    assert ok.sum() > N / 3
    # The microfacet normal is drawn by the same float32 routine (Beckmann's by three
    # Newton steps of an erf inversion): wo agrees to 1e-5 (the largest difference seen
    # is 3e-6). The weight G1(wo, m) F amplifies that by up to 1 / cos θo near grazing wo
    # (seen: 1.3e-4 relative), and a narrow lobe's density varies on the angular scale α,
    # so α = 1e-3 turns it into 1.4e-4 relative: 1e-3 for both (Xeon AVX-512; EPYC AVX2).
    same = same_sample(s, r, 1e-5, "samples", DISCRETE)
    assert_agree(s["weight"][same], r["weight"][same], 1e-3, 1e-6, "weight")
    assert_agree(s["pdf"][same], r["pdf"][same], 1e-3, 0, "pdf")
    assert not s["delta"].any() and not r["delta"][ok].any()
    assert np.all(s["eta"] == 1) and np.all(r["eta"][ok] == 1)
    assert np.all(s["weight"][~s["ok"]] == 0) and np.all(s["pdf"][~s["ok"]] == 0)
    # The sample's density and weight are what eval_pdf gives its direction, up to the
    # rounding of h = normalize(wi + wo) against m (~1e-7), which a lobe as narrow as
    # α = 1e-3 turns into percents of its density: checked for the others.
    if case != "tiny-alpha":
        with mitsuba_visible_density():   # the density sample_local's samples report
            v, p = ours.eval_pdf(local_at(wi[ok]), array3(s["wo"][ok]))
        assert_agree(np.asarray(p), s["pdf"][ok], 2e-4, 0, "sampled pdf", DISCRETE,
                     against="eval_pdf")
        assert_agree(numpy3(v) / s["pdf"][ok, None], s["weight"][ok], 2e-4, 1e-6,
                     "sampled weight", DISCRETE, against="eval_pdf")


@pytest.mark.parametrize("vis", [True, False])
def test03_textured_matches_mitsuba(mi, vis):
    """Checkerboard alpha_u, alpha_v, eta and specular_reflectance at random uv."""
    d = {"type": "roughconductor", "distribution": "ggx", "sample_visible": vis,
         "alpha_u": {"type": "checkerboard", "color0": 0.05, "color1": 0.5},
         "alpha_v": {"type": "checkerboard", "color0": 0.3, "color1": 0.1,
                     "to_uv": np.diag([2.0, 3.0, 1.0, 1.0])},
         "eta": {"type": "checkerboard", "color0": {"type": "rgb", "value": [0.2, 0.5, 0.9]},
                 "color1": 0.7},
         "specular_reflectance": {"type": "checkerboard", "color0": 0.9, "color1": 0.5}}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo, uv = directions(N, 4), directions(N, 5), uv_points(N, 6)
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo, uv)
    # As test02; uv on a cell boundary may round either way in each renderer.
    assert_agree(value, ref_value, 1e-4, 1e-7, "eval", DISCRETE)
    assert_agree(pdf, ref_pdf, 1e-4, 1e-7, "pdf", DISCRETE)
    s, r = sample_local(mi, ours, theirs, wi, uv)
    same = same_sample(s, r, 1e-4, "samples", DISCRETE)
    assert_agree(s["weight"][same], r["weight"][same], 1e-4, 1e-6, "weight", DISCRETE)
    assert len(np.unique(np.round(pdf[pdf[:, 0] > 0, 0], 3))) > 100  # the roughness varies


CHI2_CASES = [("beckmann", 0.4, 0.4, True), ("ggx", 0.3, 0.3, True),
              ("beckmann", 0.2, 0.6, True), ("ggx", 0.6, 0.25, False),
              ("beckmann", 0.5, 0.5, False)]
CHI2_WI = [unit([0.4, -0.2, 0.9]), unit([0.9, 0.3, 0.15])]


@pytest.mark.parametrize("dist,au,av,vis", CHI2_CASES)
def test04_sampling_chi2(dist, au, av, vis):
    """Sampled wo follow pdf (χ²), at a steep and a grazing wi; samples land only where
    the density is positive. Narrower lobes need a finer grid than the test integrates
    accurately; there sampling is shown equal to Mitsuba's pointwise (test02)."""
    alpha = {"alpha": au} if au == av else {"alpha_u": au, "alpha_v": av}
    bsdf = rough(distribution=dist, sample_visible=vis, material="Cu", **alpha)
    for wi in CHI2_WI:
        # Level ALPHA per case, of 10 tests: a correct sampler fails about 1 % of runs
        # of the whole set (but the seeds are fixed, so the outcome is deterministic).
        assert BSDFAdapter(bsdf, wi).chi2(n=100_000, res=(32, 16)) > ALPHA


def test05_white_furnace_and_reciprocity():
    """With F = 1 (the default index) the albedo ∫ f |cos θo| dωo, estimated from the
    sample weights, is at most 1 (single scattering loses what shadowing-masking stops
    and what reflects below the horizon: at α = 0.8 more than half), and agrees with the
    estimate from eval under uniform hemisphere sampling. f(wi, wo) = f(wo, wi) (the
    model is reciprocal)."""
    rng = np.random.default_rng(8)
    n = 100_000
    for dist in ("beckmann", "ggx"):
        for alpha in (0.05, 0.3, 0.8):
            bsdf = rough(distribution=dist, alpha=alpha)
            for wi in (unit([0.0, 0.0, 1.0]), unit([0.7, 0.2, 0.3]), unit([1.0, 0.0, 0.05])):
                _, weight, _ = BSDFAdapter(bsdf, wi).sample(n, seed=9)
                albedo, se = weight[:, 0].mean(), weight[:, 0].std() / np.sqrt(n)
                assert albedo <= 1 + 4 * se + 1e-6, (dist, alpha, wi, albedo)
                if alpha == 0.05 and wi[2] == 1:
                    assert albedo > 0.99  # a smooth surface seen from above hardly masks
                # The same integral from uniform directions on the hemisphere.
                wo = unit(rng.normal(size=(n, 3)))
                wo[:, 2] = np.abs(wo[:, 2])
                v = numpy3(BSDFAdapter(bsdf, wi).eval_pdf(array3(wo))[0])[:, 0] * 2 * np.pi
                if alpha >= 0.3:  # narrower lobes are too rarely hit by uniform samples
                    assert abs(v.mean() - albedo) < 5 * (v.std() / np.sqrt(n) + se)
    bsdf = rough(distribution="ggx", alpha_u=0.2, alpha_v=0.5, material="Au")
    wi, wo = directions(N, 10), directions(N, 11)
    both = (wi[:, 2] > 1e-3) & (wo[:, 2] > 1e-3)
    wi, wo = wi[both], wo[both]
    f_io = numpy3(bsdf.eval_pdf(local_at(wi), array3(wo))[0]) / wo[:, 2:]
    f_oi = numpy3(bsdf.eval_pdf(local_at(wo), array3(wi))[0]) / wi[:, 2:]
    assert np.count_nonzero(f_io[:, 0]) > N / 5
    # float32; dividing by a cosine near 1e-3 amplifies the rounding of the half vector.
    assert np.allclose(f_io, f_oi, rtol=1e-4, atol=1e-6)


def test06_per_lane_parameters():
    """Rough conductors that differ only in roughness and index share one kernel (their
    parameters gathered per lane), and give on each lane what each gives alone; a
    different distribution or anisotropy gets a kernel of its own."""
    a = rough(alpha=0.1, material="Au")
    b = rough(alpha=0.4, eta={"type": "rgb", "value": [1.5, 1.0, 0.5]}, k=2.0)
    c = rough(distribution="ggx", alpha_u=0.2, alpha_v=0.05)
    table = BSDFTable([a, b, c], [a, b, c])
    assert len(table.table.groups) == 2
    n = 3 * 512
    lane = np.arange(n) % 3
    wi, wo = directions(n, 12), directions(n, 13)
    si = local_at(wi)
    si.shape = dr.arange(UInt32, n) % 3
    value, pdf = table.eval_pdf(si, array3(wo))
    u1, u2 = uniform(n, 14)
    bs, weight = table.sample(si, u1, u2)
    u1, u2 = np.asarray(u1), np.stack([np.asarray(u2.x), np.asarray(u2.y)])
    alone = []
    for k, bsdf in enumerate((a, b, c)):
        m = lane == k
        alone.append((m, *bsdf.eval_pdf(local_at(wi[m]), array3(wo[m])),
                      *bsdf.sample(local_at(wi[m]), Float(u1[m]), Array2f(*u2[:, m]))))
    dr.eval(value, pdf, bs, weight, alone)  # evaluated together: fewer kernels
    for m, v1, p1, bs1, w1 in alone:
        # The same float32 arithmetic, with parameters gathered instead of literals.
        assert np.allclose(numpy3(value)[m], numpy3(v1), rtol=1e-5, atol=1e-8)
        assert np.allclose(np.asarray(pdf)[m], np.asarray(p1), rtol=1e-5, atol=1e-8)
        assert np.allclose(numpy3(weight)[m], numpy3(w1), rtol=1e-5, atol=1e-7)
        ok = np.asarray(bs1.pdf) > 0  # elsewhere wo is undefined
        assert np.array_equal(np.asarray(bs.pdf)[m] > 0, ok)
        assert np.allclose(numpy3(bs.wo)[m][ok], numpy3(bs1.wo)[ok], rtol=0, atol=1e-6)


@pytest.mark.parametrize("d,message", [
    ({"alpha": 0.1, "alpha_u": 0.1, "alpha_v": 0.2}, "either 'alpha' or 'alpha_u'/'alpha_v'"),
    ({"alpha_u": 0.1}, "must be given together"),
    ({"distribution": "phong"}, "'phong' is not 'beckmann' or 'ggx'"),
    ({"material": "Cu", "eta": 0.5}, "not both"),
    ({"material": "Xx"}, "unknown conductor material 'Xx'"),
    ({"specular_reflectance": {"type": "rgb", "value": [0.5, 1.5, 0.5]}}, "must lie in"),
    ({"sample_visible": "yes"}, "must be a boolean"),
])
def test07_bad_input(mi, d, message):
    """gptrace rejects what Mitsuba rejects, with a message naming the parameter."""
    with pytest.raises(SceneError, match=re.escape(message)):
        rough(**d)
    with pytest.raises(Exception):
        mi.load_dict({"type": "roughconductor", **d})


def test08_negative_alpha_rejected():
    """A negative roughness is an error (Mitsuba clamps it silently to 1e-4, as it does
    alpha = 0, which gptrace accepts and clamps alike)."""
    with pytest.raises(SceneError, match="'alpha' must be positive"):
        rough(alpha=-0.1)
    wi, wo = directions(N, 15), directions(N, 16)
    for dist in ("beckmann", "ggx"):
        zero = rough(alpha=0.0, distribution=dist).eval_pdf(local_at(wi), array3(wo))
        clamped = rough(alpha=1e-4, distribution=dist).eval_pdf(local_at(wi), array3(wo))
        assert np.array_equal(numpy3(zero[0]), numpy3(clamped[0]))
        assert np.array_equal(np.asarray(zero[1]), np.asarray(clamped[1]))
