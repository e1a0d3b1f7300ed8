"""``mesh_attribute`` in the spectral and mono variants against Mitsuba 3.9.1's
``llvm_ad_spectral`` and ``llvm_ad_mono``: ``eval`` and ``eval_1`` at the points random
rays hit (every kind of attribute of :func:`~.attribute_meshes.grid_mesh`, a PLY colour
with values above 1, a three-channel attribute that is not a colour), at random
wavelengths.

Measured (an AVX-512 Xeon), on the lanes where both hit the same triangle: spectral
within 3.5e-5 of Mitsuba's values up to 2 (the sRGB model's fits of PLY colours,
gptrace's table against Mitsuba's), coefficients given as such within 1.8e-7; mono
within 1.2e-6; eval_1 alike in both.
"""
import numpy as np
import pytest

from gptrace.backend import Array3f, Array4f
from gptrace.core import variant
from gptrace.core.ray import Ray
from gptrace.loader import load_dict

from tests.variant_mitsuba import mi_variant  # noqa: F401  (fixture)
from ..materials.spectral_pairs import wavelengths
from .attribute_meshes import NAMES, _scene, grid_mesh, write_ply

N = 4096


def odd_mesh(folder):
    """A 2-triangle PLY with a vertex colour above 1 (``u_r``), a three-channel ``dir``
    attribute (``_x _y _z``: not a colour) and face colours."""
    rng = np.random.default_rng(1)
    vertex = [("x", "float", np.array([-1.0, 1, -1, 1])),
              ("y", "float", np.array([-1.0, -1, 1, 1])), ("z", "float", np.zeros(4))]
    vertex += [(f"dir_{c}", "float", rng.random(4)) for c in "xyz"]
    vertex += [("u_r", "float", rng.random(4) * 3), ("u_g", "float", rng.random(4)),
               ("u_b", "float", rng.random(4))]
    face = [(c, "float", rng.random(2)) for c in "rgb"]
    faces = np.array([[0, 1, 3], [0, 3, 2]])
    return write_ply(folder / "odd.ply", "ascii", vertex, face, faces)


def values_both(mi_variant, path, texture, seed=4):
    """(ours, Mitsuba's) ``eval`` (n, k) and ``eval_1`` (n,) at the points n random rays
    hit in :func:`_scene`, and the lanes where both hit the same triangle."""
    mi, name = mi_variant
    ours = load_dict(_scene(path, texture), variant=name)
    mi.set_log_level(mi.LogLevel.Error)
    theirs = mi.load_dict(_scene(path, texture, mi))
    mi.set_log_level(mi.LogLevel.Warn)
    rng = np.random.default_rng(seed)
    o = np.stack([rng.uniform(-1.5, 1.5, N), rng.uniform(-1.5, 1.5, N), np.full(N, 4.0)])
    d = np.stack([rng.uniform(-0.1, 0.1, N), rng.uniform(-0.1, 0.1, N), -np.ones(N)])
    d /= np.linalg.norm(d, axis=0)
    wl = np.ascontiguousarray(wavelengths(N, seed + 1).T)
    with variant.using(name):
        si = ours.ray_intersect(Ray(Array3f(*o), Array3f(*d), np.inf))
        si_mi = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*o), mi.Vector3f(*d)))
        if name == "spectral":
            si.wavelengths, si_mi.wavelengths = Array4f(*wl), mi.Spectrum(*wl)
        tex = ours.bsdfs.bsdfs[0].reflectance
        width = 4 if name == "spectral" else 1
        value = np.broadcast_to(np.array(tex.eval(si)), (width, N))
        value_1 = np.broadcast_to(np.array(tex.eval_1(si)), (N,))
    tex_mi = mi.load_dict(texture)   # it reads the attribute of the shape hit
    ref, ref_1 = np.array(tex_mi.eval(si_mi)), np.array(tex_mi.eval_1(si_mi))
    hit = np.array(si.valid) & np.array(si_mi.is_valid())
    on_mesh = hit & (np.array(si_mi.t) > 3.0)   # the sphere lies nearer
    same = hit & (~on_mesh | (np.array(si.prim) == np.array(si_mi.prim_index)))
    assert same.sum() > 0.99 * hit.sum() and on_mesh.sum() > N // 4
    return (value, value_1), (np.broadcast_to(ref, (width, N)), ref_1), same


pytestmark = pytest.mark.filterwarnings("ignore:.*the mono variant records pixel_format")


@pytest.mark.parametrize("name", NAMES + ["vertex_flow"])
def test01_grid_attributes_match_mitsuba(mi_variant, tmp_path, name):
    """Colours (float and 8-bit: the latter above 1, clamped in spectral), one-channel
    attributes and one the mesh has not, scale 2."""
    texture = {"type": "mesh_attribute", "name": name, "scale": 2.0}
    (v, v1), (r, r1), same = values_both(mi_variant, grid_mesh(tmp_path), texture)
    np.testing.assert_allclose(v[:, same], r[:, same], rtol=1e-4, atol=2e-5)
    np.testing.assert_allclose(v1[same], r1[same], rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("name", ["vertex_dir", "vertex_u_color", "face_color"])
def test02_odd_attributes_match_mitsuba(mi_variant, tmp_path, name):
    """A vertex colour above 1 and a three-channel attribute Mitsuba takes for sRGB
    coefficients in spectral (its values as they are)."""
    texture = {"type": "mesh_attribute", "name": name}
    (v, v1), (r, r1), same = values_both(mi_variant, odd_mesh(tmp_path), texture)
    np.testing.assert_allclose(v[:, same], r[:, same], rtol=1e-4, atol=2e-5)
    np.testing.assert_allclose(v1[same], r1[same], rtol=1e-5, atol=1e-5)
