"""Reader for Mitsuba's ``.serialized`` mesh format (format versions 3 and 4).

Layout (``src/shapes/serialized.cpp``), little endian: each mesh is a ``uint16`` magic
``0x041C`` and ``uint16`` version, then a zlib stream holding ``uint32`` flags, (version 4
only) a NUL-terminated UTF-8 name, ``uint64`` vertex and face counts, positions, normals if
flag ``0x0001``, uvs if ``0x0002``, colours if ``0x0008`` (skipped), all in float32 or,
with flag ``0x2000``, float64; then ``3 * F`` vertex indices. Meshes are concatenated and
the file ends with a table of each mesh's byte offset (``uint64`` in version 4, ``uint32``
in version 3) followed by a ``uint32`` mesh count.

Mitsuba 3 always reads ``uint32`` indices; the indices are ``uint64`` only when the vertex
count exceeds ``0xFFFFFFFF`` (the writer's rule, which Mitsuba 3 could not load anyway). The
face-normals flag ``0x0010`` is ignored, as in Mitsuba 3.9; use the shape's
``face_normals`` property.
"""
from __future__ import annotations

import os
import struct
import zlib

import numpy as np

from ..limits import check
from .mesh import MeshData, read_bytes

MAGIC = 0x041C
HAS_NORMALS = 0x0001
HAS_TEXCOORDS = 0x0002
HAS_COLORS = 0x0008
DOUBLE_PRECISION = 0x2000


def _mesh_offset(path: str, data: bytes, version: int, shape_index: int) -> int:
    if len(data) < 8:
        raise ValueError(f"{path}: serialized file too short for its offset table")
    (count,) = struct.unpack_from("<I", data, len(data) - 4)
    if shape_index >= count:
        raise ValueError(f"{path}: shape_index {shape_index} out of range (file holds "
                         f"{count} meshes, 0..{count - 1})")
    if version == 4:
        pos = len(data) - 8 * (count - shape_index) - 4
        fmt = "<Q"
    else:
        pos = len(data) - 4 * (count - shape_index + 1)
        fmt = "<I"
    if pos < 0:
        raise ValueError(f"{path}: corrupt offset table (mesh count {count})")
    (offset,) = struct.unpack_from(fmt, data, pos)
    if offset + 4 > len(data):
        raise ValueError(f"{path}: mesh {shape_index} offset {offset} lies past the end of file")
    return int(offset)


def mesh_count(path: str | os.PathLike) -> int:
    """Number of meshes in a ``.serialized`` file (from its end-of-file table)."""
    path = os.fspath(path)
    with open(path, "rb") as f:
        f.seek(-4, os.SEEK_END)
        return struct.unpack("<I", f.read(4))[0]


def read_serialized(path: str | os.PathLike, shape_index: int = 0) -> MeshData:
    """Read mesh ``shape_index`` of a ``.serialized`` file into an object-space
    :class:`MeshData` (normals as stored). Raises ``OSError`` if unreadable, ``ValueError``
    naming the file and mesh on malformed content."""
    path = os.fspath(path)
    if shape_index < 0:
        raise ValueError(f"{path}: shape index must be nonnegative, got {shape_index}")
    data = read_bytes(path, "serialized")
    where = f"{path} (mesh {shape_index})"
    if len(data) < 4:
        raise ValueError(f"{path}: file too short to be a serialized mesh")
    magic, version = struct.unpack_from("<HH", data, 0)
    if magic != MAGIC:
        raise ValueError(f"{path}: invalid file format (magic 0x{magic:04X}, expected 0x041C)")
    if version not in (3, 4):
        raise ValueError(f"{path}: incompatible serialized file version {version}")
    offset = 0
    if shape_index != 0:
        offset = _mesh_offset(path, data, version, shape_index)
        m2, v2 = struct.unpack_from("<HH", data, offset)
        if m2 != MAGIC or v2 != version:
            raise ValueError(f"{where}: no mesh header at offset {offset}")

    dec = zlib.decompressobj()
    try:
        raw = dec.decompress(data[offset + 4:])
    except zlib.error as e:
        raise ValueError(f"{where}: corrupt compressed data ({e})") from None
    if not dec.eof:
        raise ValueError(f"{where}: truncated file (compressed stream ends early)")

    pos = 0

    def take(nbytes: int, what: str) -> memoryview:
        nonlocal pos
        if pos + nbytes > len(raw):
            raise ValueError(f"{where}: truncated mesh data while reading {what}")
        out = memoryview(raw)[pos:pos + nbytes]
        pos += nbytes
        return out

    (flags,) = struct.unpack("<I", take(4, "flags"))
    if version == 4:
        end = raw.find(b"\0", pos)
        if end < 0:
            raise ValueError(f"{where}: unterminated mesh name")
        pos = end + 1
    vcount, fcount = struct.unpack("<QQ", take(16, "counts"))
    check("mesh_elements", max(vcount, fcount), f"{where}: {vcount} vertices, {fcount} faces")
    fdt = np.dtype("<f8") if flags & DOUBLE_PRECISION else np.dtype("<f4")

    def arr(dim: int, what: str) -> np.ndarray:
        b = take(int(vcount) * dim * fdt.itemsize, what)
        return np.frombuffer(b, dtype=fdt).astype(np.float64).reshape(-1, dim)

    positions = arr(3, "positions")
    normals = arr(3, "normals") if flags & HAS_NORMALS else None
    uvs = arr(2, "texture coordinates") if flags & HAS_TEXCOORDS else None
    if flags & HAS_COLORS:
        arr(3, "colors")
    idt = np.dtype("<u8") if vcount > 0xFFFFFFFF else np.dtype("<u4")
    faces = np.frombuffer(take(int(fcount) * 3 * idt.itemsize, "faces"), dtype=idt)
    faces = faces.astype(np.int64).reshape(-1, 3)
    if faces.size and faces.max() >= vcount:
        raise ValueError(f"{where}: face indices exceed the vertex count {vcount}")
    return MeshData(positions, faces, normals, uvs)
