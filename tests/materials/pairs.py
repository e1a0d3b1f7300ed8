"""gptrace's BSDF and Mitsuba's on the same inputs: what the BSDF tests share.

- Inputs: :func:`directions` (both sides of the surface, normal, grazing and tangent
  directions among them), :func:`uv_points`, :func:`geometry` (random shading frames,
  geometric normals and tangents) and :func:`interactions`, the same surface
  interaction in both renderers.
- Outputs as numpy arrays, one row per lane: :func:`eval_pdf_both` and
  :func:`sample_both` at full interactions, :func:`eval_pdf_local` and
  :func:`sample_local` at the local frame; :func:`assert_samples_match` compares two sets
  of samples with the outlier budget of :mod:`tests.agreement`.
- Properties of one BSDF: χ² of its smooth lobes, reciprocity, per-lane parameters; and
  the BSDFs that the composites' tests nest.
"""
from __future__ import annotations

import contextlib

import numpy as np

from gptrace.backend import Array2f, Array4f, UInt32, dr
from gptrace.core.frame import Frame
from gptrace.materials.bsdf import BSDFTable, importance_transport
from gptrace.materials.microfacet import mitsuba_visible_density

from ..adapters import array3, chi2_p_value, columns, local_interaction, numpy3, uniform, unit
from ..agreement import DISCRETE, assert_agree, assert_same

N = 10_000


def directions(n: int, seed: int) -> np.ndarray:
    """n unit directions (N, 3) on both sides of the surface, with normal incidence,
    grazing ones (|z| down to 1e-6) and directions in the tangent plane among them."""
    w = np.random.default_rng(seed).normal(size=(n, 3))
    w[:40] = [0.0, 0.0, 1.0]
    w[40:80, 2] = np.geomspace(1e-6, 1e-2, 40)             # grazing, above
    w[80:120, 2] = -np.geomspace(1e-6, 1e-2, 40)           # grazing, below
    w[120:140, 2] = 0.0                                    # in the tangent plane
    w[140:160] = [0.0, 0.0, -1.0]
    return unit(w)


def uv_points(n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-1.0, 2.0, (n, 2))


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
    with mitsuba_visible_density():
        value, pdf = ours.eval_pdf(si, array3(wo))
    ref_value, ref_pdf = theirs.eval_pdf(mi.BSDFContext(), ref, mi.Vector3f(*np.float32(wo).T))
    dr.eval(value, pdf, ref_value, ref_pdf)
    n = len(wo)
    return (lanes(value, n), lanes(pdf, n)[:, 0], lanes(ref_value, n), lanes(ref_pdf, n)[:, 0])


def sample_both(mi, ours, theirs, both, seed: int = 5):
    """Samples of both BSDFs at the interactions ``both`` with the same uniform numbers,
    as dicts of arrays: wo, weight, pdf, delta, null, eta and ``ok`` (the sample carries
    light), ``wi_z``, and Mitsuba's ``nan`` (a non-finite weight)."""
    si, ref = both
    n = dr.width(si.wi)
    u1, u2 = uniform(n, seed)
    with mitsuba_visible_density():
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


# --- At a local frame only (wi, uv): what the conductors' tests compare ------------

def local_at(wi, uv=None, wavelengths=None):
    """gptrace's local interaction with incident directions ``wi`` (and ``uv``, and in
    the spectral variant ``wavelengths`` (N, 4))."""
    si = local_interaction(wi)
    if uv is not None:
        si.uv = Array2f(*np.float32(uv).T)
    if wavelengths is not None:
        si.wavelengths = Array4f(*np.ascontiguousarray(np.float32(wavelengths).T))
    return si


def mi_interaction(mi, wi, uv=None, wavelengths=None):
    """Mitsuba's surface interaction with local frame (s, t, n) = (x, y, z)."""
    si = dr.zeros(mi.SurfaceInteraction3f, len(wi))
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.sh_frame = mi.Frame3f(mi.Normal3f(0.0, 0.0, 1.0))
    if uv is not None:
        si.uv = mi.Point2f(*np.float32(uv).T)
    if wavelengths is not None:
        si.wavelengths = mi.Spectrum(*np.ascontiguousarray(np.float32(wavelengths).T))
    return si


@contextlib.contextmanager
def _mitsubas(importance: bool):
    with mitsuba_visible_density(), \
            (importance_transport() if importance else contextlib.nullcontext()):
        yield


def transport(mi, importance: bool):
    """(gptrace's context, Mitsuba's BSDFContext) for radiance, or for importance
    (``importance``); gptrace's with Mitsuba's densities of Beckmann's visible normals
    (``mitsuba_visible_density``), so that pdfs and weights compare lane by lane."""
    if importance:
        return _mitsubas(True), mi.BSDFContext(mi.TransportMode.Importance)
    return _mitsubas(False), mi.BSDFContext()


def eval_pdf_local(mi, ours, theirs, wi, wo, uv=None, importance: bool = False,
                   wavelengths=None):
    """(value, pdf) of gptrace's and Mitsuba's BSDF at (wi, wo): four (N, k) arrays (for
    importance where ``importance``; at ``wavelengths`` in the spectral variants)."""
    mode, ctx = transport(mi, importance)
    with mode:
        value, pdf = ours.eval_pdf(local_at(wi, uv, wavelengths), array3(wo))
    ref_value, ref_pdf = theirs.eval_pdf(ctx, mi_interaction(mi, wi, uv, wavelengths),
                                         mi.Vector3f(*np.float32(wo).T))
    dr.eval(value, pdf, ref_value, ref_pdf)
    n = len(wi)
    return lanes(value, n), lanes(pdf, n), lanes(ref_value, n), lanes(ref_pdf, n)


def sample_local(mi, ours, theirs, wi, uv=None, seed: int = 5, importance: bool = False,
                 wavelengths=None):
    """Samples of both BSDFs from ``wi`` with the same uniform numbers, as dicts of (N, k)
    arrays: wo, weight, pdf, delta, eta, and ``ok`` (a sample that carries light)."""
    n = len(wi)
    u1, u2 = uniform(n, seed)
    mode, ctx = transport(mi, importance)
    with mode:
        bs, weight = ours.sample(local_at(wi, uv, wavelengths), u1, u2)
    ref_bs, ref_weight = theirs.sample(ctx, mi_interaction(mi, wi, uv, wavelengths),
                                       mi.Float(np.asarray(u1)),
                                       mi.Point2f(np.asarray(u2.x), np.asarray(u2.y)))
    dr.eval(bs, weight, ref_bs, ref_weight)
    delta = int(mi.BSDFFlags.Delta)
    ours_ = {"wo": lanes(bs.wo, n), "weight": lanes(weight, n), "pdf": lanes(bs.pdf, n)[:, 0],
             "delta": lanes(bs.delta, n)[:, 0] > 0, "eta": lanes(bs.eta, n)[:, 0]}
    ref = {"wo": lanes(ref_bs.wo, n), "weight": lanes(ref_weight, n),
           "pdf": lanes(ref_bs.pdf, n)[:, 0],
           "delta": (lanes(ref_bs.sampled_type, n)[:, 0].astype(np.uint32) & delta) > 0,
           "eta": lanes(ref_bs.eta, n)[:, 0]}
    ours_["ok"] = ours_["pdf"] > 0
    ref["ok"] = np.any(ref["weight"] != 0, axis=1)
    return ours_, ref


def mi_load(mi, d):
    """Mitsuba's plugin of dict ``d``, every ``to_uv`` array as a ``ScalarTransform4f``."""
    def convert(x):
        if isinstance(x, dict):
            return {k: (mi.ScalarTransform4f(np.asarray(v).tolist()) if k == "to_uv"
                        else convert(v)) for k, v in x.items()}
        return x
    return mi.load_dict(convert(d))


# --- Comparing samples -----------------------------------------------------------------

def same_sample(s, r, atol: float, what: str, outliers: float) -> np.ndarray:
    """The lanes where both draw a sample that carries light, with the same direction
    (within ``atol``) and lobe flags. The others may be at most ``outliers`` of the
    lanes that carry light in both (a decision flipped by an ulp), each reported."""
    ok = np.flatnonzero(s["ok"] & r["ok"])
    flags = [f for f in ("delta", "null") if f in s and f in r]

    def rows(x):
        return np.column_stack([x["wo"][ok]] + [x[f][ok].astype(np.float64) for f in flags])

    flipped = assert_agree(rows(s), rows(r), 0.0, atol, f"{what}: wo and {', '.join(flags)}",
                           outliers)
    same = np.zeros(len(s["ok"]), bool)
    same[ok] = True
    same[ok[flipped]] = False
    return same


def assert_samples_match(s, r, rtol, atol, what, outliers: float = DISCRETE, min_ok=0.25):
    """The samples carry light on the same lanes and draw the same sample
    (:func:`same_sample`), but on at most ``outliers`` of the lanes, and where they do,
    agree in weight, density and η on every lane; failed samples carry nothing (at least
    ``min_ok`` of them carry light).
    Mitsuba's blend gives NaN weights for some wi in the tangent plane or along -n (a
    nested sampler's failure that it goes on to blend), gptrace's fail there."""
    assert np.all(np.isfinite(s["weight"])) and np.all(np.isfinite(s["pdf"]))
    assert np.all(r["wi_z"][r["nan"]] <= 0), f"{what}: Mitsuba's NaN samples"
    assert_same(s["ok"], r["ok"], f"{what}: failures", outliers)
    ok = s["ok"] & r["ok"]
    assert ok.sum() >= min_ok * len(ok), what
    assert np.all(s["weight"][~s["ok"]] == 0) and np.all(s["pdf"][~s["ok"]] == 0)
    if not ok.any():
        return
    same = same_sample(s, r, atol, what, outliers)
    assert_agree(s["weight"][same], r["weight"][same], rtol, atol, f"{what}: weight")
    assert_agree(s["pdf"][same], r["pdf"][same], rtol, atol, f"{what}: pdf")
    assert_agree(s["eta"][same], r["eta"][same], 1e-6, 0, f"{what}: eta")


# --- Properties of one BSDF ------------------------------------------------------------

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


def assert_per_lane(bsdfs, n: int, groups: int = 1, seed: int = 8, geo=None,
                    rtol: float = 1e-6, atol: float = 1e-7):
    """The BSDFs bound to shapes 0, 1, ... of one table run in ``groups`` kernels, and on
    each lane (shape = lane mod their number; random wi, wo, uv and geometry ``geo``)
    eval, pdf and sample give what that lane's BSDF gives alone: the same float32
    arithmetic (``rtol``, default 1e-6 relative)."""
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
            assert np.allclose(lanes(a, n)[where], lanes(b, n)[where], rtol=rtol, atol=atol)


# --- BSDFs the composites' tests nest ---------------------------------------------------

def rgb(v):
    return {"type": "rgb", "value": v}


DIFFUSE = {"type": "diffuse", "reflectance": rgb([0.2, 0.5, 0.8])}
ROUGH = {"type": "roughconductor", "distribution": "ggx", "alpha_u": 0.1, "alpha_v": 0.4,
         "material": "Au"}
#: A wide, anisotropic rough conductor.
WIDE = {"type": "roughconductor", "distribution": "ggx", "alpha_u": 0.3, "alpha_v": 0.6}
CHECKER = {"type": "checkerboard", "color0": 0.9, "color1": 0.15,
           "to_uv": np.diag([3.0, 2.0, 1.0, 1.0])}


def p3_samples(r):
    """Mitsuba's samples of the p = 3 lobe: it leaves their tilted angle at 0, so they
    lie exactly in the cross section (materials/hair.py)."""
    return r["wo"][:, 1] == 0
