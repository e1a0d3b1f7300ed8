"""``ellipsoids``: hits against an exact (float64) shell intersection and against
Mitsuba's ``ellipsoids``, its PLY layout and attributes, its bad input, and its render."""
import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_dict

from ..adapters import array3, columns, intersect_both, random_rays
from .ellipsoid_data import (assert_image_mean_matches, exact_hits, load_cloud_both,
                             random_ellipsoids, write_ply)
from .scene_files import assert_file_refused

DATA = random_ellipsoids(40)
TO_WORLD = translate([0.2, 0.1, 0.0]) @ rotate([0, 1, 0.3], 30) @ scale(1.5)


def hits(scene, o, d):
    si = scene.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    dr.eval(si)
    return si


def test01_hits_are_the_exact_shells():
    """Hit distances are the float64 near roots of the nearest shell met from outside
    (rays that start inside a shell pass it), normals its outward gradient there, and
    uv, dp_du, dp_dv zero. Measured on AVX2: t within 2e-6 relative, normals 1e-5."""
    scene = load_dict({"type": "scene", "e": {"type": "ellipsoids", "data": DATA}})
    o, d = random_rays(4000, *scene.shapes.bbox())
    # A quarter of the rays start at a centre, inside its shell.
    o[::4] = DATA[np.arange(1000) % len(DATA), :3]
    si = hits(scene, o, d)
    t_ref, prim = exact_hits(DATA, o, d)
    valid = np.asarray(si.valid)
    assert np.mean(valid == np.isfinite(t_ref)) > 0.999
    both = valid & np.isfinite(t_ref)
    assert both.sum() > 1500
    t = np.asarray(si.t)
    assert np.allclose(t[both], t_ref[both], rtol=1e-5, atol=0)
    from gptrace.shapes.ellipsoids import quat_to_matrix
    rot = quat_to_matrix(DATA[prim[both], 6:10].astype(np.float64))
    semi = 3.0 * DATA[prim[both], 3:6].astype(np.float64)
    p = o[both] + t_ref[both, None] * d[both]
    local = np.einsum("nji,nj->ni", rot, p - DATA[prim[both], :3])
    n = np.einsum("nij,nj->ni", rot, local / semi ** 2)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    assert np.allclose(columns(si.n)[both], n, rtol=0, atol=1e-4)
    assert np.allclose(columns(si.sh_frame.n)[both], n, rtol=0, atol=1e-4)
    for name in ("uv", "dp_du", "dp_dv"):
        assert not np.any(columns(getattr(si, name))[both])


def test02_hits_match_mitsuba(mi):
    """Hit or miss, t, the normal, the shading frame (Duff et al.'s about the normal)
    and wi agree with Mitsuba's ``ellipsoids``.

    Mitsuba 3.9.1's float32 kernel strays from the exact shell (test01) by a median 7e-6
    relative, 99 % of hits within 3.4e-4 and all within 1.3e-3 (measured on AVX2), so t
    is compared to 2e-3 relative, 99 % of hits to 5e-4, and the frame (whose normal
    follows Mitsuba's point off the shell) where Mitsuba's t is within 3e-6 of the
    exact one: there to 2e-4 (the largest difference seen: 8e-5). On an AVX-512 Xeon
    one ray of 4000 grazes a shell 0.7 % outside it (|x|² = 1.014 at its closest) and
    Mitsuba hits it there; so 0.1 % of the hits may differ more, where ours is the
    exact one."""
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoids", "data": DATA})
    o, d = random_rays(4000, *ours.shapes.bbox())
    si, ref = intersect_both(mi, ours, theirs, o, d)
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == valid_ref) > 0.999
    both = valid & valid_ref
    t, t_mi = np.asarray(si.t)[both], np.asarray(ref.t)[both]
    rel = np.abs(t - t_mi) / t_mi
    assert np.mean(rel >= 2e-3) <= 1e-3 and np.quantile(rel, 0.99) < 5e-4
    t_ref, _ = exact_hits(DATA, o, d)
    far = rel >= 2e-3
    assert np.allclose(t[far], t_ref[both][far], rtol=1e-5, atol=0)
    close = both.copy()
    close[both] = np.abs(np.asarray(ref.t)[both] - t_ref[both]) < 3e-6 * t_ref[both]
    assert close.sum() > 0.1 * both.sum()
    for a, b in ((si.n, ref.n), (si.sh_frame.n, ref.sh_frame.n), (si.sh_frame.s, ref.sh_frame.s),
                 (si.sh_frame.t, ref.sh_frame.t), (si.wi, ref.wi)):
        assert np.allclose(columns(a)[close], columns(b)[close], rtol=0, atol=2e-4)
    box = theirs.bbox()
    assert np.allclose(ours.shapes.bbox(), (np.array(box.min), np.array(box.max)), atol=1e-6)


def test03_ply_layout_and_to_world_are_mitsubas(mi, tmp_path):
    """From a PLY file with ``to_world`` and ``scale_factor``: the same boxes and hits
    as Mitsuba's (tolerances of test02, 0.1 % of the hits excepted), and its extras as
    Mitsuba's attributes."""
    extras = {"opa_0": np.linspace(0, 1, 40), "col_0": np.ones(40), "col_1": np.arange(40.0),
              "col_2": np.full(40, 0.5)}
    path = write_ply(tmp_path / "e.ply", DATA, extras)
    plugin = {"type": "ellipsoids", "filename": path, "to_world": TO_WORLD,
              "scale_factor": 0.9}
    ours, theirs = load_cloud_both(mi, plugin)
    box = theirs.bbox()
    assert np.allclose(ours.shapes.bbox(), (np.array(box.min), np.array(box.max)), atol=1e-5)
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == valid_ref) > 0.999
    both = valid & valid_ref
    rel = np.abs(np.asarray(si.t)[both] - np.asarray(ref.t)[both]) / np.asarray(ref.t)[both]
    assert np.mean(rel >= 2e-3) <= 1e-3 and np.quantile(rel, 0.99) < 5e-4
    params = mi.traverse(theirs)
    attrs = ours.shapes.shapes[0].attributes
    assert sorted(attrs) == ["col", "opa"]
    for name, a in attrs.items():
        assert np.array_equal(a.ravel(), np.asarray(params[f"e.{name}"]))


def test04_gaussian_splat_attributes_are_mitsubas(mi, tmp_path):
    """A 3D Gaussian splat PLY's SH coefficients (reordered per colour) and opacities
    (the sigmoid of its ``opacity``) are Mitsuba's ``sh_coeffs`` and ``opacities``."""
    rng = np.random.default_rng(5)
    extras = {f"f_dc_{i}": rng.normal(size=40) for i in range(3)}
    extras.update({f"f_rest_{i}": rng.normal(size=40) for i in range(9)})
    extras["opacity"] = rng.normal(size=40)
    path = write_ply(tmp_path / "splats.ply", DATA, extras)
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoids", "filename": path})
    params = mi.traverse(theirs)
    attrs = ours.shapes.shapes[0].attributes
    for name in ("sh_coeffs", "opacities"):
        assert np.allclose(attrs[name].ravel(), np.asarray(params[f"e.{name}"]),
                           rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("extra", [{"extent": 2.0},
                                   {"extent_adaptive_clamping": True,
                                    "opacities": np.linspace(0.05, 0.99, 40)[:, None]}])
def test05_extent_and_adaptive_clamping(mi, extra):
    """A smaller ``extent``, and per-ellipsoid extents clamped by opacity
    (``extent / 3 · sqrt(2 ln(opacity / 0.01))``), hit the exact shells of those extents
    (test01's tolerances), and where Mitsuba's do.

    Mitsuba's deviation from the exact shells grows as they shrink against the ray's
    distance (a median 4e-5 relative at extent 2, 4e-4 at extent 1, measured on AVX2),
    and near silhouettes its hit or miss differs (0.3 % of the rays at extent 2): it is
    compared by the fraction of rays that agree and the median t."""
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoids", "data": DATA, **extra})
    o, d = random_rays(4000, *ours.shapes.bbox())
    si, ref = intersect_both(mi, ours, theirs, o, d)
    extent = extra.get("extent", 3.0)
    if "opacities" in extra:
        extent = (np.sqrt(2 * np.log(extra["opacities"] / 0.01)) * extent / 3).astype(np.float32)
    t_ref, _ = exact_hits(DATA, o, d, extent)
    valid, valid_ref = np.asarray(si.valid), np.asarray(ref.is_valid())
    assert np.mean(valid == np.isfinite(t_ref)) > 0.999
    both = valid & np.isfinite(t_ref)
    assert both.sum() > 500
    assert np.allclose(np.asarray(si.t)[both], t_ref[both], rtol=1e-5, atol=0)
    assert np.mean(valid == valid_ref) > 0.99
    both = valid & valid_ref
    rel = np.abs(np.asarray(si.t)[both] - np.asarray(ref.t)[both]) / np.asarray(ref.t)[both]
    assert np.median(rel) < 2e-4


def test06_centers_scales_quaternions_are_data():
    """``centers``, ``scales`` and ``quaternions`` given apart make the same shape as
    ``data`` (the same rows, boxes and hits)."""
    a = load_dict({"type": "scene", "e": {"type": "ellipsoids", "data": DATA.ravel()}})
    b = load_dict({"type": "scene", "e": {"type": "ellipsoids", "centers": DATA[:, :3],
                                          "scales": DATA[:, 3:6],
                                          "quaternions": DATA[:, 6:]}})
    assert np.array_equal(a.shapes.bbox(), b.shapes.bbox())
    o, d = random_rays(1000, *a.shapes.bbox())
    assert np.array_equal(np.asarray(hits(a, o, d).t), np.asarray(hits(b, o, d).t))


ROWS = DATA[:3]


@pytest.mark.parametrize("params, message", [
    ({}, "must specify either 'data' or 'filename' or 'centers'"),
    ({"data": ROWS, "centers": ROWS[:, :3]}, "cannot specify both 'centers' and 'data'"),
    ({"filename": "x.ply", "data": ROWS}, "cannot specify both 'data' and 'filename'"),
    ({"filename": "missing.ply"}, "PLY file 'missing.ply' not found"),
    ({"data": ROWS[:, :9]}, r"'data' must have shape \(N, 10\) or \(N \* 10\) \(got \(3, 9\)\)"),
    ({"data": ROWS.ravel()[:25]}, r"multiple of 10 floats \(got 25\)"),
    ({"data": ROWS, "to_world": scale(2)}, "'to_world' is only supported when loading a PLY"),
    ({"data": ROWS, "scale_factor": 2.0}, "'scale_factor' is only supported when loading"),
    ({"centers": ROWS[:, :3], "scales": ROWS[:2, 3:6], "quaternions": ROWS[:, 6:]},
     r"same number of rows \(got 3, 2 and 3\)"),
    ({"centers": ROWS[:, :2], "scales": ROWS[:, 3:6], "quaternions": ROWS[:, 6:]},
     r"'centers' must have shape \(N, 3\) \(got \(3, 2\)\)"),
    ({"data": ROWS, "rgb": np.ones(3)}, r"attribute 'rgb' must be a 2-dimensional array"),
    ({"data": ROWS, "rgb": np.ones((2, 3))}, r"as many rows as there are ellipsoids \(2 vs 3\)"),
    ({"data": ROWS, "flip_normals": True}, "unsupported parameter.*'flip_normals'"),
    ({"data": ROWS, "emitter": {"type": "area"}}, "an emitter or sensor on ellipsoids"),
])
def test07_bad_input(params, message):
    """What Mitsuba refuses is refused, naming the parameter and the value."""
    with pytest.raises(SceneError, match=message):
        load_dict({"type": "scene", "e": {"type": "ellipsoids", **params}})


def test08_bad_ply_in_a_file_names_file_and_element(tmp_path):
    """A PLY file that is not in Mitsuba's layout is refused from a scene file, naming
    the file, the line of the shape's element and the properties found."""
    bad = ("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n0 0 0\n")
    assert_file_refused(tmp_path, '<shape type="ellipsoids">\n'
                        '<string name="filename" value="bad.ply"/>\n</shape>\n',
                        r"e.xml:2 <shape type=\"ellipsoids\">.*invalid structure in PLY "
                        r"file.*\(got x y z\)", name="e.xml", files={"bad.ply": bad})


def test09_image_mean_matches_mitsuba(mi):
    """The validation scene's image mean agrees with Mitsuba's (scenes/validation/
    ellipsoids.xml; assert_image_mean_matches)."""
    assert_image_mean_matches(mi, "ellipsoids.xml")
