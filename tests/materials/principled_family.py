"""What the tests of ``principled`` and ``principledthin`` share: their dicts, a BSDF
against Mitsuba's on the same inputs (built on :mod:`tests.materials.glass`), sampling
against the density (χ²), the directional albedo, reciprocity and per-lane
parameters."""
import numpy as np

from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.validation.stats import chi2_test

from ..adapters import (ALPHA, BSDFAdapter, array3, assert_no_samples_where_pdf_is_zero,
                        frame_towards, local_interaction, numpy3, uniform)
from ..agreement import DISCRETE, assert_agree, assert_same
from ..chi2 import direction_histograms
from .glass import both, directions, eval_pdf_both, interaction, sample_both, uniforms

N = 10_000
#: Tolerances against Mitsuba (test04): relative, with an absolute floor for values near 0.
RTOL, ATOL = 1e-5, 1e-6
#: Sample weights and densities: away from grazing, and where wi or wo grazes.
RTOL_SAMPLE, RTOL_GRAZING, GRAZING = 3e-4, 1e-2, 1e-2


RGB = {"type": "rgb", "value": [0.9, 0.4, 0.2]}


def principled(**params):
    return {"type": "principled", **params}


def checker(c0, c1, scale=4.0):
    return {"type": "checkerboard", "color0": c0, "color1": c1,
            "to_uv": np.diag([scale, scale, 1.0, 1.0])}


def assert_matches_mitsuba(mi, d: dict, seed: int):
    """10⁴ incident directions on both sides (normal, grazing to |cos θ| = 1e-5, near the
    critical angle), uv on a checkerboard, the same uniform numbers in both renderers:

    - eval and pdf at uniformly random directions and at Mitsuba's samples (where the
      lobes have their mass) agree to 1e-5 relative (1e-6 absolute): both compute the
      same float32 formulas, contracted differently (the largest difference seen is
      9e-7 relative);
    - the samples are valid (weight > 0) on the same lanes, with the same eta, and the
      same direction to 1e-5 on all but 0.1 % of them (the visible-normal sampling's
      rounding; 9e-6 seen), to 1e-4 on all: the far tail of a narrow lobe (α = 0.006,
      ``principledthin``'s transmission) maps the disk's rim, where sqrt(1 − r²)
      cancels, onto wo (6e-5 seen);
    - on the lanes whose directions agree to 1e-5, weight and density agree to 3e-4
      relative (8e-5 seen): a wo that differs by its rounding moves along a lobe whose
      slope (roughness down to 0.0225 here, α = r²) amplifies it; where wi or wo
      grazes (|cos θ| < 1e-2), 1 / cos θ and G1 amplify it once more: 1e-2 (4.7e-3
      seen). Each sample's density is positive wherever its weight is."""
    ours, theirs = both(mi, d)
    wi = directions(N, 3 + seed)
    u1, u2, uv = uniforms(N, seed)
    a, b = sample_both(mi, ours, theirs, wi, u1, u2, uv)
    for wo in (b.wo, directions(N, 11 + seed)):
        (value, pdf), (value_m, pdf_m) = eval_pdf_both(mi, ours, theirs, wi, wo, uv)
        assert_agree(value, value_m, RTOL, ATOL, "eval")
        assert_agree(pdf, pdf_m, RTOL, ATOL, "pdf")

    valid, valid_m = np.any(a.weight > 0, axis=1), np.any(b.weight > 0, axis=1)
    assert_same(valid, valid_m, "failures", DISCRETE)
    valid &= valid_m
    assert valid.mean() > 0.3 and np.all(a.pdf[valid] > 0)
    assert np.array_equal(a.eta[valid], b.eta[valid])
    assert not a.delta.any() and not b.delta.any() and not a.null.any()
    dwo = np.max(np.abs(a.wo - b.wo), axis=1)[valid]
    assert_agree(a.wo[valid], b.wo[valid], 0, 1e-4, "wo", DISCRETE)
    assert np.mean(dwo > 1e-5) <= 1e-3
    close = np.flatnonzero(valid)[dwo <= 1e-5]
    grazing = (np.abs(wi[close, 2]) < GRAZING) | (np.abs(b.wo[close, 2]) < GRAZING)
    rtol = np.where(grazing, RTOL_GRAZING, RTOL_SAMPLE)
    assert_agree(a.weight[close], b.weight[close], rtol, ATOL, "weight")
    assert_agree(a.pdf[close], b.pdf[close], rtol, ATOL, "sample pdf")


def chi2_p(adapter, n: int = 200_000) -> float:
    """The χ² p-value of ``n`` samples against the density on a 48 x 24 grid whose pole
    is normal to the plane of incidence, so that the lobes around the normal, the
    mirror direction and the refracted one lie on its equator, in cells of equal
    shape. Each cell's density is integrated on 48 x 48 points: a refracted lobe is
    narrower than the reflected one by about (η − 1) / η, and the default 12 x 12
    misestimates the cells at its peak by up to 4 % (seen at roughness 0.4)."""
    wo, _, _ = adapter.sample(n)
    frame = frame_towards(np.cross(adapter.wi, [0.0, 0.0, 1.0]))
    H, E, _ = direction_histograms(wo, adapter.pdf, (48, 24), frame, sub=48)
    assert_no_samples_where_pdf_is_zero(wo, adapter.pdf, "BSDF samples")
    return chi2_test(H, np.where((E == 0) & (H > 0), 1e-12, E))[2]


def assert_sampling_matches_pdf(d: dict, wi, cases: int):
    """χ² of 2·10⁵ directions sampled from ``wi`` against eval_pdf's density over the
    whole sphere (level 0.01 over ``cases`` tests, Šidák; no sample where the density
    is 0), and each sample's density and weight are eval_pdf's at its direction (the
    same formulas: 1e-5 relative)."""
    adapter = BSDFAdapter(load_plugin(d), wi)
    assert chi2_p(adapter) > min(ALPHA, 1 - 0.99 ** (1 / cases))
    wo, weight, pdf = adapter.sample(20_000, seed=7)
    ok = pdf > 0
    value, pdf_eval = adapter.eval_pdf(array3(wo[ok]))
    value, pdf_eval = numpy3(value), np.asarray(pdf_eval)
    assert np.allclose(pdf_eval, pdf[ok], rtol=1e-5)
    assert np.allclose(value / pdf_eval[:, None], weight[ok], rtol=1e-5, atol=1e-7)


def albedo(bsdf, wi, n: int = 200_000):
    """(mean, standard error) of the sample weight from ``wi``, refraction's radiance
    scaling undone (times bs.eta²): the directional albedo of the first channel."""
    u1, u2 = uniform(n, 3)
    bs, weight = bsdf.sample(BSDFAdapter(bsdf, wi).interaction(n), u1, u2)
    w = numpy3(weight)[:, 0] * np.asarray(bs.eta) ** 2
    return w.mean(), w.std() / np.sqrt(n)


#: cos θi of the furnace tests: normal to grazing, and from behind.
FURNACE_COSINES = (1.0, 0.6, 0.2, 0.02, -0.3, -0.9)


def both_ways(bsdf, n: int = N):
    """(wi, wo, f(wi, wo), f(wo, wi)) on random directions of both sides, away from
    grazing (|cos θ| > 0.05), f being eval / |cos θo|."""
    wi, wo = directions(n, 5), directions(n, 6)
    keep = (np.abs(wi[:, 2]) > 0.05) & (np.abs(wo[:, 2]) > 0.05)
    wi, wo = wi[keep], wo[keep]
    f_io = numpy3(bsdf.eval(local_interaction(wi), array3(wo))) / np.abs(wo[:, 2:])
    f_oi = numpy3(bsdf.eval(local_interaction(wo), array3(wi))) / np.abs(wi[:, 2:])
    return wi, wo, f_io, f_oi


def assert_per_lane(ds: list[dict], groups: int, n: int = 4096):
    """The BSDFs ``ds`` in one table (``groups`` kernels), lanes alternating between
    them, against each alone. The same formulas on gathered instead of literal
    parameters, fused differently: values and densities agree to 1e-5 relative.
    Sampled directions agree to 1e-4 and their weights and densities to 1e-3 relative:
    a narrow lobe (a clearcoat of α = 0.021) turns a wo that differs by its rounding
    (6e-6) into a density 4e-4 apart. Where wi grazes (|cos θi| < 1e-2) the
    visible-normal sampling amplifies the rounding further and samples are not
    compared."""
    bsdfs = [load_plugin(d) for d in ds]
    table = BSDFTable(bsdfs, bsdfs)
    assert len(table.table.groups) == groups
    wi, wo = directions(n, 21), directions(n, 22)
    u1, u2, uv = uniforms(n, 23)
    si = interaction(wi, uv)
    si.shape = dr.arange(UInt32, n) % len(bsdfs)
    (value, pdf), (bs, weight) = table.eval_pdf(si, array3(wo)), table.sample(
        si, Float(u1), Array2f(*u2.T))
    dr.eval(value, pdf, bs, weight)
    lane = np.arange(n) % len(bsdfs)
    for k, b in enumerate(bsdfs):
        (v_k, p_k), (bs_k, w_k) = b.eval_pdf(interaction(wi, uv), array3(wo)), b.sample(
            interaction(wi, uv), Float(u1), Array2f(*u2.T))
        dr.eval(v_k, p_k, bs_k, w_k)
        here = lane == k
        steady = here & (np.abs(wi[:, 2]) >= 1e-2)
        for got, ref, lanes, rtol, atol in (
                (numpy3(value), numpy3(v_k), here, 1e-5, 1e-6),
                (np.asarray(pdf), np.asarray(p_k), here, 1e-5, 1e-6),
                (numpy3(weight), numpy3(w_k), steady, 1e-3, 1e-6),
                (np.asarray(bs.pdf), np.asarray(bs_k.pdf), steady, 1e-3, 1e-6),
                (numpy3(bs.wo), numpy3(bs_k.wo), steady, 0.0, 1e-4)):
            assert np.allclose(got[lanes], ref[lanes], rtol=rtol, atol=atol), b
