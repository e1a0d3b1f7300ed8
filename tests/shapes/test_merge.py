"""``merge``: which child meshes it merges, the merged meshes' interactions and area
samples, its bad input, and its render, against Mitsuba's ``merge``."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_dict
from gptrace.validation.suite import SCENES

from ..adapters import (assert_interactions_match, assert_shape_sampling_matches,
                        intersect_both, load_both, random_rays, unit)
from ..sensors.helpers import image_means
from .meshes import write_grid_obj
from .scene_files import assert_file_refused

MAT = {"type": "diffuse", "id": "mat", "reflectance": 0.4}
REF = {"type": "ref", "id": "mat"}


def members(grid: str, flip: bool = False) -> dict:
    """Two bumpy grids and a cube sharing the BSDF ``mat`` (all with normals and uvs:
    one merged mesh), a cube with a BSDF of its own and a sphere (handed on)."""
    f = {"flip_normals": True} if flip else {}
    return {
        "g1": {"type": "obj", "filename": grid, "bsdf": REF, **f,
               "to_world": rotate(unit([1, 0.3, 0.2]), 50) @ scale(0.8)},
        "g2": {"type": "obj", "filename": grid, "bsdf": REF, **f,
               "to_world": translate([1.5, 0.2, -0.4]) @ rotate([0, 1, 0], 70) @ scale(0.6)},
        "c1": {"type": "cube", "bsdf": REF, **f,
               "to_world": translate([-1.2, 0.5, 0.6]) @ rotate([1, 1, 0], 25) @ scale(0.3)},
        "c2": {"type": "cube", "bsdf": {"type": "diffuse"},
               "to_world": translate([0.4, -1.1, 0.3]) @ scale(0.25)},
        "s": {"type": "sphere", "center": [-0.5, 1.1, -0.5], "radius": 0.3},
    }


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    return write_grid_obj(tmp_path_factory.mktemp("merge") / "grid.obj")


@pytest.fixture(scope="module", params=["plain", "flipped"])
def scenes(mi, grid, request):
    return load_both(mi, {"mat": MAT, "m": {"type": "merge",
                                            **members(grid, request.param == "flipped")}})


def layout(shapes):
    """The sorted face counts of the mesh shapes (0 for an analytic shape)."""
    return sorted(s.data.face_count if s.is_mesh else 0 for s in shapes)


def mi_layout(shapes):
    return sorted(s.face_count() if s.is_mesh() else 0 for s in shapes)


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame, uv, dp_du, dp_dv and wi agree with Mitsuba's merged
    scene on random rays, with the members unflipped and all flipped."""
    ours, theirs = scenes
    lo, hi = ours.shapes.bbox()
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, lo, hi))
    assert_interactions_match(si, ref, scale=float(np.max(hi - lo)))


def test02_merges_what_mitsuba_merges(scenes):
    """The members sharing ``mat`` become one mesh of all their faces (2 x 40 + 12), the
    rest are handed on: Mitsuba's shapes, face count by face count."""
    ours, theirs = scenes
    assert layout(ours.shapes.shapes) == mi_layout(theirs.shapes()) == [0, 12, 92]


@pytest.mark.parametrize("change, expected", [("no-bsdf", [0, 12, 12, 40, 40]),
                                              ("face-normals", [0, 12, 40, 52]),
                                              ("no-normals-uvs", [0, 12, 80, 80])])
def test03_group_keys_are_mitsubas(mi, grid, change, expected):
    """Meshes without a BSDF (each has a default one of its own), and meshes that differ
    in face_normals or in having vertex normals and uvs, are not merged: the same shapes as Mitsuba's."""
    m = members(grid)
    if change == "no-bsdf":
        for k in ("g1", "g2"):
            del m[k]["bsdf"]
    elif change == "face-normals":
        m["g2"]["face_normals"] = True
    else:
        # An icosphere of 80 faces, without vertex normals and uvs.
        m["c1"] = {"type": "obj", "filename": str(SCENES / "meshes" / "icosphere.obj"),
                   "bsdf": REF}
    ours, theirs = load_both(mi, {"mat": MAT, "m": {"type": "merge", **m}})
    assert layout(ours.shapes.shapes) == mi_layout(theirs.shapes()) == expected


def test04_merged_area_sampling_matches_mitsuba(mi, grid):
    """A merged mesh is sampled uniformly by area over all its members: from points
    around it, gptrace's directions' densities are Mitsuba's ``pdf_direction`` on its
    merged mesh, and conversely."""
    m = {k: v for k, v in members(grid).items() if k in ("g1", "g2", "c1")}
    ours, theirs = load_both(mi, {"mat": MAT, "m": {"type": "merge", **m}})
    assert len(ours.shapes.shapes) == len(theirs.shapes()) == 1
    lo, hi = ours.shapes.bbox()
    ref_p = np.random.default_rng(4).uniform(lo - 0.5, hi + 0.5, (3000, 3))
    assert_shape_sampling_matches(mi, ours, theirs, ref_p)


@pytest.mark.parametrize("params, message", [
    ({"to_world": scale(2)}, r"unsupported parameter\(s\) 'to_world'"),
    ({"flip_normals": True}, r"unsupported parameter\(s\) 'flip_normals'"),
    ({"b": {"type": "diffuse"}}, r"a merge holds shapes only \(got 'diffuse' 'b'\)"),
    ({"g": {"type": "shapegroup", "c": {"type": "cube"}}},
     r"a merge cannot hold a shapegroup \('g'\)"),
    ({"c2": {"type": "cube", "bsdf": REF, "flip_normals": True}},
     r"meshes 'c1' and 'c2' share a BSDF but differ in flip_normals \(False and True\)"),
])
def test05_bad_input(params, message):
    """What Mitsuba leaves unread on a merge, or refuses to merge (members of one group
    that differ in flip_normals), is refused, naming the value; so is a nested plugin
    that is not a mesh-like shape."""
    scene = {"type": "scene", "mat": MAT,
             "m": {"type": "merge", "c1": {"type": "cube", "bsdf": REF}, **params}}
    with pytest.raises(SceneError, match=message):
        load_dict(scene)


def test06_bad_input_in_a_file_names_file_and_element(tmp_path):
    """From a scene file, the error names the file, the line of the merge's element and
    the two meshes."""
    assert_file_refused(tmp_path, '<bsdf type="diffuse" id="mat"/>\n<shape type="merge">\n'
                        '<shape type="cube" id="a"><ref id="mat"/></shape>\n'
                        '<shape type="cube" id="b"><ref id="mat"/>'
                        '<boolean name="flip_normals" value="true"/></shape>\n</shape>\n',
                        r"merge.xml:3 <shape type=\"merge\">.*meshes 'a' and 'b' share a "
                        r"BSDF but differ in flip_normals", name="merge.xml")


def test07_image_mean_matches_mitsuba(mi):
    """The validation scene (scenes/validation/merge.xml) at 32 x 32 pixels, 8 passes of
    4 spp a side: image means within 5 standard errors (tests/shapes/test_renders.py)."""
    (ours, theirs), (se_ours, se_theirs) = image_means(mi, SCENES / "merge.xml", spp=4,
                                                       passes=8)
    t = (ours - theirs) / np.hypot(se_ours, se_theirs)
    print(f"merge: {ours:.5g} vs {theirs:.5g}, t = {t:.2f}")
    assert abs(t) < 5.0, f"mean {ours:.5g} vs Mitsuba's {theirs:.5g} (t = {t:.2f})"
