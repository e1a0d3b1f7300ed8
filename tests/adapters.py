"""Adapters between the plugins under test and what the tests compare them with.

- :class:`BSDFAdapter` and :class:`EmitterAdapter` turn a BSDF (for one fixed ``wi``) and
  a scene's emitters (seen from one reference point) into a direction sampler and its
  density, for the χ² test of ``tests/chi2.py``; :func:`assert_no_samples_where_pdf_is_zero`
  fails where a sample lands where the density is zero.
- The Mitsuba helpers (:func:`load_both` and the functions after it) build the same scene
  in Mitsuba 3 and compare gptrace's interactions, samples and densities with Mitsuba's
  on the same rays and the same uniform numbers.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from gptrace.backend import PCG32, Array2f, Array3f, Float, UInt32, dr
from gptrace.core.interaction import Interaction, SurfaceInteraction
from gptrace.core.ray import Ray
from gptrace.core.transform import Transform
from gptrace.loader import load_dict
from gptrace.media.medium import MediumInteraction
from gptrace.validation.stats import chi2_test

from .chi2 import direction_histograms

#: Significance level of every χ² test. The seeds are fixed, so each outcome is
#: deterministic; the tests of the tests' power show wrong densities at p < 1e-6.
ALPHA = 1e-3


def uniform(n: int, seed: int) -> tuple[Float, Array2f]:
    """(u1, u2): n uniform numbers and n uniform 2D points, from one PCG32 stream."""
    rng = PCG32(n, seed)
    u1 = rng.next_float32()
    return u1, Array2f(rng.next_float32(), rng.next_float32())


def numpy3(v) -> np.ndarray:
    """A Dr.Jit (or Mitsuba) 3-vector array as an (N, 3) float64 array."""
    return np.stack([np.asarray(c, np.float64) for c in (v.x, v.y, v.z)], axis=1)


def array3(a) -> Array3f:
    """An (N, 3) array as an Array3f."""
    a = np.asarray(a, np.float32).reshape(-1, 3)
    return Array3f(*a.T)


def unit(v) -> np.ndarray:
    v = np.asarray(v, np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_directions(n: int, seed: int = 0) -> np.ndarray:
    """n unit vectors (N, 3), uniform on the sphere."""
    return unit(np.random.default_rng(seed).normal(size=(n, 3)))


def shape_index(n: int, k: int = 0) -> UInt32:
    """Scene shape ``k`` on n lanes."""
    return dr.full(UInt32, k, n)


def frame_towards(z) -> np.ndarray:
    """An orthonormal frame (rows x, y, z) whose z axis is the direction ``z``."""
    z = unit(z)
    a = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = unit(np.cross(a, z))
    return np.stack([x, np.cross(z, x), z])


def assert_no_samples_where_pdf_is_zero(d: np.ndarray, pdf, what: str = "samples"):
    """Fail if a sampled direction (rows of ``d``; NaN rows: failed samples) has density
    0: the sampler drew what its density says it cannot.

    The check is per sample, not per histogram cell: the χ² test pools cells of small
    expectation, which can hide such samples, and a cell that the support's edge only
    grazes can look empty to any finite integration grid while holding valid samples."""
    ok = np.all(np.isfinite(d), axis=1)
    zero = np.asarray(pdf(array3(d[ok]))) <= 0
    assert not zero.any(), (f"{what}: {int(zero.sum())} of {int(ok.sum())} sample(s) where "
                            f"the density is 0, e.g. {d[ok][zero][0]}")


def chi2_p_value(d: np.ndarray, pdf, res=(24, 12), frame=None, cos_range=(-1.0, 1.0),
                 what: str = "samples") -> float:
    """The χ² p-value of directions ``d`` (NaN rows: failed samples) against ``pdf``,
    after checking that every sample lies in the band and where the density is positive.

    Cells that hold samples but no expectation are then cells the support's edge only
    grazes, thinner than the integration grid resolves: their expectation is tiny, and
    they are pooled with the other cells of small expectation."""
    H, E, outside = direction_histograms(d, pdf, res, frame, cos_range)
    assert outside == 0, f"{what}: {outside} sample(s) outside cos θ in {cos_range}"
    assert_no_samples_where_pdf_is_zero(d, pdf, what)
    return chi2_test(H, np.where((E == 0) & (H > 0), 1e-12, E))[2]


def local_interaction(wi) -> SurfaceInteraction:
    """A valid interaction on shape 0 whose incident directions are ``wi`` (N, 3, in the
    local shading frame): what a BSDF needs to be evaluated."""
    si = dr.zeros(SurfaceInteraction, len(wi))
    si.wi = array3(wi)
    si.valid = dr.full(dr.mask_t(Float), True, len(wi))
    return si


class BSDFAdapter:
    """Directions ``wo`` a BSDF samples for one incident direction ``wi`` (local frame),
    and the density it gives them. ``bsdf`` is a BSDF plugin or a ``BSDFTable`` (whose
    shape 0 is then evaluated, front or back as ``wi`` says)."""

    def __init__(self, bsdf, wi):
        self.bsdf = bsdf
        self.wi = unit(wi)

    def interaction(self, n: int) -> SurfaceInteraction:
        return local_interaction(np.broadcast_to(self.wi, (n, 3)))

    def sample(self, n: int, seed: int = 1):
        """(wo (n, 3), weight (n, 3), pdf (n,)); failed samples (pdf 0) have NaN wo."""
        u1, u2 = uniform(n, seed)
        bs, weight = self.bsdf.sample(self.interaction(n), u1, u2)
        dr.eval(bs, weight)
        wo, pdf = numpy3(bs.wo), np.asarray(bs.pdf, np.float64)
        wo[~(pdf > 0)] = np.nan
        return wo, numpy3(weight), pdf

    def eval_pdf(self, wo: Array3f):
        return self.bsdf.eval_pdf(self.interaction(dr.width(wo)), wo)

    def pdf(self, wo: Array3f) -> Float:
        return self.eval_pdf(wo)[1]

    def chi2(self, n: int = 200_000, res=(24, 12), seed: int = 1) -> float:
        return chi2_p_value(self.sample(n, seed)[0], self.pdf, res, what="BSDF samples")


def interaction_at(p) -> Interaction:
    """Reference points ``p`` (N, 3) as gptrace interactions (normal +z, which emitter
    sampling does not use)."""
    return Interaction(array3(p), dr.zeros(Array3f, len(p)) + Array3f(0.0, 0.0, 1.0))


class EmitterAdapter:
    """Directions a scene's emitter table samples from the point ``ref_p``, and the
    density ``pdf_direction`` gives each direction (found by tracing it in the scene).
    The directions are histogrammed in a frame whose z axis points to ``toward``."""

    def __init__(self, scene, ref_p, toward=None):
        self.scene = scene
        self.ref_p = np.asarray(ref_p, np.float64)
        self.frame = None if toward is None else frame_towards(np.asarray(toward) - self.ref_p)

    def reference(self, n: int) -> Interaction:
        return interaction_at(np.broadcast_to(self.ref_p, (n, 3)))

    def sample(self, n: int, seed: int = 1):
        """(DirectionSample, weight, d (n, 3)); samples of weight 0 have NaN d."""
        _, u = uniform(n, seed)
        ds, weight = self.scene.emitters.sample_direction(self.reference(n), u)
        dr.eval(ds, weight)
        d = numpy3(ds.d)
        d[~np.any(numpy3(weight) > 0, axis=1)] = np.nan
        return ds, weight, d

    def trace(self, d: Array3f) -> SurfaceInteraction:
        n = dr.width(d)
        return self.scene.ray_intersect(Ray(self.reference(n).p, d, dr.full(Float, dr.inf, n)))

    def pdf(self, d: Array3f) -> Float:
        return self.scene.emitters.pdf_direction(self.reference(dr.width(d)), self.trace(d))

    def chi2(self, n: int = 200_000, res=(24, 12), cos_range=(-1.0, 1.0), seed: int = 1):
        return chi2_p_value(self.sample(n, seed)[2], self.pdf, res, self.frame, cos_range,
                            what="emitter samples")


# --- Mitsuba 3 ---------------------------------------------------------------------------

def mi_dict(mi, d):
    """A scene dict for ``mi.load_dict``: every gptrace ``Transform`` (or 4x4 array) under
    ``to_world`` or ``to_uv`` becomes a ``mi.ScalarTransform4f``."""
    if isinstance(d, dict):
        return {k: (mi.ScalarTransform4f(np.asarray(Transform.coerce(v).matrix).tolist())
                    if k in ("to_world", "to_uv") else mi_dict(mi, v)) for k, v in d.items()}
    return d


def load_both(mi, plugins: dict):
    """(gptrace scene, Mitsuba scene) of the same top-level plugins."""
    scene = {"type": "scene", **plugins}
    return load_dict(scene), mi.load_dict(mi_dict(mi, scene))


def random_rays(n: int, lo, hi, seed: int = 0):
    """(o, d) of n rays from a shell around the box [lo, hi] towards points inside it."""
    rng = np.random.default_rng(seed)
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    c, size = (lo + hi) / 2, np.max(hi - lo)
    o = c + unit(rng.normal(size=(n, 3))) * size * rng.uniform(1.5, 3.0, (n, 1))
    target = c + rng.uniform(-0.5, 0.5, (n, 3)) * (hi - lo)
    return o, unit(target - o)


def intersect_both(mi, ours, theirs, o, d):
    """(gptrace interaction, Mitsuba interaction) of the rays (o, d) in both scenes."""
    n = len(o)
    si = ours.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, n)))
    ref = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*np.float32(o).T),
                                        mi.Vector3f(*np.float32(d).T)))
    dr.eval(si, ref)  # one kernel each, not one per field read
    return si, ref


#: gptrace field -> how to read Mitsuba's.
MI_FIELDS = {
    "t": lambda r: r.t, "p": lambda r: r.p, "n": lambda r: r.n, "uv": lambda r: r.uv,
    "dp_du": lambda r: r.dp_du, "dp_dv": lambda r: r.dp_dv, "wi": lambda r: r.wi,
    "sh_frame.n": lambda r: r.sh_frame.n, "sh_frame.s": lambda r: r.sh_frame.s,
    "sh_frame.t": lambda r: r.sh_frame.t,
}


def columns(v) -> np.ndarray:
    """A Dr.Jit or Mitsuba array (scalar or vector per lane) as an (N, k) array."""
    a = np.asarray(v, np.float64)
    return a.reshape(1, -1).T if a.ndim == 1 else a.T


def field(si, name: str) -> np.ndarray:
    """A field of a gptrace interaction (``sh_frame.s`` etc. too) as an (N, k) array."""
    v = si
    for part in name.split("."):
        v = getattr(v, part)
    return columns(v)


def assert_interactions_match(si, ref, scale: float = 1.0, fields=tuple(MI_FIELDS),
                              min_hits: int = 500, regular=None):
    """Every field of gptrace's interaction ``si`` agrees with Mitsuba's ``ref`` on the
    lanes where both hit.

    Hit/miss agrees on all but 0.1 % of the rays: rays within float32 rounding of a
    silhouette or a shared triangle edge may go either way in each renderer. Fields
    agree to 2e-4 (times ``scale``, the size of the shape, for lengths): both renderers
    work in float32 (relative rounding 6e-8); the largest difference seen is 5e-5.

    ``regular(uv)`` (N,) -> mask, if given, says where the uv parametrisation is regular:
    elsewhere (a disk's centre, a sphere's poles) the direction of ∂p/∂u turns by the
    hit point's rounding error over the distance to the singular point, so the fields
    that follow it (dp_du, dp_dv, s, t and wi) are not compared there."""
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == valid_ref) > 0.999
    both = valid & valid_ref
    assert both.sum() >= min_hits, f"only {both.sum()} hits to compare"
    unitless = ("n", "sh_frame.n", "sh_frame.s", "sh_frame.t", "wi", "uv")
    follow_du = ("dp_du", "dp_dv", "sh_frame.s", "sh_frame.t", "wi")
    ok = both if regular is None else both & regular(columns(ref.uv))
    for name in fields:
        lanes = ok if name in follow_du else both
        a, b = field(si, name)[lanes], columns(MI_FIELDS[name](ref))[lanes]
        tol = 2e-4 * (1.0 if name in unitless else scale)
        err = np.max(np.abs(a - b), axis=1)
        k = int(np.argmax(err))
        assert err[k] <= tol, (f"{name}: gptrace {a[k]} vs Mitsuba {b[k]} (|Δ| = "
                               f"{err[k]:.3g} > {tol:.3g}; {np.mean(err > tol):.2%} of hits)")


def mi_interaction(mi, p):
    """A Mitsuba ``Interaction3f`` at the points ``p`` (N, 3)."""
    it = dr.zeros(mi.Interaction3f, len(p))
    it.p = mi.Point3f(*np.float32(p).T)
    return it


def medium_interactions(wi, p=None):
    """gptrace's and a function making Mitsuba's medium interactions: incident directions
    ``wi`` (N, 3) at the points ``p`` (N, 3; default the origin), Mitsuba's with the
    shading frame ``Frame3f(wi)`` its media give them."""
    wi = np.asarray(wi, np.float32).reshape(-1, 3)
    p = np.zeros_like(wi) if p is None else np.broadcast_to(np.float32(p), wi.shape)
    ours = dr.zeros(MediumInteraction, len(wi))
    ours.wi, ours.p = array3(wi), array3(p)

    def theirs(mi):
        mei = dr.zeros(mi.MediumInteraction3f, len(wi))
        mei.wi = mi.Vector3f(*wi.T)
        mei.p = mi.Point3f(*p.T)
        mei.sh_frame = mi.Frame3f(mei.wi)
        return mei
    return ours, theirs


def assert_phase_matches_mitsuba(mi, ours, theirs, wi, p=None, sample_pdf_rtol=2e-4,
                                 wo_atol=2e-5, eval_rtol=2e-5, sample=True):
    """A phase function against Mitsuba's plugin, at the incident directions ``wi``
    (N, 3) and points ``p``: eval and pdf at random ``wo`` (to ``eval_rtol``), and, with
    ``sample``, ``sample`` on the same uniform numbers: directions (to ``wo_atol``),
    weights (1e-6) and densities (``sample_pdf_rtol``). Returns gptrace's interactions
    and samples (None without ``sample``)."""
    n = len(wi)
    wo = random_directions(n, 2)
    ours_mei, theirs_mei = medium_interactions(wi, p)
    ctx = mi.PhaseFunctionContext(None)
    value, pdf = ours.eval_pdf(ours_mei, array3(wo))
    ref_value, ref_pdf = theirs.eval_pdf(ctx, theirs_mei(mi), mi.Vector3f(*np.float32(wo).T))
    for a, b in ((value, ref_value.x), (pdf, ref_pdf)):   # Mitsuba's isotropic: width 1
        np.testing.assert_allclose(np.asarray(a), np.broadcast_to(np.asarray(b), (n,)),
                                   rtol=eval_rtol)
    if not sample:
        return ours_mei, None
    u1, u2 = uniform(n, 3)
    sample = ours.sample(ours_mei, u1, u2)
    r_wo, r_weight, r_pdf = theirs.sample(ctx, theirs_mei(mi), mi.Float(np.asarray(u1)),
                                          mi.Point2f(np.asarray(u2.x), np.asarray(u2.y)))
    np.testing.assert_allclose(numpy3(sample[0]), numpy3(r_wo), atol=wo_atol)
    for a, b, rtol in ((sample[1], r_weight.x, 1e-6), (sample[2], r_pdf, sample_pdf_rtol)):
        np.testing.assert_allclose(np.asarray(a), np.broadcast_to(np.asarray(b), (n,)),
                                   rtol=rtol)
    return ours_mei, sample


def emitter_samples_both(mi, ours, theirs, ref_p, seed: int = 3):
    """gptrace's and Mitsuba's (ds, weight) of a direction sampled from each point of
    ``ref_p`` (N, 3) with the same u. The scenes have one emitter, so gptrace's
    selection (pmf 1) leaves u as it is and Mitsuba's emitter is ``emitters()[0]``."""
    _, u = uniform(len(ref_p), seed)
    ds, weight = ours.emitters.sample_direction(interaction_at(ref_p), u)
    ds_ref, weight_ref = theirs.emitters()[0].sample_direction(
        mi_interaction(mi, ref_p), mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
    dr.eval(ds, weight, ds_ref, weight_ref)
    return ds, weight, ds_ref, weight_ref


class Towards(NamedTuple):
    """What rays from reference points towards given points found there."""

    pdf: np.ndarray     # the density pdf_direction gives the point hit (N,)
    found: np.ndarray   # the point hit is the given point (N,)
    cos: np.ndarray     # the smaller |cos| of the ray with the geometric and shading normal
    normal: np.ndarray  # the shading normal there (N, 3)


def _towards(pdf, valid, t, n, sh_n, d, dist) -> Towards:
    cos = np.minimum(np.abs(np.sum(n * d, axis=1)), np.abs(np.sum(sh_n * d, axis=1)))
    # The point hit lies within 2e-6 (1 + dist) of the surface through the given point
    # (~30 float32 ulp): its distance along the ray may differ by that over cos θ.
    found = np.asarray(valid) & (np.abs(np.asarray(t) - dist) * cos < 2e-6 * (1 + dist))
    return Towards(np.asarray(pdf, np.float64), found, cos, sh_n)


def mi_pdf_towards(mi, theirs, emitter_or_shape, ref_p, points) -> Towards:
    """Mitsuba's rays from ``ref_p`` (N, 3) towards ``points`` (N, 3), and the density
    ``emitter_or_shape.pdf_direction`` gives what they find."""
    d = unit(points - ref_p)
    si = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*np.float32(ref_p).T),
                                       mi.Vector3f(*np.float32(d).T)))
    it = mi_interaction(mi, ref_p)
    pdf = emitter_or_shape.pdf_direction(it, mi.DirectionSample3f(theirs, si, it))
    dr.eval(si, pdf)
    return _towards(pdf, si.is_valid(), si.t, columns(si.n), columns(si.sh_frame.n), d,
                    np.linalg.norm(points - ref_p, axis=1))


def ours_pdf_towards(ours, pdf_direction, ref_p, points) -> Towards:
    """gptrace's rays from ``ref_p`` (N, 3) towards ``points`` (N, 3), and the density
    ``pdf_direction(ref, si)`` gives what they find."""
    d = unit(points - ref_p)
    ref = interaction_at(ref_p)
    si = ours.ray_intersect(Ray(ref.p, array3(d), dr.full(Float, dr.inf, len(points))))
    pdf = pdf_direction(ref, si)
    dr.eval(si, pdf)
    return _towards(pdf, si.valid, si.t, field(si, "n"),
                    field(si, "sh_frame.n"), d, np.linalg.norm(points - ref_p, axis=1))


def mi_bsdf_eval_pdf(mi, bsdf, wi, wo):
    """Mitsuba's ``bsdf.eval_pdf`` for local directions ``wi``, ``wo`` (N, 3) in the
    frame (s, t, n) = (x, y, z): (f |cos θo| (N, 3), pdf (N,))."""
    si = dr.zeros(mi.SurfaceInteraction3f, len(wi))
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.sh_frame = mi.Frame3f(mi.Normal3f(0.0, 0.0, 1.0))
    value, pdf = bsdf.eval_pdf(mi.BSDFContext(), si, mi.Vector3f(*np.float32(wo).T))
    return columns(value), np.asarray(pdf, np.float64)


def assert_shape_sampling_matches(mi, ours, theirs, ref_p, seed: int = 3,
                                  min_found: float = 0.3, min_cos: float = 0.05,
                                  ref_sample_normal: float = 1.0):
    """Direction sampling of scene shape 0 from the points ``ref_p`` (N, 3), against
    Mitsuba's shape 0 (one-shape scenes).

    gptrace's sampled points lie on the shape (Mitsuba's ray towards each finds it there,
    where no other part of the shape is in the way: at least ``min_found`` of them), its
    normal is Mitsuba's shading normal there and its density Mitsuba's
    ``shape.pdf_direction``; gptrace's ``pdf_direction`` at Mitsuba's own samples is
    Mitsuba's density. ``ref_sample_normal`` is the sign of Mitsuba's sampled normals
    against those its hits report (-1 where it samples them reversed).

    Rays that graze the surface (|cos θ| < ``min_cos`` with its geometric or shading
    normal) are left out: there the hit point found again moves along the surface by its
    float32 error over cos θ, and the density d² / |cos θ| amplifies that once more.
    Elsewhere densities agree to 1e-4 relative and normals to 5e-5 (the largest seen:
    3e-5)."""
    n = len(ref_p)
    shape = theirs.shapes()[0]
    _, u = uniform(n, seed)
    p, normal, _, pdf = ours.shapes.sample_direction(shape_index(n), array3(ref_p), u)
    dr.eval(p, normal, pdf)
    ref = mi_pdf_towards(mi, theirs, shape, ref_p, numpy3(p))
    assert ref.found.mean() >= min_found, f"only {ref.found.mean():.1%} of the samples found"
    lanes = ref.found & (ref.cos > min_cos)
    assert np.allclose(np.asarray(pdf)[lanes], ref.pdf[lanes], rtol=1e-4, atol=0)
    assert np.allclose(numpy3(normal)[lanes], ref.normal[lanes], rtol=0, atol=5e-5)

    ds_ref = shape.sample_direction(mi_interaction(mi, ref_p),
                                    mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
    dr.eval(ds_ref)
    got = ours_pdf_towards(
        ours, lambda r, si: ours.shapes.pdf_direction(shape_index(n), r.p, si), ref_p,
        columns(ds_ref.p))
    assert got.found.mean() >= min_found, f"only {got.found.mean():.1%} of Mitsuba's found"
    lanes = got.found & (got.cos > min_cos)
    assert np.allclose(got.pdf[lanes], np.asarray(ds_ref.pdf)[lanes], rtol=1e-4, atol=0)
    normal_ref = np.broadcast_to(columns(ds_ref.n) * ref_sample_normal,
                                 got.normal.shape)  # width 1 if constant
    assert np.allclose(got.normal[lanes], normal_ref[lanes], rtol=0, atol=5e-5)


def assert_derivatives_of(p_of_uv, si, h: float = 1e-3, scale: float = 1.0):
    """``si.dp_du`` and ``si.dp_dv`` are the derivatives of the parametrisation
    ``p_of_uv(uv (N, 2)) -> (N, 3)`` (float64) at ``si.uv``, by central differences of
    step ``h``: their error, h² times the third derivative, stays below 1e-5 for the
    smooth maps here, the float32 fields' own error below 2e-5 (times ``scale``)."""
    valid = np.asarray(si.valid)
    uv = columns(si.uv)[valid]
    for k, name in ((0, "dp_du"), (1, "dp_dv")):
        step = np.zeros(2)
        step[k] = h
        fd = (p_of_uv(uv + step) - p_of_uv(uv - step)) / (2 * h)
        assert np.allclose(field(si, name)[valid], fd, rtol=0, atol=5e-5 * scale), name
