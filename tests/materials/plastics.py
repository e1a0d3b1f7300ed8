"""What the tests of ``plastic`` and ``roughplastic`` share: a BSDF against Mitsuba's on
the same inputs (built on :mod:`tests.materials.pairs`), reciprocity, the directional
albedo and per-lane parameters."""
import numpy as np

from gptrace.backend import UInt32, dr
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable

from ..adapters import BSDFAdapter, array3, local_interaction, numpy3, uniform
from ..agreement import DISCRETE, agreeing, assert_agree, assert_same
from .pairs import N, directions, eval_pdf_local, local_at, mi_load, sample_local, uv_points


RGB = {"type": "rgb", "value": [0.9, 0.3, 0.1]}


CHECKER = {"type": "checkerboard", "color0": {"type": "rgb", "value": [0.8, 0.5, 0.1]},
           "color1": 0.05}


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
