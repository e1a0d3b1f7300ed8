"""``linearcurve``: hits against the exact (float64) surface and against Mitsuba's
``linearcurve`` on random rays, ``to_world``, rays from inside, the curve file's errors,
the validation scene's curve file, its render, and segments without a cone."""
import importlib.util

import numpy as np
import pytest

from gptrace.loader import load_dict
from gptrace.scenes import HERE

from ..adapters import assert_interactions_match, columns, intersect_both, random_rays
from .curve_data import FIELDS, load_curves_both, write_curves
from .ellipsoid_data import assert_image_mean_matches
from .scene_files import assert_file_refused

def random_curves(seed: int = 0, count: int = 8) -> list[np.ndarray]:
    """``count`` random walks of 2 to 6 control points (N, 4) ``x y z radius`` in about
    [-1.5, 1.5]³: steps of 0.3 to 0.7, radii 0.03 to 0.2 (no sphere inside its
    neighbour's)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        n = rng.integers(2, 7)
        steps = rng.normal(size=(n - 1, 3))
        steps *= rng.uniform(0.3, 0.7, (n - 1, 1)) / np.linalg.norm(steps, axis=1, keepdims=True)
        p = rng.uniform(-1, 1, 3) + np.concatenate([np.zeros((1, 3)), np.cumsum(steps, 0)])
        out.append(np.concatenate([p, rng.uniform(0.03, 0.2, (n, 1))], 1))
    return out


def round_cone_distance(p: np.ndarray, a, b, r1: float, r2: float) -> np.ndarray:
    """Exact distance (float64) from points ``p`` (N, 3) to the round cone, the convex
    hull of the spheres (a, r1) and (b, r2): Quílez's ``sdRoundCone``
    (https://iquilezles.org/articles/distfunctions/)."""
    ba = b - a
    l2 = ba @ ba
    rr = r1 - r2
    a2 = l2 - rr * rr
    pa = p - a
    y = pa @ ba
    z = y - l2
    x2 = np.sum((pa * l2 - y[:, None] * ba) ** 2, axis=1)
    y2, z2 = y * y * l2, z * z * l2
    k = np.sign(rr) * rr * rr * x2
    inner = (np.sqrt(x2 * a2 / l2) + y * rr) / l2 - r1
    return np.where(np.sign(z) * a2 * z2 > k, np.sqrt(x2 + z2) / l2 - r2,
                    np.where(np.sign(y) * a2 * y2 < k, np.sqrt(x2 + y2) / l2 - r1, inner))


def exact_hits(points: np.ndarray, o: np.ndarray, d: np.ndarray, t_far: float,
               eps: float = 1e-11, steps: int = 4000) -> np.ndarray:
    """(N,) float64 first hits of the rays from outside on the union of segments
    ``points`` (S, 2, 4), by sphere tracing the exact distance: inf for a miss, NaN
    where it did not settle in ``steps`` (grazing rays)."""
    t = np.zeros(len(o))
    state = np.zeros(len(o), int)   # 0 marching, 1 hit, 2 miss
    for _ in range(steps):
        k = np.flatnonzero(state == 0)
        if not len(k):
            break
        p = o[k] + t[k, None] * d[k]
        dist = np.min([round_cone_distance(p, s[0, :3], s[1, :3], s[0, 3], s[1, 3])
                       for s in points], axis=0)
        t[k] += dist
        state[k[dist < eps]] = 1
        state[k[t[k] > t_far]] = 2
    return np.where(state == 1, t, np.where(state == 2, np.inf, np.nan))


def segment_points(parts: list[np.ndarray], m=np.eye(4)) -> np.ndarray:
    """(S, 2, 4) float64 control point pairs of the curves' segments, positions moved by
    ``m``, radii kept (as the shape reads them: float32)."""
    segs = []
    for c in parts:
        c = c.astype(np.float32).astype(np.float64)
        p = c[:, :3] @ m[:3, :3].T + m[:3, 3]
        cp = np.concatenate([p, c[:, 3:]], 1)
        segs += [cp[i:i + 2] for i in range(len(c) - 1)]
    return np.array(segs)


def test01_hits_are_the_exact_surface(tmp_path):
    """Hit distances are those of the exact union of round cones (float64 sphere
    tracing of Quílez's distance), 99.9 % of rays agreeing in hit or miss (rays
    within rounding of a silhouette may go either way). Measured on AVX-512 and AVX2
    (the same): t within 7e-7 relative of the exact one (median 3e-8); Mitsuba 3.9.1's
    Embree within 9e-7 (median 3e-8), so its hits are compared directly (test02)."""
    parts = random_curves()
    path = write_curves(tmp_path / "c.txt", parts)
    scene = load_dict({"type": "scene", "c": {"type": "linearcurve", "filename": path}})
    lo, hi = scene.shapes.bbox()
    o, d = random_rays(3000, lo, hi)
    from gptrace.backend import Float, dr
    from gptrace.core.ray import Ray
    from ..adapters import array3
    si = scene.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    dr.eval(si)
    t_ref = exact_hits(segment_points(parts), o, d, t_far=4 * np.max(hi - lo) + 10)
    known = ~np.isnan(t_ref)
    assert known.mean() > 0.99
    valid = np.asarray(si.valid)
    assert np.mean(valid[known] == np.isfinite(t_ref[known])) > 0.999
    both = known & valid & np.isfinite(t_ref)
    assert both.sum() > 500
    t = np.asarray(si.t, np.float64)[both]
    rel = np.abs(t - t_ref[both]) / t_ref[both]
    print(f"t vs exact: median {np.median(rel):.2g}, max {rel.max():.2g} relative")
    assert rel.max() < 5e-6


@pytest.mark.parametrize("to_world", [None, "turned"])
def test02_hits_match_mitsuba(mi, tmp_path, to_world):
    """Hit or miss, t, p, the normal, uv, the shading frame (Duff et al.'s about the
    normal: Mitsuba 3.9.1's dp_du and dp_dv are zero) and wi agree with Mitsuba's
    ``linearcurve`` to ``assert_interactions_match``'s tolerances (the largest
    difference seen: 3e-5, in the frame); under a ``to_world`` of a rotation, a
    non-uniform scale and a translation, which moves the points and keeps the radii,
    and the boxes agree."""
    from gptrace.core.transform import rotate, scale, translate
    plugin = {"type": "linearcurve", "filename": write_curves(tmp_path / "c.txt",
                                                              random_curves(1))}
    if to_world:
        plugin["to_world"] = translate([0.3, -0.2, 0.5]) @ rotate([1, 2, 0.5], 40) @ \
            scale([1.5, 0.8, 1.2])
    ours, theirs = load_curves_both(mi, plugin)
    box = theirs.bbox()
    assert np.allclose(ours.shapes.bbox(), (np.array(box.min), np.array(box.max)), atol=1e-5)
    si, ref = intersect_both(mi, ours, theirs, *random_rays(6000, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, scale=3.0, fields=FIELDS, min_hits=800)


def test03_rays_from_inside_pass(mi, tmp_path):
    """Rays that start on a segment's axis leave it unhit, as Embree culls the inside
    in Mitsuba, and the spheres at its joints too (a joint's sphere counts only where
    the ray enters both its segments); what they hit beyond (other segments, entered
    from outside) is what Mitsuba's rays hit: all 2000 rays agree (measured)."""
    parts = random_curves(2)
    segs = segment_points(parts)
    ours, theirs = load_curves_both(mi, {"type": "linearcurve",
                                         "filename": write_curves(tmp_path / "c.txt", parts)})
    rng = np.random.default_rng(3)
    k = rng.integers(0, len(segs), 2000)
    s = rng.uniform(0.2, 0.8, (2000, 1))
    o = segs[k, 0, :3] * (1 - s) + segs[k, 1, :3] * s
    d = rng.normal(size=(2000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    si, ref = intersect_both(mi, ours, theirs, o, d)
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == valid_ref) > 0.999
    assert valid.mean() < 0.5
    both = valid & valid_ref
    assert np.allclose(columns(si.t)[both], columns(ref.t)[both], rtol=1e-4, atol=1e-5)


@pytest.mark.parametrize("text, message", [
    ("0 0 0 0.1\n1 0 0 0.1\n\n2 0 0 0.1\n", r"c\.txt:4: the curve beginning here has 1 "
                                           r"control point; a curve needs at least 2"),
    ("0 0 0 0.1\n1 0 x 0.1\n", r"c\.txt:2: could not parse control point '1 0 x 0.1'"),
    ("0 0 0 0.1\n1 0 0\n", r"c\.txt:2: a control point is 4 numbers 'x y z radius' "
                           r"\(got 3: '1 0 0'\)"),
    ("0 0 0 0.1\n1 0 inf 0.1\n", r"c\.txt:2: control point '1 0 inf 0.1' is not finite"),
    ("0 0 0 0.1\n1 0 0 -0.5\n", r"c\.txt:2: control point radius -0.5 is negative"),
    ("\n  \n", r"c\.txt: empty curve file: no control points"),
    ("0 0 0 0.1\n0 0 0 0.2\n", r"c\.txt:2: control point '0 0 0 0.2' is where the one "
                               r"before it is"),
])
def test04_bad_curve_files_are_refused(tmp_path, text, message):
    """A curve file's errors name the scene file and line of the shape, the curve
    file, its line and the value."""
    body = '    <shape type="linearcurve">\n        <string name="filename" value="c.txt"/>\n' \
           '    </shape>\n'
    assert_file_refused(tmp_path, body, r"scene\.xml:2 .*" + message, files={"c.txt": text})


@pytest.mark.parametrize("nested, message", [
    ('<boolean name="flip_normals" value="true"/>', "'flip_normals' .*does not read it"),
    ('<emitter type="area"/>', "an emitter or sensor on linearcurve is not supported"),
])
def test05_what_mitsuba_cannot_do_is_refused(tmp_path, nested, message):
    """``flip_normals`` (Mitsuba leaves it unread) and an emitter (Mitsuba's curve has
    no area to sample) are refused, naming the shape."""
    body = (f'    <shape type="linearcurve">\n        <string name="filename" value="c.txt"/>\n'
            f'        {nested}\n    </shape>\n')
    assert_file_refused(tmp_path, body, r"scene\.xml:2 .*" + message,
                        files={"c.txt": "0 0 0 0.1\n1 0 0 0.1\n"})


def test06_generated_curves_are_up_to_date():
    """``scenes/validation/make_curves.py`` makes the committed curve file."""
    spec = importlib.util.spec_from_file_location("make_curves",
                                                  HERE / "validation" / "make_curves.py")
    make_curves = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_curves)
    for name, text in make_curves.files().items():
        assert (HERE / "validation" / "curves" / name).read_text() == text, name


def test07_image_mean_matches_mitsuba(mi):
    assert_image_mean_matches(mi, "linearcurve.xml")


@pytest.mark.parametrize("points", [
    [[0, 0, 0, 0.5], [0.2, 0, 0, 0.1], [1, 0.3, 0, 0.1]],    # a sphere holding the next
    [[0, 0, 0, 0.05], [0.2, 0, 0, 0.5], [1, 0.3, 0, 0.1]],   # one held by the next
    [[0, 0, 0, 0.1], [1, 0, 0, 0.1], [0.1, 0.2, 0, 0.1]],    # a joint turning back
], ids=["shrinking", "growing", "sharp-turn"])
def test08_degenerate_segments_match_mitsuba(mi, tmp_path, points):
    """Segments with no cone (one end sphere inside the other) and a joint whose
    segments overlap: as Mitsuba's, to ``assert_interactions_match``'s tolerances (the
    largest difference seen: 2.4e-5, in the normal)."""
    path = write_curves(tmp_path / "c.txt", [np.array(points, float)])
    ours, theirs = load_curves_both(mi, {"type": "linearcurve", "filename": path})
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, fields=FIELDS, min_hits=2000)
