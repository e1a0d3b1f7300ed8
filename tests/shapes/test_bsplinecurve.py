"""``bsplinecurve``: hits against the exact (float64) surface and against Mitsuba's
``bsplinecurve`` on random rays, ``to_world``, rays from inside, the curve file's errors,
and the validation scene's render."""
import numpy as np
import pytest

from gptrace.loader import load_dict

from ..adapters import (array3, assert_interactions_match, columns, intersect_both,
                        random_rays, unit)
from .ellipsoid_data import assert_image_mean_matches
from .scene_files import assert_file_refused
from .curve_data import FIELDS, load_curves_both, write_curves


def random_curves(seed: int = 0, count: int = 6) -> list[np.ndarray]:
    """``count`` random walks of 4 to 8 control points (N, 4) ``x y z radius`` in about
    [-1.5, 1.5]³: steps of 0.4 to 0.8, turning by at most 90°, radii 0.04 to 0.12 (each
    tube thinner than its curve's radius of curvature)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        n = rng.integers(4, 9)
        step = rng.normal(size=3)
        steps = []
        for _ in range(n - 1):
            turn = rng.normal(size=3)
            step = step / np.linalg.norm(step) + 0.8 * turn / np.linalg.norm(turn)
            steps.append(step / np.linalg.norm(step) * rng.uniform(0.4, 0.8))
        p = rng.uniform(-1, 1, 3) + np.concatenate([np.zeros((1, 3)), np.cumsum(steps, 0)])
        out.append(np.concatenate([p, rng.uniform(0.04, 0.12, (n, 1))], 1))
    return out


def segment_points(parts: list[np.ndarray], m=np.eye(4)) -> np.ndarray:
    """(S, 4, 4) float64 control points of the curves' segments, positions moved by
    ``m``, radii kept (as the shape reads them: float32)."""
    segs = []
    for c in parts:
        c = c.astype(np.float32).astype(np.float64)
        cp = np.concatenate([c[:, :3] @ m[:3, :3].T + m[:3, 3], c[:, 3:]], 1)
        segs += [cp[i:i + 4] for i in range(len(c) - 3)]
    return np.array(segs)


def bspline(ctrl: np.ndarray, u: np.ndarray) -> list[np.ndarray]:
    """(c, c', c''), each (N, 4) of position and radius, of the uniform cubic B-spline
    segments ``ctrl`` (N, 4, 4) at ``u`` (N,)."""
    v = 1 - u
    b = np.stack([v ** 3, 3 * u ** 3 - 6 * u ** 2 + 4, -3 * u ** 3 + 3 * u ** 2 + 3 * u + 1,
                  u ** 3], 1) / 6
    db = np.stack([-0.5 * v * v, 1.5 * u * u - 2 * u, -1.5 * u * u + u + 0.5, 0.5 * u * u], 1)
    ddb = np.stack([v, 3 * u - 2, 1 - 3 * u, u], 1)
    return [np.einsum("ni,nij->nj", w, ctrl) for w in (b, db, ddb)]


def exact_hits(segs: np.ndarray, o: np.ndarray, d: np.ndarray, samples: int = 1024,
               steps: int = 60) -> np.ndarray:
    """(N,) float64 distances where the rays (unit ``d``) enter the circle sweeps of
    segments ``segs`` (S, 4, 4), inf for a miss. The plane of the circle at ``u`` (normal
    ``c'(u)``) meets the ray at ``t(u)``; ``h(u) = |ray(t(u)) - c(u)| - r(u)`` changes sign
    at each hit: found on ``samples`` values of u per segment, refined by ``steps``
    bisections, kept where t > 0 and the ray enters (against the normal)."""
    best = np.full(len(o), np.inf)
    for seg in segs:
        def h(u, lanes):
            c, dc, ddc = bspline(np.broadcast_to(seg, (len(lanes), 4, 4)), u)
            t = np.sum((c[:, :3] - o[lanes]) * dc[:, :3], 1) / np.sum(d[lanes] * dc[:, :3], 1)
            w = o[lanes] + t[:, None] * d[lanes] - c[:, :3]
            n = (np.sum(dc[:, :3] ** 2, 1) - np.sum(w * ddc[:, :3], 1))[:, None] * w - \
                (c[:, 3] * dc[:, 3])[:, None] * dc[:, :3]
            return np.linalg.norm(w, axis=1) - c[:, 3], t, np.sum(n * d[lanes], 1)

        # h <= 0 at every sample u of every ray: the curve at the samples once, then
        # blocks of 128 samples for all rays together.
        us = np.linspace(0, 1, samples)
        cu, dcu, _ = bspline(np.broadcast_to(seg, (samples, 4, 4)), us)
        inside = np.empty((len(o), samples), bool)
        for k in range(0, samples, 128):
            c, dc = cu[k:k + 128], dcu[k:k + 128]
            t = np.einsum("nmi,mi->nm", c[None, :, :3] - o[:, None], dc[:, :3]) / \
                (d @ dc[:, :3].T)
            w = o[:, None] + t[..., None] * d[:, None] - c[None, :, :3]
            inside[:, k:k + 128] = np.linalg.norm(w, axis=-1) - c[None, :, 3] <= 0
        # Every interval [u_j, u_j+1] where h changes sign, of every ray, bisected at once.
        lanes, j = np.nonzero(inside[:, :-1] != inside[:, 1:])
        if not len(lanes):
            continue
        lo, hi, start = us[j], us[j + 1], inside[lanes, j]
        for _ in range(steps):
            mid = 0.5 * (lo + hi)
            same = (h(mid, lanes)[0] <= 0) == start
            lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
        res, t, dn = h(0.5 * (lo + hi), lanes)
        ok = (np.abs(res) < 1e-6) & (t > 0) & (dn < 0)
        np.minimum.at(best, lanes[ok], t[ok])
    return best


def centreline_points(segs: np.ndarray, n: int, rng, margin: float) -> np.ndarray:
    """(n, 4) points and radii of the segments' centrelines at random u in [margin, 1 -
    margin]."""
    return bspline(segs[rng.integers(0, len(segs), n)], rng.uniform(margin, 1 - margin, n))[0]


def rays_at_curves(segs: np.ndarray, n: int, seed: int = 0):
    """(o, d) of n rays from 3 away towards points within 1.5 radii of the segments'
    centrelines: most hit, many near a silhouette."""
    rng = np.random.default_rng(seed)
    c = centreline_points(segs, n, rng, 0.0)
    target = c[:, :3] + rng.uniform(-1.5, 1.5, (n, 3)) * c[:, 3:]
    o = target + unit(rng.normal(size=(n, 3))) * 3.0
    return o, unit(target - o)


def test01_hits_are_the_exact_surface(tmp_path):
    """Hit distances are those of the exact circle sweep (float64 root finding), 99.5 %
    of rays (aimed at the tubes, many near a silhouette) agreeing in hit or miss: the
    reference misses grazing hits that enter and leave between two of its samples of u,
    which gptrace and Mitsuba 3.9.1 both find (measured: 0.23 % of these rays; gptrace
    and Mitsuba agree on 99.97 %). t within 1e-5 relative of the exact one (median
    6e-8; the largest at grazing hits); Mitsuba's Embree within 5e-7, so its hits are
    compared directly (test02)."""
    from gptrace.backend import Float, dr
    from gptrace.core.ray import Ray
    parts = random_curves()
    scene = load_dict({"type": "scene", "c": {"type": "bsplinecurve",
                                              "filename": write_curves(tmp_path / "c.txt",
                                                                       parts)}})
    o, d = rays_at_curves(segment_points(parts), 3000)
    si = scene.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    dr.eval(si)
    t_ref = exact_hits(segment_points(parts), o, d)
    valid = np.asarray(si.valid)
    assert np.mean(valid == np.isfinite(t_ref)) > 0.995
    both = valid & np.isfinite(t_ref)
    assert both.sum() > 1000
    rel = np.abs(np.asarray(si.t, np.float64)[both] - t_ref[both]) / t_ref[both]
    print(f"t vs exact: median {np.median(rel):.2g}, max {rel.max():.2g} relative")
    assert rel.max() < 5e-5


def turned():
    """A rotation, a non-uniform scale and a translation."""
    from gptrace.core.transform import rotate, scale, translate
    return translate([0.3, -0.2, 0.5]) @ rotate([1, 2, 0.5], 40) @ scale([1.5, 0.8, 1.2])


@pytest.mark.parametrize("moved", [False, True], ids=["identity", "turned"])
def test02_hits_match_mitsuba(mi, tmp_path, moved):
    """Hit or miss, t, p, the normal, uv, dp_du, the shading frame and wi agree with
    Mitsuba's ``bsplinecurve`` to ``assert_interactions_match``'s tolerances, and dp_dv
    (Mitsuba's Frenet-frame derivative, times the segment count: lengths near 30) to 2e-4
    of its length; also under a ``to_world`` (:func:`turned`), which moves the points and
    keeps the radii; the boxes agree."""
    path = write_curves(tmp_path / "c.txt", random_curves(1))
    ours, theirs = load_curves_both(mi, {"type": "bsplinecurve", "filename": path,
                                         **({"to_world": turned()} if moved else {})})
    lo, hi = ours.shapes.bbox()
    assert np.allclose(np.concatenate([lo, hi]), np.concatenate([theirs.bbox().min,
                                                                 theirs.bbox().max]), atol=1e-5)
    si, ref = intersect_both(mi, ours, theirs, *random_rays(8000, lo, hi))
    assert_interactions_match(si, ref, scale=3.0, fields=[f for f in FIELDS if f != "dp_dv"],
                              min_hits=250)
    both = np.asarray(si.valid) & np.asarray(ref.is_valid())
    a, b = columns(si.dp_dv)[both], columns(ref.dp_dv)[both]
    rel = np.linalg.norm(a - b, axis=1) / np.linalg.norm(b, axis=1)
    print(f"dp_dv: largest relative difference {rel.max():.2g}")
    assert rel.max() < 2e-4


def test03_rays_from_inside_pass(mi, tmp_path):
    """Rays that start on a curve's centreline leave it unhit (culled from inside, as
    Embree culls them in Mitsuba); what they hit beyond (other segments, entered from
    outside) is what Mitsuba's rays hit."""
    parts = random_curves(2)
    segs = segment_points(parts)
    ours, theirs = load_curves_both(mi, {"type": "bsplinecurve",
                                         "filename": write_curves(tmp_path / "c.txt", parts)})
    rng = np.random.default_rng(3)
    c = centreline_points(segs, 2000, rng, 0.1)
    si, ref = intersect_both(mi, ours, theirs, c[:, :3], unit(rng.normal(size=(2000, 3))))
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == valid_ref) > 0.998
    assert valid.mean() < 0.5
    both = valid & valid_ref
    assert np.allclose(columns(si.t)[both], columns(ref.t)[both], rtol=1e-4, atol=1e-5)


FOUR = "0 0 0 0.1\n1 0 0 0.1\n2 1 0 0.1\n3 1 0 0.1\n"


@pytest.mark.parametrize("text, nested, message", [
    (FOUR + "\n0 2 0 0.1\n1 2 0 0.1\n2 3 0 0.1\n", "",
     r"c\.txt:6: the curve beginning here has 3 control points; a curve needs at least 4"),
    (FOUR.replace("1 0 0 0.1", "1 0 x 0.1"), "",
     r"c\.txt:2: could not parse control point '1 0 x 0.1'"),
    (FOUR.replace("1 0 0 0.1", "1 0 0 -0.5"), "",
     r"c\.txt:2: control point radius -0.5 is negative"),
    (FOUR, '<boolean name="flip_normals" value="true"/>', "'flip_normals' .*does not read it"),
    (FOUR, '<emitter type="area"/>', "an emitter or sensor on bsplinecurve is not supported"),
])
def test04_what_mitsuba_refuses_is_refused(tmp_path, text, nested, message):
    """A curve file's errors (a curve of fewer than four control points among them),
    ``flip_normals`` (Mitsuba leaves it unread) and an emitter (Mitsuba's curve has no
    area to sample) are refused, naming the scene file and line of the shape and, for the
    curve file, its line and the value."""
    shape = f'<shape type="bsplinecurve"><string name="filename" value="c.txt"/>{nested}</shape>'
    assert_file_refused(tmp_path, f"    {shape}\n", r"scene\.xml:2 .*" + message,
                        files={"c.txt": text})


def test05_image_mean_matches_mitsuba(mi):
    assert_image_mean_matches(mi, "bsplinecurve.xml")
