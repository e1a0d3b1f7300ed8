"""``mesh_attribute`` against Mitsuba's: the attributes read from PLY files (names and
values), the texture's values at the points random rays hit, and its bad input."""
import numpy as np
import pytest

from gptrace.backend import Array3f
from gptrace.core.ray import Ray
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_plugin
from gptrace.readers.ply import read_ply

from .attribute_meshes import NAMES, _scene, grid_mesh

@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
def test01_ply_attributes_are_mitsubas(mi, tmp_path, fmt):
    """The attributes of a PLY file, their names, sizes and values, are those Mitsuba
    reads from it (``mi.traverse`` of its shape)."""
    path = grid_mesh(tmp_path, fmt)
    ours = read_ply(path).attributes
    mi.set_log_level(mi.LogLevel.Error)   # its warnings about the left-out properties
    params = mi.traverse(mi.load_dict({"type": "ply", "filename": str(path)}))
    mi.set_log_level(mi.LogLevel.Warn)
    theirs = {k: np.array(params[k]) for k in params.keys()
              if k.startswith(("vertex_", "face_")) and k not in
              ("vertex_positions", "vertex_normals", "vertex_texcoords")}
    assert sorted(ours) == sorted(theirs) == sorted(NAMES)
    for k, a in ours.items():
        np.testing.assert_array_equal(a.ravel(), theirs[k].ravel(), err_msg=k)


def test02_polygon_attributes_go_to_each_triangle(tmp_path):
    """A face attribute of a quad (fan-triangulated here; Mitsuba reads triangles only)
    belongs to both of its triangles."""
    p = tmp_path / "quad.ply"
    p.write_text("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                 "property float w_x\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n"
                 "4 0 1 2 3 0.25\n3 1 4 2 0.75\n")
    assert read_ply(p).attributes["face_w"].ravel().tolist() == [0.25, 0.25, 0.75]


def ray_values(mi, path, texture, n=4096):
    """(ours, Mitsuba's, hits): ``eval`` (3, n) and ``eval_1`` (n,) of ``texture`` in
    both renderers at the points ``n`` random rays hit in :func:`_scene` of the mesh at
    ``path``, and the lanes (the sphere's, counted apart) where both hit the same
    triangle."""
    ours = load_dict(_scene(path, texture))
    mi.set_log_level(mi.LogLevel.Error)
    theirs = mi.load_dict(_scene(path, texture, mi))
    mi.set_log_level(mi.LogLevel.Warn)
    rng = np.random.default_rng(4)
    o = np.stack([rng.uniform(-1.5, 1.5, n), rng.uniform(-1.5, 1.5, n), np.full(n, 4.0)])
    d = np.stack([rng.uniform(-0.1, 0.1, n), rng.uniform(-0.1, 0.1, n), -np.ones(n)])
    d /= np.linalg.norm(d, axis=0)
    si = ours.ray_intersect(Ray(Array3f(*o), Array3f(*d), np.inf))
    si_mi = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*o), mi.Vector3f(*d)))
    tex, tex_mi = ours.bsdfs.bsdfs[0].reflectance, mi.load_dict(texture)
    hit = np.array(si.valid) & np.array(si_mi.is_valid())
    on_mesh = hit & (np.array(si_mi.t) > 3.0)   # the sphere lies nearer
    same = hit & (~on_mesh | (np.array(si.prim) == np.array(si_mi.prim_index)))
    assert same.sum() > 0.99 * hit.sum() and on_mesh.sum() > n // 4 and \
        (same & ~on_mesh).sum() > n // 80
    values = [(np.broadcast_to(np.array(tex.eval(si)), (3, n)),
               np.broadcast_to(np.array(tex.eval_1(si)), (n,))),
              (np.array(tex_mi.eval(si_mi)), np.array(tex_mi.eval_1(si_mi)))]
    return values[0], values[1], same


@pytest.mark.parametrize("name", NAMES + ["vertex_flow"])
def test03_texture_matches_mitsuba_on_random_rays(mi, tmp_path, name):
    """``eval`` and ``eval_1`` (scale 2) at the points 4096 random rays hit, on a placed
    mesh and on a sphere (which has no attributes), and of an attribute the mesh has not
    (``vertex_flow``, left out): equal to Mitsuba's to 1e-5 relative
    and absolute (largest measured 1.2e-6, vertex attributes, whose barycentrics both
    recompute from the hit point; face attributes exact), on the lanes where both
    renderers hit the same triangle (all but those within float error of an edge);
    AMD EPYC (AVX2), znver3 code and the forced avx2 target alike."""
    texture = {"type": "mesh_attribute", "name": name, "scale": 2.0}
    (ours, ours_1), (theirs, theirs_1), same = ray_values(mi, grid_mesh(tmp_path), texture)
    np.testing.assert_allclose(ours[:, same], theirs[:, same], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(ours_1[same], theirs_1[same], rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("d,message", [
    ({"type": "mesh_attribute", "name": "color"},
     "invalid mesh attribute name 'color': it must start with 'vertex_' or 'face_'"),
    ({"type": "mesh_attribute"}, "name")])
def test04_bad_name_rejected_as_by_mitsuba(mi, d, message):
    with pytest.raises(Exception):
        mi.load_dict(d)
    with pytest.raises(SceneError, match=r"texture 'mesh_attribute': .*" + message):
        load_plugin({"type": "diffuse", "reflectance": d})


def test05_no_mean_for_plastic(mi, tmp_path):
    """Mitsuba's plastic needs its texture's mean, which a mesh attribute has not: both
    refuse it, gptrace naming the texture."""
    texture = {"type": "mesh_attribute", "name": "vertex_color"}
    with pytest.raises(Exception, match="mean"):
        mi.load_dict({"type": "plastic", "diffuse_reflectance": texture})
    with pytest.raises(SceneError, match=r"mesh_attribute 'vertex_color' has no mean"):
        load_plugin({"type": "plastic", "diffuse_reflectance": texture})


def test06_bad_name_in_a_file_names_file_and_element(tmp_path):
    """From a scene file, the error names the file, the line of the texture's element,
    the parameter and its value."""
    from gptrace.loader import load_file
    path = tmp_path / "attr.xml"
    path.write_text('<scene version="3.0.0">\n<shape type="ply">\n'
                    f'<string name="filename" value="{grid_mesh(tmp_path)}"/>\n'
                    '<bsdf type="diffuse">\n<texture type="mesh_attribute" name="reflectance">\n'
                    '<string name="name" value="colour"/>\n</texture>\n</bsdf>\n</shape>\n'
                    '</scene>\n')
    with pytest.raises(SceneError, match=r"attr.xml:5 <texture type=\"mesh_attribute\">.*"
                                         r"invalid mesh attribute name 'colour'"):
        load_file(path)
