"""Triangle meshes (``cube``, ``obj``, ``ply``): their surface interaction and sampling
against Mitsuba's, with and without uvs and vertex normals, and on a real scene."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate
from gptrace.loader import load_file
from gptrace.scenes import HERE as SCENES

from ..adapters import (assert_derivatives_of, assert_interactions_match,
                        assert_shape_sampling_matches, field, intersect_both, load_both,
                        random_directions, random_rays, unit)
from .meshes import write_grid_obj

MESHES = SCENES / "validation" / "meshes"
TO_WORLD = translate([0.5, -0.3, 0.2]) @ rotate(unit([1, 2, 0.5]), 40) @ scale([1.3, 0.8, 1])


@pytest.fixture(scope="module")
def grid_obj(tmp_path_factory):
    return write_grid_obj(tmp_path_factory.mktemp("meshes") / "grid.obj")


def compare(mi, shape: dict, n: int = 4000):
    """Every field of the interactions of n random rays with ``shape`` agrees with
    Mitsuba's; returns (gptrace scene, Mitsuba scene, gptrace interaction)."""
    ours, theirs = load_both(mi, {"s": shape})
    si, ref = intersect_both(mi, ours, theirs, *random_rays(n, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, scale=2.0)  # the meshes here span about 2
    return ours, theirs, si


@pytest.mark.parametrize("flip", [False, True])
def test01_cube(mi, flip):
    """Mitsuba's cube (24 vertices, per-face uvs): every field, under a rotating, unevenly
    scaling to_world."""
    compare(mi, {"type": "cube", "to_world": TO_WORLD, "flip_normals": flip})


@pytest.mark.parametrize("options", [{}, {"flip_normals": True}, {"face_normals": True},
                                     {"flip_tex_coords": False}])
def test02_obj_with_uvs_and_normals(mi, grid_obj, options):
    """An OBJ with uvs and vertex normals: interpolated shading normals, dp_du and dp_dv
    from the uv parametrisation of each triangle, the shading frame's s along dp_du;
    with flip_normals, face_normals and either flip_tex_coords."""
    compare(mi, {"type": "obj", "filename": grid_obj, "to_world": TO_WORLD, **options})


def test03_uv_parametrisation(mi, grid_obj):
    """dp_du and dp_dv are the derivatives of the point along uv on the triangle hit:
    p(uv) = Σ b_i(uv) p_i, with the barycentrics b_i that interpolate uv to it."""
    ours, _, si = compare(mi, {"type": "obj", "filename": grid_obj, "to_world": TO_WORLD})
    data = ours.shapes.shapes[0].data
    tri = np.asarray(data.faces)[np.asarray(si.prim)[np.asarray(si.valid)]]
    P, UV = data.positions[tri], data.uvs[tri]  # per hit: (3, 3) and (3, 2), world space

    def p_of_uv(uv):
        A = (UV[:, 1:] - UV[:, :1]).transpose(0, 2, 1)  # columns uv1 - uv0, uv2 - uv0
        b = np.linalg.solve(A, (uv - UV[:, 0])[..., None])[..., 0]
        return P[:, 0] + b[:, :1] * (P[:, 1] - P[:, 0]) + b[:, 1:] * (P[:, 2] - P[:, 0])

    assert_derivatives_of(p_of_uv, si, scale=2.0)


@pytest.mark.parametrize("name", ["icosphere.ply", "prism.ply", "icosphere.obj"])
def test04_meshes_without_uvs(mi, name):
    """Without uvs, uv is the barycentric (b1, b2) and dp_du, dp_dv the edges p1 - p0 and
    p2 - p0 (the derivatives along it), as Mitsuba 3.9.1 returns them; with stored or
    recomputed vertex normals."""
    kind = name.rsplit(".", 1)[1]
    compare(mi, {"type": kind, "filename": str(MESHES / name), "to_world": TO_WORLD})


def test05_degenerate_uvs(mi, tmp_path):
    """A triangle whose uvs have no area: Duff et al.'s tangents of the geometric normal,
    as Mitsuba; the one beside it, without uvs, its edges."""
    p = np.array([[0, 0, 0], [2, 0.5, 0.3], [0.3, 1, -0.2]])
    path = tmp_path / "degenerate.obj"
    path.write_text("".join(f"v {a} {b} {c}\n" for a, b, c in p)
                    + "vt 0.5 0.5\n" * 3 + "f 1/1 2/2 3/3\n")
    ours, theirs = load_both(mi, {"s": {"type": "obj", "filename": str(path)}})
    n = unit(np.cross(p[1] - p[0], p[2] - p[0]))
    o = p.mean(axis=0) + n + 0.1 * random_directions(200, 1)
    si, ref = intersect_both(mi, ours, theirs, o, unit(p.mean(axis=0) - o))
    assert_interactions_match(si, ref, min_hits=150)
    assert np.allclose(np.linalg.norm(field(si, "dp_du"), axis=1), 1, atol=1e-6)


def test06_direction_sampling_matches_mitsuba(mi, grid_obj):
    """Area sampling of meshes with vertex normals (converted to solid angle with the
    shading normal, as Mitsuba): gptrace's densities are Mitsuba's ``pdf_direction`` at its
    points, and conversely."""
    for shape in ({"type": "obj", "filename": str(MESHES / "icosphere.obj"),
                   "to_world": TO_WORLD},
                  {"type": "obj", "filename": grid_obj, "to_world": TO_WORLD,
                   "flip_normals": True}):
        ours, theirs = load_both(mi, {"s": shape})
        lo, hi = ours.shapes.bbox()
        ref_p = (lo + hi) / 2 + random_directions(3000, 2) * np.max(hi - lo) * 1.5
        assert_shape_sampling_matches(mi, ours, theirs, ref_p)


def test07_real_meshes(mi, shared_scenes):
    """A PLY with uvs and recomputed vertex normals (Blender's Suzanne), and the whole
    Mitsuba Cornell box (OBJ files, merged by Mitsuba into fewer shapes)."""
    suzanne = shared_scenes / "lajolla-blender-test" / "scenes" / "test" / "meshes" / "Suzanne.ply"
    cbox = shared_scenes / "mi-cbox" / "scenes" / "cbox" / "cbox-rgb.xml"
    if not (suzanne.is_file() and cbox.is_file()):
        pytest.skip("the shared scenes lack Suzanne or the Cornell box")
    compare(mi, {"type": "ply", "filename": str(suzanne), "to_world": TO_WORLD})
    ours, theirs = load_file(cbox), mi.load_file(str(cbox))
    lo, hi = ours.shapes.bbox()
    # Rays from the top of the room, above the boxes: from outside or inside a box, a
    # ray could meet its bottom face where it lies on the floor, a tie either renderer
    # may break its own way.
    rng = np.random.default_rng(4)
    o = lo + (hi - lo) * rng.uniform([0.05, 0.7, 0.05], [0.95, 0.95, 0.95], (4000, 3))
    si, ref = intersect_both(mi, ours, theirs, o, random_directions(4000, 5))
    assert_interactions_match(si, ref, scale=float(np.max(hi - lo)))
