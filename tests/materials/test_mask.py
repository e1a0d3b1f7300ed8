"""``mask``: defaults and bad input, eval, pdf and samples against Mitsuba's plugin on the
same inputs (smooth, rough, delta and two-sided nested BSDFs, textured and out-of-range
opacity), χ² of the nested lobe's sampling, energy, reciprocity and per-lane parameters.

The helpers here drive both renderers' BSDFs at full surface interactions (shading
frame, geometric normal, tangents, uv) and serve the other composites' tests as well.
"""
import re

import numpy as np
import pytest

from gptrace.backend import Array2f, UInt32, dr
from gptrace.core.frame import Frame
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.twosided import TwoSided
from gptrace.materials.mask import Mask

from ..adapters import (ALPHA, array3, chi2_p_value, columns, local_interaction, numpy3,
                        uniform, unit)
from .test_conductor import directions, mi_load, uv_points

N = 10_000


# --- Both renderers at the same interactions -------------------------------------------

def geometry(n: int, seed: int) -> dict:
    """Random surface geometry (world space, (N, 3) each): an orthonormal shading frame
    (s, t, n), a geometric normal ``ng`` near n, and tangents dp_du, dp_dv of random
    lengths that are neither orthogonal to each other nor to n."""
    rng = np.random.default_rng(seed)
    nrm = unit(rng.normal(size=(n, 3)))
    a = unit(rng.normal(size=(n, 3)))
    s = unit(a - nrm * np.sum(a * nrm, axis=1, keepdims=True))
    t = np.cross(nrm, s)
    k = lambda lo, hi: rng.uniform(lo, hi, (n, 1))  # noqa: E731
    return {"s": s, "t": t, "n": nrm, "ng": unit(nrm + 0.2 * rng.normal(size=(n, 3))),
            "dp_du": s * k(0.5, 2) + nrm * k(-0.3, 0.3),
            "dp_dv": t * k(0.5, 2) + s * k(-0.3, 0.3) + nrm * k(-0.3, 0.3)}


#: The world frame as surface geometry: n = z = ng, dp_du = x, dp_dv = y.
FLAT = {"s": [1, 0, 0], "t": [0, 1, 0], "n": [0, 0, 1], "ng": [0, 0, 1],
        "dp_du": [1, 0, 0], "dp_dv": [0, 1, 0]}


def _inputs(wi, uv, geo):
    n = len(wi)
    geo = {k: np.broadcast_to(np.asarray(v, np.float64), (n, 3))
           for k, v in (FLAT if geo is None else geo).items()}
    return geo, np.zeros((n, 2)) if uv is None else np.broadcast_to(uv, (n, 2))


def interaction(wi, uv=None, geo=None):
    """gptrace's surface interaction with local incident directions ``wi`` (N, 3), ``uv``
    and the geometry ``geo`` (:func:`geometry`; default :data:`FLAT`)."""
    geo, uv = _inputs(wi, uv, geo)
    si = local_interaction(wi)
    si.sh_frame = Frame(array3(geo["s"]), array3(geo["t"]), array3(geo["n"]))
    si.n, si.dp_du, si.dp_dv = array3(geo["ng"]), array3(geo["dp_du"]), array3(geo["dp_dv"])
    si.uv = Array2f(*np.float32(uv).T)
    return si


def interactions(mi, wi, uv=None, geo=None):
    """(gptrace's, Mitsuba's) surface interactions of :func:`interaction`."""
    si = interaction(wi, uv, geo)
    geo, uv = _inputs(wi, uv, geo)
    n = len(wi)

    def v3(a, cls=mi.Vector3f):
        return cls(*np.float32(a).T)

    ref = dr.zeros(mi.SurfaceInteraction3f, n)
    frame = mi.Frame3f()
    frame.s, frame.t, frame.n = v3(geo["s"]), v3(geo["t"]), v3(geo["n"], mi.Normal3f)
    ref.sh_frame = frame
    ref.n = v3(geo["ng"], mi.Normal3f)
    ref.dp_du, ref.dp_dv = v3(geo["dp_du"]), v3(geo["dp_dv"])
    ref.uv = mi.Point2f(*np.float32(uv).T)
    ref.wi = v3(wi)
    return si, ref


def lanes(v, n: int) -> np.ndarray:
    """A per-lane result (scalar or 3-vector, possibly a width-1 literal) as (n, k)."""
    return np.broadcast_to(columns(v), (n, columns(v).shape[1]))


def eval_pdf_both(mi, ours, theirs, both, wo):
    """(value (N, 3), pdf (N,)) of gptrace's and of Mitsuba's BSDF at the interactions
    ``both`` (of :func:`interactions`) and local directions ``wo``."""
    si, ref = both
    value, pdf = ours.eval_pdf(si, array3(wo))
    ref_value, ref_pdf = theirs.eval_pdf(mi.BSDFContext(), ref, mi.Vector3f(*np.float32(wo).T))
    dr.eval(value, pdf, ref_value, ref_pdf)
    n = len(wo)
    return (lanes(value, n), lanes(pdf, n)[:, 0], lanes(ref_value, n), lanes(ref_pdf, n)[:, 0])


def sample_both(mi, ours, theirs, both, seed: int = 5):
    """Samples of both BSDFs at the interactions ``both`` with the same uniform numbers,
    as dicts of arrays: wo, weight, pdf, delta, null, eta and ``ok`` (the sample carries
    light)."""
    si, ref = both
    n = dr.width(si.wi)
    u1, u2 = uniform(n, seed)
    bs, weight = ours.sample(si, u1, u2)
    ref_bs, ref_weight = theirs.sample(mi.BSDFContext(), ref, mi.Float(np.asarray(u1)),
                                       mi.Point2f(np.asarray(u2.x), np.asarray(u2.y)))
    dr.eval(bs, weight, ref_bs, ref_weight)
    flags = lanes(ref_bs.sampled_type, n)[:, 0].astype(np.uint32)
    s = {"wo": lanes(bs.wo, n), "weight": lanes(weight, n), "pdf": lanes(bs.pdf, n)[:, 0],
         "delta": lanes(bs.delta, n)[:, 0] > 0, "null": lanes(bs.null, n)[:, 0] > 0,
         "eta": lanes(bs.eta, n)[:, 0]}
    r = {"wo": lanes(ref_bs.wo, n), "weight": lanes(ref_weight, n),
         "pdf": lanes(ref_bs.pdf, n)[:, 0],
         "delta": (flags & int(mi.BSDFFlags.Delta)) > 0,
         "null": (flags & int(mi.BSDFFlags.Null)) > 0, "eta": lanes(ref_bs.eta, n)[:, 0]}
    for x in (s, r):
        x["ok"] = np.any(x["weight"] != 0, axis=1) & np.all(np.isfinite(x["weight"]), axis=1)
        x["wi_z"] = lanes(si.wi.z, n)[:, 0]
    r["nan"] = ~np.all(np.isfinite(r["weight"]), axis=1)
    return s, r


def assert_close(a, b, rtol, atol, what, min_fraction=1.0):
    """Rows of ``a`` and ``b`` agree (all of them, or ``min_fraction``)."""
    close = np.all(np.isclose(a, b, rtol=rtol, atol=atol), axis=-1)
    if close.all():
        return
    k = int(np.argmin(close))
    assert close.mean() >= min_fraction, (f"{what}: {1 - close.mean():.3%} differ, e.g. "
                                          f"{a[k]} vs Mitsuba {b[k]}")


def assert_samples_match(s, r, rtol, atol, what, min_fraction=1.0, min_ok=0.25):
    """The samples carry light on the same lanes and agree there in direction, weight,
    density and lobe flags (at least ``min_ok`` of them carry light); failed samples
    carry nothing. Mitsuba's blend gives NaN
    weights for some wi in the tangent plane or along -n (a nested sampler's failure
    that it goes on to blend), gptrace's fail there."""
    assert np.all(np.isfinite(s["weight"])) and np.all(np.isfinite(s["pdf"]))
    assert np.all(r["wi_z"][r["nan"]] <= 0), f"{what}: Mitsuba's NaN samples"
    assert np.mean(s["ok"] == r["ok"]) >= min_fraction, f"{what}: failures differ"
    ok = s["ok"] & r["ok"]
    assert ok.sum() >= min_ok * len(ok), what
    assert np.all(s["weight"][~s["ok"]] == 0) and np.all(s["pdf"][~s["ok"]] == 0)
    if not ok.any():
        return
    assert_close(s["wo"][ok], r["wo"][ok], 0, atol, f"{what}: wo", min_fraction)
    assert_close(s["weight"][ok], r["weight"][ok], rtol, atol, f"{what}: weight", min_fraction)
    assert_close(s["pdf"][ok, None], r["pdf"][ok, None], rtol, atol, f"{what}: pdf",
                 min_fraction)
    for flag in ("delta", "null"):
        assert np.mean(s[flag][ok] == r[flag][ok]) >= min_fraction, f"{what}: {flag}"
    assert_close(s["eta"][ok, None], r["eta"][ok, None], 1e-6, 0, f"{what}: eta")


def smooth_part_chi2(bsdf, wi, n: int = 200_000, seed: int = 1, uv=None, geo=None) -> float:
    """χ² p-value of the samples of ``bsdf`` from ``wi`` (at one point: ``uv`` (2,), one
    geometry of :func:`geometry`) that come from non-delta lobes, against its pdf (delta
    samples count as failed: the pdf integrates to less than 1)."""
    wi = unit(wi)
    one = None if geo is None else {k: v[:1] for k, v in geo.items()}

    def at(m):
        return interaction(np.broadcast_to(wi, (m, 3)), uv, one)

    u1, u2 = uniform(n, seed)
    bs, _ = bsdf.sample(at(n), u1, u2)
    dr.eval(bs)
    wo = numpy3(bs.wo)
    wo[~(np.asarray(bs.pdf) > 0) | np.asarray(bs.delta)] = np.nan
    return chi2_p_value(wo, lambda w: bsdf.eval_pdf(at(dr.width(w)), w)[1],
                        what="smooth samples")


def reciprocal(bsdf, n: int = N, seed: int = 10, uv=None):
    """(f(wi, wo), f(wo, wi)) of ``bsdf`` on random pairs of directions above the surface
    (|cos| > 1e-3), f = value / |cos θo|."""
    wi, wo = directions(n, seed), directions(n, seed + 1)
    up = (wi[:, 2] > 1e-3) & (wo[:, 2] > 1e-3)
    wi, wo = wi[up], wo[up]
    f_io = numpy3(bsdf.eval_pdf(local_interaction(wi), array3(wo))[0]) / wo[:, 2:]
    f_oi = numpy3(bsdf.eval_pdf(local_interaction(wo), array3(wi))[0]) / wi[:, 2:]
    return f_io, f_oi


def assert_per_lane(bsdfs, n: int, groups: int = 1, seed: int = 8, geo=None):
    """The BSDFs bound to shapes 0, 1, ... of one table run in ``groups`` kernels, and on
    each lane (shape = lane mod their number; random wi, wo, uv and geometry ``geo``)
    eval, pdf and sample give what that lane's BSDF gives alone: the same float32
    arithmetic (1e-6 relative)."""
    table = BSDFTable(bsdfs, bsdfs)
    assert len(table.table.groups) == groups
    wo = array3(directions(n, seed + 1))
    si = interaction(directions(n, seed), uv_points(n, seed + 2), geo)
    si.shape = dr.arange(UInt32, n) % len(bsdfs)
    u1, u2 = uniform(n, seed + 3)
    (value, pdf), (bs, weight) = table.eval_pdf(si, wo), table.sample(si, u1, u2)
    lane = np.arange(n) % len(bsdfs)
    for k, bsdf in enumerate(bsdfs):
        (v1, p1), (bs1, w1) = bsdf.eval_pdf(si, wo), bsdf.sample(si, u1, u2)
        here = lane == k
        drawn = here & (lanes(bs1.pdf, n)[:, 0] > 0)
        for a, b, where in ((value, v1, here), (pdf, p1, here), (weight, w1, here),
                            (bs.pdf, bs1.pdf, here), (bs.wo, bs1.wo, drawn),
                            (bs.null, bs1.null, drawn)):
            assert np.allclose(lanes(a, n)[where], lanes(b, n)[where], rtol=1e-6, atol=1e-7)


# --- mask --------------------------------------------------------------------------------

def rgb(v):
    return {"type": "rgb", "value": v}


DIFFUSE = {"type": "diffuse", "reflectance": rgb([0.2, 0.5, 0.8])}
ROUGH = {"type": "roughconductor", "distribution": "ggx", "alpha_u": 0.1, "alpha_v": 0.4,
         "material": "Au"}
CHECKER = {"type": "checkerboard", "color0": 0.9, "color1": 0.15,
           "to_uv": np.diag([3.0, 2.0, 1.0, 1.0])}

CASES = {
    "diffuse": {"opacity": 0.3, "bsdf": DIFFUSE},
    "default-opacity": {"bsdf": DIFFUSE},
    "rough-textured": {"opacity": CHECKER, "bsdf": ROUGH},
    "conductor": {"opacity": 0.6, "bsdf": {"type": "conductor", "material": "Cu"}},
    "dielectric": {"opacity": 0.45, "bsdf": {"type": "dielectric"}},
    "twosided": {"opacity": rgb([0.2, 0.4, 0.9]), "leaf": {"type": "twosided", "bsdf": DIFFUSE}},
    "over-one": {"opacity": 1.5, "bsdf": DIFFUSE},     # clamped to 1
    "below-zero": {"opacity": -0.5, "bsdf": DIFFUSE},  # clamped to 0
}


def mask(**kw):
    return load_plugin({"type": "mask", **kw})


def test01_create_and_defaults():
    """Opacity 0.5 by default and any value accepted (clamped when used, as Mitsuba
    does); smooth when the nested BSDF is; a nested twosided BSDF is called through
    its two sides."""
    m = mask(bsdf=DIFFUSE)
    assert isinstance(m, Mask) and m.name == "mask" and m.smooth
    assert np.array_equal(m.opacity.constant, [0.5] * 3) and m.sides() == (m, None)
    assert not mask(bsdf={"type": "conductor"}).smooth
    assert mask(bsdf={"type": "conductor"}).static_key() != m.static_key()
    leaf = mask(**CASES["twosided"])
    assert isinstance(leaf.nested, TwoSided) and leaf.nested.front is leaf.nested.back


@pytest.mark.parametrize("d,message", [
    ({}, "needs exactly 1 nested bsdf plugin(s) (got 0)"),
    ({"a": DIFFUSE, "b": DIFFUSE}, "needs exactly 1 nested bsdf plugin(s) (got 2)"),
    ({"bsdf": DIFFUSE, "alpha": 0.5}, "unsupported parameter(s) 'alpha'"),
    ({"bsdf": {"type": "nosuchbsdf"}}, "unsupported bsdf plugin 'nosuchbsdf'"),
    ({"bsdf": DIFFUSE, "opacity": "half"}, "'opacity'"),
])
def test02_bad_input(mi, d, message):
    """Mitsuba rejects the same inputs (checked here too)."""
    with pytest.raises(SceneError, match=re.escape(message)):
        mask(**d)
    with pytest.raises(Exception):
        mi.load_dict({"type": "mask", **d})


@pytest.mark.parametrize("case", list(CASES))
def test03_matches_mitsuba(mi, case):
    """eval and pdf on random (wi, wo) on both sides, grazing and normal directions
    included, at random uv; samples from random wi with the same uniform numbers: the
    nested lobe (pdf times the opacity, the nested weight) where ``u1 < opacity``, else
    the null lobe (wo = -wi, pdf 1 - opacity, weight 1)."""
    d = {"type": "mask", **CASES[case]}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo, uv = directions(N, 1), directions(N, 2), uv_points(N, 3)
    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs,
                                                   interactions(mi, wi, uv), wo)
    # The nested BSDF's float32 formulas times the same float32 opacity: the largest
    # difference seen is 2e-6 relative (the rough conductor's, test_roughconductor).
    assert_close(value, ref_value, 2e-5, 1e-7, "eval")
    assert_close(pdf[:, None], ref_pdf[:, None], 2e-5, 1e-7, "pdf")
    assert np.array_equal(pdf > 0, ref_pdf > 0)
    wi = directions(N, 4)
    s, r = sample_both(mi, ours, theirs, interactions(mi, wi, uv))
    # The nested sampler's tolerances (test_roughconductor: 1e-5 in wo, 1e-3 relative in
    # the weight and density of a sample near grazing).
    assert_samples_match(s, r, 1e-3, 1e-5, case)
    assert np.all(s["delta"][s["null"]])
    assert np.array_equal(s["wo"][s["null"]], -np.float32(wi[s["null"]]))


def test04_lobe_choice():
    """The null lobe is taken where u1 >= opacity, from either side, and passes wi
    straight through; the nested one where u1 < opacity, with u1 / opacity."""
    opacity = 0.3
    m = mask(opacity=opacity, bsdf=DIFFUSE)
    wi = directions(N, 5)
    u1, u2 = uniform(N, 6)
    bs, weight = m.sample(local_interaction(wi), u1, u2)
    null = np.asarray(u1) >= np.float32(opacity)
    assert np.array_equal(np.asarray(bs.null), null)
    assert np.array_equal(numpy3(bs.wo)[null], -np.float32(wi[null]))
    assert np.all(numpy3(weight)[null] == 1)
    assert np.allclose(np.asarray(bs.pdf)[null], 1 - opacity, rtol=1e-6)
    nested = load_plugin(DIFFUSE)
    bs_n, w_n = nested.sample(local_interaction(wi), u1 / np.float32(opacity), u2)
    up = ~null & (wi[:, 2] > 0)
    assert np.array_equal(numpy3(bs.wo)[up], numpy3(bs_n.wo)[up])
    assert np.array_equal(numpy3(weight)[up], numpy3(w_n)[up])
    assert np.allclose(np.asarray(bs.pdf)[up], opacity * np.asarray(bs_n.pdf)[up], rtol=1e-6)


@pytest.mark.parametrize("nested,wi", [(DIFFUSE, [0.3, 0.2, 0.9]), (ROUGH, [0.8, -0.3, 0.4]),
                                       ({"type": "twosided", "bsdf": ROUGH}, [0.3, 0.5, -0.6])])
def test05_sampling_chi2(nested, wi):
    """The nested lobe's samples follow the pdf (opacity times the nested density; the
    null samples, a fraction 1 - opacity, count as failed)."""
    assert smooth_part_chi2(mask(opacity=0.7, bsdf=nested), wi) > ALPHA


def test06_energy_and_reciprocity():
    """The albedo (the mean sample weight, null lobe included) is opacity times the
    nested BSDF's plus 1 - opacity: at most 1. f(wi, wo) = f(wo, wi)."""
    n = 100_000
    for opacity in (0.0, 0.25, 0.8, 1.0):
        for wi in ([0, 0, 1], [0.7, 0.2, 0.3], [0.4, 0.1, -0.5]):
            wi = unit(wi)
            m = mask(opacity=opacity, bsdf={"type": "diffuse", "reflectance": 0.9})
            u1, u2 = uniform(n, 7)
            _, weight = m.sample(local_interaction(np.broadcast_to(wi, (n, 3))), u1, u2)
            albedo = numpy3(weight)[:, 0].mean()
            expected = (1 - opacity) + (opacity * 0.9 if wi[2] > 0 else 0.0)
            assert albedo <= 1 + 1e-6
            assert abs(albedo - expected) < 5 * np.sqrt(opacity * (1 - opacity) / n) + 1e-6
    f_io, f_oi = reciprocal(mask(opacity=CHECKER, bsdf=ROUGH))
    assert np.count_nonzero(f_io[:, 0]) > N / 5
    # float32; dividing by a cosine near 1e-3 amplifies the rounding of the half vector.
    assert np.allclose(f_io, f_oi, rtol=1e-4, atol=1e-6)


def test07_per_lane_parameters():
    """Masks that differ in opacity and nested BSDF share one kernel; each lane gets its
    own mask's opacity and nested BSDF, in eval and in sample."""
    assert_per_lane([mask(opacity=0.3, bsdf=DIFFUSE), mask(opacity=CHECKER, bsdf=ROUGH)], 2048)
