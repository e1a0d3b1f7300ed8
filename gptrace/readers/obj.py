"""Wavefront OBJ reader with the vertex numbering of Mitsuba 3's ``obj`` shape.

Mitsuba (``src/shapes/obj.cpp``) builds one mesh vertex per distinct ``(v, vt, vn)`` index
triple, numbered in order of first use by a face corner; unreferenced positions are dropped.
Polygons are fan-triangulated: corners ``c0 c1 c2 c3 ...`` give ``(c0, c1, c2)``,
``(c0, c2, c3)``, ... Reproduced quirks:

- within one ``f`` line the triple is *not* reset between corners, so a corner that omits
  ``vt`` or ``vn`` inherits the previous corner's (``f 1/1/1 2 3`` uses ``vt 1``/``vn 1`` on
  every corner; ``f 1 2 3`` uses none);
- ``vt`` takes the first two numbers, ``v``/``vn`` the first three; extra numbers are ignored;
- lines other than ``v``, ``vt``, ``vn`` and ``f`` (``o``, ``g``, ``s``, ``usemtl``,
  ``mtllib``, comments, ...) are ignored, and a face with fewer than 3 corners adds nothing.

Extensions over Mitsuba, which rejects or leaves undefined: negative (relative) indices are
resolved as in the OBJ specification; a mesh whose corners only partly reference ``vn`` gets
no stored normals (they are recomputed); corners without ``vt`` in a file with texture
coordinates get uv (0, 0).
"""
from __future__ import annotations

import os

import numpy as np

from .mesh import MeshData, read_bytes


def _floats(path: str, lineno: int, parts: list[str], count: int, what: str) -> list[float]:
    if len(parts) < count:
        raise ValueError(f"{path}:{lineno}: {what} needs {count} numbers, got {len(parts)}")
    try:
        vals = [float(x) for x in parts[:count]]
    except ValueError:
        raise ValueError(f"{path}:{lineno}: could not parse {what} {' '.join(parts)!r}") from None
    if not all(np.isfinite(vals)):
        raise ValueError(f"{path}:{lineno}: {what} contains non-finite values")
    return vals


def read_obj(path: str | os.PathLike) -> MeshData:
    """Read an OBJ file into an object-space :class:`MeshData` (uv not flipped; normals as
    stored, not normalized). Raises ``OSError`` if unreadable, ``ValueError`` naming the file
    and line on malformed content."""
    path = os.fspath(path)
    data = read_bytes(path, "OBJ")
    text = data.decode("utf-8", errors="replace")

    positions: list[list[float]] = []
    normals: list[list[float]] = []
    texcoords: list[list[float]] = []
    vertex_ids: dict[tuple[int, int, int], int] = {}
    keys: list[tuple[int, int, int]] = []
    key_lines: list[int] = []
    triangles: list[tuple[int, int, int]] = []

    for lineno, line in enumerate(text.split("\n"), 1):
        parts = line.split()
        if not parts:
            continue
        tag = parts[0]
        if tag == "v":
            positions.append(_floats(path, lineno, parts[1:], 3, "vertex position"))
        elif tag == "vn":
            normals.append(_floats(path, lineno, parts[1:], 3, "vertex normal"))
        elif tag == "vt":
            texcoords.append(_floats(path, lineno, parts[1:], 2, "texture coordinate"))
        elif tag == "f":
            key = [0, 0, 0]
            counts = (len(positions), len(texcoords), len(normals))
            corners: list[int] = []
            for tok in parts[1:]:
                if tok.startswith("#"):
                    break
                fields = tok.split("/")
                if len(fields) > 3:
                    raise ValueError(f"{path}:{lineno}: bad face corner {tok!r}")
                for i, s in enumerate(fields):
                    if not s:
                        continue  # empty field: keep the previous corner's index (Mitsuba)
                    try:
                        idx = int(s)
                    except ValueError:
                        raise ValueError(f"{path}:{lineno}: bad face corner {tok!r}") from None
                    if idx < 0:
                        idx += counts[i] + 1  # relative index (OBJ spec; Mitsuba rejects it)
                        if idx <= 0:
                            raise ValueError(f"{path}:{lineno}: relative index {s} in {tok!r} "
                                             "points before the first element")
                    key[i] = idx
                if key[0] == 0 or key[0] > len(positions):
                    raise ValueError(f"{path}:{lineno}: reference to invalid vertex {key[0]} "
                                     f"(only {len(positions)} defined so far)")
                k = (key[0], key[1], key[2])
                vid = vertex_ids.get(k)
                if vid is None:
                    vid = vertex_ids[k] = len(keys)
                    keys.append(k)
                    key_lines.append(lineno)
                corners.append(vid)
            for j in range(2, len(corners)):
                triangles.append((corners[0], corners[j - 1], corners[j]))

    if not triangles:
        raise ValueError(f"{path}: OBJ file contains no faces")

    key_arr = np.array(keys, dtype=np.int64).reshape(-1, 3)
    for col, (pool, what) in enumerate([(None, None), (texcoords, "texture coordinate"),
                                        (normals, "normal")]):
        if pool is None:
            continue
        bad = np.nonzero(key_arr[:, col] > len(pool))[0]
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"{path}:{key_lines[i]}: reference to invalid {what} "
                             f"{key_arr[i, col]} (only {len(pool)} defined)")

    pos = np.asarray(positions, np.float64).reshape(-1, 3)[key_arr[:, 0] - 1]
    uvs = None
    if texcoords:
        tc = np.vstack([np.zeros((1, 2)), np.asarray(texcoords, np.float64).reshape(-1, 2)])
        uvs = tc[key_arr[:, 1]]
    nrm = None
    if normals and np.all(key_arr[:, 2] > 0):
        nrm = np.asarray(normals, np.float64).reshape(-1, 3)[key_arr[:, 2] - 1]
    faces = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    return MeshData(pos, faces, nrm, uvs)
