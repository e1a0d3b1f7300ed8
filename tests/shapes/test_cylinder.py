"""``cylinder``: its surface interaction, area sampling and bad input against Mitsuba's
``cylinder``, and the uv parametrisation its derivatives belong to."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Float, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_file, load_plugin

from ..adapters import (array3, assert_derivatives_of, assert_interactions_match,
                        assert_shape_sampling_matches, columns, intersect_both, load_both,
                        numpy3, random_rays, uniform, unit)
from ..chi2 import chi2_planar

P0, P1, RADIUS = [0.1, -0.2, 0.3], [0.5, 0.4, 1.2], 0.4
TILTED = translate([0.5, -0.3, 0.2]) @ rotate(unit([1, 2, 0.5]), 40) @ scale(1.3)
#: The default axis (+z) stretched along itself: a radius and a length scaled apart.
STRETCHED = translate([0.2, 0.1, -0.4]) @ scale([0.6, 0.6, 2.0])
MIRRORED = translate([0.5, -0.3, 0.2]) @ rotate(unit([1, 2, 0.5]), 40) @ scale([-1.3, 1.3, 1.3])

CASES = {
    "tilted": dict(p0=P0, p1=P1, radius=RADIUS, to_world=TILTED),
    "tilted-flipped": dict(p0=P0, p1=P1, radius=RADIUS, to_world=TILTED, flip_normals=True),
    "stretched": dict(to_world=STRETCHED),
    "mirrored": dict(p0=P0, p1=P1, radius=RADIUS, to_world=MIRRORED),
}


def cylinder(case: str) -> dict:
    return {"type": "cylinder", **CASES[case]}


@pytest.fixture(scope="module", params=list(CASES))
def scenes(mi, request):
    return load_both(mi, {"s": cylinder(request.param)})


def frame(shape):
    """(Q (3, 3), T) of the cylinder's own frame."""
    return np.column_stack([shape.q_x, shape.q_y, shape.q_z]), np.asarray(shape.origin)


def near_rays(lo, hi, n: int = 4000, seed: int = 0):
    """(o, d) of n rays from the box [lo, hi] grown by half its size on each side,
    towards points inside it."""
    rng = np.random.default_rng(seed)
    o = rng.uniform(lo - (hi - lo) / 2, hi + (hi - lo) / 2, (n, 3))
    return o, unit(rng.uniform(lo, hi, (n, 3)) - o)


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame, uv = (φ / 2π, z / L), dp_du, dp_dv and wi agree with
    Mitsuba on random rays from around the cylinder (the tube is open: many hit its
    inside), under a tilted axis, a uniformly scaling to_world, a length scaled apart
    from the radius, and a mirror. Measured (AMD EPYC, AVX2): every field within 3e-5
    of Mitsuba's; from farther (test09) Mitsuba's own float32 roots drift more."""
    ours, theirs = scenes
    lo, hi = ours.shapes.bbox()
    si, ref = intersect_both(mi, ours, theirs, *near_rays(lo, hi))
    assert_interactions_match(si, ref, scale=float(np.max(hi - lo)) * 2 * np.pi)


def test02_uv_parametrisation(mi, scenes):
    """dp_du and dp_dv are the derivatives of p = Q (r cos 2πu, r sin 2πu, L v) + T."""
    ours, theirs = scenes
    shape = ours.shapes.shapes[0]
    q, o = frame(shape)

    def p_of_uv(uv):
        phi = 2 * np.pi * uv[:, 0]
        local = np.stack([shape.radius * np.cos(phi), shape.radius * np.sin(phi),
                          shape.length * uv[:, 1]], axis=1)
        return local @ q.T + o

    si, _ = intersect_both(mi, ours, theirs, *random_rays(2000, *ours.shapes.bbox()))
    assert_derivatives_of(p_of_uv, si, scale=2 * np.pi * shape.radius + shape.length)


def test03_position_samples_are_mitsubas(mi, scenes):
    """Surface area 2π r L and the bounding box (of the end circles) are Mitsuba's, and
    position samples (point, normal, uv, pdf) from the same u are Mitsuba's
    ``sample_position``; but under a mirror, where Mitsuba's sampled normals point
    opposite to those its own hits report, gptrace's are its hits'."""
    ours, theirs = scenes
    shape, ref_shape = ours.shapes.shapes[0], theirs.shapes()[0]
    box = ref_shape.bbox()
    assert np.allclose(shape.bbox(), (np.array(box.min), np.array(box.max)), rtol=0, atol=1e-6)
    # Mitsuba computes the area in float32: 1e-6 relative.
    assert shape.surface_area() == pytest.approx(ref_shape.surface_area()[0], rel=1e-6)
    _, u = uniform(2000, 4)
    p, n, uv, pdf = shape.sample_position(u, True)
    ps = ref_shape.sample_position(0.0, mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
    dr.eval(p, n, uv, pdf, ps)
    size = 2 * shape.radius + shape.length
    # float32 points and unit vectors, rotated by float32 matrices: a few ulps.
    assert np.allclose(numpy3(p), columns(ps.p), rtol=0, atol=2e-6 * size)
    mirror = np.sign(np.linalg.det(frame(shape)[0]))   # -1 where Q mirrors
    assert np.allclose(numpy3(n), mirror * columns(ps.n), rtol=0, atol=2e-6)
    assert np.allclose(columns(uv), columns(ps.uv), rtol=0, atol=1e-7)
    assert np.allclose(np.asarray(pdf), np.asarray(ps.pdf), rtol=1e-6, atol=0)


def test04_area_sampling_chi2(scenes):
    """Position samples are uniform by area with the density ``sample_position`` reports:
    the points' cylinder coordinates (φ / 2π, z / L), found from the points, pass a χ²
    test against pdf · |∂p/∂u × ∂p/∂v| = pdf · 2π r L."""
    ours, _ = scenes
    shape = ours.shapes.shapes[0]
    q, o = frame(shape)
    jacobian = 2 * np.pi * shape.radius * shape.length

    def sample(u):
        p, _, _, pdf = shape.sample_position(u, True)
        x = (numpy3(p) - o) @ q
        phi = np.mod(np.arctan2(x[:, 1], x[:, 0]), 2 * np.pi)
        sample.pdf = float(np.asarray(pdf)[0])
        return Array2f(phi / (2 * np.pi), x[:, 2] / shape.length)

    def pdf(uv):
        return dr.full(Float, sample.pdf * jacobian, dr.width(uv.x))

    assert chi2_planar(sample, pdf, ((0, 1), (0, 1)), n=100_000) > 1e-3


def test05_direction_sampling_matches_mitsuba(mi, scenes):
    """From points around the cylinder (inside the tube and out): gptrace's densities
    per solid angle are Mitsuba's ``pdf_direction`` at its points, and conversely.

    Rays within |cos θ| < 0.1 of the tangent plane are left out (the sphere's and disk's
    tests: 0.05): a re-found point on the curved tube moves by its float32 error over
    cos θ, and there Mitsuba's density at it differed from the sample's by up to 1.4e-4
    relative (measured on AVX2), more than the 1e-4 compared."""
    ours, theirs = scenes
    lo, hi = ours.shapes.bbox()
    ref_p = np.random.default_rng(2).uniform(lo - 0.5, hi + 0.5, (3000, 3))
    mirror = np.sign(np.linalg.det(frame(ours.shapes.shapes[0])[0]))   # test03
    assert_shape_sampling_matches(mi, ours, theirs, ref_p, min_cos=0.1, ref_sample_normal=mirror)


@pytest.mark.parametrize("params, message", [
    ({"radius": 0.0}, r"radius must be positive \(got 0.0\)"),
    ({"radius": -0.5}, r"radius must be positive \(got -0.5\)"),
    ({"p0": [1, 2, 3], "p1": [1, 2, 3]}, r"p0 and p1 must differ \(both are \[1.0, 2.0, 3.0\]\)"),
    ({"to_world": scale([1, 2, 1])}, "shears or scales the radius unevenly"),
    ({"p1": [1, 0, 1], "to_world": scale([1, 1, 2])}, "shears or scales the radius unevenly"),
])
def test06_bad_input(params, message):
    """A degenerate radius or axis, and a to_world under which it would not be a
    cylinder, are refused, naming the value."""
    with pytest.raises(SceneError, match=message):
        load_plugin({"type": "cylinder", **params})


def test07_bad_input_in_a_file_names_file_and_element(tmp_path):
    """From a scene file, the error names the file, the line of the shape's element and
    the value."""
    path = tmp_path / "cyl.xml"
    path.write_text('<scene version="3.0.0">\n<shape type="cylinder">\n'
                    '<float name="radius" value="-2"/>\n</shape>\n</scene>\n')
    with pytest.raises(SceneError, match=r"cyl.xml:2 <shape type=\"cylinder\">.*"
                                         r"radius must be positive \(got -2.0\)"):
        load_file(path)


def test08_binds_media():
    """A cylinder binds interior and exterior media, as every shape does in Mitsuba."""
    scene = load_dict({"type": "scene", "c": {"type": "cylinder",
                                              "interior": {"type": "homogeneous"},
                                              "exterior": {"type": "homogeneous"}}})
    assert scene.media.count == 2
    assert np.asarray(scene.media.interior).tolist() == [0]
    assert np.asarray(scene.media.exterior).tolist() == [1]


def test09_distant_rays_meet_it_exactly(scenes):
    """From 1.5 to 3 times its size away, hit distances are the float64 roots of the
    traced (float32) rays to 1e-5 relative (measured on AVX2: 1e-6). Mitsuba's float32
    quadratic cancels there: its distances drift by up to 8e-5 and its normals by 1.3e-4
    (measured on these cases), which is why test01 compares from nearer."""
    ours, _ = scenes
    shape = ours.shapes.shapes[0]
    o, d = random_rays(4000, *ours.shapes.bbox())
    si = ours.shapes.intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    q, origin = frame(shape)
    ol = (np.float32(o).astype(np.float64) - origin) @ q
    dl = np.float32(d).astype(np.float64) @ q
    a = dl[:, 0] ** 2 + dl[:, 1] ** 2
    b = dl[:, 0] * ol[:, 0] + dl[:, 1] * ol[:, 1]
    disc = b * b - a * (ol[:, 0] ** 2 + ol[:, 1] ** 2 - shape.radius ** 2)
    exact = np.full(len(o), np.inf)
    for sign in (1, -1):   # the far root, then the near one over it
        t = (-b + sign * np.sqrt(np.maximum(disc, 0))) / a
        z = ol[:, 2] + dl[:, 2] * t
        exact = np.where((disc >= 0) & (t > 0) & (z >= 0) & (z <= shape.length), t, exact)
    hit = np.isfinite(exact) & np.asarray(si.valid)
    assert hit.sum() > 1000 and np.mean(np.isfinite(exact) == np.asarray(si.valid)) > 0.999
    t = np.asarray(si.t, np.float64)[hit]
    assert np.max(np.abs(t - exact[hit]) / exact[hit]) < 1e-5
