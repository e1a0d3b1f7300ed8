"""``area``: direction sampling against its own density (χ²) on a sphere, a rectangle and
a disk, and its samples, densities, weights and radiance, uniform and textured, against
Mitsuba's."""
import functools

import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.transform import rotate, scale, translate
from gptrace.loader import load_dict

from ..adapters import (ALPHA, EmitterAdapter, columns, emitter_samples_both,
                        interaction_at, intersect_both, load_both, mi_pdf_towards, numpy3,
                        ours_pdf_towards, random_rays, uniform, unit)
from ..agreement import DISCRETE, assert_agree
from ..chi2 import chi2_direction_points

LE = [1.0, 2.0, 3.0]
CENTER, RADIUS = np.array([0.1, 0.2, 0.3]), 0.7
DISK_TO_WORLD = translate([0.2, 0.1, -0.5]) @ rotate(unit([1, 0.3, 0]), 35) @ scale([0.8, 0.5, 1])
RECT_TO_WORLD = translate([0, 0.2, 0]) @ rotate([1, 0, 0], -60) @ scale([1.5, 0.7, 1])


def light(shape: dict) -> dict:
    return dict(shape, emitter={"type": "area", "radiance": {"type": "rgb", "value": LE}})


SHAPES = {
    "sphere": {"type": "sphere", "center": CENTER.tolist(), "radius": RADIUS},
    "inside": {"type": "sphere", "center": CENTER.tolist(), "radius": RADIUS,
               "flip_normals": True},
    "disk": {"type": "disk", "to_world": DISK_TO_WORLD},
    "rectangle": {"type": "rectangle", "to_world": RECT_TO_WORLD},
}


def front_points(kind: str, n: int, seed: int = 0) -> np.ndarray:
    """Reference points that see the front of the light: around the sphere, inside the
    flipped sphere, in front of the planar shapes (local z > 0)."""
    rng = np.random.default_rng(seed)
    if kind in ("sphere", "inside"):
        r = rng.uniform(1.3, 4.0, (n, 1)) if kind == "sphere" else rng.uniform(0, 0.9, (n, 1))
        return CENTER + unit(rng.normal(size=(n, 3))) * RADIUS * r
    q = rng.normal(size=(n, 3))
    q[:, 2] = np.abs(q[:, 2]) + 0.05
    m = (DISK_TO_WORLD if kind == "disk" else RECT_TO_WORLD).matrix
    return q @ m[:3, :3].T + m[:3, 3]


@pytest.fixture(scope="module")
def scenes(mi):
    """(gptrace scene, Mitsuba scene) of each light."""
    return {k: load_both(mi, {"light": light(v)}) for k, v in SHAPES.items()}


@functools.cache
def scene(kind: str):
    """The gptrace scene of one light (for the tests that need no Mitsuba)."""
    return load_dict({"type": "scene", "light": light(SHAPES[kind])})


def plane_normal(m):
    n = np.linalg.inv(m.matrix[:3, :3]).T @ [0, 0, 1]
    return n / np.linalg.norm(n)


def test01_sphere_from_outside_chi2():
    """Seen from outside, directions are uniform in the cone the sphere subtends."""
    ref = CENTER + np.array([0.0, -1.6, 0.4])
    cos_max = np.sqrt(1 - RADIUS ** 2 / np.sum((CENTER - ref) ** 2))
    # The band starts just below the cone's edge, closer than the first sub-cell point.
    band = (cos_max - 1e-3 * (1 - cos_max), 1.0)
    assert EmitterAdapter(scene("sphere"), ref, CENTER).chi2(cos_range=band) > ALPHA


def test02_sphere_from_inside_chi2():
    """Seen from inside (flipped normals, so the light faces the point), points are uniform
    by area: the density per solid angle grows with distance."""
    ref = CENTER + np.array([0.3, -0.2, 0.25])
    assert EmitterAdapter(scene("inside"), ref).chi2() > ALPHA


@pytest.mark.parametrize("kind, to_world", [("disk", DISK_TO_WORLD),
                                            ("rectangle", RECT_TO_WORLD)])
def test03_planar_chi2(kind, to_world):
    """Uniform points on a disk or a rectangle, close enough to subtend a wide angle."""
    m = to_world.matrix
    ref = m[:3, :3] @ [0.3, -0.2, 0.6] + m[:3, 3]
    adapter = EmitterAdapter(scene(kind), ref, ref - plane_normal(to_world))
    assert adapter.chi2(cos_range=(0.0, 1.0)) > ALPHA


@pytest.mark.parametrize("kind", ["sphere", "inside", "disk"])
def test04_samples_match_mitsuba(mi, scenes, kind):
    """With the same u, the same point, density and weight Le / pdf as Mitsuba's
    ``emitter.sample_direction`` (the sphere's cone, its area sampling inside, the
    disk's concentric map)."""
    ours, theirs = scenes[kind]
    ref_p = front_points(kind, 3000)
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    # float32 on both sides; the cone's point goes through acos-free trigonometry whose
    # error is a few 1e-6 of the radius (the largest seen: 4e-6).
    assert np.allclose(numpy3(ds.p), columns(ds_ref.p), rtol=0, atol=2e-5)
    assert np.allclose(numpy3(ds.d), columns(ds_ref.d), rtol=0, atol=2e-5)
    # Densities and weights: relative float32 error (largest seen: 3e-6).
    assert np.allclose(np.asarray(ds.pdf), np.asarray(ds_ref.pdf), rtol=2e-5, atol=0)
    assert np.allclose(numpy3(weight), columns(weight_ref), rtol=2e-5, atol=0)
    assert np.all(np.asarray(ds.pdf) > 0) and not np.any(np.asarray(ds.delta))


@pytest.mark.parametrize("kind", list(SHAPES))
def test05_densities_match_mitsuba(mi, scenes, kind):
    """gptrace's density of its samples is Mitsuba's ``pdf_direction`` at the same points
    (and its weight Le over it), and gptrace's ``pdf_direction`` at Mitsuba's samples is
    Mitsuba's density: this holds where the two draw different points from the same u
    (the rectangle, two triangles here, analytic in Mitsuba)."""
    ours, theirs = scenes[kind]
    ref_p = front_points(kind, 3000, seed=1)
    ds, weight, ds_ref, _ = emitter_samples_both(mi, ours, theirs, ref_p)
    emitter = theirs.emitters()[0]
    ref = mi_pdf_towards(mi, theirs, emitter, ref_p, numpy3(ds.p))
    assert ref.found.all()  # every sampled point lies on the light, in view of ref
    # Relative float32 error of d² / |cos θ| (largest seen: 6e-6).
    assert np.allclose(np.asarray(ds.pdf), ref.pdf, rtol=2e-5, atol=0)
    assert np.allclose(numpy3(weight) * ref.pdf[:, None], LE, rtol=2e-5, atol=0)
    got = ours_pdf_towards(ours, ours.emitters.pdf_direction, ref_p, columns(ds_ref.p))
    assert got.found.all()
    assert np.allclose(got.pdf, np.asarray(ds_ref.pdf), rtol=2e-5, atol=0)


@pytest.mark.parametrize("kind", ["disk", "rectangle"])
def test06_one_sided(mi, scenes, kind):
    """Behind a planar light: no weight, no density, no radiance, as in Mitsuba; on random
    rays the radiance seen is Mitsuba's, Le on front hits and 0 elsewhere."""
    ours, theirs = scenes[kind]
    m = (DISK_TO_WORLD if kind == "disk" else RECT_TO_WORLD).matrix
    behind = front_points(kind, 2000, seed=2)
    behind = 2 * m[:3, 3] - behind  # mirrored through the light's centre: behind it
    ds, weight, _, weight_ref = emitter_samples_both(mi, ours, theirs, behind)
    assert np.all(numpy3(weight) == 0) and np.all(columns(weight_ref) == 0)
    got = ours_pdf_towards(ours, ours.emitters.pdf_direction, behind, numpy3(ds.p))
    assert got.found.all() and np.all(got.pdf == 0)
    ref = mi_pdf_towards(mi, theirs, theirs.emitters()[0], behind, numpy3(ds.p))
    assert np.all(ref.pdf == 0)

    lo, hi = ours.shapes.bbox()
    si, si_ref = intersect_both(mi, ours, theirs, *random_rays(4000, lo, hi))
    Le = numpy3(ours.eval_emitter(si))
    Le_ref = columns(si_ref.emitter(theirs).eval(si_ref, si_ref.is_valid()))
    both = np.asarray(si.valid) == np.asarray(si_ref.is_valid())
    assert both.mean() > 0.999  # rays within rounding of the outline may go either way
    assert np.array_equal(Le[both], Le_ref[both])  # exactly Le or 0 in both
    assert 0 < np.mean(Le[:, 0] > 0) < np.mean(np.asarray(si.valid))  # both sides were hit


def test07_selection_pmf(mi):
    """With two lights, each is picked with probability 1/2: the table's densities are
    half the emitter's own (Mitsuba's ``emitter.pdf_direction``), its weights twice."""
    center, radius = np.array([-2.0, 0.5, 0.0]), 0.5  # apart from the rectangle
    ball = {"type": "sphere", "center": center.tolist(), "radius": radius}
    ours, theirs = load_both(mi, {"a": light(ball), "b": light(SHAPES["rectangle"])})
    assert ours.emitters.pmf == 0.5
    ref_p = np.array([[-1.0, 2.0, 2.0]] * 4000)  # sees the front of both
    _, u = uniform(len(ref_p), 4)
    ds, weight = ours.emitters.sample_direction(interaction_at(ref_p), u)
    p = numpy3(ds.p)
    on_ball = np.abs(np.linalg.norm(p - center, axis=1) - radius) < 1e-4
    # u.x < 1/2 picks the first emitter (the ball), as Mitsuba's uniform selection.
    assert np.array_equal(on_ball, np.asarray(u.x) < 0.5)
    pdf = np.asarray(ds.pdf)
    for k, mask in ((0, on_ball), (1, ~on_ball)):
        emitter = [e for e in theirs.emitters() if e.get_shape() == theirs.shapes()[k]][0]
        ref = mi_pdf_towards(mi, theirs, emitter, ref_p[mask], p[mask])
        assert ref.found.all()  # nothing hides one light's points from ref
        # The emitter's own density, halved: relative float32 error as in test05.
        assert np.allclose(pdf[mask], 0.5 * ref.pdf, rtol=2e-5)
        assert np.allclose(numpy3(weight)[mask] * 0.5 * ref.pdf[:, None], LE, rtol=2e-5)
        got = ours_pdf_towards(ours, ours.emitters.pdf_direction, ref_p[mask], p[mask])
        assert np.allclose(got.pdf, pdf[mask], rtol=2e-5)


def test08_chi2_has_power():
    """The test rejects a wrong density: area samples seen from inside the sphere are not
    uniform over directions."""
    adapter = EmitterAdapter(scene("inside"), CENTER + np.array([0.3, -0.2, 0.25]))
    d = adapter.sample(200_000)[2]
    assert chi2_direction_points(d, lambda w: dr.full(Float, 1 / (4 * np.pi), dr.width(w))) < 1e-6


@pytest.mark.parametrize("kind", ["sphere", "disk"])
def test09_textured_radiance_matches_mitsuba(mi, kind):
    """A checkerboard radiance (issue 20). Mitsuba samples a spatially varying radiance
    by the texture's uv (uniform, for a checkerboard) mapped onto the shape
    (``src/emitters/area.cpp``), gptrace by the shape's own density, so their points
    differ: each of gptrace's samples carries, as weight times density, the radiance
    Mitsuba's emitter gives where the ray towards it meets the light, and so does any
    ray, to 1e-6 but on 0.1 % of the lanes (a point on a square's edge); both colours
    occur."""
    colours = np.array([[1.0, 0.8, 0.6], [0.1, 0.3, 0.5]])
    checker = {"type": "checkerboard", "to_uv": scale([4.0, 4.0, 1.0]),
               "color0": {"type": "rgb", "value": colours[0].tolist()},
               "color1": {"type": "rgb", "value": colours[1].tolist()}}
    shape = dict(SHAPES[kind], emitter={"type": "area", "radiance": checker})
    ours, theirs = load_both(mi, {"light": shape})
    ref_p = front_points(kind, 3000, seed=4)
    ds, weight, _, _ = emitter_samples_both(mi, ours, theirs, ref_p)
    le = numpy3(weight) * np.asarray(ds.pdf)[:, None]
    which = [np.all(np.isclose(le, c, rtol=2e-5), axis=1) for c in colours]
    assert np.all(which[0] | which[1]) and min(which[0].mean(), which[1].mean()) > 0.2

    lo, hi = ours.shapes.bbox()
    towards = (ref_p, numpy3(ds.d))
    for o, d, sampled in (towards + (True,), random_rays(4000, lo, hi) + (False,)):
        si, si_ref = intersect_both(mi, ours, theirs, o, d)
        Le_ref = columns(si_ref.emitter(theirs).eval(si_ref, si_ref.is_valid()))
        Le = le if sampled else numpy3(ours.eval_emitter(si))
        both = np.asarray(si_ref.is_valid()) & (sampled | np.asarray(si.valid))
        assert both.mean() > (0.999 if sampled else 0.3)
        assert_agree(Le[both], Le_ref[both], 1e-6, 0, "radiance", DISCRETE)
