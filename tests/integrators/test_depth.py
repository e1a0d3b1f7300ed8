"""``depth``: the ray distance of the first hit in every channel, pointwise equal to
Mitsuba's ``depth`` integrator on random rays through every kind of shape
(``ladder.SHAPES``); measured from the near clip plane; 0 and not valid for a miss. Its rendered images are compared with
Mitsuba's on the suite's ``depth`` entry (``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.backend import Array2f
from gptrace.core.ray import Ray
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation import analytic

from ..adapters import load_both, random_rays
from .ladder import SHAPES, sample_both


def test01_create():
    """No parameters."""
    assert type(load_plugin({"type": "depth"})).__name__ == "DepthIntegrator"
    with pytest.raises(SceneError, match="unsupported parameter.*'max_depth'"):
        load_plugin({"type": "depth", "max_depth": 2})


def test02_pointwise_equals_mitsuba(mi):
    """On 10⁴ random rays (from all around the shapes, many missing them) gptrace's and
    Mitsuba's ``depth`` agree on validity (but for rays within rounding of a silhouette)
    and on t to 1e-5 relative: both trace in float32 (rounding 6e-8 relative), and the
    intersection routines differ in a few roundings only (measured: 6e-7)."""
    ours, theirs = load_both(mi, {**SHAPES, "integrator": {"type": "depth"}})
    o, d = random_rays(10_000, [-1, -0.5, -1], [1, 1, 1], seed=4)
    (L, valid), (L_ref, valid_ref, _) = sample_both(mi, ours, theirs, o, d)
    L, L_ref = np.asarray(L), np.asarray(L_ref)
    valid, valid_ref = np.asarray(valid), np.asarray(valid_ref)
    assert np.mean(valid == valid_ref) > 0.999 and valid.sum() > 3000
    both = valid & valid_ref
    assert np.all(L[:, ~valid] == 0) and np.all(L[0] == L[1]) and np.all(L[1] == L[2])
    err = np.abs(L[0, both] - L_ref[0, both]) / L_ref[0, both]
    assert err.max() < 1e-5, err.max()


def test03_from_the_near_clip_plane():
    """Looking straight down at a plane at distance h with near_clip c, the ray through
    film point (x, y) (camera-local direction (x, y, 1)) meets it at t = (h - c) √(1 +
    x² + y²). Pixels (the box filter's mean over the footprint) agree with its mean by
    Gauss-Legendre quadrature to 3e-4 relative: t varies by about 1e-3 across a pixel,
    so 256 samples estimate that mean to 1e-4 (measured: 6e-5). A ray that misses gives
    0."""
    h, c, fov, res = 5.0, 1.0, 40.0, 16
    scene, _, _ = analytic.point_plane(height=h, fov=fov, res=res)
    scene["sensor"]["near_clip"] = c
    scene["integrator"] = {"type": "depth"}
    scene = load_dict(scene)
    img = render(scene, spp=256).image
    tan = np.tan(np.radians(fov) / 2)
    xg, wg = np.polynomial.legendre.leggauss(8)
    for i, j in ((7, 7), (8, 8), (0, 15)):
        x = (1 - 2 * (j + (xg + 1) / 2) / res) * tan
        y = (1 - 2 * (i + (xg + 1) / 2) / res) * tan
        t = (h - c) * np.sqrt(1 + x[None, :] ** 2 + y[:, None] ** 2)
        expected = (wg[:, None] * wg[None, :] * t).sum() / 4
        assert abs(img[i, j, 0] / expected - 1) < 3e-4, (i, j, img[i, j, 0], expected)
    assert np.all(img[..., 0] == img[..., 1])
    ray = scene.camera.sample_ray(Array2f([0.5], [0.5]))
    miss = Ray(ray.o, -ray.d, ray.maxt)
    L, valid = scene.integrator.sample(scene, None, miss)
    assert np.all(np.asarray(L) == 0) and not np.asarray(valid)[0]
