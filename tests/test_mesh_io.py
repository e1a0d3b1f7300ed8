"""Mesh readers and load-time mesh processing against Mitsuba 3's own loaders."""
from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest

import gptrace  # noqa: F401  (sets up the LLVM library path before mitsuba loads)
from gptrace.readers.mesh import MeshData, finalize, recompute_vertex_normals
from gptrace.shapes.cube import cube_mesh
from gptrace.shapes.rectangle import rectangle_mesh
from gptrace.readers.obj import read_obj
from gptrace.readers.ply import read_ply
from gptrace.readers.serialized import mesh_count, read_serialized

mi = pytest.importorskip("mitsuba")
mi.set_variant("llvm_ad_rgb")

REPO = Path(__file__).resolve().parents[1]


def _scenes_root() -> Path | None:
    cands = [os.environ.get("GPTRACE_SCENES"), REPO / "shared" / "scenes",
             REPO.parent / "shared" / "scenes"]
    for c in cands:
        if c and Path(c).is_dir():
            return Path(c)
    return None


SCENES = _scenes_root()
needs_scenes = pytest.mark.skipif(SCENES is None, reason="shared scene collection not found")


def _rel(*parts: str) -> Path:
    return SCENES.joinpath(*parts) if SCENES is not None else Path(*parts)


CBOX = ["back", "ceiling", "floor", "greenwall", "largebox", "luminaire", "redwall",
        "smallbox"]
OBJ_FILES = ([_rel("mi-cbox", "scenes", "cbox", "meshes", f"cbox_{n}.obj") for n in CBOX]
             + [_rel("mi-docs-veach-mis", "docs", "scenes", "meshes", "veach", f"{n}.obj")
                for n in ("floor", "plate1", "plate2", "plate3", "plate4")])
PLY_FILES = [_rel("mi-tut-teapot", "scenes", "meshes", "teapot.ply")]
SERIALIZED = _rel("mi-matpreview", "scenes", "matpreview", "matpreview.serialized")
SERIALIZED_INDICES = [0, 1, 2]  # the shape_index values matpreview.xml uses

# A rotation, a non-uniform scale and a translation: normals must use the inverse transpose.
TO_WORLD = np.array([[0.0, -2.0, 0.0, 1.0],
                     [1.5, 0.0, 0.3, -2.0],
                     [0.0, 0.0, 0.7, 0.5],
                     [0.0, 0.0, 0.0, 1.0]])


def _mi_mesh(props: dict):
    shape = mi.load_dict(props)
    p = mi.traverse(shape)

    def buf(key, dim):
        if key not in p.keys():
            return None
        a = np.array(p[key], dtype=np.float64)
        return a.reshape(-1, dim) if a.size else None

    faces = np.array(p["faces"], dtype=np.int64).reshape(-1, 3)
    return MeshData(buf("vertex_positions", 3), faces, buf("vertex_normals", 3),
                    buf("vertex_texcoords", 2))


def _assert_same(ours: MeshData, ref: MeshData, pos_tol=1e-5, n_tol=2e-5):
    assert ours.vertex_count == ref.vertex_count
    np.testing.assert_array_equal(ours.faces, ref.faces)
    scale = max(1.0, float(np.abs(ref.positions).max()))
    np.testing.assert_allclose(ours.positions, ref.positions, rtol=0, atol=pos_tol * scale)
    if ref.normals is None:
        assert ours.normals is None
    else:
        assert ours.normals is not None
        np.testing.assert_allclose(ours.normals, ref.normals, rtol=0, atol=n_tol)
    if ref.uvs is None:
        assert ours.uvs is None
    else:
        assert ours.uvs is not None
        np.testing.assert_allclose(ours.uvs, ref.uvs, rtol=0, atol=1e-6)


CASES = [  # (to_world, face_normals)
    (None, False), (TO_WORLD, False), (TO_WORLD, True)]


def _mi_props(kind: str, path: Path, to_world, face_normals, **extra):
    props = {"type": kind, "filename": str(path), "face_normals": face_normals, **extra}
    if to_world is not None:
        props["to_world"] = mi.ScalarTransform4f(to_world.tolist())
    return props


@needs_scenes
@pytest.mark.parametrize("to_world,face_normals", CASES)
@pytest.mark.parametrize("path", OBJ_FILES, ids=lambda p: p.name)
def test_obj_matches_mitsuba(path, to_world, face_normals):
    ours = finalize(read_obj(path), to_world, face_normals, flip_tex_coords=True)
    _assert_same(ours, _mi_mesh(_mi_props("obj", path, to_world, face_normals)))


@needs_scenes
@pytest.mark.parametrize("to_world,face_normals", CASES)
@pytest.mark.parametrize("path", PLY_FILES, ids=lambda p: p.name)
def test_ply_matches_mitsuba(path, to_world, face_normals):
    ours = finalize(read_ply(path), to_world, face_normals, flip_tex_coords=False)
    _assert_same(ours, _mi_mesh(_mi_props("ply", path, to_world, face_normals)))


@needs_scenes
@pytest.mark.parametrize("to_world,face_normals", CASES)
@pytest.mark.parametrize("index", SERIALIZED_INDICES)
def test_serialized_matches_mitsuba(index, to_world, face_normals):
    ours = finalize(read_serialized(SERIALIZED, index), to_world, face_normals)
    ref = _mi_mesh(_mi_props("serialized", SERIALIZED, to_world, face_normals,
                             shape_index=index))
    _assert_same(ours, ref)


@needs_scenes
def test_serialized_mesh_count():
    assert mesh_count(SERIALIZED) >= max(SERIALIZED_INDICES) + 1


@pytest.mark.parametrize("flip", [False, True])
def test_obj_uv_flip_and_quad_fan(tmp_path, flip):
    p = tmp_path / "quad.obj"
    p.write_text("mtllib x.mtl\no quad\ng g1\ns 1\nusemtl m\n"
                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                 "vt 0 0\nvt 1 0\nvt 1 0.25\nvt 0 1\nvn 0 0 2\n"
                 "f 1/1/1 2/2/1 3/3/1 4/4/1\n")
    ours = finalize(read_obj(p), None, False, flip_tex_coords=flip)
    ref = _mi_mesh({"type": "obj", "filename": str(p), "flip_tex_coords": flip})
    _assert_same(ours, ref)
    np.testing.assert_array_equal(ours.faces, [[0, 1, 2], [0, 2, 3]])


def test_obj_corner_forms_and_dedup(tmp_path):
    # v/vt/vn, v//vn, v/vt, bare v; a bare corner inherits the previous corner's vt/vn
    p = tmp_path / "forms.obj"
    p.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 9 9 9\n"
                 "vt 0 0\nvt 1 0\nvt 1 1\n"
                 "vn 0 0 1\nvn 0 1 0\n"
                 "f 1/1/1 2/2/2 3 4\n"
                 "f 1/1/1 2 3\n"
                 "f 1/3/2 4//2 5//1\n"
                 "f 1/1/1 3/3/1 5/2/1 2/2/2\n")
    ours = finalize(read_obj(p), None, False, flip_tex_coords=True)
    _assert_same(ours, _mi_mesh({"type": "obj", "filename": str(p)}))


def test_obj_negative_indices(tmp_path):
    pos = tmp_path / "pos.obj"
    pos.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                   "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n")
    neg = tmp_path / "neg.obj"
    neg.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nf -3//-1 -2//-1 -1//-1\n"
                   "v 0 1 0\nf -4//1 -2//1 -1//1\n")
    a, b = read_obj(pos), read_obj(neg)
    np.testing.assert_array_equal(a.faces, b.faces)
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.normals, b.normals)


def test_obj_recomputed_normals_non_uniform(tmp_path):
    # Normals are recomputed on world-space positions (after to_world), as Mitsuba does.
    p = tmp_path / "tent.obj"
    p.write_text("v -1 0 0\nv 0 1 0\nv 1 0 0\nv 0 0 1\nv 0 -1 0.5\n"
                 "f 1 3 2\nf 1 4 3\nf 1 5 4\nf 5 3 4\n")
    ours = finalize(read_obj(p), TO_WORLD, False, flip_tex_coords=True)
    _assert_same(ours, _mi_mesh(_mi_props("obj", p, TO_WORLD, False)))


def test_recompute_vertex_normals_degenerate_and_unreferenced():
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0], [7, 7, 7]], float)
    f = np.array([[0, 1, 2], [0, 1, 3]])  # the second face is degenerate (collinear)
    n = recompute_vertex_normals(p, f)
    np.testing.assert_allclose(n[:3], [[0, 0, 1]] * 3)
    np.testing.assert_allclose(n[3:], [[1, 0, 0]] * 2)


def test_recompute_vertex_normals_are_the_angle_weighted_sums():
    """Each vertex's normal is the normalised sum, over its corners, of the face's unit
    normal times the corner's interior angle (Thürmer and Wüthrich 1998), summed here
    corner by corner with arccos."""
    rng = np.random.default_rng(3)
    p = rng.normal(size=(30, 3))
    f = np.array([rng.choice(30, 3, replace=False) for _ in range(80)])
    want = np.zeros_like(p)
    for face in f:
        a, b, c = p[face]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        for i in range(3):
            e0 = p[face[(i + 1) % 3]] - p[face[i]]
            e1 = p[face[(i + 2) % 3]] - p[face[i]]
            cos = e0 @ e1 / (np.linalg.norm(e0) * np.linalg.norm(e1))
            want[face[i]] += n * np.arccos(np.clip(cos, -1, 1))
    used = np.linalg.norm(want, axis=1) > 0
    want[used] /= np.linalg.norm(want[used], axis=1, keepdims=True)
    want[~used] = (1, 0, 0)
    np.testing.assert_allclose(recompute_vertex_normals(p, f), want, rtol=0, atol=1e-12)


def _write_ply(path: Path, fmt: str, verts: np.ndarray, polys: list[list[int]],
               uv_names=("u", "v"), count_type="uchar", index_type="int"):
    order = {"binary_little_endian": "<", "binary_big_endian": ">"}.get(fmt)
    names = ["x", "y", "z", "nx", "ny", "nz", *uv_names]
    head = ["ply", f"format {fmt} 1.0", "comment test", f"element vertex {len(verts)}"]
    head += [f"property float {n}" for n in names]
    head += [f"element face {len(polys)}",
             f"property list {count_type} {index_type} vertex_indices", "end_header"]
    out = ("\n".join(head) + "\n").encode()
    if order is None:
        body = "".join(" ".join(f"{x:.9g}" for x in row) + "\n" for row in verts)
        body += "".join(f"{len(q)} " + " ".join(map(str, q)) + "\n" for q in polys)
        out += body.encode()
    else:
        cfmt = {"uchar": "B", "int": "i", "uint": "I", "ushort": "H"}
        out += b"".join(struct.pack(order + "8f", *row) for row in verts)
        for q in polys:
            out += struct.pack(order + cfmt[count_type] + cfmt[index_type] * len(q), len(q), *q)
    path.write_bytes(out)


PLY_VERTS = np.array([[0, 0, 0, 0, 0, 1, 0, 0], [1, 0, 0, 0, 0, 1, 1, 0],
                      [1, 1, 0, 0, 0, 1, 1, 1], [0, 1, 0, 0, 0, 1, 0, 1],
                      [0.5, 0.5, 1, 0, 1, 1, 0.5, 0.5]], np.float32)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
@pytest.mark.parametrize("uv_names", [("u", "v"), ("s", "t"), ("texture_u", "texture_v")])
def test_ply_formats_match_mitsuba(tmp_path, fmt, uv_names):
    p = tmp_path / "m.ply"
    _write_ply(p, fmt, PLY_VERTS, [[0, 1, 2], [0, 2, 3], [0, 1, 4]], uv_names)
    ours = finalize(read_ply(p), TO_WORLD, False, flip_tex_coords=False)
    _assert_same(ours, _mi_mesh(_mi_props("ply", p, TO_WORLD, False)))


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
def test_ply_polygons_fan(tmp_path, fmt):
    # Mitsuba accepts triangles only; mixed polygons are fan-triangulated here.
    p = tmp_path / "poly.ply"
    _write_ply(p, fmt, PLY_VERTS, [[0, 1, 2, 3], [0, 1, 4]], count_type="uchar",
               index_type="uint")
    m = read_ply(p)
    np.testing.assert_array_equal(m.faces, [[0, 1, 2], [0, 2, 3], [0, 1, 4]])
    np.testing.assert_allclose(m.uvs, PLY_VERTS[:, 6:8])
    _write_ply(p, fmt, PLY_VERTS, [[0, 1, 2, 3], [1, 2, 3, 4]], index_type="uint")
    np.testing.assert_array_equal(read_ply(p).faces, [[0, 1, 2], [0, 2, 3], [1, 2, 3], [1, 3, 4]])


def test_ply_extra_elements_and_properties(tmp_path):
    # Unknown elements and extra per-vertex / per-face properties are skipped.
    p = tmp_path / "extra.ply"
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
            "property uchar red\nproperty float y\nproperty float z\n"
            "element face 2\nproperty list uchar int vertex_indices\nproperty short tag\n"
            "element edge 1\nproperty int a\nproperty int b\nend_header\n")
    body = b"".join(struct.pack("<fBff", *v) for v in [(0, 9, 0, 0), (1, 9, 0, 0), (0, 9, 1, 0)])
    body += struct.pack("<Biiih", 3, 0, 1, 2, 5) + struct.pack("<Biiiih", 4, 0, 1, 2, 0, 6)
    body += struct.pack("<ii", 0, 1)
    p.write_bytes(head.encode() + body)
    m = read_ply(p)
    np.testing.assert_array_equal(m.positions, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_array_equal(m.faces, [[0, 1, 2], [0, 1, 2], [0, 2, 0]])
    assert m.normals is None and m.uvs is None


# --- built-in mesh shapes -----------------------------------------------------------------

@pytest.mark.parametrize("to_world", [None, TO_WORLD])
def test_cube_matches_mitsuba(to_world):
    props = {"type": "cube"}
    if to_world is not None:
        props["to_world"] = mi.ScalarTransform4f(to_world.tolist())
    _assert_same(finalize(cube_mesh(), to_world), _mi_mesh(props))


@pytest.mark.parametrize("to_world", [None, TO_WORLD])
def test_rectangle_matches_mitsuba(to_world):
    # Mitsuba's rectangle is analytic: compare hit points' uv and normals.
    import drjit as dr

    m = np.eye(4) if to_world is None else to_world
    props = {"type": "rectangle"}
    if to_world is not None:
        props["to_world"] = mi.ScalarTransform4f(to_world.tolist())
    scene = mi.load_dict({"type": "scene", "r": props})
    mesh = finalize(rectangle_mesh(), to_world)
    rng = np.random.default_rng(3)
    local = np.c_[rng.uniform(-0.98, 0.98, (64, 2)), np.zeros(64)]
    target = local @ m[:3, :3].T + m[:3, 3]
    n_world = mesh.normals[0]
    origin = target + 3.0 * n_world
    ray = mi.Ray3f(mi.Point3f(*origin.T.astype(np.float32)),
                   mi.Vector3f(*(-np.tile(n_world, (64, 1))).T.astype(np.float32)))
    si = scene.ray_intersect(ray)
    assert bool(dr.all(si.is_valid()))
    uv = np.array(si.uv).T if np.array(si.uv).shape[0] == 2 else np.array(si.uv)
    n = np.array(si.n).T if np.array(si.n).shape[0] == 3 else np.array(si.n)
    # barycentric interpolation on our triangles (x/y in object space decide the triangle)
    ours_uv = (local[:, :2] + 1.0) * 0.5
    np.testing.assert_allclose(uv, ours_uv, atol=2e-5)
    np.testing.assert_allclose(n, np.tile(n_world, (64, 1)), atol=1e-5)
    np.testing.assert_allclose(mesh.uvs, (rectangle_mesh().positions[:, :2] + 1) / 2)
    e0 = mesh.positions[mesh.faces[:, 1]] - mesh.positions[mesh.faces[:, 0]]
    e1 = mesh.positions[mesh.faces[:, 2]] - mesh.positions[mesh.faces[:, 0]]
    area = 0.5 * np.linalg.norm(np.cross(e0, e1), axis=1).sum()
    shape = scene.shapes()[0]
    np.testing.assert_allclose(area, float(dr.ravel(shape.surface_area())[0]), rtol=1e-5)


def test_flip_normals_only_recorded():
    a = finalize(cube_mesh(), None, flip_normals=True)
    b = finalize(cube_mesh(), None)
    assert a.flip_normals and not b.flip_normals
    np.testing.assert_array_equal(a.normals, b.normals)


# --- errors ---------------------------------------------------------------------------------

@pytest.mark.parametrize("reader", [read_obj, read_ply, read_serialized])
def test_missing_file_names_it(tmp_path, reader):
    p = tmp_path / "nope.mesh"
    with pytest.raises(OSError, match="nope.mesh"):
        reader(p)


def test_obj_bad_lines(tmp_path):
    p = tmp_path / "bad.obj"
    p.write_text("v 0 0 0\nv 1 0\n")
    with pytest.raises(ValueError, match=r"bad\.obj:2"):
        read_obj(p)
    p.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
    with pytest.raises(ValueError, match=r"bad\.obj:4.*invalid vertex 4"):
        read_obj(p)
    p.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n")
    with pytest.raises(ValueError, match=r"bad\.obj:4.*texture coordinate"):
        read_obj(p)
    p.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n")
    with pytest.raises(ValueError, match=r"bad\.obj:4.*corner"):
        read_obj(p)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
def test_ply_truncated(tmp_path, fmt):
    p = tmp_path / "trunc.ply"
    _write_ply(p, fmt, PLY_VERTS, [[0, 1, 2], [0, 2, 3]])
    data = p.read_bytes()
    p.write_bytes(data[:-7])
    with pytest.raises(ValueError, match=r"trunc\.ply"):
        read_ply(p)


def test_ply_bad_header(tmp_path):
    p = tmp_path / "hdr.ply"
    p.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty floot x\nend_header\n0\n")
    with pytest.raises(ValueError, match=r"hdr\.ply.*line 4"):
        read_ply(p)
    p.write_bytes(b"plx\n")
    with pytest.raises(ValueError, match=r"hdr\.ply"):
        read_ply(p)


def _serialized_bytes(version=4, double=False):
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float64)
    flags = 0x2000 if double else 0x1000
    body = struct.pack("<I", flags)
    if version == 4:
        body += b"tri\0"
    body += struct.pack("<QQ", 3, 1)
    body += pos.astype("<f8" if double else "<f4").tobytes()
    body += np.array([0, 1, 2], "<u4").tobytes()
    mesh = struct.pack("<HH", 0x041C, version) + zlib.compress(body)
    table = struct.pack("<Q" if version == 4 else "<I", 0) + struct.pack("<I", 1)
    return mesh + table


@pytest.mark.parametrize("version", [3, 4])
@pytest.mark.parametrize("double", [False, True])
def test_serialized_versions(tmp_path, version, double):
    p = tmp_path / "tri.serialized"
    p.write_bytes(_serialized_bytes(version, double))
    m = read_serialized(p)
    np.testing.assert_array_equal(m.faces, [[0, 1, 2]])
    ref = _mi_mesh({"type": "serialized", "filename": str(p)})
    _assert_same(finalize(m), ref)


def test_serialized_errors(tmp_path):
    p = tmp_path / "bad.serialized"
    good = _serialized_bytes()
    p.write_bytes(good[:30])
    with pytest.raises(ValueError, match=r"bad\.serialized"):
        read_serialized(p)
    p.write_bytes(b"\x1d\x04\x04\x00" + good[4:])
    with pytest.raises(ValueError, match=r"bad\.serialized.*format"):
        read_serialized(p)
    p.write_bytes(good)
    with pytest.raises(ValueError, match=r"bad\.serialized.*shape_index 1"):
        read_serialized(p, 1)
    p.write_bytes(good[:3])
    for read in (read_serialized, mesh_count):
        with pytest.raises(ValueError, match=r"bad\.serialized: truncated or corrupt serialized"):
            read(p)


def _serialized_stream(body: bytes) -> bytes:
    return struct.pack("<HH", 0x041C, 4) + zlib.compress(body, 9) + struct.pack("<QI", 0, 1)


def test_serialized_inflates_only_what_its_counts_declare(tmp_path):
    # A zip bomb: one triangle, then 512 MiB of zeros in the same zlib stream. The reader
    # must stop at the triangle's bytes instead of inflating the whole stream.
    body = _serialized_bytes()[4:-12]
    bomb = zlib.compressobj(9)
    stream = bomb.compress(zlib.decompress(body))
    zeros = bytes(1 << 20)
    for _ in range(512):
        stream += bomb.compress(zeros)
    stream += bomb.flush()
    p = tmp_path / "bomb.serialized"
    p.write_bytes(struct.pack("<HH", 0x041C, 4) + stream + struct.pack("<QI", 0, 1))
    assert p.stat().st_size < 1 << 20
    import tracemalloc
    tracemalloc.start()
    m = read_serialized(p)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    np.testing.assert_array_equal(m.faces, [[0, 1, 2]])
    assert peak < 1 << 22


def test_serialized_counts_beyond_the_compressed_size(tmp_path):
    body = struct.pack("<I", 0x1000) + b"tri\0" + struct.pack("<QQ", 10 ** 9, 10 ** 9)
    p = tmp_path / "counts.serialized"
    p.write_bytes(_serialized_stream(body))
    with pytest.raises(ValueError, match=r"counts\.serialized.*1000000000 vertices.*corrupt"):
        read_serialized(p)
    body = struct.pack("<I", 0x1000) + b"x" * 70000
    p.write_bytes(_serialized_stream(body))
    with pytest.raises(ValueError, match=r"counts\.serialized.*unterminated mesh name"):
        read_serialized(p)
