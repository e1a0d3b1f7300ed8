"""The perspective camera against Mitsuba's sensor for the same film samples."""
import numpy as np
import pytest

from gptrace.backend import Array2f
from gptrace.camera import PerspectiveCamera, x_fov
from gptrace.transform import look_at

CASES = [  # (fov, fov_axis, width, height)
    (45.0, "x", 64, 48), (30.0, "y", 64, 48), (50.0, "diagonal", 48, 64),
    (39.3, "smaller", 64, 48), (39.3, "smaller", 48, 64), (60.0, "larger", 48, 64),
]


def _mitsuba_sensor(mi, fov, axis, w, h, to_world, near, far):
    return mi.load_dict({
        "type": "perspective", "fov": fov, "fov_axis": axis, "near_clip": near,
        "far_clip": far, "to_world": mi.ScalarTransform4f(to_world.tolist()),
        "film": {"type": "hdrfilm", "width": w, "height": h}})


@pytest.mark.parametrize("fov,axis,w,h", CASES)
def test01_rays_match_mitsuba(mi, fov, axis, w, h):
    rng = np.random.default_rng(1)
    to_world = look_at(rng.normal(size=3) * 3, rng.normal(size=3), [0.2, 1, 0.1]).matrix
    near, far = 0.05, 500.0
    sensor = _mitsuba_sensor(mi, fov, axis, w, h, to_world, near, far)
    assert np.isclose(mi.traverse(sensor)["x_fov"][0], x_fov(fov, axis, w, h), rtol=1e-5)
    cam = PerspectiveCamera(to_world, x_fov(fov, axis, w, h), w, h, near, far)
    uv = rng.random((2, 4096))
    ray_ref, _ = sensor.sample_ray(0.0, 0.5, mi.Point2f(uv[0], uv[1]), mi.Point2f(0.5, 0.5))
    ray = cam.sample_ray(Array2f(uv[0], uv[1]))
    for ours, ref in ((ray.o, ray_ref.o), (ray.d, ray_ref.d)):
        assert np.allclose(np.array(ours), np.array(ref), atol=2e-5)
    assert np.allclose(np.array(ray.maxt), np.array(ray_ref.maxt), rtol=1e-4)


def test02_image_orientation():
    """An object up and to the left of the optical axis lands in the image's upper left."""
    cam = PerspectiveCamera(look_at([0, 0, 0], [0, 0, 1], [0, 1, 0]).matrix, 60, 64, 64)
    target = np.array([0.8, 0.4, 3.0])  # +x is the left of a camera looking down +z, up +y
    ray = cam.sample_ray(Array2f([0.2, 0.8, 0.2], [0.2, 0.2, 0.8]))
    d = np.array(ray.d)
    best = np.argmax(d.T @ (target / np.linalg.norm(target)))
    assert best == 0  # (u, v) = (0.2, 0.2): left, top


def test03_scaling_to_world_rejected():
    with pytest.raises(ValueError, match="must not scale"):
        PerspectiveCamera(np.diag([2.0, 2.0, 2.0, 1.0]), 45, 8, 8)
