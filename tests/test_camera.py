"""The perspective camera against Mitsuba's sensor for the same film samples."""
import numpy as np
import pytest

from gptrace.backend import Array2f
from gptrace.core.transform import look_at
from gptrace.errors import SceneError
from gptrace.loader import load_plugin

CASES = [  # (fov, fov_axis, width, height)
    (45.0, "x", 64, 48), (30.0, "y", 64, 48), (50.0, "diagonal", 48, 64),
    (39.3, "smaller", 64, 48), (39.3, "smaller", 48, 64), (60.0, "larger", 48, 64),
]


def _sensor(fov, axis, w, h, to_world, near=0.01, far=10000.0):
    return {"type": "perspective", "fov": fov, "fov_axis": axis, "near_clip": near,
            "far_clip": far, "to_world": to_world,
            "film": {"type": "hdrfilm", "width": w, "height": h}}


@pytest.mark.parametrize("fov,axis,w,h", CASES)
def test01_rays_match_mitsuba(mi, fov, axis, w, h):
    rng = np.random.default_rng(1)
    to_world = look_at(rng.normal(size=3) * 3, rng.normal(size=3), [0.2, 1, 0.1]).matrix
    near, far = 0.05, 500.0
    d = _sensor(fov, axis, w, h, to_world, near, far)
    sensor = mi.load_dict(dict(d, to_world=mi.ScalarTransform4f(to_world.tolist())))
    cam = load_plugin(d)
    assert np.isclose(mi.traverse(sensor)["x_fov"][0], cam.fov_x, rtol=1e-5)
    uv = rng.random((2, 4096))
    ray_ref, _ = sensor.sample_ray(0.0, 0.5, mi.Point2f(uv[0], uv[1]), mi.Point2f(0.5, 0.5))
    ray = cam.sample_ray(Array2f(uv[0], uv[1]))
    for ours, ref in ((ray.o, ray_ref.o), (ray.d, ray_ref.d)):
        assert np.allclose(np.array(ours), np.array(ref), atol=2e-5)
    assert np.allclose(np.array(ray.maxt), np.array(ray_ref.maxt), rtol=1e-4)


def test02_image_orientation():
    """An object up and to the left of the optical axis lands in the image's upper left."""
    cam = load_plugin(_sensor(60, "x", 64, 64, look_at([0, 0, 0], [0, 0, 1], [0, 1, 0]).matrix))
    target = np.array([0.8, 0.4, 3.0])  # +x is the left of a camera looking down +z, up +y
    ray = cam.sample_ray(Array2f([0.2, 0.8, 0.2], [0.2, 0.2, 0.8]))
    d = np.array(ray.d)
    best = np.argmax(d.T @ (target / np.linalg.norm(target)))
    assert best == 0  # (u, v) = (0.2, 0.2): left, top


def test03_scaling_to_world_rejected():
    with pytest.raises(SceneError, match="must not scale"):
        load_plugin(_sensor(45, "x", 8, 8, np.diag([2.0, 2.0, 2.0, 1.0])))
