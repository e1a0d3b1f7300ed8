"""Adapters between the plugins under test and what the tests compare them with.

- :class:`BSDFAdapter` and :class:`EmitterAdapter` turn a BSDF (for one fixed ``wi``) and
  a scene's emitters (seen from one reference point) into a direction sampler and its
  density, for the χ² test of ``tests/chi2.py``; :func:`assert_no_samples_where_pdf_is_zero`
  fails, naming the cells, where samples land in cells of zero density.
- The ``mi_*`` helpers build the same scene in Mitsuba 3 and compare gptrace's surface
  interactions with Mitsuba's, field by field, on the same rays.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import PCG32, Array2f, Array3f, Float, UInt32, dr
from gptrace.core.interaction import Interaction, SurfaceInteraction
from gptrace.core.ray import Ray
from gptrace.core.transform import Transform
from gptrace.validation.stats import chi2_test

from .chi2 import direction_histograms

#: Significance level of every χ² test: the seeds are fixed, so a test that passes once
#: always passes; a density that is wrong by a few percent gives p-values below 1e-10.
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


def frame_towards(z) -> np.ndarray:
    """An orthonormal frame (rows x, y, z) whose z axis is the direction ``z``."""
    z = unit(z)
    a = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = unit(np.cross(a, z))
    return np.stack([x, np.cross(z, x), z])


def assert_no_samples_where_pdf_is_zero(observed, expected, what: str = "samples"):
    """Fail if a cell holds samples where the density integrates to zero.

    The χ² test pools cells of small expectation, which can hide such samples; they
    always mean that the sampler draws what its density says it cannot."""
    bad = np.argwhere((np.asarray(expected) == 0) & (np.asarray(observed) > 0))
    assert len(bad) == 0, (f"{what}: {int(np.asarray(observed)[tuple(bad.T)].sum())} "
                           f"sample(s) in {len(bad)} cell(s) of zero density, e.g. cell "
                           f"{tuple(bad[0])}")


def chi2_p_value(d: np.ndarray, pdf, res=(24, 12), frame=None, cos_range=(-1.0, 1.0),
                 what: str = "samples") -> float:
    """The χ² p-value of directions ``d`` (NaN rows: failed samples) against ``pdf``,
    after checking that no sample falls outside the band or where the density is 0."""
    H, E, outside = direction_histograms(d, pdf, res, frame, cos_range)
    assert outside == 0, f"{what}: {outside} sample(s) outside cos θ in {cos_range}"
    assert_no_samples_where_pdf_is_zero(H, E, what)
    return chi2_test(H, E)[2]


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
        wo, pdf = numpy3(bs.wo), np.asarray(bs.pdf, np.float64)
        wo[~(pdf > 0)] = np.nan
        return wo, numpy3(weight), pdf

    def eval_pdf(self, wo: Array3f):
        return self.bsdf.eval_pdf(self.interaction(dr.width(wo)), wo)

    def pdf(self, wo: Array3f) -> Float:
        return self.eval_pdf(wo)[1]

    def chi2(self, n: int = 200_000, res=(24, 12), seed: int = 1) -> float:
        return chi2_p_value(self.sample(n, seed)[0], self.pdf, res, what="BSDF samples")


class EmitterAdapter:
    """Directions a scene's emitter table samples from the point ``ref_p``, and the
    density ``pdf_direction`` gives each direction (found by tracing it in the scene).
    The directions are histogrammed in a frame whose z axis points to ``toward``."""

    def __init__(self, scene, ref_p, toward=None):
        self.scene = scene
        self.ref_p = np.asarray(ref_p, np.float64)
        self.frame = None if toward is None else frame_towards(np.asarray(toward) - self.ref_p)

    def reference(self, n: int) -> Interaction:
        p = dr.zeros(Array3f, n) + Array3f(*[float(c) for c in self.ref_p])
        return Interaction(p, dr.zeros(Array3f, n) + Array3f(0.0, 0.0, 1.0))

    def sample(self, n: int, seed: int = 1):
        """(DirectionSample, weight, d (n, 3)); samples of weight 0 have NaN d."""
        _, u = uniform(n, seed)
        ds, weight = self.scene.emitters.sample_direction(self.reference(n), u)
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
    """A scene dict for ``mi.load_dict``: every gptrace ``Transform`` (or 4x4 array under
    ``to_world``) becomes a ``mi.ScalarTransform4f``."""
    if isinstance(d, dict):
        return {k: (mi.ScalarTransform4f(np.asarray(Transform.coerce(v).matrix).tolist())
                    if k == "to_world" else mi_dict(mi, v)) for k, v in d.items()}
    return d


def load_both(mi, plugins: dict):
    """(gptrace scene, Mitsuba scene) of the same top-level plugins."""
    from gptrace.loader import load_dict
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
    ref = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*np.float32(o).T), mi.Vector3f(*np.float32(d).T)))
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
                              min_hits: int = 500):
    """Every field of gptrace's interaction ``si`` agrees with Mitsuba's ``ref`` on the
    lanes where both hit.

    Hit/miss agrees on all but 0.1 % of the rays: rays within float32 rounding of a
    silhouette or a shared triangle edge may go either way in each renderer. Fields
    agree to 2e-4 (times ``scale``, the size of the shape, for lengths): both renderers
    work in float32 (relative rounding 6e-8), and the largest difference observed,
    5e-5, comes from unit vectors derived through atan2 close to a disk's centre."""
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == valid_ref) > 0.999
    both = valid & valid_ref
    assert both.sum() >= min_hits, f"only {both.sum()} hits to compare"
    unitless = ("n", "sh_frame.n", "sh_frame.s", "sh_frame.t", "wi", "uv")
    for name in fields:
        a, b = field(si, name)[both], columns(MI_FIELDS[name](ref))[both]
        tol = 2e-4 * (1.0 if name in unitless else scale)
        err = np.max(np.abs(a - b), axis=1)
        k = int(np.argmax(err))
        assert err[k] <= tol, (f"{name}: gptrace {a[k]} vs Mitsuba {b[k]} "
                               f"(|Δ| = {err[k]:.3g} > {tol:.3g}; {np.mean(err > tol):.2%} of hits)")


def mi_interaction(mi, p) -> object:
    """A Mitsuba ``Interaction3f`` at the points ``p`` (N, 3)."""
    it = dr.zeros(mi.Interaction3f, len(p))
    it.p = mi.Point3f(*np.float32(p).T)
    return it


def mi_pdf_towards(mi, theirs, emitter_or_shape, ref_p, points):
    """Mitsuba's ``pdf_direction`` from ``ref_p`` (N, 3) of the points its rays towards
    ``points`` (N, 3) find, and whether they found them (a hit within 1e-4 of the
    distance: ``points`` lie on the surface)."""
    d = points - ref_p
    dist = np.linalg.norm(d, axis=1)
    si = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*np.float32(ref_p).T),
                                       mi.Vector3f(*np.float32(d / dist[:, None]).T)))
    it = mi_interaction(mi, ref_p)
    pdf = np.asarray(emitter_or_shape.pdf_direction(it, mi.DirectionSample3f(theirs, si, it)))
    found = np.asarray(si.is_valid()) & (np.abs(np.asarray(si.t) - dist) < 1e-4 * (1 + dist))
    return pdf, found


def ours_pdf_towards(ours, pdf_direction, ref_p, points):
    """gptrace's ``pdf_direction(ref, si)`` of the points its rays from ``ref_p`` towards
    ``points`` find, and whether they found them (as :func:`mi_pdf_towards`)."""
    d = points - ref_p
    dist = np.linalg.norm(d, axis=1)
    n = len(points)
    ref = Interaction(array3(ref_p), dr.zeros(Array3f, n) + Array3f(0.0, 0.0, 1.0))
    si = ours.ray_intersect(Ray(ref.p, array3(d / dist[:, None]), dr.full(Float, dr.inf, n)))
    pdf = np.asarray(pdf_direction(ref, si), np.float64)
    found = np.asarray(si.valid) & (np.abs(np.asarray(si.t) - dist) < 1e-4 * (1 + dist))
    return pdf, found


def shape_index(n: int, k: int = 0) -> UInt32:
    return dr.full(UInt32, k, n)


def random_directions(n: int, seed: int = 0) -> np.ndarray:
    """n unit vectors (N, 3), uniform on the sphere."""
    return unit(np.random.default_rng(seed).normal(size=(n, 3)))


def mi_bsdf_eval_pdf(mi, bsdf, wi, wo):
    """Mitsuba's ``bsdf.eval_pdf`` for local directions ``wi``, ``wo`` (N, 3) in the
    frame (s, t, n) = (x, y, z): (f |cos θo| (N, 3), pdf (N,))."""
    si = dr.zeros(mi.SurfaceInteraction3f, len(wi))
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.sh_frame = mi.Frame3f(mi.Normal3f(0.0, 0.0, 1.0))
    value, pdf = bsdf.eval_pdf(mi.BSDFContext(), si, mi.Vector3f(*np.float32(wo).T))
    return columns(value), np.asarray(pdf, np.float64)
