"""``sdfgrid``: hits, normals and voxels against Mitsuba's ``sdfgrid`` on random rays
(a sphere's distance, a less regular function, a surface cut by the grid's faces, both
shading normals, ``to_world``, ``.vol`` files, an instance), non-cubic grids against the
exact zero set, and bad input."""
import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.ray import Ray
from gptrace.loader import load_dict
from gptrace.readers.vol import write_vol
from gptrace.shapes.sdfgrid import NUM_SOLVE_EPSILON

from ..adapters import array3, assert_interactions_match, columns, intersect_both, random_rays
from .scene_files import assert_file_refused

FIELDS = ("t", "p", "n", "sh_frame.n", "sh_frame.s", "sh_frame.t", "wi", "uv", "dp_du",
          "dp_dv")


def samples(shape, bumps: float = 0.0, centre=(0.5, 0.5, 0.5),
            radius: float = 0.3) -> np.ndarray:
    """(zres, yres, xres, 1) float32 samples at i / (res - 1): the distance to the
    sphere of ``radius`` about ``centre`` (x, y, z), plus ``bumps`` times a product of
    sines (a function that is no distance, with saddles in some voxels)."""
    z, y, x = np.meshgrid(*[np.linspace(0, 1, n) for n in shape], indexing="ij")
    cx, cy, cz = centre
    f = np.sqrt((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) - radius
    f += bumps * np.sin(9 * x) * np.cos(7 * y + 2 * z)
    return f[..., None].astype(np.float32)


def exact_values(grid: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The trilinear interpolant of ``grid`` (zres, yres, xres, 1) at object-space
    points ``p`` (N, 3), in float64."""
    g = grid[..., 0].astype(np.float64)
    res = np.array(g.shape[::-1]) - 1
    q = np.clip(p, 0, 1) * res
    i = np.minimum(np.floor(q).astype(int), res - 1)
    w = q - i
    out = np.zeros(len(p))
    for c in range(8):
        o = np.array([c & 1, (c >> 1) & 1, c >> 2])
        weight = np.prod(np.where(o == 1, w, 1 - w), axis=1)
        out += weight * g[i[:, 2] + o[2], i[:, 1] + o[1], i[:, 0] + o[0]]
    return out


def mi_grid(mi, plugin: dict) -> dict:
    """The plugin for Mitsuba: a ``grid`` array as its tensor."""
    return {k: mi.TensorXf(v) if k == "grid" else v for k, v in plugin.items()}


def both(mi, plugin: dict, n: int = 4000, inside: bool = True):
    """(gptrace scene, gptrace interaction, Mitsuba interaction, o, d) of random rays
    towards the grid's box; with ``inside``, a quarter start near the centre, inside
    the surface."""
    from ..adapters import mi_dict
    ours = load_dict({"type": "scene", "s": plugin})
    theirs = mi.load_dict({"type": "scene", "s": mi_dict(mi, mi_grid(mi, plugin))})
    lo, hi = ours.shapes.bbox()
    o, d = random_rays(n, lo, hi)
    if inside:
        o[::4] = (lo + hi) / 2 + (hi - lo) * 0.05 * np.random.default_rng(3).normal(
            size=(len(o[::4]), 3))
    si, ref = intersect_both(mi, ours, theirs, o, d)
    return ours, si, ref, o, d


def assert_voxels_hold_the_hits(scene, o, d, si, ref):
    """The voxel each ray hits (``prim``, numbered in the grid's order) holds Mitsuba's
    hit point, wherever that lies over 1e-3 voxel from a voxel face.

    Mitsuba's own ``prim_index`` numbers the voxels in the order its parallel build
    reaches them, which varies from run to run: it is not compared."""
    shape = scene.shapes.analytic.shapes[0]
    ray = Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o)))
    prim = np.asarray(shape.hit_prim(ray, si.t, si.valid))
    nx, ny, _ = shape.res
    g = np.asarray(shape.voxel_index)[prim]
    ours = np.stack([g % nx, g // nx % ny, g // (nx * ny)], 1)
    q = (columns(ref.p) - shape.offset) / shape.scale * (np.array(shape.res) - 1)
    ok = (np.asarray(si.valid) & np.asarray(ref.is_valid()) &
          np.all(np.abs(q - np.round(q)) > 1e-3, axis=1))
    assert ok.sum() > 500
    assert np.array_equal(ours[ok], np.floor(q[ok]).astype(int))


GRIDS = {"sphere": samples((24, 24, 24)), "bumps": samples((24, 24, 24), 0.05),
         # Cut by the grid's faces x = 0 and z = 1: the smooth normals' voxels about
         # samples on the boundary lie partly outside the grid.
         "boundary": samples((24, 24, 24), 0.02, (0.05, 0.5, 0.95), 0.45)}


@pytest.mark.parametrize("normals", ["smooth", "analytic"])
@pytest.mark.parametrize("grid", sorted(GRIDS))
def test01_hits_match_mitsuba(mi, normals, grid):
    """Hit or miss, t, p, the normal, the shading frame (Duff et al.'s about the
    shading normal, both modes), wi, zero uv and tangents agree with Mitsuba's
    ``sdfgrid`` on 24³ grids (a sphere's distance, bumps, a sphere cut by the grid's
    faces), from outside and from inside; the voxel hit holds Mitsuba's hit point.

    Both renderers run the same float32 regula falsi in a voxel, which stops once its
    bracket is narrower than NUM_SOLVE_EPSILON (1e-5) or after 51 steps; roundings
    that differ (fused multiply-adds, the order of the coefficients' terms) move the
    estimate within that bracket, so t is compared to 1e-5; every other field to 2e-4.
    The largest differences seen: t 3.3e-6, the others 1.8e-5 (on an AVX-512 Xeon,
    with gptrace's native and its AVX2 code)."""
    plugin = {"type": "sdfgrid", "grid": GRIDS[grid], "normals": normals}
    ours, si, ref, o, d = both(mi, plugin)
    assert_interactions_match(si, ref, fields=FIELDS, min_hits=1000)
    ok = np.asarray(si.valid) & np.asarray(ref.is_valid())
    assert np.abs(np.asarray(si.t)[ok] - np.asarray(ref.t)[ok]).max() <= NUM_SOLVE_EPSILON
    assert_voxels_hold_the_hits(ours, o, d, si, ref)


def test02_to_world_matches_mitsuba(mi):
    """A scale that differs per axis and a translation: the same hits and normals as
    Mitsuba's (test01's tolerances, lengths times the largest scale), and its box.

    Each renderer takes the ray to object space with its own float32 inverse of
    ``to_world``, rounding the origin by an ulp of its coordinates, which moves a
    grazing root by that over the cosine of its angle to the surface: t differs by up
    to 2.5e-6 t (1.2e-5 at t = 4.8; AVX-512 Xeon, gptrace's native and AVX2 code), and
    is compared to 1e-5 + 4e-6 t; the other fields differ by up to 3.6e-5."""
    from gptrace.core.transform import scale, translate
    plugin = {"type": "sdfgrid", "grid": samples((20, 20, 20), 0.03),
              "to_world": translate([0.5, -1.0, 2.0]) @ scale([2.0, 1.5, 0.8])}
    ours, si, ref, o, d = both(mi, plugin)
    assert_interactions_match(si, ref, scale=2.0, fields=FIELDS, min_hits=1500)
    ok = np.asarray(si.valid) & np.asarray(ref.is_valid())
    t, t_mi = np.asarray(si.t)[ok], np.asarray(ref.t)[ok]
    assert np.all(np.abs(t - t_mi) <= NUM_SOLVE_EPSILON + 4e-6 * t_mi)
    assert_voxels_hold_the_hits(ours, o, d, si, ref)
    lo, hi = ours.shapes.bbox()
    assert np.allclose(lo, [0.5, -1.0, 2.0]) and np.allclose(hi, [2.5, 0.5, 2.8])


def test03_turned_by_an_instance_matches_mitsuba(mi):
    """Turned, as Mitsuba asks, by an instance of a shapegroup holding it: the same
    hits, normals and shading frames as Mitsuba's (test01's tolerances)."""
    from gptrace.core.transform import rotate, translate
    from ..adapters import mi_dict
    grid = samples((16, 16, 16), 0.05)
    scene = {"type": "scene", "group": {"type": "shapegroup", "s": {"type": "sdfgrid",
                                                                    "grid": grid}},
             "turned": {"type": "instance", "shapegroup": {"type": "ref", "id": "group"},
                        "to_world": translate([0.2, 0.0, 0.0]) @ rotate([0, 1, 0.3], 35)}}
    ours = load_dict(scene)
    scene["group"]["s"]["grid"] = mi.TensorXf(grid)
    theirs = mi.load_dict(mi_dict(mi, scene))
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, fields=FIELDS, min_hits=500)


def test04_vol_file_is_the_grid(mi, tmp_path):
    """A one-channel ``.vol`` file gives the hits of the same samples as ``grid``, in
    both renderers."""
    grid = samples((16, 16, 16), 0.05)
    path = tmp_path / "sdf.vol"
    write_vol(path, grid)
    from_file = {"type": "sdfgrid", "filename": str(path)}
    _, si, ref, o, d = both(mi, from_file, n=1000)
    assert_interactions_match(si, ref, fields=FIELDS, min_hits=300)
    same = load_dict({"type": "scene", "s": {"type": "sdfgrid", "grid": grid}})
    si_grid = same.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    assert np.array_equal(np.asarray(si.t), np.asarray(si_grid.t))


def test05_non_cubic_grids_hit_the_zero_set():
    """On a 20 x 16 x 12 grid (samples at i / (res - 1) along each axis) the hits lie on
    the trilinear function's zero set: |f| / |∇f| (a distance) below 1e-5 at every
    hit; and every ray that meets the sampled sphere with margin hits, every one that
    misses it with margin does not. (Mitsuba 3.9.1 takes the voxel size and the voxel
    numbering along x from the z resolution, so on such grids it reports almost no
    hits; docs/validation.md.)"""
    grid = samples((12, 16, 20))
    scene = load_dict({"type": "scene", "s": {"type": "sdfgrid", "grid": grid}})
    o, d = random_rays(3000, [0, 0, 0], [1, 1, 1])
    si = scene.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    valid = np.asarray(si.valid)
    p = o + np.asarray(si.t, np.float64)[:, None] * d
    grad = np.asarray(columns(si.n))   # unit: |f| is then compared as a distance below
    assert np.allclose(np.linalg.norm(grad[valid], axis=1), 1, atol=1e-5)
    h = 1e-6
    slope = np.abs(exact_values(grid, p[valid] + h * grad[valid]) -
                   exact_values(grid, p[valid] - h * grad[valid])) / (2 * h)
    assert np.max(np.abs(exact_values(grid, p[valid])) / slope) < 1e-5
    # Distance of each ray's line from the centre: hits below 0.29, misses above 0.31.
    b = np.linalg.norm(np.cross(0.5 - o, d), axis=1)
    assert valid[b < 0.29].all() and not valid[b > 0.31].any()
    assert (b < 0.29).sum() > 500


def test06_rays_parallel_to_grid_planes():
    """Axis-aligned rays, several along sample planes (where a slab's distances are
    NaN), hit the sphere where the float64 zero set is, from outside and inside."""
    grid = samples((11, 11, 11))
    scene = load_dict({"type": "scene", "s": {"type": "sdfgrid", "grid": grid}})
    yz = np.array([(y, z) for y in (0.4, 0.5, 0.6) for z in (0.4, 0.5, 0.55)])
    o = np.concatenate([np.c_[np.full(len(yz), -1.0), yz], np.c_[np.full(len(yz), 0.5), yz]])
    d = np.tile([1.0, 0.0, 0.0], (len(o), 1))
    si = scene.ray_intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    assert np.asarray(si.valid).all()
    p = o + np.asarray(si.t, np.float64)[:, None] * d
    assert np.max(np.abs(exact_values(grid, p))) < 1e-5


@pytest.mark.parametrize("body, message", [
    ('<shape type="sdfgrid"/>\n',
     r"s.xml:2 <shape type=\"sdfgrid\">.*either the 'filename' or 'grid' parameter"),
    ('<shape type="sdfgrid">\n<string name="filename" value="rgb.vol"/>\n</shape>\n',
     r"s.xml:2 .*rgb.vol' has 3 channels, expected 1"),
    ('<shape type="sdfgrid">\n<string name="filename" value="sdf.vol"/>\n'
     '<string name="normals" value="phong"/>\n</shape>\n',
     r"s.xml:2 .*invalid normals mode 'phong', must be one of: smooth, analytic"),
    ('<shape type="sdfgrid">\n<string name="filename" value="missing.vol"/>\n</shape>\n',
     r"s.xml:2 .*missing.vol.* not found"),
    ('<shape type="sdfgrid">\n<string name="filename" value="sdf.vol"/>\n'
     '<transform name="to_world"><rotate y="1" angle="30"/></transform>\n</shape>\n',
     r"s.xml:2 .*'to_world' must be a positive scale and a translation"),
    ('<shape type="sdfgrid">\n<string name="filename" value="sdf.vol"/>\n'
     '<boolean name="flip_normals" value="true"/>\n</shape>\n',
     r"s.xml:2 .*'flip_normals'"),
    ('<shape type="sdfgrid">\n<string name="filename" value="sdf.vol"/>\n'
     '<emitter type="area"/>\n</shape>\n',
     r"s.xml:2 .*an emitter or sensor on sdfgrid is not supported"),
    ('<shape type="sdfgrid">\n<string name="filename" value="far.vol"/>\n</shape>\n',
     r"s.xml:2 .*no voxel that can hold the surface"),
])
def test07_bad_input_is_refused(tmp_path, body, message):
    """Errors name the file and line of the element, and the value at fault."""
    write_vol(tmp_path / "sdf.vol", samples((8, 8, 8)))
    write_vol(tmp_path / "rgb.vol", np.repeat(samples((8, 8, 8)), 3, axis=3))
    write_vol(tmp_path / "far.vol", samples((8, 8, 8)) + 1.0)
    assert_file_refused(tmp_path, body, message, name="s.xml")


@pytest.mark.parametrize("grid, message", [
    (np.zeros((4, 4, 4), np.float32), "SDF grid tensor has dimension 3, expected 4"),
    (np.zeros((4, 4, 4, 2), np.float32), "SDF grid shape at index 3 is 2, expected 1"),
    (np.zeros((4, 1, 4, 1), np.float32), "at least 2 samples along each axis"),
    (np.full((4, 4, 4, 1), np.nan, np.float32), "non-finite values"),
])
def test08_bad_grid_arrays_are_refused(grid, message):
    from gptrace.errors import SceneError
    with pytest.raises(SceneError, match=message):
        load_dict({"type": "scene", "s": {"type": "sdfgrid", "grid": grid}})
    with pytest.raises(SceneError, match="cannot specify both 'filename' and 'grid'"):
        load_dict({"type": "scene", "s": {"type": "sdfgrid", "grid": grid,
                                          "filename": "sdf.vol"}})
