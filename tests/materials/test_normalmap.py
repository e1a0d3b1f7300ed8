"""``normalmap``: the perturbed frame, eval, pdf and samples against Mitsuba's plugin on the
same inputs at random surface geometry (constant, checkerboard and PNG normal maps;
anisotropic, delta and two-sided nested BSDFs; both options off), χ² of its sampling,
energy, per-lane parameters and bad input.

A normal-mapped BSDF is not reciprocal (the flip of invalid normals depends on wi, the
shadowing term on wo), so reciprocity is not tested."""
import re

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.normalmap import NormalMap

from ..adapters import ALPHA, array3, numpy3, uniform, unit
from ..agreement import DISCRETE, assert_agree, assert_same
from .pairs import (DIFFUSE, ROUGH, WIDE, assert_per_lane, assert_samples_match, directions,
                    eval_pdf_both, geometry, interaction, interactions, mi_load, rgb,
                    sample_both, smooth_part_chi2, uv_points)

N = 10_000
TILT = rgb([0.7, 0.35, 0.8])   # n' = (0.4, -0.3, 0.6)
C0, C1 = [0.1, 0.9, 0.6], [0.5, 0.3, 0.9]
CHECKER = {"type": "checkerboard", "color0": rgb(C0), "color1": rgb(C1)}

CASES = {
    "rough-anisotropic": {"normalmap": TILT, "bsdf": ROUGH},
    "no-flip": {"normalmap": TILT, "bsdf": DIFFUSE, "flip_invalid_normals": False},
    "no-shadowing": {"normalmap": rgb([0.2, 0.6, 0.7]), "bsdf": ROUGH,
                     "use_shadowing_function": False},
    "conductor": {"normalmap": TILT, "bsdf": {"type": "conductor", "material": "Au"}},
    "twosided": {"normalmap": rgb([0.45, 0.8, 0.75]),
                 "bsdf": {"type": "twosided", "bsdf": ROUGH}},
    "degenerate": {"normalmap": rgb([0.5, 0.5, 0.5]), "bsdf": DIFFUSE},  # n' = 0: black
}


def normalmap(**kw):
    return load_plugin({"type": "normalmap", **kw})


def test01_create_and_defaults():
    """Both options on by default; smooth when the nested BSDF is; the options select
    the kernel."""
    b = normalmap(normalmap=TILT, bsdf=DIFFUSE)
    assert isinstance(b, NormalMap) and b.name == "normalmap" and b.smooth
    assert b.flip_invalid_normals and b.use_shadowing_function and b.sides() == (b, None)
    assert not normalmap(normalmap=TILT, bsdf={"type": "conductor"}).smooth
    assert normalmap(**CASES["no-flip"]).static_key() != b.static_key()


@pytest.mark.parametrize("d,message", [
    ({"bsdf": DIFFUSE}, "missing required parameter 'normalmap'"),
    ({"normalmap": TILT}, "needs exactly 1 nested bsdf plugin(s) (got 0)"),
    ({"normalmap": TILT, "a": DIFFUSE, "b": DIFFUSE}, "needs exactly 1 nested bsdf plugin(s)"),
    ({"normalmap": TILT, "bsdf": DIFFUSE, "flip_invalid_normals": "yes"},
     "'flip_invalid_normals' must be a boolean"),
    ({"normalmap": TILT, "bsdf": DIFFUSE, "scale": 2.0}, "unsupported parameter(s) 'scale'"),
])
def test02_bad_input(mi, d, message):
    """Mitsuba rejects the same inputs (checked here too)."""
    with pytest.raises(SceneError, match=re.escape(message)):
        normalmap(**d)
    with pytest.raises(Exception):
        mi.load_dict({"type": "normalmap", **d})


def test03_frame():
    """The perturbed frame (in the shading frame) is orthonormal, its normal 2 rgb - 1
    normalised, mirrored to (-x, -y, z) where wi sees it from the other side; its s lies
    in the plane of the shading tangent and the normal."""
    wi = directions(N, 1)
    local, si_p = normalmap(normalmap=TILT, bsdf=DIFFUSE).frames(interaction(wi), True)
    s, t, n = (numpy3(v) for v in (local.s, local.t, local.n))
    m = unit([0.4, -0.3, 0.6])
    flip = wi[:, 2] * (wi @ m) <= 0
    assert np.allclose(n, np.where(flip[:, None], m * [-1, -1, 1], m), atol=1e-6)
    for a, b in ((s, t), (t, n), (n, s)):
        assert np.allclose(np.sum(a * b, axis=1), 0, atol=1e-6)
    assert np.allclose(np.linalg.norm(s, axis=1), 1, atol=1e-6)
    assert np.allclose(np.cross(s, t), n, atol=1e-6)
    assert np.allclose(s @ [1, 0, 0], np.sqrt(1 - n[:, 0] ** 2), atol=1e-6)  # s in the x-n
    assert np.allclose(s[:, 1] * n[:, 2] - s[:, 2] * n[:, 1], 0, atol=1e-6)  # plane, ⊥ n
    # The nested BSDF sees wi in that frame.
    assert np.allclose(numpy3(si_p.wi), np.stack([np.sum(wi * v, 1) for v in (s, t, n)], 1),
                       atol=1e-6)


def compare(mi, d, uv=None, seed=1, outliers=0.0, theirs=None, min_ok=0.25):
    """eval, pdf and samples of gptrace's and Mitsuba's normal map ``d`` (Mitsuba's
    ``theirs`` where its dict differs) at random geometry and (wi, wo) on both sides,
    grazing and normal directions included; ``outliers``: the share of lanes that may
    take another branch (:mod:`tests.agreement`)."""
    ours, theirs = load_plugin(d), theirs or mi_load(mi, d)
    geo = geometry(N, seed)
    wi, wo = directions(N, seed + 1), directions(N, seed + 2)
    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs,
                                                   interactions(mi, wi, uv, geo), wo)
    # The frame is the same float32 arithmetic (agreeing to ~1e-7); the rough conductor's
    # narrow lobe (α = 0.1) amplifies that to 7e-6 relative at most (seen): 1e-4.
    assert_agree(value, ref_value, 1e-4, 1e-6, "eval", outliers)
    assert_agree(pdf, ref_pdf, 1e-4, 1e-6, "pdf", outliers)
    assert_same(pdf > 0, ref_pdf > 0, "support", outliers)
    s, r = sample_both(mi, ours, theirs, interactions(mi, directions(N, seed + 3), uv, geo))
    # The nested sampler's tolerances (test_roughconductor: 1e-5 in wo, 1e-3 relative in
    # the weight and density of a sample near grazing); the frame adds ~1e-7.
    assert_samples_match(s, r, 1e-3, 2e-5, d["bsdf"]["type"], max(outliers, DISCRETE),
                         min_ok)
    return value, s


@pytest.mark.parametrize("case", list(CASES))
def test04_matches_mitsuba(mi, case):
    """Constant normal maps (every option, nested BSDF, the degenerate map, which is
    black in both)."""
    value, s = compare(mi, {"type": "normalmap", **CASES[case]},
                       min_ok=0 if case == "degenerate" else 0.25)
    if case == "degenerate":
        assert np.all(value == 0) and not s["ok"].any()


def test05_checkerboard_matches_mitsuba(mi):
    """A checkerboard normal map at random uv, against Mitsuba's normal map of a 2x2
    nearest-neighbour bitmap that holds the same pattern (Mitsuba's checkerboard has no
    RGB lookup for normal maps): uv within float32 rounding of a cell edge may fall in
    either cell."""
    data = np.array([[C0, C1], [C1, C0]], np.float32)  # row 0: v < 1/2
    bitmap = {"type": "bitmap", "data": mi.TensorXf(data), "raw": True,
              "filter_type": "nearest"}
    d = {"type": "normalmap", "normalmap": CHECKER, "bsdf": ROUGH}
    theirs = mi.load_dict({"type": "normalmap", "normalmap": bitmap, "bsdf": ROUGH})
    compare(mi, d, uv_points(N, 6), seed=7, outliers=1e-3, theirs=theirs)


def test06_png_matches_mitsuba(mi, tmp_path):
    """A normal map from an 8-bit PNG (bilinear, raw), read by both renderers' bitmap."""
    PIL = pytest.importorskip("PIL.Image")
    rng = np.random.default_rng(8)
    n = unit(rng.normal(size=(6, 5, 3)) * [0.4, 0.4, 1] + [0, 0, 1.2])
    path = tmp_path / "normals.png"
    PIL.fromarray(np.round((n + 1) / 2 * 255).astype(np.uint8), "RGB").save(path)
    texture = {"type": "bitmap", "filename": str(path), "raw": True}
    compare(mi, {"type": "normalmap", "normalmap": texture, "bsdf": ROUGH},
            uv_points(N, 9), seed=10)


#: A lobe wide enough for the χ² grid (narrower ones: test_roughconductor).
@pytest.mark.parametrize("nm,nested,wi", [(TILT, WIDE, [0.3, 0.2, 0.9]),
                                          (rgb([0.2, 0.6, 0.7]), WIDE, [0.1, -0.8, 0.3]),
                                          (TILT, DIFFUSE, [-0.6, 0.1, 0.3]),
                                          (TILT, {"type": "twosided", "bsdf": WIDE},
                                           [0.4, 0.3, -0.6])])
def test07_sampling_chi2(nm, nested, wi):
    """Sampled wo follow the pdf (χ²) at one random surface point, where the perturbed
    frame is tilted against the shading frame (the third wi sees the map's normal from
    behind, which is flipped)."""
    b = normalmap(normalmap=nm, bsdf=nested)
    assert smooth_part_chi2(b, wi, geo=geometry(1, 11)) > ALPHA


def test08_energy():
    """With a white diffuse BSDF the albedo (mean sample weight) is at most 1: the side
    checks only lose light, the shadowing term only attenuates it."""
    n = 100_000
    for nm in (TILT, rgb([0.9, 0.5, 0.6]), rgb([0.5, 0.5, 1.0])):
        b = normalmap(normalmap=nm, bsdf={"type": "diffuse", "reflectance": 1.0})
        for wi in ([0, 0, 1], [0.7, 0.2, 0.3], [-0.9, 0.1, 0.1]):
            _, weight = b.sample(interaction(np.broadcast_to(unit(wi), (n, 3))), *uniform(n, 12))
            w = numpy3(weight)[:, 0]
            assert np.all(w <= 1 + 1e-6) and w.mean() <= 1
    flat = normalmap(normalmap=rgb([0.5, 0.5, 1.0]), bsdf=DIFFUSE)  # (0, 0, 1): no change
    wi, wo = directions(N, 13), directions(N, 14)
    value, pdf = flat.eval_pdf(interaction(wi), array3(wo))
    plain, plain_pdf = load_plugin(DIFFUSE).eval_pdf(interaction(wi), array3(wo))
    assert np.allclose(numpy3(value), numpy3(plain), atol=1e-7)
    assert np.allclose(np.asarray(pdf), np.asarray(plain_pdf), atol=1e-7)


def test09_per_lane_parameters():
    """Normal maps of different maps and nested BSDFs share one kernel; each lane gets
    its own."""
    assert_per_lane([normalmap(normalmap=TILT, bsdf=DIFFUSE),
                     normalmap(normalmap=CHECKER, bsdf=ROUGH)], 2048, geo=geometry(2048, 18))
