"""``rectangle`` (two triangles here, analytic in Mitsuba): what a texture or a normal map
sees (uv, dp_du and dp_dv in direction and length, the shading frame) and its sampling,
against Mitsuba's ``rectangle``."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate

from ..adapters import (assert_derivatives_of, assert_interactions_match,
                        assert_shape_sampling_matches, intersect_both, load_both, random_rays,
                        unit)

PLACEMENTS = {
    "scaled": translate([0, -1.2, 0]) @ rotate([1, 0, 0], -70) @ scale([1.5, 0.7, 1]),
    "mirrored": translate([0.3, 0.2, 0.1]) @ rotate(unit([1, 1, 0]), 30) @ scale([1, -0.8, 1]),
}


@pytest.fixture(scope="module", params=[(k, f) for k in PLACEMENTS for f in (False, True)],
                ids=lambda p: f"{p[0]}{'-flipped' if p[1] else ''}")
def scenes(mi, request):
    kind, flip = request.param
    ours, theirs = load_both(mi, {"s": {"type": "rectangle", "to_world": PLACEMENTS[kind],
                                        "flip_normals": flip}})
    return ours, theirs, PLACEMENTS[kind]


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame, uv, dp_du, dp_dv and wi agree with Mitsuba on random
    rays, on both triangles, also under a mirroring to_world and with flip_normals."""
    ours, theirs, _ = scenes
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert np.unique(np.asarray(si.prim)[np.asarray(si.valid)]).size == 2
    assert_interactions_match(si, ref, scale=1.5)


def test02_uv_parametrisation(mi, scenes):
    """dp_du and dp_dv are the derivatives of p = to_world (2u - 1, 2v - 1, 0), the same
    on both triangles."""
    ours, theirs, to_world = scenes
    m = to_world.matrix

    def p_of_uv(uv):
        local = np.stack([2 * uv[:, 0] - 1, 2 * uv[:, 1] - 1, 0 * uv[:, 0]], axis=1)
        return local @ m[:3, :3].T + m[:3, 3]

    si, _ = intersect_both(mi, ours, theirs, *random_rays(2000, *ours.shapes.bbox()))
    assert_derivatives_of(p_of_uv, si, scale=1.5)


def test03_area_and_direction_sampling(mi, scenes):
    """The area is Mitsuba's; from points on either side, gptrace's densities are Mitsuba's
    ``pdf_direction`` at its points, and conversely (the two draw different points from
    the same u: triangles here, one square map in Mitsuba)."""
    ours, theirs, to_world = scenes
    # Mitsuba computes the area in float32: 1e-6 relative.
    assert ours.shapes.shapes[0].surface_area() == pytest.approx(
        theirs.shapes()[0].surface_area()[0], rel=1e-6)
    m = to_world.matrix
    q = np.random.default_rng(1).normal(size=(3000, 3))
    q[:, 2] += np.sign(q[:, 2]) * 0.05  # off the rectangle's plane
    assert_shape_sampling_matches(mi, ours, theirs, q @ m[:3, :3].T + m[:3, 3], min_found=0.99)
