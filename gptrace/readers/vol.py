"""Mitsuba's binary ``.vol`` grid format (``include/mitsuba/render/volume_grid.h``).

Little-endian: the bytes ``VOL`` and the version byte 3; an int32 encoding (1: float32,
the only one Mitsuba 3 reads); int32 sizes ``xres, yres, zres``; an int32 channel count;
six float32 ``xmin, ymin, zmin, xmax, ymax, zmax`` (a bounding box); then
``xres * yres * zres * channels`` float32 values, x varying fastest, then y, then z, the
channels of one cell together.
"""
from __future__ import annotations

import struct

import numpy as np

from .damage import damaged, read_signed

HEADER = struct.Struct("<3sBiiiii6f")
SIGNATURE = b"VOL\x03"


def read_vol(path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(data (zres, yres, xres, channels) float32, bbox lower, bbox upper) of a ``.vol``
    file; ValueError naming the file for anything it cannot read (one that ends early or
    whose sizes do not match its data says it is truncated or corrupt)."""
    path, raw = read_signed(path, SIGNATURE, "volume", ".vol")
    if len(raw) < HEADER.size:
        raise damaged(path, ".vol", f"{len(raw)} bytes, shorter than the {HEADER.size}-byte "
                                    "header")
    _, _, encoding, xres, yres, zres, channels, *box = HEADER.unpack_from(raw)
    if encoding != 1:
        raise ValueError(f"{path}: .vol encoding {encoding} is not supported (only 1, float32)")
    if min(xres, yres, zres, channels) < 1:
        raise damaged(path, ".vol", f"its size {xres}x{yres}x{zres} with {channels} "
                                    "channel(s) holds no values")
    count = xres * yres * zres * channels
    if len(raw) != HEADER.size + 4 * count:
        raise damaged(path, ".vol", f"{len(raw) - HEADER.size} bytes of data, expected "
                                    f"{4 * count} for {xres}x{yres}x{zres}x{channels} float32")
    data = np.frombuffer(raw, "<f4", count, HEADER.size).reshape(zres, yres, xres, channels)
    return data.astype(np.float32), np.array(box[:3]), np.array(box[3:])


def write_vol(path, data: np.ndarray, lower=(0, 0, 0), upper=(1, 1, 1)) -> None:
    """Write ``data`` (zres, yres, xres[, channels]) as a float32 ``.vol`` file."""
    data = np.asarray(data, np.float32)
    if data.ndim == 3:
        data = data[..., None]
    zres, yres, xres, channels = data.shape
    with open(path, "wb") as f:
        f.write(HEADER.pack(b"VOL", 3, 1, xres, yres, zres, channels,
                            *map(float, lower), *map(float, upper)))
        f.write(data.astype("<f4").tobytes())
