"""Write the tiny meshes of the validation scenes into ``meshes/`` (run from anywhere).

- ``icosphere.obj``: a unit icosphere (80 triangles) with per-vertex normals (``vn``).
- ``icosphere.ply``: the same sphere, binary little-endian, with ``nx ny nz``.
- ``prism.ply``: a triangular prism (8 triangles), ASCII, positions only (flat shading).
- ``painted.ply``: the icosphere, binary little-endian, with mesh attributes: vertex
  colours ``red green blue`` (``vertex_color``, from the vertex positions) and a
  one-channel face value ``shade_x`` (``face_shade``, from the face centres), in [0, 1].
- ``icosphere.serialized``: the same sphere in Mitsuba's format version 4 (one mesh with
  normals), ``prism.serialized`` holds two meshes (the prism, then the sphere without
  normals) to exercise the offset table and ``shape_index``.

The output is deterministic; the files are committed so the scenes load without this
script.
"""
from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "meshes"


def icosphere(subdivisions: int = 1):
    """Unit icosphere: positions (V, 3), faces (F, 3) counter-clockwise seen from outside."""
    t = (1.0 + 5 ** 0.5) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(subdivisions):
        cache, faces = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                cache[key] = len(verts) - 1
            return cache[key]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = faces
    return np.array(verts), np.array(f, dtype=np.int64)


def prism():
    """A triangular prism: unit triangle in the xz-plane, extruded from y=0 to y=1."""
    tri = np.array([[0.0, 0.0, -0.6], [0.6, 0.0, 0.4], [-0.6, 0.0, 0.4]])
    p = np.vstack([tri, tri + [0, 1, 0]])
    f = [(0, 1, 2), (3, 5, 4),                      # bottom (facing -y), top (+y)
         (0, 3, 4), (0, 4, 1), (1, 4, 5), (1, 5, 2), (2, 5, 3), (2, 3, 0)]
    p, f = np.asarray(p), np.array(f, dtype=np.int64)
    # Orient every face outwards (normal away from the centroid).
    c = p.mean(0)
    for i, (a, b, d) in enumerate(f):
        n = np.cross(p[b] - p[a], p[d] - p[a])
        if np.dot(n, p[a] - c) < 0:
            f[i] = (a, d, b)
    return p, f


def write_obj(path: Path, p, f, normals=None):
    lines = ["# icosphere written by make_meshes.py"]
    lines += [f"v {x:.7f} {y:.7f} {z:.7f}" for x, y, z in p]
    if normals is not None:
        lines += [f"vn {x:.7f} {y:.7f} {z:.7f}" for x, y, z in normals]
        lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in f]
    else:
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in f]
    path.write_text("\n".join(lines) + "\n")


def write_ply_binary(path: Path, p, f, normals=None):
    props = "property float x\nproperty float y\nproperty float z\n"
    if normals is not None:
        props += "property float nx\nproperty float ny\nproperty float nz\n"
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(p)}\n{props}"
            f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
    vert = p if normals is None else np.hstack([p, normals])
    body = np.ascontiguousarray(vert, "<f4").tobytes()
    face = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", 3)])
    face["n"], face["i"] = 3, f
    path.write_bytes(head.encode() + body + face.tobytes())


def write_ply_ascii(path: Path, p, f):
    head = (f"ply\nformat ascii 1.0\nelement vertex {len(p)}\nproperty float x\n"
            f"property float y\nproperty float z\nelement face {len(f)}\n"
            "property list uchar int vertex_indices\nend_header\n")
    body = "".join(f"{x:.7f} {y:.7f} {z:.7f}\n" for x, y, z in p)
    body += "".join(f"3 {a} {b} {c}\n" for a, b, c in f)
    path.write_text(head + body)


def write_ply_painted(path: Path, p, f):
    """``p``, ``f`` with vertex colours and a face value (the module docstring)."""
    colour = (0.5 + 0.5 * p).astype("<f4")
    centre = p[f].mean(axis=1)
    shade = (0.05 + 0.45 * (0.5 + 0.5 * np.sin(4.0 * centre[:, 0] + 3.0 * centre[:, 1])))
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(p)}\n"
            "property float x\nproperty float y\nproperty float z\nproperty float red\n"
            f"property float green\nproperty float blue\nelement face {len(f)}\n"
            "property list uchar int vertex_indices\nproperty float shade_x\nend_header\n")
    vert = np.ascontiguousarray(np.hstack([p, colour]), "<f4")
    face = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", 3), ("s", "<f4")])
    face["n"], face["i"], face["s"] = 3, f, shade
    path.write_bytes(head.encode() + vert.tobytes() + face.tobytes())


def serialized_mesh(name: str, p, f, normals=None) -> bytes:
    """One mesh record of Mitsuba's ``.serialized`` format, version 4, float32."""
    flags = 0x1000 | (0x0001 if normals is not None else 0)   # single precision [+ normals]
    raw = struct.pack("<I", flags) + name.encode() + b"\0"
    raw += struct.pack("<QQ", len(p), len(f))
    raw += np.ascontiguousarray(p, "<f4").tobytes()
    if normals is not None:
        raw += np.ascontiguousarray(normals, "<f4").tobytes()
    raw += np.ascontiguousarray(f, "<u4").tobytes()
    return struct.pack("<HH", 0x041C, 4) + zlib.compress(raw, 9)


def write_serialized(path: Path, meshes: list[bytes]):
    data, offsets = b"", []
    for m in meshes:
        offsets.append(len(data))
        data += m
    data += b"".join(struct.pack("<Q", o) for o in offsets) + struct.pack("<I", len(meshes))
    path.write_bytes(data)


def main():
    OUT.mkdir(exist_ok=True)
    p, f = icosphere(1)
    write_obj(OUT / "icosphere.obj", p, f, normals=p)
    write_ply_binary(OUT / "icosphere.ply", p, f, normals=p)
    write_ply_painted(OUT / "painted.ply", p, f)
    q, g = prism()
    write_ply_ascii(OUT / "prism.ply", q, g)
    write_serialized(OUT / "icosphere.serialized", [serialized_mesh("icosphere", p, f, p)])
    write_serialized(OUT / "prism.serialized",
                     [serialized_mesh("prism", q, g), serialized_mesh("icosphere", p, f)])


if __name__ == "__main__":
    main()
