"""``instance`` and ``shapegroup``: the interactions and shadow rays of instanced meshes
and analytic shapes against Mitsuba's, what a hit names (the group's shape, its BSDF and
media), the memory many instances take, merges in groups, ``gptrace info``'s counts, and
bad input."""
import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_file
from gptrace.scenes import HERE as SCENES

from ..adapters import (array3, assert_interactions_match, columns, intersect_both, load_both,
                        random_directions, random_rays, unit)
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
    """The groups compared: a mesh of a few triangles (tested unrolled in each instance),
    two meshes with their own BSDFs, one with uvs and vertex normals (a BVH), and a
    sphere, a flipped disk and a cylinder beside a mesh."""
    ball = {"type": "obj", "filename": ICOSPHERE, "bsdf": diffuse(BALL_ALBEDO),
            "to_world": translate([0, 0, 1]) @ scale(0.4)}
    return {
        "unrolled": {"ball": ball},
        "analytic": {"sphere": {"type": "sphere", "center": [0.3, 0, 0.2], "radius": 0.5,
                                "bsdf": diffuse(BALL_ALBEDO)},
                     "disk": {"type": "disk", "bsdf": diffuse(GRID_ALBEDO), "flip_normals": True,
                              "to_world": translate([0, 0.2, -0.5]) @ rotate([1, 0, 0], 30)},
                     "tube": {"type": "cylinder", "p0": [-0.5, 0, 0], "p1": [0.5, 0.3, 0.2],
                              "radius": 0.3, "bsdf": diffuse(GRID_ALBEDO)},
                     "ball": ball},
        "bvh": {"grid": {"type": "obj", "filename": grid, "bsdf": diffuse(GRID_ALBEDO),
                         "to_world": scale([0.5, 0.5, 0.5])}, "ball": ball},
    }


@pytest.fixture(scope="module", params=["unrolled", "bvh", "analytic"])
def scenes(mi, grid_obj, request):
    return load_both(mi, instances(groups(grid_obj)[request.param], 60))


def test01_interaction_matches_mitsuba(mi, scenes):
    """t, p, n, the shading frame, uv, dp_du, dp_dv and wi of 60 instances (turned,
    scaled unevenly, mirrored) agree with Mitsuba's on random rays: the ray carried
    into each instance, the group's BVH (or unrolled triangles, or analytic shapes) met
    there, and the interaction carried back. Measured (AMD EPYC, AVX2): every field
    within 6.1e-5 of Mitsuba's (dp_du, a length; the unitless ones 4.2e-5), against
    2e-4 (8e-4 for lengths) compared."""
    ours, theirs = scenes
    o, d = random_rays(4000, *ours.shapes.bbox())
    # From inside the cloud of instances: from outside (10 to 20 away) the float32
    # rounding of far hits moves barycentrics on the small triangles by up to 1.4e-4
    # in both renderers, and Mitsuba's float32 quadratics of the analytic shapes lose
    # up to 3.5e-5 of the distance (test07).
    lo, hi = ours.shapes.bbox()
    o = np.random.default_rng(5).uniform(lo, hi, o.shape)
    si, ref = intersect_both(mi, ours, theirs, o, d)
    assert 0.2 < np.mean(np.asarray(si.valid)) < 0.95
    assert_interactions_match(si, ref, scale=4.0)  # the instances span about 4


def test02_interactions_name_the_groups_shape(mi, scenes):
    """A hit names the group's shape that was hit, so its BSDF applies: the albedo of the
    hit shape's BSDF is Mitsuba's on every common hit."""
    ours, theirs = scenes
    si, ref = intersect_both(mi, ours, theirs, *random_rays(2000, *ours.shapes.bbox(), seed=1))
    front = np.asarray(ours.bsdfs.front)   # each scene shape's front BSDF
    albedo = {id(s): float(ours.bsdfs.bsdfs[front[k]].reflectance.constant[0])
              for k, s in enumerate(ours.shapes.shapes) if getattr(s, "instanced", False)}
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
    ({"g": {"type": "shapegroup", "b": diffuse(0.5)}},
     "a shapegroup holds shapes only .got 'diffuse' 'b'."),
    ({"g": {"type": "shapegroup"}}, "a shapegroup needs at least one shape"),
    ({"h": {"type": "shapegroup", "m": {"type": "cube"}},
      "g": {"type": "shapegroup", "m": {"type": "merge", "i": {
          "type": "instance", "h": {"type": "ref", "id": "h"}}}}},
     "nested instancing is not permitted .shape 'm' holds an instance."),
])
def test05_bad_input(scene, message):
    """Mitsuba's rules of what an instance and a shapegroup hold, each refused naming
    the element and the value."""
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


def test07_distant_rays_meet_instanced_cylinders_exactly(mi, grid_obj):
    """From 10 to 20 away, hit distances on 60 instanced cylinders (turned, scaled
    unevenly, mirrored) are the float64 roots of the traced (float32) rays to 1e-5
    relative (measured on AVX2: 2.6e-6, the float32 transforms of the ray); Mitsuba's
    are within 1e-4 (measured: 3.5e-5: its float32 quadratic in the instance's scaled
    space cancels). This is why test01 compares analytic shapes from nearer."""
    tube = groups(grid_obj)["analytic"]["tube"]
    ours, theirs = load_both(mi, instances({"tube": tube}, 60))
    o, d = random_rays(1000, *ours.shapes.bbox())
    si, ref = intersect_both(mi, ours, theirs, o, d)
    o, d = np.float32(o).astype(np.float64), np.float32(d).astype(np.float64)  # as traced
    placed = [s for s in ours.shapes.shapes if getattr(s, "is_instance", False)]
    cyl = placed[0].group.shapes[0]
    q, origin = np.column_stack([cyl.q_x, cyl.q_y, cyl.q_z]), np.asarray(cyl.origin)
    exact = np.full(len(o), np.inf)
    for inst in placed:   # the nearest root in float64, instance by instance
        inv = np.linalg.inv(inst.to_world)
        ol = (o @ inv[:3, :3].T + inv[:3, 3] - origin) @ q
        dl = d @ inv[:3, :3].T @ q
        a = dl[:, 0] ** 2 + dl[:, 1] ** 2
        b = dl[:, 0] * ol[:, 0] + dl[:, 1] * ol[:, 1]
        disc = b * b - a * (ol[:, 0] ** 2 + ol[:, 1] ** 2 - cyl.radius ** 2)
        for sign in (-1, 1):
            t = (-b + sign * np.sqrt(np.maximum(disc, 0))) / a
            z = ol[:, 2] + dl[:, 2] * t
            ok = (disc >= 0) & (t > 0) & (z >= 0) & (z <= cyl.length) & (t < exact)
            exact = np.where(ok, t, exact)
    hit = np.isfinite(exact) & np.asarray(si.valid) & np.asarray(ref.is_valid())
    assert hit.sum() > 300
    t, t_ref = np.asarray(si.t, np.float64)[hit], np.asarray(ref.t, np.float64)[hit]
    err, err_ref = (np.max(np.abs(x - exact[hit]) / exact[hit]) for x in (t, t_ref))
    print(f"relative error of t: gptrace {err:.2g}, Mitsuba {err_ref:.2g}")
    assert err < 1e-5
    assert err_ref < 1e-4


def test08_group_shapes_keep_their_media():
    """A group's shape binds its media at its own scene index, and a ray that meets an
    instance of it names that shape, so the medium inside applies there."""
    scene = load_dict({"type": "scene", "g": {"type": "shapegroup", "id": "g",
                       "m": {"type": "cube", "interior": {"type": "homogeneous"}}},
                       "i": {"type": "instance", "g": {"type": "ref", "id": "g"},
                             "to_world": translate([0, 0, 5])}})
    member = next(k for k, s in enumerate(scene.shapes.shapes) if getattr(s, "instanced", False))
    assert np.asarray(scene.media.interior).tolist()[member] == 0
    si = scene.ray_intersect(Ray(array3([[0, 0, 0]]), array3([[0, 0, 1]]),
                                 dr.full(Float, dr.inf, 1)))
    assert bool(si.valid[0]) and int(si.shape[0]) == member
    assert float(si.t[0]) == pytest.approx(4.0, abs=1e-6)


def test09_info_counts_what_instances_render():
    """``gptrace info`` counts each instance's group (9 of an 80-triangle icosphere, a
    12-triangle cube and a cylinder) and not the group on its own."""
    from gptrace.readers.xml import load_xml
    from gptrace.tools.info import describe
    path = SCENES / "validation" / "instances-few.xml"
    info = describe(load_xml(str(path)), str(path))
    assert not info["unsupported"] and not info["errors"]
    assert info["triangles"] == 2 * 2 + 9 * (80 + 12)   # the floor and light, 2 each
    assert info["analytic_shapes"] == 9


def test10_a_merge_in_a_group(mi):
    """A merge in a shapegroup hands on its shapes (two cubes sharing a BSDF become one
    mesh, a sphere stays itself): 20 instances of it agree with Mitsuba's on random
    rays from inside their cloud."""
    red = {"type": "diffuse", "id": "red", "reflectance": 0.3}
    cube = {"type": "cube", "bsdf": {"type": "ref", "id": "red"}}
    group = {"m": {"type": "merge", "a": cube,
                   "b": dict(cube, to_world=translate([2.5, 0, 0]) @ scale(0.5)),
                   "s": {"type": "sphere", "center": [0, 2.5, 0], "radius": 0.5}}}
    ours, theirs = load_both(mi, {"red": red, **instances(group, 20)})
    members = [s for s in ours.shapes.shapes if getattr(s, "instanced", False)]
    assert sorted(type(s).__name__ for s in members) == ["MergedMesh", "Sphere"]
    lo, hi = ours.shapes.bbox()
    o = np.random.default_rng(5).uniform(lo, hi, (4000, 3))
    si, ref = intersect_both(mi, ours, theirs, o, random_directions(4000, 6))
    assert_interactions_match(si, ref, scale=6.0)   # the instances span about 6
