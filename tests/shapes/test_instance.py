"""``instance`` and ``shapegroup``: instanced meshes' interactions and shadow rays against
Mitsuba's, the memory many instances take, and bad input."""
import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_file
from gptrace.scenes import HERE as SCENES

from ..adapters import (array3, assert_interactions_match, columns, intersect_both, load_both,
                        random_rays, unit)
from .meshes import write_grid_obj

ICOSPHERE = str(SCENES / "validation" / "meshes" / "icosphere.obj")  # 80 triangles
GRID_ALBEDO, BALL_ALBEDO = 0.2, 0.7


@pytest.fixture(scope="module")
def grid_obj(tmp_path_factory):
    """A bumpy 12 x 12 grid with uvs and vertex normals: 242 triangles, more than the
    unrolled test takes, so its group has a BVH."""
    return write_grid_obj(tmp_path_factory.mktemp("instances") / "grid.obj", nx=12, ny=12)


def diffuse(albedo: float) -> dict:
    return {"type": "diffuse", "reflectance": albedo}


def instances(group: dict, n: int, seed: int = 0) -> dict:
    """A scene of ``group`` (id "g") and ``n`` instances of it: turned, scaled unevenly,
    every third mirrored (a negative scale), scattered over [-2, 2]³."""
    rng = np.random.default_rng(seed)
    scene = {"g": {"type": "shapegroup", "id": "g", **group}}
    for k in range(n):
        s = rng.uniform(0.5, 1.5, 3) * (-1 if k % 3 == 0 else 1)
        m = translate(rng.uniform(-2, 2, 3)) @ rotate(unit(rng.normal(size=3)),
                                                      float(rng.uniform(0, 180))) @ scale(s)
        scene[f"i{k}"] = {"type": "instance", "g": {"type": "ref", "id": "g"}, "to_world": m}
    return scene


def groups(grid: str) -> dict:
    """The groups compared: a mesh of a few triangles (tested unrolled in each instance)
    and two meshes with their own BSDFs, one with uvs and vertex normals (a BVH)."""
    ball = {"type": "obj", "filename": ICOSPHERE, "bsdf": diffuse(BALL_ALBEDO),
            "to_world": translate([0, 0, 1]) @ scale(0.4)}
    return {
        "unrolled": {"ball": ball},
        "bvh": {"grid": {"type": "obj", "filename": grid, "bsdf": diffuse(GRID_ALBEDO),
                         "to_world": scale([0.5, 0.5, 0.5])}, "ball": ball},
    }


@pytest.fixture(scope="module", params=["unrolled", "bvh"])
def scenes(mi, grid_obj, request):
    return load_both(mi, instances(groups(grid_obj)[request.param], 60))


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame, uv, dp_du, dp_dv and wi of 60 instances (turned,
    scaled unevenly, mirrored) agree with Mitsuba's on random rays: the ray carried
    into each instance, the group's BVH (or unrolled triangles) met there, and the
    interaction carried back."""
    ours, theirs = scenes
    si, ref = intersect_both(mi, ours, theirs, *random_rays(4000, *ours.shapes.bbox()))
    assert 0.3 < np.mean(np.asarray(si.valid)) < 0.9
    assert_interactions_match(si, ref, scale=4.0)  # the instances span about 4


def test02_interactions_name_the_groups_shape(mi, scenes):
    """A hit names the group's shape that was hit, so its BSDF applies: the albedo of the
    hit shape's BSDF is Mitsuba's on every common hit."""
    ours, theirs = scenes
    si, ref = intersect_both(mi, ours, theirs, *random_rays(2000, *ours.shapes.bbox(), seed=1))
    albedo = {id(s): GRID_ALBEDO if s.data.face_count > 80 else BALL_ALBEDO
              for s in ours.shapes.shapes if getattr(s, "instanced", False)}
    both = np.asarray(si.valid) & np.asarray(ref.is_valid())
    ours_albedo = np.array([albedo[id(ours.shapes.shapes[k])]
                            for k in np.asarray(si.shape)[both]])
    theirs_albedo = columns(ref.bsdf().eval_diffuse_reflectance(ref))[both, 0]
    assert both.sum() > 500
    assert np.allclose(ours_albedo, theirs_albedo, rtol=1e-6)


def test03_shadow_rays_match_mitsuba(mi, scenes):
    """Bounded rays: an instance blocks a ray (any-hit traversal) exactly where the
    closest-hit query finds a hit, and where Mitsuba's ``ray_test`` does (rays ending
    within 1e-4 of a surface left out)."""
    ours, theirs = scenes
    o, d = random_rays(4000, *ours.shapes.bbox(), seed=2)
    lo, hi = ours.shapes.bbox()
    dist = np.linalg.norm(o - (lo + hi) / 2, axis=1)
    maxt = (dist * np.random.default_rng(3).uniform(0.6, 1.4, len(o))).astype(np.float32)
    ray = Ray(array3(o), array3(d), Float(maxt))
    blocked = np.asarray(ours.shapes.occluded(ray))
    si = ours.shapes.intersect(Ray(array3(o), array3(d), dr.full(Float, dr.inf, len(o))))
    t = np.asarray(si.t)
    assert np.array_equal(blocked, np.asarray(si.valid) & (t < maxt))
    ref_ray = mi.Ray3f(mi.Point3f(*np.float32(o).T), mi.Vector3f(*np.float32(d).T))
    ref_ray.maxt = mi.Float(maxt)
    ref = np.asarray(theirs.ray_test(ref_ray))
    clear = ~np.asarray(si.valid) | (np.abs(t - maxt) > 1e-4 * dist)
    assert 0.1 < blocked.mean() < 0.9
    assert np.array_equal(blocked[clear], ref[clear])


def test04_thousand_instances_hold_one_copy(grid_obj):
    """1000 instances of a mesh keep one copy of its vertices, faces and BVH triangles
    (the device buffers of one instance's scene), plus two 3x4 matrices per instance
    and a BVH over the instances; the scene's own mesh buffer stays empty."""
    group = {"grid": {"type": "obj", "filename": grid_obj}}
    one = load_dict({"type": "scene", **instances(group, 1)}).shapes
    many = load_dict({"type": "scene", **instances(group, 1000)}).shapes
    g1, g = one.instances.groups[0].meshes, many.instances.groups[0].meshes
    assert g.n_triangles == 242 and many.n_triangles == 0
    for name in ("positions", "normals", "uvs", "faces", "tri_cdf"):
        assert dr.width(getattr(g, name)) == dr.width(getattr(g1, name)), name
    assert dr.width(g.positions) == 3 * 12 * 12
    assert dr.width(g.accel.tris) == dr.width(g1.accel.tris)
    assert dr.width(g.accel.nodes) == dr.width(g1.accel.nodes)
    assert dr.width(many.instances.to_world) == dr.width(many.instances.to_object) == 12_000
    top = many.instances.groups[0].bvh
    assert top.n_prims == 1000 and top.n_nodes < 1000


@pytest.mark.parametrize("scene, message", [
    ({"i": {"type": "instance"}}, "a reference to a 'shapegroup' must be specified"),
    ({"i": {"type": "instance", "bsdf": diffuse(0.5)}},
     "only a shapegroup can be specified in an instance .got 'diffuse' 'bsdf'."),
    ({"g": {"type": "shapegroup", "m": {"type": "cube"}},
      "i": {"type": "instance", "a": {"type": "ref", "id": "g"}, "b": {"type": "ref", "id": "g"}}},
     "only a single shapegroup can be specified per instance .got 2."),
    ({"g": {"type": "shapegroup", "m": {"type": "cube"}},
      "i": {"type": "instance", "a": {"type": "ref", "id": "g"}, "to_world": np.diag([1.0, 0, 1, 1])}},
     "'to_world' is not a transform .transform matrix is singular."),
    ({"i": {"type": "instance", "a": {"type": "ref", "id": "nowhere"}}},
     "reference to unknown id 'nowhere'"),
    ({"g": {"type": "shapegroup", "h": {"type": "shapegroup", "m": {"type": "cube"}}}},
     "nested instancing is not permitted .shape 'h' is of type 'shapegroup'."),
    ({"g": {"type": "shapegroup", "m": {"type": "cube"}},
      "h": {"type": "shapegroup", "i": {"type": "instance", "g": {"type": "ref", "id": "g"}}}},
     "nested instancing is not permitted .shape 'i' is of type 'instance'."),
    ({"g": {"type": "shapegroup", "m": {"type": "cube", "e": {"type": "area", "radiance": 1}}}},
     "instancing of emitters is not supported .shape 'm' carries one."),
    ({"g": {"type": "shapegroup", "s": {"type": "sphere"}}},
     "gptrace instances triangle meshes only .shape 's' is of type 'sphere'."),
    ({"g": {"type": "shapegroup", "b": diffuse(0.5)}},
     "a shapegroup holds shapes only .got 'diffuse' 'b'."),
    ({"g": {"type": "shapegroup"}}, "a shapegroup needs at least one shape"),
])
def test05_bad_input(scene, message):
    """Mitsuba's rules of what an instance and a shapegroup hold (and gptrace's limit,
    meshes only), each refused naming the element and the value."""
    with pytest.raises(SceneError, match=message):
        load_dict({"type": "scene", **scene})


def test06_bad_input_in_a_file_names_file_and_element(tmp_path):
    """From a scene file, the error names the file, the line of the group's element and
    the shape at fault."""
    path = tmp_path / "inst.xml"
    path.write_text('<scene version="3.0.0">\n<shape type="shapegroup" id="g">\n'
                    '<shape type="cube" id="lamp">\n<emitter type="area"/>\n</shape>\n'
                    '</shape>\n<shape type="instance"><ref id="g"/></shape>\n</scene>\n')
    with pytest.raises(SceneError, match=r"inst.xml:2 <shape type=\"shapegroup\" id=\"g\">: .*"
                                         r"instancing of emitters is not supported "
                                         r"\(shape 'lamp' carries one\)"):
        load_file(path)
