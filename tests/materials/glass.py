"""What the tests of the glass BSDFs (``dielectric``, ``thindielectric``,
``roughdielectric``) share: incident directions with the hard cases in them, and one
BSDF sampled and evaluated in gptrace and in Mitsuba on the same directions, uv and
uniform numbers."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.microfacet import mitsuba_visible_density

from ..adapters import (array3, columns, local_interaction, mi_dict, numpy3,
                        random_directions, uniform, unit)

#: A checkerboard texture (repeated 4 times along u and v) for textured parameters.
CHECKER = {"type": "checkerboard", "color0": {"type": "rgb", "value": [0.9, 0.6, 0.3]},
           "color1": {"type": "rgb", "value": [0.2, 0.5, 0.8]},
           "to_uv": np.diag([4.0, 4.0, 1.0, 1.0])}
#: Coloured and textured factors of the two lobes.
TINTED = {"specular_reflectance": {"type": "rgb", "value": [0.9, 0.5, 0.1]},
          "specular_transmittance": {"type": "rgb", "value": [0.2, 0.7, 1.0]}}
TEXTURED = {"specular_reflectance": dict(CHECKER, to_uv=np.diag([3.0, 2.0, 1.0, 1.0])),
            "specular_transmittance": CHECKER}


def directions(n: int, seed: int) -> np.ndarray:
    """n unit vectors (N, 3): uniform on the sphere, both hemispheres, with normal
    incidence, grazing angles (|z| = 1e-3 and 1e-5) and directions just either side of
    the critical angle of bk7 in air (sin θ = 1 / 1.504) on both sides."""
    d = unit(np.random.default_rng(seed).normal(size=(n, 3)))
    special = [(0.0, 1.0), (0.0, -1.0), (1.0, 1e-3), (1.0, -1e-3), (1.0, 1e-5), (1.0, -1e-5)]
    crit = np.sqrt(1 - (1 / 1.504183) ** 2)
    special += [(np.sqrt(1 - z * z), s * z) for z in (crit * 0.999, crit * 1.001)
                for s in (1, -1)]
    phi = np.random.default_rng(seed + 1).uniform(0, 2 * np.pi, len(special))
    for k, ((r, z), p) in enumerate(zip(special, phi)):
        d[k * 20:(k + 1) * 20] = unit([r * np.cos(p), r * np.sin(p), z])
    return d


def interaction(wi, uv):
    si = local_interaction(wi)
    si.uv = Array2f(*np.float32(uv).T)
    return si


def mi_interaction(mi, wi, uv):
    si = dr.zeros(mi.SurfaceInteraction3f, len(wi))
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.uv = mi.Point2f(*np.float32(uv).T)
    si.sh_frame = mi.Frame3f(mi.Normal3f(0.0, 0.0, 1.0))
    return si


class Samples(NamedTuple):
    """One renderer's samples, (N, ...) float64 arrays (width-1 results broadcast)."""
    wo: np.ndarray
    weight: np.ndarray
    pdf: np.ndarray
    eta: np.ndarray
    delta: np.ndarray
    null: np.ndarray


def _lanes(v, n: int) -> np.ndarray:
    """A per-lane result as (n, k), a width-1 (literal) result repeated."""
    a = columns(v)
    return np.broadcast_to(a, (n, a.shape[1]))


def _mi_dict(mi, d):
    """``d`` for ``mi.load_dict``: ``to_uv`` matrices as ``mi.ScalarTransform4f`` too."""
    if isinstance(d, dict):
        return {k: (mi.ScalarTransform4f(np.asarray(v).tolist()) if k == "to_uv"
                    else _mi_dict(mi, v)) for k, v in d.items()}
    return d


def both(mi, d: dict):
    """(gptrace's plugin, Mitsuba's plugin) of the BSDF dict ``d``."""
    return load_plugin(d), mi.load_dict(mi_dict(mi, _mi_dict(mi, d)))


def sample_both(mi, ours, theirs, wi, u1, u2, uv):
    """gptrace's and Mitsuba's :class:`Samples` from ``wi`` (N, 3) at ``uv`` (N, 2) with
    the same ``u1`` (N,) and ``u2`` (N, 2)."""
    n = len(wi)
    with mitsuba_visible_density():   # Mitsuba's density of Beckmann's visible normals
        bs, weight = ours.sample(interaction(wi, uv), Float(np.float32(u1)),
                                 Array2f(*np.float32(u2).T))
    bs_m, weight_m = theirs.sample(mi.BSDFContext(), mi_interaction(mi, wi, uv),
                                   mi.Float(np.float32(u1)), mi.Point2f(*np.float32(u2).T))
    dr.eval(bs, weight, bs_m, weight_m)
    flags = np.broadcast_to(np.asarray(bs_m.sampled_type, np.uint32), (n,))
    delta_m = (flags & int(mi.BSDFFlags.Delta)) != 0
    null_m = (flags & int(mi.BSDFFlags.Null)) != 0
    ours_s = Samples(_lanes(bs.wo, n), _lanes(weight, n), _lanes(bs.pdf, n)[:, 0],
                     _lanes(bs.eta, n)[:, 0], _lanes(bs.delta, n)[:, 0].astype(bool),
                     _lanes(bs.null, n)[:, 0].astype(bool))
    theirs_s = Samples(_lanes(bs_m.wo, n), _lanes(weight_m, n), _lanes(bs_m.pdf, n)[:, 0],
                       _lanes(bs_m.eta, n)[:, 0], delta_m, null_m)
    return ours_s, theirs_s


def eval_pdf_both(mi, ours, theirs, wi, wo, uv):
    """gptrace's and Mitsuba's ((f |cos θo|) (N, 3), pdf (N,)) at (wi, wo, uv)."""
    n = len(wi)
    with mitsuba_visible_density():
        value, pdf = ours.eval_pdf(interaction(wi, uv), array3(wo))
    value_m, pdf_m = theirs.eval_pdf(mi.BSDFContext(), mi_interaction(mi, wi, uv),
                                     mi.Vector3f(*np.float32(wo).T))
    dr.eval(value, pdf, value_m, pdf_m)
    return ((_lanes(value, n), _lanes(pdf, n)[:, 0]),
            (_lanes(value_m, n), _lanes(pdf_m, n)[:, 0]))


def uniforms(n: int, seed: int):
    """(u1 (N,), u2 (N, 2), uv (N, 2)): uniform numbers in [0, 1) and uv in [0, 1)²."""
    rng = np.random.default_rng(seed)
    return (rng.random(n, np.float32), rng.random((n, 2), np.float32),
            rng.random((n, 2), np.float32))


def worst(a, b, atol: float) -> float:
    """The largest |a - b| / max(|b|, atol): the relative error, absolute below atol."""
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), atol), initial=0.0))


def assert_delta_samples_match(mi, d: dict, seed: int, n: int = 10_000) -> dict:
    """The delta BSDF ``d`` samples what Mitsuba's does, lane by lane, from
    :func:`directions` with the same numbers: direction, weight, pdf, eta and lobe type;
    eval and pdf are 0 in both. Returns the largest errors.

    Both evaluate the same float32 Fresnel and Snell formulas, up to contraction into
    fused multiply-adds: 1e-5 relative (~100 ulp) bounds the rounding that refraction
    near the critical angle amplifies (cos θt = sqrt(1 - η² sin²θi) loses digits there);
    the lobe choice, a comparison of u1 with the same F, agrees on all but the lanes
    where u1 and F round to within 1e-6 of each other."""
    ours, theirs = both(mi, d)
    wi = directions(n, seed)
    u1, u2, uv = uniforms(n, seed)
    a, b = sample_both(mi, ours, theirs, wi, u1, u2, uv)
    ok = (a.eta == b.eta) & ((np.sign(a.wo[:, 2]) == np.sign(b.wo[:, 2]))
                             | (np.abs(a.wo[:, 2]) < 1e-6))  # the same lobe
    assert ok.mean() > 0.9995
    errors = {"wo": float(np.max(np.abs(a.wo - b.wo)[ok])),
              "weight": worst(a.weight[ok], b.weight[ok], 1e-6),
              "pdf": worst(a.pdf[ok], b.pdf[ok], 1e-6),
              "eta": worst(a.eta[ok], b.eta[ok], 1e-6)}
    assert errors["wo"] <= 1e-5 and errors["weight"] <= 1e-5, errors
    assert errors["pdf"] <= 1e-5 and errors["eta"] <= 1e-6, errors
    assert np.array_equal(a.delta, b.delta) and np.array_equal(a.null, b.null)
    wo = directions(n, seed + 7)
    (value, pdf), (value_m, pdf_m) = eval_pdf_both(mi, ours, theirs, wi, wo, uv)
    assert not value.any() and not pdf.any() and not value_m.any() and not pdf_m.any()
    return errors


def assert_table_matches_instances(bsdfs: list, groups: int, n: int = 768):
    """A table of the ``bsdfs`` (shape k bound to ``bsdfs[k]``) runs them in ``groups``
    kernels (instances of one class and static key share one, their parameters gathered
    per lane), and each lane samples and evaluates as its instance alone does: the same
    kernel arithmetic on gathered instead of literal parameters, to float32 rounding."""
    table = BSDFTable(bsdfs, bsdfs)
    assert len(table.table.groups) == groups
    wi, wo = random_directions(n, 4), array3(random_directions(n, 8))
    si = local_interaction(wi)
    si.shape = dr.arange(UInt32, n) % len(bsdfs)
    u1, u2 = uniform(n, 5)
    bs, weight = table.sample(si, u1, u2)
    value, pdf = table.eval_pdf(si, wo)
    for k, bsdf in enumerate(bsdfs):
        here = np.arange(n) % len(bsdfs) == k
        bs1, weight1 = bsdf.sample(local_interaction(wi), u1, u2)
        value1, pdf1 = bsdf.eval_pdf(local_interaction(wi), wo)
        for a, b, atol in ((bs.wo, bs1.wo, 1e-6), (weight, weight1, 1e-7), (value, value1, 1e-9)):
            assert np.allclose(numpy3(a)[here], np.broadcast_to(numpy3(b), (n, 3))[here],
                               rtol=1e-5, atol=atol)
        for a, b in ((bs.pdf, bs1.pdf), (bs.eta, bs1.eta), (pdf, pdf1)):
            assert np.allclose(_lanes(a, n)[here, 0], _lanes(b, n)[here, 0], rtol=1e-5, atol=1e-9)
        assert np.array_equal(_lanes(bs.null, n)[here, 0], _lanes(bs1.null, n)[here, 0])
