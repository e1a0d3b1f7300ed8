"""``ellipsoidsmesh``: its tessellated shells against Mitsuba's ``ellipsoidsmesh`` (each
template's triangles, interactions on rays from outside and from inside, flipped
normals, PLY input, extents), its bad input, and its render."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_dict
from gptrace.shapes.ellipsoid_shells import SHELLS

from ..adapters import assert_interactions_match, columns, intersect_both, random_rays
from .meshes import write_grid_obj
from .ellipsoid_data import (assert_image_mean_matches, load_cloud_both,
                             random_ellipsoids, write_ply)
from .scene_files import assert_file_refused

DATA = random_ellipsoids(40)
SHELL_NAMES = ("box", "ico_sphere", "uv_sphere")


def rays(ours, inside: bool):
    """4000 rays towards the cloud; with ``inside``, every other one starts at an
    ellipsoid's centre, inside its shell."""
    o, d = random_rays(4000, *ours.shapes.bbox())
    if inside:
        o[::2] = DATA[np.arange(2000) % len(DATA), :3]
    return o, d


@pytest.mark.parametrize("shell", SHELL_NAMES)
def test01_triangles_are_mitsubas(mi, shell):
    """Each template, and its triangles placed for every ellipsoid, are Mitsuba's: its
    unit shell's vertex buffer equals the template (bit for bit, face order included),
    and the placed triangles agree with its mesh's to float32 rounding."""
    unit = mi.TensorXf(np.array([[0, 0, 0, 1, 1, 1, 0, 0, 0, 1]], np.float32))
    ref = mi.load_dict({"type": "ellipsoidsmesh", "data": unit, "extent": 1.0,
                        "shell": shell})
    vertices, faces = SHELLS[shell]
    assert np.array_equal(np.asarray(ref.vertex_positions_buffer()).reshape(-1, 3), vertices)
    assert np.array_equal(np.asarray(ref.faces_buffer()).reshape(-1, 3), faces)
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoidsmesh", "data": DATA,
                                        "shell": shell})
    mesh = theirs.shapes()[0]
    v = np.asarray(mesh.vertex_positions_buffer()).reshape(-1, 3)
    f = np.asarray(mesh.faces_buffer()).reshape(-1, 3)
    assert len(f) == len(DATA) * len(faces)
    table = np.asarray(ours.shapes.shapes[0].table).reshape(-1, 3, 3)
    assert np.allclose(table, v[f], rtol=0, atol=3e-7)
    box = theirs.bbox()
    assert np.allclose(ours.shapes.bbox(), (np.array(box.min), np.array(box.max)), atol=3e-7)


@pytest.mark.parametrize("inside", [False, True], ids=["outside", "inside"])
@pytest.mark.parametrize("shell", SHELL_NAMES)
def test02_interactions_match_mitsuba(mi, shell, inside):
    """Hit or miss and every field agree with Mitsuba's (assert_interactions_match), on
    rays from around the cloud and rays of which half start inside a shell: each shell
    is culled from inside, so those pass their own shell and meet others'. Largest
    differences measured on AVX2: t 2.7e-5, uv 5e-5 (box shells, from outside)."""
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoidsmesh", "data": DATA,
                                        "shell": shell})
    si, ref = intersect_both(mi, ours, theirs, *rays(ours, inside))
    assert_interactions_match(si, ref, min_hits=1500)


def nested_shells(tmp_path):
    """Nested meshes as shells: a scaled cube, and a bumpy OBJ grid with a transform
    (open, with vertices of several norms, so that the scaling to the unit sphere shows)."""
    grid = write_grid_obj(tmp_path / "grid.obj", nx=3, ny=2)
    return {"cube": {"type": "cube", "to_world": scale([1.0, 0.5, 2.0])},
            "obj": {"type": "obj", "filename": grid, "face_normals": True,
                    "to_world": translate([0.1, -0.2, 0.3]) @ rotate([1, 0, 0], 40)}}


@pytest.mark.parametrize("nested", ["cube", "obj"])
def test02b_nested_mesh_shells_are_mitsubas(mi, tmp_path, nested):
    """A nested mesh as ``shell``: the placed triangles (its world-space vertices and
    faces scaled to enclose the unit sphere) and the interactions agree with Mitsuba's."""
    plugin = {"type": "ellipsoidsmesh", "data": DATA,
              "shell": nested_shells(tmp_path)[nested]}
    ours, theirs = load_cloud_both(mi, plugin)
    mesh = theirs.shapes()[0]
    v = np.asarray(mesh.vertex_positions_buffer()).reshape(-1, 3)
    f = np.asarray(mesh.faces_buffer()).reshape(-1, 3)
    table = np.asarray(ours.shapes.shapes[0].table).reshape(-1, 3, 3)
    assert table.shape == v[f].shape
    assert np.allclose(table, v[f], rtol=0, atol=2e-6)
    si, ref = intersect_both(mi, ours, theirs, *rays(ours, inside=True))
    assert_interactions_match(si, ref, min_hits=1000)


def test03_flipped_normals_are_mitsubas(mi):
    """``flip_normals`` negates the normals and keeps the hits (the culling follows the
    winding, not the flag), as Mitsuba's Mesh does."""
    plugin = {"type": "ellipsoidsmesh", "data": DATA}
    ours, theirs = load_cloud_both(mi, {**plugin, "flip_normals": True})
    o, d = rays(ours, inside=True)
    si, ref = intersect_both(mi, ours, theirs, o, d)
    assert_interactions_match(si, ref, min_hits=1500)
    plain, _ = intersect_both(mi, load_dict({"type": "scene", "e": plugin}), theirs, o, d)
    assert np.array_equal(np.asarray(si.t), np.asarray(plain.t))
    hit = np.asarray(si.valid)
    assert np.array_equal(columns(si.n)[hit], -columns(plain.n)[hit])


def test04_ply_layout_and_to_world_are_mitsubas(mi, tmp_path):
    """From a PLY file with ``to_world``, ``scale_factor`` and an extra column: the same
    box and interactions as Mitsuba's, and its attribute."""
    path = write_ply(tmp_path / "e.ply", DATA, {"opa_0": np.linspace(0, 1, 40)})
    to_world = translate([0.2, 0.1, 0.0]) @ rotate([0, 1, 0.3], 30) @ scale(1.5)
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoidsmesh", "filename": path,
                                        "to_world": to_world, "scale_factor": 0.9,
                                        "shell": "uv_sphere"})
    box = theirs.bbox()
    assert np.allclose(ours.shapes.bbox(), (np.array(box.min), np.array(box.max)), atol=1e-5)
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert_interactions_match(si, ref, scale=1.5, min_hits=1500)
    attrs = ours.shapes.shapes[0].attributes
    assert list(attrs) == ["opa"]
    assert np.array_equal(attrs["opa"].ravel(), np.asarray(mi.traverse(theirs)["e.opa"]))


@pytest.mark.parametrize("extra", [{"extent": 2.0},
                                   {"extent_adaptive_clamping": True,
                                    "opacities": np.linspace(0.05, 0.99, 40)[:, None]}])
def test05_extent_and_adaptive_clamping(mi, extra):
    """A smaller ``extent``, and extents clamped by opacity, shrink the shells as
    Mitsuba's."""
    ours, theirs = load_cloud_both(mi, {"type": "ellipsoidsmesh", "data": DATA, **extra})
    si, ref = intersect_both(mi, ours, theirs, *rays(ours, inside=False))
    assert_interactions_match(si, ref, min_hits=1000)


@pytest.mark.parametrize("params, message", [
    ({"data": DATA[:3], "shell": "sphere"}, "shell type 'sphere' is not supported; should "
     "be one of box, default, ico_sphere, uv_sphere"),
    ({"data": DATA[:3], "shell": {"type": "sphere"}}, "a nested 'shell' must be a mesh "
     r"\(obj, ply, serialized, cube\); got 'sphere'"),
    ({"data": DATA[:3], "emitter": {"type": "area"}}, "an emitter or sensor on "
     "ellipsoidsmesh is not supported"),
    ({"data": DATA[:3, :9]}, r"'data' must have shape \(N, 10\)"),
])
def test06_bad_input(params, message):
    """A shell Mitsuba does not know, a nested shell that is no mesh in Mitsuba, an
    emitter, and what ``ellipsoids`` refuses are refused, naming the value."""
    with pytest.raises(SceneError, match=message):
        load_dict({"type": "scene", "e": {"type": "ellipsoidsmesh", **params}})


def test07_bad_shell_in_a_file_names_file_element_and_value(tmp_path):
    """An unknown shell in a scene file is refused naming the file, the line of the
    shape's element and the shell given."""
    write_ply(tmp_path / "e.ply", DATA)
    assert_file_refused(tmp_path, '<shape type="ellipsoidsmesh">\n'
                        '<string name="filename" value="e.ply"/>\n'
                        '<string name="shell" value="cone"/>\n</shape>\n',
                        r"e.xml:2 <shape type=\"ellipsoidsmesh\">.*shell type 'cone' is "
                        r"not supported", name="e.xml")


def test08_image_mean_matches_mitsuba(mi):
    """The validation scene's image mean agrees with Mitsuba's (scenes/validation/
    ellipsoidsmesh.xml; assert_image_mean_matches)."""
    assert_image_mean_matches(mi, "ellipsoidsmesh.xml")
