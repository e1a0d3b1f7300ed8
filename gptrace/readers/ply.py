"""Stanford PLY reader following Mitsuba 3's ``ply`` shape (``src/shapes/ply.cpp``).

Formats: ``ascii``, ``binary_little_endian``, ``binary_big_endian`` (version 1.0). Vertex
properties: ``x y z``; normals only when all of ``nx ny nz`` exist; texture coordinates from
``u v``, else ``texture_u texture_v``, else ``s t`` (Mitsuba's order of preference). Faces:
the ``vertex_indices`` or ``vertex_index`` list. Other elements are skipped.

The vertices' and faces' other properties become mesh attributes (``MeshData.attributes``,
for ``mesh_attribute`` textures) by Mitsuba's rules (``src/shapes/ply.h``,
``find_other_fields``), their values as stored (integers are not normalised):

- ``r g b`` (or ``red green blue``), with ``a`` (``alpha``) if there is one, are
  ``vertex_color`` / ``face_color``;
- the other properties are read in order and grouped by the prefix before their last
  ``_``: a run of 1 or 3 properties of one prefix whose one-letter postfixes follow one
  of ``x y z``, ``r g b``, ``0 1 2`` or ``1 2 3`` is the attribute ``vertex_<prefix>``
  (``vertex_<prefix>_color`` for ``r g b``); a property without a one-letter postfix, a
  run out of sequence, of 2 or of 4 and more, or a prefix seen before is left out.

Differences from Mitsuba: it accepts only triangles, this reader fan-triangulates polygons
(``(c0, c1, c2)``, ``(c0, c2, c3)``, ...); integer-typed vertex properties are read as plain
numbers (Mitsuba normalizes integer fields, which only makes sense for colours). As in
Mitsuba, bytes or tokens left after the last element are an error.
"""
from __future__ import annotations

import os
import struct
from dataclasses import dataclass, field

import numpy as np

from ..limits import check
from .damage import cut_in_signature, damaged
from .mesh import MeshData, read_bytes

_TYPES = {
    "char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
    "float": "f4", "double": "f8",
    # unofficial names Mitsuba also accepts
    "int8": "i1", "uint8": "u1", "int16": "i2", "uint16": "u2", "int32": "i4", "uint32": "u4",
    "long": "i8", "ulong": "u8", "half": "f2", "float16": "f2", "float32": "f4",
    "float64": "f8",
}


@dataclass
class _Property:
    name: str
    dtype: str                      # scalar type, or the item type of a list
    count_dtype: str | None = None  # set for list properties


@dataclass
class _Element:
    name: str
    count: int
    props: list[_Property] = field(default_factory=list)


def _parse_header(path: str, data: bytes) -> tuple[str, list[_Element], int]:
    """(format, elements, byte offset of the body)."""
    if cut_in_signature(data, b"ply\n"):
        raise damaged(path, "PLY", f"{len(data)} bytes, fewer than its 'ply' line")
    if not data.startswith(b"ply"):
        raise ValueError(f"{path}: not a PLY file (missing 'ply' magic)")
    end = data.find(b"end_header")
    if end < 0:
        raise damaged(path, "PLY", "its header has no 'end_header' line")
    nl = data.find(b"\n", end)
    body = len(data) if nl < 0 else nl + 1
    fmt = None
    elements: list[_Element] = []
    lines = data[:end].decode("ascii", errors="replace").splitlines()
    for lineno, line in enumerate(lines, 1):
        tok = line.split()
        if not tok or tok[0] in ("ply", "comment", "obj_info"):
            continue
        where = f"{path}: PLY header line {lineno}"
        if tok[0] == "format":
            if len(tok) != 3 or tok[1] not in ("ascii", "binary_little_endian",
                                              "binary_big_endian"):
                raise ValueError(f"{where}: invalid format line {line.strip()!r}")
            if tok[2] != "1.0":
                raise ValueError(f"{where}: unknown PLY version {tok[2]!r}")
            fmt = tok[1]
        elif tok[0] == "element":
            if len(tok) != 3:
                raise ValueError(f"{where}: invalid element line {line.strip()!r}")
            try:
                count = int(tok[2])
            except ValueError:
                raise ValueError(f"{where}: invalid element count {tok[2]!r}") from None
            if count < 0:
                raise ValueError(f"{where}: negative element count {count}")
            check("mesh_elements", count, f"{where}: element {tok[1]!r}")
            elements.append(_Element(tok[1], count))
        elif tok[0] == "property":
            if not elements:
                raise ValueError(f"{where}: 'property' before any 'element'")
            if len(tok) == 5 and tok[1] == "list":
                if tok[2] not in _TYPES or tok[3] not in _TYPES:
                    raise ValueError(f"{where}: unknown type in {line.strip()!r}")
                elements[-1].props.append(_Property(tok[4], _TYPES[tok[3]], _TYPES[tok[2]]))
            elif len(tok) == 3 and tok[1] in _TYPES:
                elements[-1].props.append(_Property(tok[2], _TYPES[tok[1]]))
            else:
                raise ValueError(f"{where}: invalid property line {line.strip()!r}")
        else:
            raise ValueError(f"{where}: unknown token {tok[0]!r}")
    if fmt is None:
        raise ValueError(f"{path}: PLY header has no 'format' line")
    return fmt, elements, body


def _column_sets(el: _Element):
    names = {p.name for p in el.props}
    uv = next(((a, b) for a, b in (("u", "v"), ("texture_u", "texture_v"), ("s", "t"))
               if a in names and b in names), None)
    has_n = all(c in names for c in ("nx", "ny", "nz"))
    return names, uv, has_n


#: Postfix sequences of an attribute's fields: column k is one sequence (x y z, r g b,
#: 0 1 2, 1 2 3), row j the postfix of its field j.
_POSTFIXES = ("xr01", "yg12", "zb23")


def _attributes(kind: str, el: _Element, cols: dict, reserved: set) -> dict:
    """The mesh attributes (name -> (count, dim) float32) among the scalar properties of
    ``el`` that are not ``reserved``, named ``<kind>_...`` (module docstring)."""
    fields = [p.name for p in el.props if p.count_dtype is None]
    source = dict(zip(fields, fields))
    if not {"r", "g", "b"} <= set(fields) and {"red", "green", "blue"} <= set(fields):
        source.update(r="red", g="green", b="blue")
        if "alpha" in fields:
            source["a"] = "alpha"
        fields = [{"red": "r", "green": "g", "blue": "b", "alpha": "a"}.get(f, f)
                  for f in fields]
    out = {}

    def column(name):
        return np.asarray(cols[source[name]], np.float32)

    if {"r", "g", "b"} <= set(fields):
        names = ["r", "g", "b"] + (["a"] if "a" in fields else [])
        out[f"{kind}_color"] = np.stack([column(c) for c in names], axis=1)
    skip = set(reserved) | {"r", "g", "b", "a"}
    seen: set[str] = set()
    run: list[str] = []        # the fields of the attribute being read
    prefix, seq = "", 0

    def flush():
        if len(run) in (1, 3):
            name = f"{kind}_{prefix}" + ("_color" if seq == 1 else "")
            out[name] = np.stack([column(f) for f in run], axis=1)
        if run:
            seen.add(prefix)
        run.clear()

    for f in fields:
        if f in skip:
            continue
        head, sep, post = f.rpartition("_")
        if not sep or len(post) != 1:
            flush()
            continue
        if run and head != prefix:
            flush()
        if not run:
            seq = _POSTFIXES[0].find(post)
            if head in seen or seq < 0:
                continue
            prefix = head
        elif len(run) == len(_POSTFIXES) or post != _POSTFIXES[len(run)][seq]:
            run.clear()         # out of sequence, or a 4th field: the attribute is left out
            seen.add(prefix)
            continue
        run.append(f)
    flush()
    return out


def _face_list_name(path: str, el: _Element) -> str:
    for name in ("vertex_index", "vertex_indices"):
        for p in el.props:
            if p.name == name and p.count_dtype is not None:
                return name
    raise ValueError(f"{path}: face element has no vertex_index/vertex_indices list property")


def _fan(path: str, counts: np.ndarray, flat: np.ndarray) -> np.ndarray:
    """Fan-triangulate polygons given per-polygon corner counts and the concatenated corners."""
    counts = np.asarray(counts, np.int64)
    flat = np.asarray(flat).astype(np.int64)
    small = np.nonzero(counts < 3)[0]
    if small.size:
        i = int(small[0])
        raise ValueError(f"{path}: face {i} has {counts[i]} vertices (need at least 3)")
    if np.all(counts == 3):
        return flat.reshape(-1, 3)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    ntri = counts - 2
    first = np.repeat(starts, ntri)
    # j runs over 1..n-2 within each polygon: triangle (c0, c_j, c_j+1)
    j = np.arange(ntri.sum()) - np.repeat(np.cumsum(ntri) - ntri, ntri) + 1
    return np.stack([flat[first], flat[first + j], flat[first + j + 1]], axis=1)


def _read_binary(path: str, data: bytes, body: int, elements: list[_Element], order: str):
    """{element: {property: column}}; a list property's column is ``(counts, flat values)``."""
    out: dict[str, dict[str, object]] = {}
    off = body
    for el in elements:
        cols: dict[str, object] = {}
        if all(p.count_dtype is None for p in el.props):
            dt = np.dtype([(p.name, order + p.dtype) for p in el.props])
            size = dt.itemsize * el.count
            if off + size > len(data):
                raise damaged(path, "PLY", f"element {el.name!r} needs {size} bytes at "
                                           f"offset {off}, the file has {len(data)}")
            rec = np.frombuffer(data, dtype=dt, count=el.count, offset=off)
            for p in el.props:
                cols[p.name] = rec[p.name]
            off += size
            out[el.name] = cols
            continue
        fast = None
        if el.count > 0:
            # Guess that every row's lists are as long as the first row's; verified below.
            fields, pos = [], off
            for p in el.props:
                if p.count_dtype is None:
                    fields.append((p.name, order + p.dtype))
                    pos += np.dtype(p.dtype).itemsize
                else:
                    cdt = np.dtype(order + p.count_dtype)
                    if pos + cdt.itemsize > len(data):
                        break
                    n = int(np.frombuffer(data, cdt, 1, pos)[0])
                    fields.append((p.name + ".count", cdt.str))
                    fields.append((p.name, order + p.dtype, (n,)))
                    pos += cdt.itemsize + n * np.dtype(p.dtype).itemsize
            else:
                dt = np.dtype(fields)
                if off + dt.itemsize * el.count <= len(data):
                    rec = np.frombuffer(data, dtype=dt, count=el.count, offset=off)
                    if all(np.all(rec[p.name + ".count"] == rec[p.name].shape[1])
                           for p in el.props if p.count_dtype is not None):
                        fast = rec
        if fast is not None:
            for p in el.props:
                if p.count_dtype is None:
                    cols[p.name] = fast[p.name]
                else:
                    v = fast[p.name]
                    cols[p.name] = (np.full(el.count, v.shape[1]), v.reshape(-1))
            off += fast.dtype.itemsize * el.count
        else:
            # Row by row: only the list lengths are read here, the values are gathered after.
            layout = []
            for p in el.props:
                sz = np.dtype(p.dtype).itemsize
                if p.count_dtype is None:
                    layout.append((p.name, None, sz))
                else:
                    c = np.dtype(p.count_dtype)
                    code = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I",
                            "i8": "q", "u8": "Q"}.get(c.str[1:])
                    if code is None:
                        raise ValueError(f"{path}: list count of {p.name!r} must be an integer")
                    layout.append((p.name, order + code, sz))
            # Every row holds at least its scalars and list counts: a count the file
            # cannot hold is refused before anything of its size is allocated.
            least = sum(np.dtype(p.count_dtype or p.dtype).itemsize for p in el.props)
            if el.count * least > len(data) - off:
                raise damaged(path, "PLY", f"element {el.name!r} has {el.count} rows of at "
                                           f"least {least} bytes, {len(data) - off} left")
            starts = {p.name: np.empty(el.count, np.int64) for p in el.props}
            counts = {p.name: np.empty(el.count, np.int64) for p in el.props}
            unpack = struct.unpack_from
            try:
                for row in range(el.count):
                    for name, code, sz in layout:
                        if code is None:
                            starts[name][row] = off
                            counts[name][row] = 1
                            off += sz
                        else:
                            (n,) = unpack(code, data, off)
                            off += struct.calcsize(code)
                            starts[name][row] = off
                            counts[name][row] = n
                            off += n * sz
                    if off > len(data):
                        raise struct.error
            except struct.error:
                raise damaged(path, "PLY", f"the data ends in element {el.name!r} "
                                           f"row {row}") from None
            buf = np.frombuffer(data, np.uint8)
            for p in el.props:
                sz = np.dtype(p.dtype).itemsize
                n = counts[p.name]
                nb = n * sz
                byte = (np.repeat(starts[p.name], nb) + np.arange(int(nb.sum()))
                        - np.repeat(np.cumsum(nb) - nb, nb))
                vals = buf[byte].view(order + p.dtype)
                cols[p.name] = vals if p.count_dtype is None else (n, vals)
        out[el.name] = cols
    if off != len(data):
        raise ValueError(f"{path}: invalid PLY file -- {len(data) - off} bytes of trailing "
                         "content after the last element")
    return out


def _read_ascii(path: str, data: bytes, body: int, elements: list[_Element]):
    """Like :func:`_read_binary`, for the ascii format (whitespace-separated tokens)."""
    tokens = data[body:].split()
    out: dict[str, dict[str, object]] = {}
    pos = 0
    for el in elements:
        cols: dict[str, object] = {}
        k = len(el.props)
        if all(p.count_dtype is None for p in el.props):
            need = k * el.count
            if pos + need > len(tokens):
                raise damaged(path, "PLY", f"element {el.name!r} needs {need} values, "
                                           f"{len(tokens) - pos} left")
            try:
                arr = np.array(tokens[pos:pos + need], dtype=np.float64).reshape(el.count, k)
            except ValueError:
                raise ValueError(f"{path}: could not parse a number in element "
                                 f"{el.name!r}") from None
            for i, p in enumerate(el.props):
                cols[p.name] = arr[:, i]
            pos += need
            out[el.name] = cols
            continue
        if k == 1 and el.count > 0 and pos < len(tokens):
            # One list per row (the usual face element): try rows of a constant length.
            try:
                n = int(tokens[pos])
                need = (n + 1) * el.count
                if n >= 0 and pos + need <= len(tokens):
                    arr = np.array(tokens[pos:pos + need], dtype=np.float64)
                    arr = arr.reshape(el.count, n + 1)
                    if np.all(arr[:, 0] == n):
                        cols[el.props[0].name] = (np.full(el.count, n), arr[:, 1:].reshape(-1))
                        pos += need
                        out[el.name] = cols
                        continue
            except ValueError:
                pass  # fall through to the row loop, which names the row
        vals: dict[str, list] = {p.name: [] for p in el.props}
        cnts: dict[str, list] = {p.name: [] for p in el.props}
        row = 0
        try:
            for row in range(el.count):
                for p in el.props:
                    if p.count_dtype is None:
                        vals[p.name].append(float(tokens[pos]))
                        pos += 1
                    else:
                        n = int(tokens[pos])
                        items = tokens[pos + 1:pos + 1 + n]
                        if n < 0 or len(items) != n:
                            raise IndexError
                        vals[p.name].extend(float(t) for t in items)
                        cnts[p.name].append(n)
                        pos += 1 + n
        except IndexError:
            raise damaged(path, "PLY", f"the data ends in element {el.name!r} "
                                       f"row {row}") from None
        except ValueError:
            raise ValueError(f"{path}: could not parse element {el.name!r} row {row}") from None
        for p in el.props:
            v = np.asarray(vals[p.name], np.float64)
            cols[p.name] = v if p.count_dtype is None else (np.asarray(cnts[p.name], np.int64), v)
        out[el.name] = cols
    if pos != len(tokens):
        raise ValueError(f"{path}: trailing tokens after the end of the PLY data")
    return out


def read_ply(path: str | os.PathLike) -> MeshData:
    """Read a PLY file into an object-space :class:`MeshData` (uv not flipped; normals as
    stored). Raises ``OSError`` if unreadable, ``ValueError`` naming the file on malformed
    content."""
    path = os.fspath(path)
    data = read_bytes(path, "PLY")
    fmt, elements, body = _parse_header(path, data)
    by_name = {el.name: el for el in elements}
    if "vertex" not in by_name:
        raise ValueError(f"{path}: PLY file has no 'vertex' element")
    if "face" not in by_name:
        raise ValueError(f"{path}: PLY file has no 'face' element")
    vel = by_name["vertex"]
    names, uv, has_n = _column_sets(vel)
    for c in ("x", "y", "z"):
        if c not in names:
            raise ValueError(f"{path}: vertex element has no {c!r} property")
    fname = _face_list_name(path, by_name["face"])

    if fmt == "ascii":
        cols = _read_ascii(path, data, body, elements)
    else:
        order = "<" if fmt.endswith("little_endian") else ">"
        cols = _read_binary(path, data, body, elements, order)

    v = cols["vertex"]
    positions = np.stack([np.asarray(v[c], np.float64) for c in ("x", "y", "z")], axis=1)
    normals = (np.stack([np.asarray(v[c], np.float64) for c in ("nx", "ny", "nz")], axis=1)
               if has_n else None)
    uvs = (np.stack([np.asarray(v[c], np.float64) for c in uv], axis=1) if uv else None)
    if not np.all(np.isfinite(positions)):
        raise ValueError(f"{path}: mesh contains invalid vertex position data")

    counts, flat = cols["face"][fname]
    faces = _fan(path, counts, flat)
    if faces.size and (faces.min() < 0 or faces.max() >= len(positions)):
        bad = int(np.nonzero((faces < 0) | (faces >= len(positions)))[0][0])
        raise ValueError(f"{path}: triangle {bad} references a vertex outside "
                         f"0..{len(positions) - 1}")
    reserved = {"x", "y", "z", "nx", "ny", "nz", *(uv or ())}
    attributes = _attributes("vertex", vel, v, reserved)
    # A polygon's attributes go to each triangle of its fan.
    per_triangle = np.asarray(counts, np.int64) - 2
    attributes.update({k: np.repeat(a, per_triangle, axis=0) for k, a in
                       _attributes("face", by_name["face"], cols["face"], set()).items()})
    return MeshData(positions, faces, normals, uvs, attributes=attributes)
