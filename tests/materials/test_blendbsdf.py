"""``blendbsdf``: defaults and bad input, eval and pdf against Mitsuba's plugin, samples
against Mitsuba's on the same inputs (equal for non-delta lobes; for delta lobes the
density and weight that make the estimator unbiased, where Mitsuba's differ by its
formula), χ² of the sampling, energy, reciprocity and per-lane parameters."""
import re

import numpy as np
import pytest

from gptrace.backend import Array2f, Float
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.blendbsdf import BlendBSDF

from ..adapters import ALPHA, array3, local_interaction, numpy3, uniform, unit
from ..agreement import assert_agree
from .pairs import (CHECKER, DIFFUSE, ROUGH, assert_per_lane, assert_samples_match, directions,
                    eval_pdf_both, interactions, mi_load, reciprocal, rgb, sample_both,
                    smooth_part_chi2, uv_points)

N = 10_000
CONDUCTOR = {"type": "conductor", "material": "Cu"}
PLASTIC = {"type": "plastic", "diffuse_reflectance": rgb([0.6, 0.3, 0.1])}

#: name -> (weight, first BSDF, second BSDF)
CASES = {
    "diffuse-rough": (0.3, DIFFUSE, ROUGH),
    "textured": (CHECKER, ROUGH, DIFFUSE),
    "rgb-weight": (rgb([0.1, 0.5, 0.6]), DIFFUSE, PLASTIC),
    "over-one": (1.7, DIFFUSE, ROUGH),      # clamped to 1: the second BSDF alone
    "below-zero": (-0.4, DIFFUSE, ROUGH),   # clamped to 0: the first alone
    "conductor-diffuse": (0.4, CONDUCTOR, DIFFUSE),
    "plastic-dielectric": (0.5, {"type": "plastic"}, {"type": "dielectric"}),
    "twosided": (0.5, {"type": "twosided", "bsdf": DIFFUSE}, ROUGH),
}


def blend(weight, a, b):
    return {"type": "blendbsdf", "weight": weight, "a": a, "b": b}


def test01_create_and_defaults():
    """The nested BSDFs in the order given (the first is blended with 1 - weight, as in
    Mitsuba, whatever their names); smooth when either is."""
    b = load_plugin({"type": "blendbsdf", "weight": 0.25, "zz": DIFFUSE, "aa": ROUGH})
    assert isinstance(b, BlendBSDF) and b.name == "blendbsdf" and b.smooth
    assert b.bsdf_0.name == "diffuse" and b.bsdf_1.name == "roughconductor"
    assert np.array_equal(b.weight.constant, [0.25] * 3) and b.sides() == (b, None)
    assert load_plugin(blend(0.5, CONDUCTOR, DIFFUSE)).smooth
    delta = load_plugin(blend(0.5, CONDUCTOR, {"type": "dielectric"}))
    assert not delta.smooth and delta.static_key() != b.static_key()


@pytest.mark.parametrize("d,message", [
    ({"a": DIFFUSE, "b": DIFFUSE}, "missing required parameter 'weight'"),
    ({"weight": 0.5, "a": DIFFUSE}, "needs exactly 2 nested bsdf plugin(s) (got 1)"),
    ({"weight": 0.5, "a": DIFFUSE, "b": DIFFUSE, "c": DIFFUSE},
     "needs exactly 2 nested bsdf plugin(s) (got 3)"),
    ({"weight": "half", "a": DIFFUSE, "b": DIFFUSE}, "'weight'"),
    ({"weight": 0.5, "a": DIFFUSE, "b": DIFFUSE, "alpha": 0.1}, "unsupported parameter(s) 'alpha'"),
])
def test02_bad_input(mi, d, message):
    """Mitsuba rejects the same inputs (checked here too, but for a missing ``weight``:
    Mitsuba 3.9.1's error path for it corrupts memory, and repeated loads, or one late in
    a long process, crash it with a segmentation fault)."""
    with pytest.raises(SceneError, match=re.escape(message)):
        load_plugin({"type": "blendbsdf", **d})
    if "weight" in d:
        with pytest.raises(Exception):
            mi.load_dict({"type": "blendbsdf", **d})


@pytest.mark.parametrize("case", list(CASES))
def test03_eval_pdf_matches_mitsuba(mi, case):
    """eval and pdf, the weighted sums of the nested BSDFs', on random (wi, wo) on both
    sides (grazing and normal directions included) at random uv."""
    d = blend(*CASES[case])
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo, uv = directions(N, 1), directions(N, 2), uv_points(N, 3)
    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs,
                                                   interactions(mi, wi, uv), wo)
    # Mitsuba's roughplastic has a NaN density for wi in the tangent plane; gptrace's 0.
    nan = np.isnan(ref_pdf)
    assert np.all(wi[nan, 2] == 0) and np.all(pdf[nan] == 0)
    # The nested BSDFs' float32 formulas, blended alike: the largest difference seen is
    # 3e-6 relative (the rough conductor's; Xeon AVX-512 and EPYC AVX2).
    assert_agree(value, ref_value, 2e-5, 1e-7, "eval")
    assert_agree(pdf[~nan], ref_pdf[~nan], 2e-5, 1e-7, "pdf")
    assert np.array_equal(pdf[~nan] > 0, ref_pdf[~nan] > 0)


@pytest.mark.parametrize("case", list(CASES))
def test04_samples_match_mitsuba(mi, case):
    """With the same uniform numbers both choose the same BSDF and direction. A
    non-delta sample has Mitsuba's density (the mixture pdf, = eval_pdf's) and weight
    (blend value / mixture pdf). A delta sample has the chosen BSDF's own weight and its
    probability times the selection probability; Mitsuba's adds the other BSDF's density
    p_o and value v_o there: pdf = q pdf_k + (1 - q) p_o, weight = (q pdf_k weight_k +
    (1 - q) v_o) / pdf, which is checked too."""
    weight, a, b = CASES[case]
    d = blend(weight, a, b)
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, uv = directions(N, 4), uv_points(N, 5)
    both = interactions(mi, wi, uv)
    s, r = sample_both(mi, ours, theirs, both)
    smooth = ~s["delta"]
    # The nested samplers' tolerances (test_roughconductor: 1e-5 in wo, 1e-3 relative in
    # the weight and density of a sample near grazing).
    assert_samples_match({k: v[smooth] for k, v in s.items()},
                         {k: v[smooth] for k, v in r.items()}, 1e-3, 1e-5, case)
    ok = s["ok"] & r["ok"]
    if ours.smooth:  # the non-delta sample's density is eval_pdf's (as MIS needs)
        _, p = ours.eval_pdf(both[0], array3(s["wo"]))
        assert_agree(np.asarray(p)[ok & smooth], s["pdf"][ok & smooth], 2e-5, 1e-7,
                     "pdf vs eval_pdf", against="eval_pdf")

    delta = ok & s["delta"]
    if not delta.any():
        return
    assert np.array_equal(s["wo"][delta], r["wo"][delta]) and np.all(r["delta"][delta])
    w = np.clip(np.broadcast_to(np.asarray(ours.weight.eval_1(both[0])), (N,)), 0, 1)[delta]
    u1, u2 = uniform(N, 5)
    u = np.asarray(u1)[delta]
    first = u <= w                                     # the second BSDF was chosen
    q = np.where(first, w, 1 - w)
    # The chosen BSDF alone, with Mitsuba's rescaled u1, gives the same sample.
    kids = [load_plugin(a), load_plugin(b)]
    si = local_interaction(wi[delta])
    si.uv = Array2f(*np.float32(uv[delta]).T)
    one = np.float32(1)  # float32 arithmetic, as the plugin's
    u_kid = np.where(first, u / np.where(w > 0, w, one), (u - w) / np.where(w < 1, one - w, one))
    chosen = [kid.sample(si, Float(u_kid), Array2f(np.asarray(u2.x)[delta],
                                                          np.asarray(u2.y)[delta]))
              for kid in kids]
    pdf_k = np.where(first, np.asarray(chosen[1][0].pdf), np.asarray(chosen[0][0].pdf))
    weight_k = np.where(first[:, None], numpy3(chosen[1][1]), numpy3(chosen[0][1]))
    # float32 products of the same values.
    assert_agree(s["pdf"][delta], q * pdf_k, 1e-5, 1e-7, "delta pdf", against="the chosen BSDF")
    assert_agree(s["weight"][delta], weight_k, 1e-5, 1e-7, "delta weight",
                 against="the chosen BSDF")
    other = [kid.eval_pdf(si, array3(s["wo"][delta])) for kid in kids]
    v_o = np.where(first[:, None], numpy3(other[0][0]), numpy3(other[1][0]))
    p_o = np.where(first, np.asarray(other[0][1]), np.asarray(other[1][1]))
    mi_pdf = q * pdf_k + (1 - q) * p_o
    assert_agree(r["pdf"][delta], mi_pdf, 1e-5, 1e-7, "Mitsuba's delta pdf",
                 against="its formula")
    assert_agree(r["weight"][delta], (q[:, None] * pdf_k[:, None] * weight_k +
                                      (1 - q[:, None]) * v_o) / mi_pdf[:, None],
                 1e-5, 1e-7, "Mitsuba's delta weight", against="its formula")


@pytest.mark.parametrize("case,wi", [("diffuse-rough", [0.3, 0.2, 0.9]),
                                     ("textured", [0.8, -0.3, 0.4]),
                                     ("rgb-weight", [0.1, 0.6, 0.5]),
                                     ("conductor-diffuse", [0.5, 0.1, 0.7]),
                                     ("twosided", [0.2, -0.4, -0.7])])
def test05_sampling_chi2(case, wi):
    """Non-delta samples follow the mixture pdf (χ²): the density eval_pdf reports is
    the one sample draws from (delta samples count as failed)."""
    assert smooth_part_chi2(load_plugin(blend(*CASES[case])), wi) > ALPHA


def test06_energy_and_reciprocity():
    """The albedo (mean sample weight) is the blend of the nested albedos, at most 1,
    also with a delta child; f(wi, wo) = f(wo, wi)."""
    n = 100_000
    white = {"type": "diffuse", "reflectance": 1.0}
    for wi in ([0, 0, 1], [0.7, 0.2, 0.3]):
        si = local_interaction(np.broadcast_to(unit(wi), (n, 3)))
        parts = [numpy3(load_plugin(k).sample(si, *uniform(n, 9))[1]).mean(axis=0)
                 for k in (ROUGH, DIFFUSE)]
        for w in (0.0, 0.35, 1.0):
            b = load_plugin(blend(w, {"type": "conductor"}, white))  # both of albedo 1
            _, weight = b.sample(si, *uniform(n, 7))
            assert np.allclose(numpy3(weight)[:, 0].mean(), 1.0, rtol=0, atol=1e-5)
            _, weight = load_plugin(blend(w, ROUGH, DIFFUSE)).sample(si, *uniform(n, 8))
            albedo = numpy3(weight).mean(axis=0)
            assert np.all(albedo <= 1)
            # Independent estimates of 100 000 samples each: a few % apart at most.
            assert np.allclose(albedo, (1 - w) * parts[0] + w * parts[1], rtol=0.03)
    f_io, f_oi = reciprocal(load_plugin(blend(CHECKER, ROUGH, PLASTIC)))
    assert np.count_nonzero(f_io[:, 0]) > N / 5
    # float32; dividing by a cosine near 1e-3 amplifies the rounding of the half vector.
    assert np.allclose(f_io, f_oi, rtol=1e-4, atol=1e-6)


def test07_per_lane_parameters():
    """Blends of different weights and nested BSDFs share one kernel; each lane gets its
    own blend, in eval and in sample."""
    assert_per_lane([load_plugin(blend(0.3, DIFFUSE, ROUGH)),
                     load_plugin(blend(CHECKER, PLASTIC, {"type": "diffuse"}))], 2048)
