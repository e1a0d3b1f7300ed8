"""``disk``: its surface interaction and its sampling against Mitsuba's ``disk``, and
the uv parametrisation its derivatives belong to."""
import numpy as np
import pytest

from gptrace.core.transform import Transform, rotate, scale, translate

from ..adapters import (assert_derivatives_of, assert_interactions_match,
                        assert_shape_sampling_matches, intersect_both, load_both, numpy3,
                        random_rays, uniform, unit)

SHEAR = Transform(np.array([[1, 0.3, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]))
TO_WORLD = translate([1, 1, -0.5]) @ rotate(unit([1, 0.3, 0]), 35) @ SHEAR \
    @ scale([0.8, 0.5, 1.7])


@pytest.fixture(scope="module", params=[False, True], ids=["front", "flipped"])
def scenes(mi, request):
    return load_both(mi, {"s": {"type": "disk", "to_world": TO_WORLD,
                                "flip_normals": request.param}})


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame, uv = (r, φ / 2π), dp_du, dp_dv and wi agree with Mitsuba
    on random rays, under a to_world that rotates, shears and scales unevenly (the fields
    that follow φ away from the centre, r > 0.01)."""
    ours, theirs = scenes
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, scale=2 * np.pi, regular=lambda uv: uv[:, 0] > 0.01)


def test02_uv_parametrisation(mi, scenes):
    """dp_du and dp_dv are the derivatives of p = to_world (u cos 2πv, u sin 2πv, 0)."""
    ours, theirs = scenes
    m = TO_WORLD.matrix

    def p_of_uv(uv):
        phi = 2 * np.pi * uv[:, 1]
        local = np.stack([uv[:, 0] * np.cos(phi), uv[:, 0] * np.sin(phi), 0 * phi], axis=1)
        return local @ m[:3, :3].T + m[:3, 3]

    si, _ = intersect_both(mi, ours, theirs, *random_rays(2000, *ours.shapes.bbox()))
    assert_derivatives_of(p_of_uv, si, scale=2 * np.pi)


def test03_area_and_position_density(mi, scenes):
    """Surface area π |a × b| (a, b: to_world's images of x and y) is Mitsuba's; position
    samples lie on the disk, uniform by area, with Mitsuba's normal."""
    ours, theirs = scenes
    shape = ours.shapes.shapes[0]
    m = TO_WORLD.matrix
    assert shape.surface_area() == pytest.approx(
        np.pi * np.linalg.norm(np.cross(m[:3, 0], m[:3, 1])), rel=1e-12)
    # Mitsuba computes the area in float32: 1e-6 relative.
    assert shape.surface_area() == pytest.approx(theirs.shapes()[0].surface_area()[0], rel=1e-6)
    _, u = uniform(1000, 2)
    p, n, _, pdf = shape.sample_position(u, True)
    local = (numpy3(p) - m[:3, 3]) @ np.linalg.inv(m[:3, :3]).T
    assert np.all(np.abs(local[:, 2]) < 1e-6)  # on the plane, to float32 rounding
    assert np.all(np.hypot(local[:, 0], local[:, 1]) <= 1 + 1e-6)
    normal = unit(np.linalg.inv(m[:3, :3]).T @ [0, 0, 1]) * shape.flip
    assert np.allclose(numpy3(n), normal, atol=1e-6)  # float32 unit vectors
    assert np.allclose(np.asarray(pdf), 1 / shape.surface_area(), rtol=1e-7)


def test04_direction_sampling_matches_mitsuba(mi, scenes):
    """From points on either side: gptrace's densities are Mitsuba's ``pdf_direction`` at
    its points, and conversely."""
    ours, theirs = scenes
    m = TO_WORLD.matrix
    q = np.random.default_rng(1).normal(size=(3000, 3))
    q[:, 2] += np.sign(q[:, 2]) * 0.05  # off the disk's plane
    assert_shape_sampling_matches(mi, ours, theirs, q @ m[:3, :3].T + m[:3, 3], min_found=0.99)
