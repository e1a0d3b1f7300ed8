"""``projector``: defaults and bad input, the frustum's uv and the normalisation of the
irradiance in closed form, the perspective camera's pixel-to-direction map reversed, and
Mitsuba's samples for constant, bitmap and checkerboard images along every ``fov_axis``,
and the image means of the integrators that sample emitters against Mitsuba's."""
import math

import numpy as np
import pytest

from gptrace.backend import Array2f, Float, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.transform import look_at, rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.image_io import write_exr
from gptrace.lights.projector import Projector
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.validation.stats import t_sf2, welch_t

from ..adapters import (columns, emitter_samples_both, interaction_at, intersect_both,
                        load_both, mi_dict, mi_interaction, numpy3, random_directions,
                        uniform, unit)
from ..agreement import DISCRETE, assert_agree, assert_same
from ..shapes.scene_files import assert_file_refused

ORIGIN, TARGET, UP = np.array([0.3, 1.5, -0.2]), np.array([0.0, 0.0, 0.1]), [0.0, 0.0, 1.0]
TO_WORLD = look_at(ORIGIN, TARGET, UP)
BALL = {"type": "sphere", "center": [0.0, 0.0, 0.1], "radius": 0.2}
#: The image: 6 x 4 texels (aspect 1.5) of random colours.
IMAGE = np.random.default_rng(11).uniform(0.05, 1.0, (4, 6, 3)).astype(np.float32)
CHECKER = {"type": "checkerboard", "color0": {"type": "rgb", "value": [1.0, 0.8, 0.5]},
           "color1": {"type": "rgb", "value": [0.1, 0.2, 0.4]}}
#: Ways to give the frustum: (parameters, aspect ratio of the image they project).
CASES = {
    "rgb": ({"irradiance": {"type": "rgb", "value": [1.0, 2.0, 3.0]}, "fov": 50.0}, 1.0),
    "default": ({}, 1.0),
    # An equal-energy spectrum: Mitsuba's RGB of an emitted spectrum, not (1, 1, 1).
    "spectrum": ({"irradiance": {"type": "spectrum", "value": 1.0}, "fov": 60.0}, 1.0),
    "checkerboard": ({"irradiance": CHECKER, "fov": 70.0, "scale": 0.5}, 1.0),
    **{f"bitmap-{axis}": ({"fov": 40.0, "fov_axis": axis, "scale": 1.7}, 1.5)
       for axis in ("x", "y", "diagonal", "smaller", "larger")},
    "bitmap-focal-length": ({"focal_length": "28mm"}, 1.5),
}


@pytest.fixture(scope="module")
def image(tmp_path_factory) -> str:
    return write_image(tmp_path_factory.mktemp("projector"))


def write_image(folder) -> str:
    """Write :data:`IMAGE` into ``folder`` as an EXR (the pointwise error table of
    ``tests/pointwise.py`` projects the same image); its path."""
    path = folder / "slide.exr"
    write_exr(path, {c: IMAGE[..., k] for k, c in enumerate("RGB")})
    return str(path)


def projector(case: str, image: str | None = None, **extra) -> dict:
    params, _ = CASES[case]
    d = {"type": "projector", "to_world": TO_WORLD, **params, **extra}
    if case.startswith("bitmap"):
        d["irradiance"] = {"type": "bitmap", "filename": image}
    return d


def reference_points(n: int, seed: int) -> np.ndarray:
    """Points around the projector, at distances 0.2 to 3, most of them in front of it."""
    rng = np.random.default_rng(seed)
    d = unit(random_directions(n, seed) + 1.5 * unit(TARGET - ORIGIN))
    return ORIGIN + d * rng.uniform(0.2, 3.0, (n, 1))


def local64(p: np.ndarray) -> np.ndarray:
    """Points in the projector's frame, in float64."""
    m = TO_WORLD.matrix
    return (p - m[:3, 3]) @ m[:3, :3]


def test01_create():
    """Mitsuba's defaults: irradiance 1, scale 1, a 50mm lens on a square image; a
    delta light, placed by to_world."""
    light = load_plugin({"type": "projector"})
    assert isinstance(light, Projector) and light.delta and not light.environment
    assert np.array_equal(light.irradiance.constant, [1, 1, 1])
    assert light.intensity == np.float32(math.pi)
    # 50mm: the diagonal of 36 x 24 mm seen at 2 atan(43.27 / 100) = 46.8 degrees; on a
    # square image the horizontal one is 2 atan(tan(23.4°) / √2).
    diagonal = 2 * math.atan(math.hypot(36, 24) / 100)
    x = 2 * math.atan(math.tan(diagonal / 2) / math.sqrt(2))
    assert math.isclose(light.u_factor, 0.5 / math.tan(x / 2), rel_tol=1e-6)
    assert light.v_factor == light.u_factor
    moved = load_plugin(projector("rgb"))
    assert np.allclose(moved.position, ORIGIN)
    assert np.allclose(moved.local_z, unit(TARGET - ORIGIN), atol=1e-12)


@pytest.mark.parametrize("params, message", [
    ({"scale": -2.0}, r"'scale' must be a non-negative number \(got -2.0\)"),
    ({"irradiance": {"type": "rgb", "value": [1, -1, 1]}},
     r"'irradiance' must be non-negative \(got \[1.0, -1.0, 1.0\]\)"),
    ({"fov": 0.0}, r"fov must lie in \(0, 180\) degrees \(got 0.0\)"),
    ({"fov": 180.0}, r"fov must lie in \(0, 180\) degrees \(got 180.0\)"),
    ({"fov": 30.0, "focal_length": "50mm"}, "either 'fov' or 'focal_length'"),
    ({"fov_axis": "width"}, "fov_axis 'width' is not one of x, y, diagonal"),
    ({"focal_length": "fifty"}, "focal_length 'fifty' is not a length"),
    ({"to_world": scale(2.0)}, r"'to_world' must be a rotation and a translation .*"
                               r"\[2.0, 2.0, 2.0\]"),
    ({"position": [0, 0, 0]}, r"unsupported parameter.*'position'"),  # Mitsuba has none
])
def test02_bad_input(params, message):
    """Refused as Mitsuba refuses them (the field of view, fov with focal_length, the
    axis), or as gptrace refuses negative light and a transform that would scale it."""
    with pytest.raises(SceneError, match=message):
        load_plugin({"type": "projector", **params})


def test03_bad_input_in_a_file_names_file_and_element(tmp_path):
    """From a scene file, the error names the file, the line of the emitter's element
    and the value."""
    assert_file_refused(tmp_path, '<emitter type="projector">\n'
                        '<float name="fov" value="200"/>\n</emitter>\n',
                        r"slides.xml:2 <emitter type=\"projector\">.*"
                        r"fov must lie in \(0, 180\) degrees \(got 200.0\)", "slides.xml")


@pytest.mark.parametrize("case", ["rgb", "bitmap-y", "bitmap-diagonal"])
def test04_closed_form(image, case):
    """From points around the light: the image is looked up at u = ½ − ½ cot(fov_x/2)
    x/z, v = ½ − ½ (W/H) cot(fov_x/2) y/z, and the weight is π scale irradiance /
    (z² cos θ), 0 outside the frustum and behind the light; a delta sample of density
1 where it lights the point, 0 where the sample fails."""
    d = projector(case, image)
    light = load_plugin(d)
    n = 20_000
    p = reference_points(n, 4)
    scene = load_dict({"type": "scene", "light": d, "ball": BALL})
    ds, weight = scene.emitters.sample_direction(interaction_at(p), uniform(n, 1)[1])
    assert np.all(np.asarray(ds.delta))
    assert np.allclose(numpy3(ds.d), unit(ORIGIN - p), rtol=0, atol=1e-6)
    q = local64(p)
    cot = 2 * float(light.u_factor)
    aspect = float(light.v_factor) / float(light.u_factor)
    assert math.isclose(aspect, CASES[case][1], rel_tol=1e-6)
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = np.stack([0.5 - 0.5 * cot * q[:, 0] / q[:, 2],
                       0.5 - 0.5 * aspect * cot * q[:, 1] / q[:, 2]], axis=1)
    inside = (q[:, 2] > 0) & np.all((uv >= 0) & (uv <= 1), axis=1)
    clear = np.all(np.abs(uv - np.round(uv)) > 1e-5, axis=1) | ~inside  # not on an edge
    assert 0.1 < inside.mean() < 0.9 and clear.mean() > 0.999
    si = scene.emitters.emitters[0].irradiance.eval(
        _uv_interaction(uv[inside & clear]), True)
    E = numpy3(si) if case.startswith("bitmap") else np.asarray(CASES[case][0]["irradiance"]
                                                                  ["value"], np.float64)
    cos_theta = q[:, 2] / np.linalg.norm(q, axis=1)
    want = np.zeros((n, 3))
    want[inside & clear] = (math.pi * d.get("scale", 1.0) * E
                            / (q[inside & clear, 2] ** 2 * cos_theta[inside & clear])[:, None])
    # float32 against float64 uv and weights: as against Mitsuba (assert_weights_match).
    assert_agree(numpy3(weight)[clear], want[clear], rtol=2e-5,
                 atol=2e-5 * want[clear].max(axis=1), what="weights", against="float64")
    assert np.array_equal(np.asarray(ds.pdf)[clear], inside[clear].astype(np.float32))


def _uv_interaction(uv: np.ndarray) -> SurfaceInteraction:
    si = dr.zeros(SurfaceInteraction, len(uv))
    si.uv = Array2f(Float(uv[:, 0].astype(np.float32)), Float(uv[:, 1].astype(np.float32)))
    return si


def test05_a_facing_screen_is_lit_evenly():
    """On the plane z = 1 in front of the light, facing it, a constant image delivers
    the irradiance π scale irradiance everywhere in the frustum (no cos³ falloff), so a
    white Lambertian screen there shows the image's own value."""
    d = projector("rgb", fov=100.0, scale=0.8)
    scene = load_dict({"type": "scene", "light": d})
    rng = np.random.default_rng(2)
    q = np.column_stack([rng.uniform(-2.0, 2.0, (5000, 2)), np.ones(5000)])  # z = 1
    m = TO_WORLD.matrix
    p = q @ m[:3, :3].T + m[:3, 3]
    ds, weight = scene.emitters.sample_direction(interaction_at(p), uniform(5000, 2)[1])
    cos_receiver = np.sum(numpy3(ds.d) * -m[:3, 2], axis=1)  # the screen's normal: -axis
    E = numpy3(weight) * cos_receiver[:, None]
    half = math.tan(math.radians(50.0))  # the frustum's half-width at z = 1
    inside = np.all(np.abs(q[:, :2]) < half * (1 - 1e-5), axis=1)
    outside = np.any(np.abs(q[:, :2]) > half * (1 + 1e-5), axis=1)
    assert inside.mean() > 0.3 and outside.mean() > 0.3
    assert np.allclose(E[inside], math.pi * 0.8 * np.array([1.0, 2.0, 3.0]), rtol=1e-5)
    assert np.all(E[outside] == 0)


@pytest.mark.parametrize("case", ["bitmap-x", "bitmap-y", "bitmap-diagonal"])
def test06_reverses_the_perspective_camera(image, case):
    """The image position lighting a point is where a ``perspective`` camera of the same
    to_world, fov and fov_axis, with a film of the image's size, sees it: the camera's
    ray through that film position heads for the point."""
    d = projector(case, image)
    params = {k: v for k, v in d.items() if k in ("fov", "fov_axis", "focal_length")}
    camera = load_plugin({"type": "perspective", "to_world": TO_WORLD, **params,
                          "film": {"type": "hdrfilm", "width": 6, "height": 4}}, "sensor")
    light = load_plugin(d)
    p = reference_points(5000, 6)
    q = local64(p)
    p, q = p[q[:, 2] > 0.3], q[q[:, 2] > 0.3]
    uv = np.stack([0.5 - light.u_factor * q[:, 0] / q[:, 2],
                   0.5 - light.v_factor * q[:, 1] / q[:, 2]], axis=1)
    ray = camera.sample_ray(Array2f(Float(uv[:, 0]), Float(uv[:, 1])), None)
    assert np.allclose(numpy3(ray.d), unit(p - ORIGIN), rtol=0, atol=2e-6)


def assert_weights_match(w: np.ndarray, w_ref: np.ndarray) -> None:
    """gptrace's weights (N, 3) are Mitsuba's to 2e-5 of each lane's largest channel.
    The uv of the two differ by a few float32 ulp (Mitsuba maps through its 4x4
    projection, gptrace through two factors); through a bilinear lookup of 6 x 4 texels
    of contrast up to 20:1 that moves a channel by up to 3.3e-6 of the lane's largest
    (7.7e-7 .. 1.1e-6 for constant and checkerboard images; Xeon with AVX-512, and the
    AVX2 target)."""
    assert_agree(w, w_ref, atol=2e-5 * w_ref.max(axis=1), what="weights")


@pytest.mark.parametrize("case", list(CASES))
def test07_samples_match_mitsuba(mi, image, case):
    """From random points around the light, the same direction, distance, delta sample
    and weight as Mitsuba's ``projector``; no ray ever finds the light."""
    ours, theirs = load_both(mi, {"light": projector(case, image), "ball": BALL})
    ref_p = reference_points(20_000, 5)
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    # Unit vectors and distances of O(1) in float32: a few ulp.
    assert np.allclose(numpy3(ds.d), columns(ds_ref.d), rtol=0, atol=1e-6)
    assert np.allclose(np.asarray(ds.dist), np.asarray(ds_ref.dist), rtol=1e-6)
    assert np.all(np.asarray(ds_ref.delta)) and np.all(np.asarray(ds.delta))
    w, w_ref = numpy3(weight), columns(weight_ref)
    lit, lit_ref = np.any(w > 0, axis=1), np.any(w_ref > 0, axis=1)
    # Density 1 where the light reaches, 0 where the sample failed, in both.
    assert np.array_equal(np.asarray(ds.pdf), lit.astype(np.float32))
    assert np.array_equal(np.asarray(ds_ref.pdf), lit_ref.astype(np.float32))
    assert 0.1 < lit.mean() < 0.9
    # Points within float32 rounding of the frustum's sides, or of a checker's edge.
    assert_same(lit, lit_ref, "lit", outliers=DISCRETE)
    both = lit & lit_ref
    if case == "checkerboard":  # the two colours' ratios tell where an edge was crossed
        same = np.all(np.isclose(w[both] / w[both, :1], w_ref[both] / w_ref[both, :1]), axis=1)
        assert same.mean() > 1 - DISCRETE
        both[both] = same
    assert_weights_match(w[both], w_ref[both])

    o = np.tile(ORIGIN + [0.0, 0.0, 0.5], (2000, 1))
    si, _ = intersect_both(mi, ours, theirs, o, unit(ORIGIN - o + random_directions(2000)
                                                     * 0.3))
    assert np.all(np.asarray(ours.emitters.pdf_direction(interaction_at(o), si)) == 0)
    assert np.all(numpy3(ours.eval_emitter(si)) == 0)


def test08_two_projectors_gathered_per_lane(mi):
    """Two projectors of different frusta, scales and placements share a kernel whose
    parameters are gathered per lane; each lane gets Mitsuba's light and weight."""
    a = projector("rgb", scale=2.0)
    b = {"type": "projector", "fov": 25.0, "irradiance": 3.0,
         "to_world": translate([-0.4, 1.0, 0.6]) @ rotate([1, 0, 0], 80)}
    scene = {"type": "scene", "a_light": a, "b_light": b, "ball": BALL}
    ours, theirs = load_dict(scene), mi.load_dict(mi_dict(mi, scene))
    assert len(ours.emitters.table.groups) == 1 and ours.emitters.count == 2
    ref_p = reference_points(20_000, 7)
    _, u = uniform(len(ref_p), 8)
    ds, weight = ours.emitters.sample_direction(interaction_at(ref_p), u)
    ds_ref, weight_ref = theirs.sample_emitter_direction(
        mi_interaction(mi, ref_p), mi.Point2f(np.asarray(u.x), np.asarray(u.y)), False)
    assert np.allclose(numpy3(ds.p), columns(ds_ref.p), rtol=0, atol=1e-6)
    w, w_ref = numpy3(weight), columns(weight_ref)
    lit = np.any(w > 0, axis=1)
    assert np.any(lit & (w[:, 0] != w[:, 2])) and np.any(lit & (w[:, 0] == w[:, 2]))  # a, b
    assert_same(lit, np.any(w_ref > 0, axis=1), "lit", outliers=DISCRETE)
    both = lit & np.any(w_ref > 0, axis=1)
    assert_weights_match(w[both], w_ref[both])


#: gptrace's integrators that sample emitters, each with a Mitsuba integrator of the same
#: expectation (path_nee's is path's).
INTEGRATORS = {"path": "path", "path_nee": "path", "direct": "direct", "volpath": "volpath",
               "volpathmis": "volpathmis"}


@pytest.mark.slow
@pytest.mark.parametrize("integrator", list(INTEGRATORS))
def test09_integrators_agree_with_mitsuba(mi, image, integrator):
    """A projected image and a second, constant projector over a floor and a sphere:
    every integrator that samples emitters gives Mitsuba's image mean (Welch's t over
    independent renders, per channel), with no bad samples."""
    res, spp, reps = 16, 32, 5
    camera = {"type": "perspective", "fov": 50.0,
              "to_world": look_at([0.0, 1.2, 3.0], [0.0, 0.3, 0.0], [0, 1, 0]),
              "film": {"type": "hdrfilm", "width": res, "height": res,
                       "rfilter": {"type": "box"}}}
    scene = {"type": "scene", "sensor": camera,
             "floor": {"type": "rectangle", "to_world": rotate([1, 0, 0], -90) @ scale(2.0)},
             "ball": {"type": "sphere", "center": [0.2, 0.4, 0.0], "radius": 0.4},
             "slide": {"type": "projector", "fov": 45.0, "scale": 8.0,
                       "irradiance": {"type": "bitmap", "filename": image},
                       "to_world": look_at([-0.8, 2.0, 1.5], [0.0, 0.0, 0.0], [0, 1, 0])},
             "spot": {"type": "projector", "fov": 20.0, "fov_axis": "y", "scale": 4.0,
                      "irradiance": {"type": "rgb", "value": [0.9, 0.6, 0.3]},
                      "to_world": look_at([1.5, 1.5, 0.5], [0.2, 0.4, 0.0], [0, 1, 0])}}
    ours = load_dict({**scene, "integrator": {"type": integrator}})
    theirs = mi.load_dict(mi_dict(mi, {**scene, "integrator": {"type": INTEGRATORS[integrator]}}))
    a, b = [], []
    for seed in range(reps):
        r = render(ours, spp=spp, seed=seed, min_passes=1)
        assert r.bad_count == 0
        a.append(r.image.mean(axis=(0, 1)))
        b.append(np.asarray(mi.render(theirs, spp=spp, seed=seed)).mean(axis=(0, 1)))
    a, b = np.array(a), np.array(b)
    assert np.all(a.mean(0) > 0.02)  # the lights reach the camera
    t, dof = welch_t(a.mean(0), a.var(0, ddof=1), reps, b.mean(0), b.var(0, ddof=1), reps)
    p = min(t_sf2(float(ti), float(di)) for ti, di in zip(t, dof))
    assert p * 3 > 1e-3, (a.mean(0), b.mean(0), t)
