"""``mesh_attribute`` textures on a shapegroup's mesh, seen through its instances, against
Mitsuba 3.9.1's: face attributes on every instance, vertex attributes on an instance
placed by the identity and, on a turned and mirrored one, against Mitsuba's value on the
same mesh placed outside a group (Mitsuba's own instanced value there is off: it takes
the barycentrics of the world point against the group-space corners); and a mesh outside
any group beside them."""
import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate
from gptrace.scenes import HERE as SCENES

from ..adapters import intersect_both, load_both
from ..textures.attribute_meshes import grid_mesh

#: The turned, unevenly scaled and mirrored instance; the identity one; the plain mesh.
TURNED = translate([2.6, 0.1, 0.0]) @ rotate([1, 0, 0], -20) @ rotate([0, 0, 1], 30) \
    @ scale([-0.9, 0.8, 1.1])
PLAIN = translate([-2.6, 0.0, 0.0])
FACES = 32   # the grid's triangles


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    return str(grid_mesh(tmp_path_factory.mktemp("instance-attributes")))


def _bsdf(name: str) -> dict:
    return {"type": "diffuse", "reflectance": {"type": "mesh_attribute", "name": name,
                                               "scale": 2.0}}


def _scene(grid: str, name: str, turned_placed: bool = False) -> dict:
    """The grid mesh with attribute ``name`` as its reflectance, in a group placed by the
    identity and by :data:`TURNED` (or, ``turned_placed``, that copy a plain mesh placed
    by it), and a plain mesh at :data:`PLAIN`."""
    mesh = {"type": "ply", "filename": grid, "bsdf": _bsdf(name)}
    scene = {"g": {"type": "shapegroup", "id": "g", "m": dict(mesh)},
             "a": {"type": "instance", "g": {"type": "ref", "id": "g"}},
             "plain": {**mesh, "to_world": PLAIN}}
    if turned_placed:
        scene["b"] = {**mesh, "to_world": TURNED}
    else:
        scene["b"] = {"type": "instance", "g": {"type": "ref", "id": "g"}, "to_world": TURNED}
    return scene


def _rays(n: int = 6000, seed: int = 3):
    """Rays from above, nearly straight down, over the three copies."""
    rng = np.random.default_rng(seed)
    o = np.stack([rng.uniform(-3.7, 3.7, n), rng.uniform(-1.3, 1.3, n), np.full(n, 4.0)], 1)
    d = np.stack([rng.uniform(-0.05, 0.05, n), rng.uniform(-0.05, 0.05, n), -np.ones(n)], 1)
    return o, d / np.linalg.norm(d, axis=1, keepdims=True)


def _values(mi, scenes, name: str):
    """(ours (n, 3), ours eval_1, Mitsuba's (n, 3), its eval_1, the lanes where both hit
    the same triangle, each lane's copy: 0 plain, 1 identity instance, 2 turned)."""
    ours, theirs = scenes
    o, d = _rays()
    si, ref = intersect_both(mi, ours, theirs, o, d)
    tex, tex_mi = ours.bsdfs.bsdfs[0].reflectance, mi.load_dict(_bsdf(name)["reflectance"])
    # gptrace's plain meshes number their triangles in one merged buffer, Mitsuba's each.
    same = np.array(si.valid) & np.array(ref.is_valid()) & \
        (np.array(si.prim) % FACES == np.array(ref.prim_index))
    x = np.array(ref.p)[0]
    copy = np.where(x < -1.3, 0, np.where(x < 1.3, 1, 2))
    n = len(o)   # a texture that no mesh has gives one 0 for every lane
    out = (np.broadcast_to(np.array(tex.eval(si)).T, (n, 3)),
           np.broadcast_to(np.array(tex.eval_1(si)), (n,)),
           np.array(tex_mi.eval(ref)).T, np.array(tex_mi.eval_1(ref)), same, copy)
    for k in range(3):   # every copy is hit, nearly everywhere alike
        assert (same & (copy == k)).sum() > 500
    assert same.sum() > 0.99 * (np.array(si.valid) | np.array(ref.is_valid())).sum()
    return out


def _load(mi, grid, name, turned_placed=False):
    mi.set_log_level(mi.LogLevel.Error)   # the PLY's left-out properties
    scenes = load_both(mi, _scene(grid, name, turned_placed))
    mi.set_log_level(mi.LogLevel.Warn)
    return scenes


@pytest.mark.parametrize("name", ["face_color", "face_id"])
def test01_face_attributes_match_mitsuba_on_every_instance(mi, grid, name):
    """A face attribute (scale 2) at 6000 random hits, on both instances and the plain
    mesh: equal to Mitsuba's (a face's value, exact)."""
    ours, ours_1, theirs, theirs_1, same, _ = _values(mi, _load(mi, grid, name), name)
    np.testing.assert_array_equal(ours[same], theirs[same])
    np.testing.assert_array_equal(ours_1[same], theirs_1[same])


@pytest.mark.parametrize("name", ["vertex_color", "vertex_density", "vertex_tint_color"])
def test02_vertex_attributes_match_mitsuba(mi, grid, name):
    """A vertex attribute (scale 2), interpolated at the hit, equal to Mitsuba's to 1e-5
    on the instance placed by the identity and on the plain mesh beside it (largest
    measured 2.0e-6); on the turned, mirrored instance equal to Mitsuba's on the same mesh
    placed there outside a group (3.1e-6), where Mitsuba's instanced values run from -11
    to 13 (its barycentrics of the world point against the group-space corners)."""
    ours, ours_1, theirs, theirs_1, same, copy = _values(mi, _load(mi, grid, name), name)
    _, _, placed, placed_1, same_placed, _ = _values(mi, _load(mi, grid, name, True), name)
    near = same & (copy < 2)
    np.testing.assert_allclose(ours[near], theirs[near], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(ours_1[near], theirs_1[near], rtol=1e-5, atol=1e-5)
    turned = same & same_placed & (copy == 2)
    np.testing.assert_allclose(ours[turned], placed[turned], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(ours_1[turned], placed_1[turned], rtol=1e-5, atol=1e-5)
    assert np.abs(theirs[turned] - placed[turned]).max() > 0.1


def test03_missing_attribute_is_zero_everywhere(mi, grid):
    """An attribute no mesh has (``vertex_flow``, left out of the PLY) is 0 on every copy,
    as in Mitsuba."""
    ours, ours_1, theirs, theirs_1, same, _ = _values(mi, _load(mi, grid, "vertex_flow"),
                                                      "vertex_flow")
    assert not ours[same].any() and not ours_1[same].any()
    assert not theirs[same].any() and not theirs_1[same].any()


def test04_attribute_only_in_the_group(mi, grid):
    """The attribute on the group's mesh alone (the plain mesh an icosphere without
    attributes): the instances' values are the group's, the plain shape's 0, as
    Mitsuba's on the identity instance."""
    scene = _scene(grid, "vertex_color")
    scene["plain"] = {"type": "obj", "to_world": PLAIN @ scale(0.8), "bsdf": _bsdf("vertex_color"),
                      "filename": str(SCENES / "validation" / "meshes" / "icosphere.obj")}
    mi.set_log_level(mi.LogLevel.Error)
    ours, theirs = load_both(mi, scene)
    mi.set_log_level(mi.LogLevel.Warn)
    o, d = _rays()
    si, ref = intersect_both(mi, ours, theirs, o, d)
    tex = ours.bsdfs.bsdfs[0].reflectance
    tex_mi = mi.load_dict(_bsdf("vertex_color")["reflectance"])
    value, value_mi = np.array(tex.eval(si)).T, np.array(tex_mi.eval(ref)).T
    x = np.array(ref.p)[0]
    hit = np.array(si.valid) & np.array(ref.is_valid())
    plain = hit & (x < -1.3)
    ident = hit & (x > -1.3) & (x < 1.3) & (np.array(si.prim) == np.array(ref.prim_index))
    assert plain.sum() > 300 and ident.sum() > 500
    assert not value[plain].any() and not value_mi[plain].any()
    np.testing.assert_allclose(value[ident], value_mi[ident], rtol=1e-5, atol=1e-5)
    assert value[ident].max() > 0.5
