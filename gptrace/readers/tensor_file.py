"""Mitsuba's tensor file (``src/core/tensor.cpp``; ``mitsuba.tensor_io``), the container of
RGL's measured ``.bsdf`` files: the 12 bytes ``tensor_file\\0``, the version (two bytes,
1 and 0), the field count (uint32), then per field its name (uint16 length and UTF-8
bytes), ndim (uint16), dtype (one byte, Mitsuba's Struct type: 1 uint8 ... 10 float32,
11 float64), the data's offset from the file's start (uint64) and its shape (ndim uint64),
all little endian; each field's data, C order, at its offset."""
from __future__ import annotations

import struct

import numpy as np

from .damage import damaged, read_signed

SIGNATURE = b"tensor_file\0"

#: Mitsuba's Struct type codes (``Struct::Type``) and the numpy types they name.
DTYPES = {1: np.uint8, 2: np.int8, 3: np.uint16, 4: np.int16, 5: np.uint32, 6: np.int32,
          7: np.uint64, 8: np.int64, 9: np.float16, 10: np.float32, 11: np.float64}


def read_tensor_file(path) -> dict[str, np.ndarray]:
    """The fields of a tensor file, name -> array (its dtype and shape as stored);
    ValueError naming the file, and the field where one is at fault, for anything it
    cannot read (a file cut off or with offsets past its end says so)."""
    path, raw = read_signed(path, SIGNATURE, "tensor", "tensor")
    pos = 0

    def unpack(fmt: str, what: str):
        nonlocal pos
        size = struct.calcsize(fmt)
        if pos + size > len(raw):
            raise damaged(path, "tensor", f"{len(raw)} bytes, ending inside {what}")
        out = struct.unpack_from(fmt, raw, pos)
        pos += size
        return out

    unpack("<12s", "the header")
    version = unpack("<BB", "the version")
    if version != (1, 0):
        raise ValueError(f"{path}: tensor file version {version[0]}.{version[1]} is not "
                         "supported (only 1.0)")
    (count,) = unpack("<I", "the field count")
    headers = []
    for i in range(count):
        (length,) = unpack("<H", f"field {i}'s name")
        (name,) = unpack(f"<{length}s", f"field {i}'s name")
        try:
            name = name.decode()
        except UnicodeDecodeError:
            raise damaged(path, "tensor", f"field {i}'s name {name!r} is not UTF-8") from None
        ndim, code, offset = unpack("<HBQ", f"field '{name}''s header")
        shape = unpack(f"<{ndim}Q", f"field '{name}''s shape")
        if code not in DTYPES:
            raise damaged(path, "tensor", f"field '{name}' has dtype code {code}, not one "
                                          f"of 1 to {len(DTYPES)}")
        headers.append((name, np.dtype(DTYPES[code]).newbyteorder("<"), shape, offset))
    fields = {}
    for name, dtype, shape, offset in headers:
        nbytes = dtype.itemsize * int(np.prod(shape, dtype=np.uint64))
        if offset + nbytes > len(raw):
            raise damaged(path, "tensor", f"field '{name}' of shape {tuple(shape)} needs "
                                          f"{nbytes} bytes at offset {offset}, the file has "
                                          f"{len(raw)}")
        data = np.frombuffer(raw, dtype, int(np.prod(shape)), offset).reshape(shape)
        fields[name] = data.astype(dtype.newbyteorder("="))
    return fields
