"""``sphere``: its surface interaction and its sampling against Mitsuba's ``sphere``, and
the uv parametrisation its derivatives belong to."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_plugin

from ..adapters import (assert_derivatives_of, assert_interactions_match,
                        assert_shape_sampling_matches, intersect_both, load_both, numpy3,
                        random_directions, random_rays, uniform, unit)

CENTER, RADIUS, SCALE = np.array([0.1, 0.2, 0.3]), 0.7, 1.3
TO_WORLD = translate([0.5, -0.3, 0.2]) @ rotate(unit([1, 2, 0.5]), 40) @ scale(SCALE)


def sphere(flip: bool) -> dict:
    return {"type": "sphere", "center": CENTER.tolist(), "radius": RADIUS,
            "to_world": TO_WORLD, "flip_normals": flip}


def world_center():
    return TO_WORLD.transform_point(CENTER)


@pytest.fixture(scope="module", params=[False, True], ids=["outward", "flipped"])
def scenes(mi, request):
    return load_both(mi, {"s": sphere(request.param)})


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame (Mitsuba's Gram-Schmidt s from dp_du), uv, dp_du, dp_dv
    and wi agree with Mitsuba on random rays, under a rotating, scaling to_world, with and
    without flip_normals (the fields that follow φ away from the poles, sin θ > 0.01)."""
    ours, theirs = scenes
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, scale=RADIUS * SCALE * 2 * np.pi,
                              regular=lambda uv: np.sin(np.pi * uv[:, 1]) > 0.01)


def test02_uv_parametrisation(mi, scenes):
    """dp_du and dp_dv are the derivatives of the point along uv = (φ / 2π, θ / π) of
    the sphere's own frame."""
    ours, theirs = scenes
    m = TO_WORLD.matrix[:3, :3]

    def p_of_uv(uv):
        phi, theta = 2 * np.pi * uv[:, 0], np.pi * uv[:, 1]
        x = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                      np.cos(theta)], axis=1)
        return world_center() + RADIUS * x @ m.T

    si, _ = intersect_both(mi, ours, theirs, *random_rays(2000, *ours.shapes.bbox()))
    assert_derivatives_of(p_of_uv, si, scale=RADIUS * SCALE * 2 * np.pi)


def test03_area_and_position_density(mi, scenes):
    """Surface area 4π r² (to_world's scale included) is Mitsuba's; position samples are
    uniform by area, on the surface, with Mitsuba's normal orientation."""
    ours, theirs = scenes
    shape = ours.shapes.shapes[0]
    r = RADIUS * SCALE
    assert shape.surface_area() == pytest.approx(4 * np.pi * r * r, rel=1e-12)
    # Mitsuba computes the area in float32: 1e-6 relative.
    assert shape.surface_area() == pytest.approx(theirs.shapes()[0].surface_area()[0], rel=1e-6)
    _, u = uniform(1000, 2)
    p, n, _, pdf = shape.sample_position(u, True)
    p, n = numpy3(p), numpy3(n)
    assert np.allclose(np.linalg.norm(p - world_center(), axis=1), r, rtol=1e-6)
    outward = (p - world_center()) / r
    assert np.allclose(n, outward * shape.flip, atol=1e-6)  # float32 unit vectors
    assert np.allclose(np.asarray(pdf), 1 / shape.surface_area(), rtol=1e-7)


def test04_direction_sampling_matches_mitsuba(mi, scenes):
    """From outside (the cone) and from inside (by area): gptrace's densities are
    Mitsuba's ``pdf_direction`` at its points, and conversely."""
    ours, theirs = scenes
    rng = np.random.default_rng(1)
    r = RADIUS * SCALE
    outside = world_center() + random_directions(2000, 2) * r * rng.uniform(1.2, 4, (2000, 1))
    inside = world_center() + random_directions(2000, 3) * r * rng.uniform(0, 0.9, (2000, 1))
    for ref_p in (outside, inside):
        assert_shape_sampling_matches(mi, ours, theirs, ref_p)


def test05_rejects_non_similarity():
    """A to_world that shears or scales unevenly is refused (Mitsuba's sphere would not be
    a sphere either)."""
    with pytest.raises(SceneError, match="rotate, scale uniformly"):
        load_plugin({"type": "sphere", "to_world": scale([1, 2, 1])})
