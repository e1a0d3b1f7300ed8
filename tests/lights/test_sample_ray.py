"""Every emitter's ``sample_ray`` (the light paths of ``ptracer``) against Mitsuba's on the
same uniform numbers: origins, directions and weights of spot, directional, constant,
envmap, projector, directionalarea and area lights on each analytic shape; the χ² fit
of each new sampling routine to its density (the spot's cone, the constant's cosine
about the inward normal, the envmap's directions, the disks the parallel rays of the
directional light and the envmap leave from, the projector's image points)."""
import warnings
from pathlib import Path

import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f, Bool, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.transform import rotate, scale, translate
from gptrace.core.warp import square_to_uniform_cone_pdf
from gptrace.image_io import write_exr
from gptrace.loader import load_dict
from gptrace.validation.stats import chi2_test

from ..adapters import ALPHA, chi2_p_value, load_both, numpy3, uniform
from ..chi2 import uniform_2d

N = 4096
BALL = {"type": "sphere", "center": [0.3, -0.2, 0.5], "radius": 0.8}
TILES = Path(__file__).resolve().parents[2] / "scenes" / "validation" / "images" / "tiles.png"
SPOT_FRAME = (translate([0.1, 0.8, -0.3]) @ rotate([1, 0, 0], 60) @ rotate([0, 1, 0], 20))


def both_rays(mi, plugins: dict, seed: int = 7):
    """(gptrace (o, d, weight), Mitsuba's) of the scene's first emitter's ``sample_ray``
    on N uniform position and direction samples, as (N, 3) arrays."""
    ours, theirs = load_both(mi, plugins)
    _, u_pos = uniform(N, seed)
    _, u_dir = uniform(N, seed + 1)
    ray, w = ours.emitters.emitters[0].sample_ray(u_pos, u_dir)
    mray, mw = theirs.emitters()[0].sample_ray(0.0, 0.5, mi.Point2f(u_pos.x, u_pos.y),
                                               mi.Point2f(u_dir.x, u_dir.y))
    return ([np.broadcast_to(numpy3(x), (N, 3)) for x in (ray.o, ray.d, w)],
            [np.broadcast_to(numpy3(x), (N, 3)) for x in (mray.o, mray.d, mw)])


def assert_rays_match(ours, theirs, o_atol=2e-5, d_atol=2e-6, w_rtol=2e-5, scale=1.0):
    for a, b, what in zip(ours, theirs, ("origin", "direction", "weight")):
        assert np.all(np.isfinite(a)), what
    (o, d, w), (mo, md, mw) = ours, theirs
    assert np.allclose(o, mo, atol=o_atol * scale), np.abs(o - mo).max()
    assert np.allclose(d / np.linalg.norm(d, axis=1, keepdims=True),
                       md / np.linalg.norm(md, axis=1, keepdims=True), atol=d_atol)
    # atol: the spot's falloff ramp, float32 acos near the cutoff (1e-6 relative there)
    assert np.allclose(w, mw, rtol=w_rtol, atol=1e-5 * np.abs(mw).max())


@pytest.mark.parametrize("spot", [
    {"cutoff_angle": 35.0},
    {"cutoff_angle": 25.0, "beam_width": 10.0},
    {"cutoff_angle": 30.0, "texture": {"type": "bitmap", "filename": str(TILES)}},
], ids=["plain", "narrow-beam", "textured"])
def test01_spot(mi, spot):
    """A direction uniform in the cutoff cone, weight I T falloff / pdf_cone."""
    light = {"type": "spot", "to_world": SPOT_FRAME, **spot,
             "intensity": {"type": "rgb", "value": [3, 2, 1]}}
    ours, theirs = both_rays(mi, {"light": light, "ball": BALL})
    assert_rays_match(ours, theirs)
    assert (ours[2] > 0).any(axis=1).mean() > 0.5


@pytest.mark.parametrize("placement", [{"direction": [0.3, -1.0, 0.2]},
                                       {"to_world": rotate([1, 0, 0], 70) @ rotate([0, 1, 0], 30)}])
def test02_directional(mi, placement):
    """From the disk of the bounding sphere's radius normal to the beam, one radius
    back: weight E π R²; the disk's frame Mitsuba's for a ``direction`` too."""
    light = {"type": "directional", **placement, "irradiance": {"type": "rgb",
                                                                "value": [2, 1, 0.5]}}
    ours, theirs = both_rays(mi, {"light": light, "ball": BALL})
    assert_rays_match(ours, theirs)


def test03_constant(mi):
    """A uniform point of the padded bounding sphere, a cosine direction inwards:
    weight Le 4πR² π."""
    ours, theirs = both_rays(mi, {"light": {"type": "constant", "radiance": 0.7},
                                  "ball": BALL})
    assert_rays_match(ours, theirs)


@pytest.fixture(scope="module")
def env_file(tmp_path_factory):
    rng = np.random.default_rng(4)
    rgb = (rng.uniform(0, 1, (9, 16, 3)) ** 2 * 2).astype(np.float32)
    rgb[3, 5] = [40.0, 30.0, 20.0]
    path = tmp_path_factory.mktemp("env") / "env.exr"
    write_exr(path, {c: rgb[..., k] for k, c in enumerate("RGB")})
    return str(path)


def test04_envmap(mi, env_file):
    """A direction as sample_direction draws it, the ray from the disk of radius R
    normal to it one radius out: weight π R² Le / pdf (unrotated, where Mitsuba's disk
    is normal to its rays: module docstring of gptrace.lights.envmap)."""
    ours, theirs = both_rays(mi, {"light": {"type": "envmap", "filename": env_file,
                                            "scale": 1.5}, "ball": BALL})
    assert_rays_match(ours, theirs, w_rtol=2e-4, d_atol=2e-5)


def test04b_rotated_envmap_disk_is_normal_to_its_rays(env_file):
    """Rotated: the rays' origins lie on the plane normal to them through the sphere's
    centre moved back by R, within R of that point (Mitsuba's is tilted there)."""
    scene = load_dict({"type": "scene", "ball": BALL,
                       "light": {"type": "envmap", "filename": env_file,
                                 "to_world": rotate([0, 0, 1], 50) @ rotate([1, 0, 0], 30)}})
    env = scene.emitters.emitters[0]
    _, u_pos = uniform(N, 2)
    _, u_dir = uniform(N, 3)
    ray, _ = env.sample_ray(u_pos, u_dir)
    o, d = numpy3(ray.o), numpy3(ray.d)
    c, r = env.bsphere_center, env.bsphere_radius
    foot = c - d * r
    along = np.einsum("ij,ij->i", o - foot, d)
    assert np.abs(along).max() < 1e-5 * r
    assert np.linalg.norm(o - foot, axis=1).max() <= r * (1 + 1e-5)


def test05_projector(mi):
    """Through a uniform image point (an untextured irradiance), weight
    π scale E A, A the image plane's area at z = 1."""
    light = {"type": "projector", "to_world": SPOT_FRAME, "fov": 40, "scale": 2.0,
             "irradiance": {"type": "rgb", "value": [1.0, 0.5, 0.25]}}
    ours, theirs = both_rays(mi, {"light": light, "ball": BALL})
    assert_rays_match(ours, theirs)


#: A 12 x 8 image of random colours, one texel 20 times brighter and one row 100 times
#: darker than the rest: the projector's bitmap sampling has much to follow.
SLIDE = np.random.default_rng(3).uniform(0.0, 1.0, (8, 12, 3)).astype(np.float32)
SLIDE[2, 3] *= 20
SLIDE[5, :] *= 0.01


@pytest.fixture(scope="module")
def slide(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("slide") / "slide.exr"
    write_exr(path, {c: SLIDE[..., k] for k, c in enumerate("RGB")})
    return str(path)


BITMAPS = {"bilinear": {}, "nearest": {"filter_type": "nearest"},
           "clamp": {"wrap_mode": "clamp"}, "mirror": {"wrap_mode": "mirror"}}


@pytest.mark.parametrize("bitmap", [*BITMAPS, "png", "png-raw"])
def test05b_projector_bitmap(mi, slide, bitmap):
    """Through an image point drawn in proportion to a bitmap's luminance (Mitsuba's
    ``BitmapTexture::sample_position``: a texel by its row's and column's CDFs, a tent
    about its centre unless ``nearest``), weight π scale E A / pdf: Mitsuba's
    directions (to 2e-6; measured 1e-7) and weights (2e-5; measured 0: the same float32
    steps), for an EXR under each filter and wrap mode and an 8-bit PNG, decoded and
    raw."""
    irradiance = ({"type": "bitmap", "filename": slide, **BITMAPS[bitmap]} if bitmap in BITMAPS
                  else {"type": "bitmap", "filename": str(TILES), "raw": bitmap == "png-raw"})
    light = {"type": "projector", "to_world": SPOT_FRAME, "fov": 40, "scale": 2.0,
             "irradiance": irradiance}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # texels above 1
        ours, theirs = both_rays(mi, {"light": light, "ball": BALL})
    assert_rays_match(ours, theirs)


@pytest.mark.parametrize("shape", [
    {"type": "sphere", "center": [0.2, 1.0, -0.3], "radius": 0.3},
    {"type": "disk", "to_world": translate([0.1, 0.5, 0.2]) @ rotate([1, 0, 0], 40)},
    {"type": "cylinder", "p0": [0, 0, 0], "p1": [0.2, 0.5, 0.1], "radius": 0.2},
], ids=["sphere", "disk", "cylinder"])
@pytest.mark.parametrize("emitter", ["area", "directionalarea"])
def test06_shape_emitters(mi, shape, emitter):
    """area: a point by area, a cosine direction about the normal, weight π Le / pdf_A;
    directionalarea: the point, along its normal, weight Le A. gptrace's origins are
    spawned off the surface by RayEpsilon. (Meshes, rectangles and cubes among them,
    draw their points by area otherwise than Mitsuba's, the same density with other
    samples: test12.)"""
    lamp = {**shape, "emitter": {"type": emitter,
                                 "radiance": {"type": "rgb", "value": [4, 2, 1]}}}
    ours, theirs = both_rays(mi, {"lamp": lamp})
    assert_rays_match(ours, theirs, o_atol=1e-4)


# ------------------------------ χ² of the samplers ------------------------------

def directions_of(emitter_dict, n=200_000, seed=5, scene_extra=None):
    scene = load_dict({"type": "scene", "light": emitter_dict, **(scene_extra or {})})
    e = scene.emitters.emitters[0]
    ray, w = e.sample_ray(uniform_2d(n, seed), uniform_2d(n, seed + 1))
    return e, numpy3(ray.o), numpy3(ray.d), numpy3(w)


def test07_chi2_spot_cone():
    """The spot's directions: uniform in its cone about the local +z axis."""
    e, _, d, _ = directions_of({"type": "spot", "to_world": SPOT_FRAME,
                                "cutoff_angle": 40.0})
    axis = np.asarray(SPOT_FRAME.matrix)[:3, 2]
    cos_c = e.cos_cutoff

    def pdf(w):
        local_z = w.x * float(axis[0]) + w.y * float(axis[1]) + w.z * float(axis[2])
        return square_to_uniform_cone_pdf(Array3f(0.0, 0.0, local_z), cos_c)

    frame = np.linalg.inv(np.asarray(SPOT_FRAME.matrix)[:3, :3])
    assert chi2_p_value(d, pdf, frame=frame, cos_range=(cos_c, 1.0)) > ALPHA


def test08_chi2_constant_cosine_inwards():
    """The constant's directions about the inward normal at each origin: cos θ / π,
    histogrammed in the origin's own frame (as cos θ and φ of the local direction)."""
    e, o, d, _ = directions_of({"type": "constant"}, scene_extra={"ball": BALL})
    c, _ = e.ray_sphere
    n = -(o - c) / np.linalg.norm(o - c, axis=1, keepdims=True)
    cos_t = np.einsum("ij,ij->i", d, n)
    # cos² θ is uniform for a cosine-weighted hemisphere.
    H, _ = np.histogram(cos_t ** 2, bins=20, range=(0, 1))
    assert cos_t.min() >= -1e-6 and chi2_test(H, np.full(20, len(d) / 20))[2] > ALPHA


def test09_chi2_parallel_ray_disks(env_file):
    """The directional light's and the envmap's origins: uniform on the disk of radius R
    normal to the ray one radius out (|offset|² uniform on [0, 1]); the directional
    light's also uniform in angle about the beam, in its frame's axes."""
    for light in ({"type": "directional", "direction": [0.3, -1, 0.2]},
                  {"type": "envmap", "filename": env_file}):
        e, o, d, _ = directions_of(light, scene_extra={"ball": BALL})
        c, r = np.asarray(e.bsphere_center), e.bsphere_radius
        offset = (o - c) / r + d   # in the disk, of length at most 1
        assert np.abs(np.einsum("ij,ij->i", offset, d)).max() < 1e-5
        H, _ = np.histogram(np.einsum("ij,ij->i", offset, offset), bins=20, range=(0, 1))
        assert chi2_test(H, np.full(20, len(o) / 20))[2] > ALPHA
        if light["type"] == "directional":
            phi = np.arctan2(offset @ e.axis_y, offset @ e.axis_x)
            H, _ = np.histogram(phi, bins=24, range=(-np.pi, np.pi))
            assert chi2_test(H, np.full(24, len(o) / 24))[2] > ALPHA


def test10_chi2_envmap_directions(env_file):
    """The envmap's ray directions: the opposites of sample_direction's, density
    pdf_direction."""
    e, _, d, _ = directions_of({"type": "envmap", "filename": env_file},
                               scene_extra={"ball": BALL})

    def pdf(w):
        si = dr.zeros(SurfaceInteraction, dr.width(w.x))
        si.wi, si.valid = w, Bool(False)   # escaped along -w: the map seen towards -w
        return e.pdf_direction(None, si)

    assert chi2_p_value(d, pdf) > ALPHA


def test11_chi2_projector_image_points():
    """The projector's rays meet the plane z = 1 uniformly over its image rectangle."""
    e, _, d, _ = directions_of({"type": "projector", "fov": 50})
    x, y = d[:, 0] / d[:, 2], d[:, 1] / d[:, 2]
    hx, hy = 0.5 / e.u_factor, 0.5 / e.v_factor
    H, _, _ = np.histogram2d(x, y, bins=(12, 12), range=((-hx, hx), (-hy, hy)))
    assert H.sum() == len(d) and chi2_test(H.ravel(), np.full(144, len(d) / 144))[2] > ALPHA


@pytest.mark.parametrize("bitmap", list(BITMAPS) + ["repeat-uniform"])
def test11b_chi2_projector_bitmap_image_points(slide, bitmap):
    """The projector's image points through a bitmap follow the density its sampler
    reports (χ², 2·10^5 points on half-texel cells, whose edges hold the bilinear
    density's kinks: its integral over a cell is the mean of the cell's corners, the
    centre's value for ``nearest``); the uniform density of an untextured projector does
    not fit them."""
    mode = BITMAPS.get(bitmap, {})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # texels above 1
        e, _, d, _ = directions_of({"type": "projector", "fov": 50, "irradiance": {
            "type": "bitmap", "filename": slide, **mode}})
    uv = np.stack([0.5 - e.u_factor * d[:, 0] / d[:, 2], 0.5 - e.v_factor * d[:, 1] / d[:, 2]],
                  axis=1)
    res = (24, 16)
    H, _, _ = np.histogram2d(uv[:, 0], uv[:, 1], bins=res, range=((0, 1), (0, 1)))
    assert H.sum() == len(uv)

    def density(u, v):
        u, v = np.broadcast_arrays(u, v)
        if bitmap == "repeat-uniform":
            return np.ones(u.shape)
        return np.asarray(e.texels.density(Array2f(*np.float32([u.ravel(), v.ravel()])))
                          ).reshape(u.shape)
    edges = [np.linspace(0, 1, r + 1) for r in res]
    if bitmap == "nearest":
        mid = [(x[:-1] + x[1:]) / 2 for x in edges]
        mean = density(mid[0][:, None], mid[1][None, :])
    else:
        corners = density(edges[0][:, None], edges[1][None, :])
        mean = (corners[:-1, :-1] + corners[1:, :-1] + corners[:-1, 1:] + corners[1:, 1:]) / 4
    E = mean * len(uv) / (res[0] * res[1])
    p = chi2_test(H.ravel(), E.ravel())[2]
    assert p < 1e-6 if bitmap == "repeat-uniform" else p > ALPHA


def test12_chi2_mesh_area_light_rays():
    """An area light on a mesh (a rectangle, two triangles, rotated and scaled): origins
    uniform over its area, directions cosine-distributed about its normal."""
    frame = translate([0.2, 1.0, -0.3]) @ rotate([1, 0, 0], 70) @ scale([0.5, 0.3, 1.0])
    scene = load_dict({"type": "scene", "lamp": {"type": "rectangle", "to_world": frame,
                                                 "emitter": {"type": "area"}}})
    e = scene.emitters.emitters[0]
    ray, w = e.sample_ray(uniform_2d(200_000, 3), uniform_2d(200_000, 4))
    o, d = numpy3(ray.o), numpy3(ray.d)
    m = np.asarray(frame.matrix)
    local = (o - m[:3, 3]) @ np.linalg.inv(m[:3, :3]).T   # on [-1, 1]² x {0}
    H, _, _ = np.histogram2d(local[:, 0], local[:, 1], bins=12, range=((-1, 1), (-1, 1)))
    assert H.sum() == len(o) and chi2_test(H.ravel(), np.full(144, len(o) / 144))[2] > ALPHA
    n = m[:3, 2] / np.linalg.norm(m[:3, 2])
    H, _ = np.histogram(np.clip(d @ n, 0, 1) ** 2, bins=20, range=(0, 1))
    assert chi2_test(H, np.full(20, len(d) / 20))[2] > ALPHA
    assert np.allclose(numpy3(w), np.pi * 4 * 0.5 * 0.3, rtol=1e-5)   # π Le A
