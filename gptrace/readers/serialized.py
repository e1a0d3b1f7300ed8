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
from .damage import damaged
from .mesh import MeshData, read_bytes

MAGIC = 0x041C
HAS_NORMALS = 0x0001
HAS_TEXCOORDS = 0x0002
HAS_COLORS = 0x0008
DOUBLE_PRECISION = 0x2000


def _mesh_offset(path: str, data: bytes, version: int, shape_index: int) -> int:
    if len(data) < 8:
        raise damaged(path, "serialized", f"{len(data)} bytes, too few for its offset table")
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
        raise damaged(path, "serialized", f"its offset table of {count} meshes does not fit "
                                          f"in its {len(data)} bytes")
    (offset,) = struct.unpack_from(fmt, data, pos)
    if offset + 4 > len(data):
        raise damaged(path, "serialized", f"mesh {shape_index} starts at byte {offset}, past "
                                          f"its end at {len(data)}")
    return int(offset)


def mesh_count(path: str | os.PathLike) -> int:
    """Number of meshes in a ``.serialized`` file (from its end-of-file table)."""
    path = os.fspath(path)
    with open(path, "rb") as f:
        size = f.seek(0, os.SEEK_END)
        if size < 8:
            raise damaged(path, "serialized", f"{size} bytes, too few for its offset table")
        f.seek(-4, os.SEEK_END)
        return struct.unpack("<I", f.read(4))[0]


class _Inflater:
    """A mesh's zlib stream, inflated only as far as the reads ask: a stream that would
    inflate past its header's counts (a zip bomb) costs no more memory than those counts."""

    #: The longest mesh name read (version 4): a name is a label, far shorter than this.
    MAX_NAME = 1 << 16

    #: Deflate's largest compression ratio (RFC 1951: a 258-byte match per ~2 bits).
    MAX_RATIO = 1032

    def __init__(self, data: bytes, where: str):
        self.compressed = len(data)
        self.dec = zlib.decompressobj()
        self.tail = data
        self.buf = bytearray()
        self.where = where

    def _fill(self, n: int, what: str) -> None:
        """Inflate until ``n`` bytes are buffered or the stream ends."""
        while len(self.buf) < n and not self.dec.eof:
            try:
                chunk = self.dec.decompress(self.tail, n - len(self.buf))
            except zlib.error:
                raise damaged(self.where, "serialized", f"its compressed data cannot be "
                                                        f"inflated while reading {what}") from None
            self.tail = self.dec.unconsumed_tail
            self.buf += chunk
            if not chunk and not self.tail:
                break  # the input ends before the stream does

    def expect(self, n: int, what: str) -> None:
        """Refuse counts whose data the compressed bytes cannot hold, before inflating."""
        if n > self.MAX_RATIO * self.compressed + 64:
            raise ValueError(f"{self.where}: {what} declare {n} bytes of mesh data, more than "
                             f"{self.compressed} compressed bytes can inflate to (corrupt counts)")

    def read(self, n: int, what: str) -> bytes:
        self._fill(n, what)
        if len(self.buf) < n:
            ends = "ends" if self.dec.eof else "is cut off"
            raise damaged(self.where, "serialized", f"the compressed stream {ends} "
                                                    f"{n - len(self.buf)} bytes short while "
                                                    f"reading {what}")
        out = bytes(self.buf[:n])
        del self.buf[:n]
        return out

    def read_name(self) -> str:
        """The NUL-terminated name of a version 4 mesh."""
        size = 256
        while True:
            self._fill(size, "the mesh name")
            end = self.buf.find(b"\0")
            if end >= 0:
                name = self.read(end + 1, "the mesh name")[:-1]
                return name.decode("utf-8", "replace")
            if len(self.buf) < size:
                raise damaged(self.where, "serialized", "the data ends within the mesh name")
            if size >= self.MAX_NAME:
                raise ValueError(f"{self.where}: unterminated mesh name (no NUL byte in its "
                                 f"first {self.MAX_NAME} bytes)")
            size *= 4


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
        raise damaged(path, "serialized", f"{len(data)} bytes, fewer than its 4-byte header")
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

    stream = _Inflater(data[offset + 4:], where)
    (flags,) = struct.unpack("<I", stream.read(4, "flags"))
    if version == 4:
        stream.read_name()
    vcount, fcount = struct.unpack("<QQ", stream.read(16, "counts"))
    check("mesh_elements", max(vcount, fcount), f"{where}: {vcount} vertices, {fcount} faces")
    fdt = np.dtype("<f8") if flags & DOUBLE_PRECISION else np.dtype("<f4")
    idt = np.dtype("<u8") if vcount > 0xFFFFFFFF else np.dtype("<u4")
    columns = 3 + 3 * bool(flags & HAS_NORMALS) + 2 * bool(flags & HAS_TEXCOORDS) \
        + 3 * bool(flags & HAS_COLORS)
    stream.expect(int(vcount) * columns * fdt.itemsize + int(fcount) * 3 * idt.itemsize,
                  f"its counts ({vcount} vertices, {fcount} faces)")

    def arr(dim: int, what: str) -> np.ndarray:
        b = stream.read(int(vcount) * dim * fdt.itemsize, what)
        return np.frombuffer(b, dtype=fdt).astype(np.float64).reshape(-1, dim)

    positions = arr(3, "positions")
    normals = arr(3, "normals") if flags & HAS_NORMALS else None
    uvs = arr(2, "texture coordinates") if flags & HAS_TEXCOORDS else None
    if flags & HAS_COLORS:
        arr(3, "colors")
    faces = np.frombuffer(stream.read(int(fcount) * 3 * idt.itemsize, "faces"), dtype=idt)
    faces = faces.astype(np.int64).reshape(-1, 3)
    if faces.size and faces.max() >= vcount:
        raise ValueError(f"{where}: face indices exceed the vertex count {vcount}")
    return MeshData(positions, faces, normals, uvs)
