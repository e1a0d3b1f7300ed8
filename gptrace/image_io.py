"""Image files: linear OpenEXR (float32 channels) and an 8-bit sRGB PNG preview."""
from __future__ import annotations

import os
import struct
import zlib

import numpy as np

from .core.color import srgb_encode


def write_exr(path, channels: dict[str, np.ndarray], half: bool = False) -> None:
    """Write (H, W) arrays as named channels of a scanline OpenEXR file (ZIP compressed)."""
    import OpenEXR

    data = {k: np.ascontiguousarray(v, dtype=np.float16 if half else np.float32)
            for k, v in channels.items()}
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, data) as f:
        f.write(os.fspath(path))


def read_exr(path) -> dict[str, np.ndarray]:
    """All channels of an OpenEXR file as float32 (H, W) arrays."""
    import OpenEXR

    with OpenEXR.File(os.fspath(path), separate_channels=True) as f:
        return {k: np.asarray(c.pixels, dtype=np.float32)
                for k, c in f.parts[0].channels.items()}


def write_png(path, rgb8: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image as PNG (RFC 2083: IHDR, one zlib IDAT, IEND)."""
    img = np.ascontiguousarray(rgb8, dtype=np.uint8)
    h, w, _ = img.shape
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))  # filter type 0 per row

    def chunk(tag: bytes, body: bytes) -> bytes:
        return (struct.pack(">I", len(body)) + tag + body +
                struct.pack(">I", zlib.crc32(tag + body) & 0xFFFFFFFF))

    png = (b"\x89PNG\r\n\x1a\n" +
           chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def preview_8bit(linear: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """sRGB-encoded 8-bit version of a linear image, scaled by 2^exposure."""
    x = np.nan_to_num(np.asarray(linear, dtype=np.float64) * 2.0 ** exposure)
    return np.round(srgb_encode(x) * 255.0).astype(np.uint8)


def save_render(path, image: np.ndarray, stderr: np.ndarray | None = None,
                png: bool = True) -> list[str]:
    """Write ``image`` (H, W, 3) and its standard error as ``R, G, B, stderr.R, ...`` to an
    EXR at ``path``, and an sRGB PNG preview beside it. Returns the paths written."""
    path = os.fspath(path)
    channels = {c: image[..., i] for i, c in enumerate("RGB")}
    if stderr is not None:
        channels.update({f"stderr.{c}": stderr[..., i] for i, c in enumerate("RGB")})
    write_exr(path, channels)
    written = [path]
    if png:
        png_path = os.path.splitext(path)[0] + ".png"
        write_png(png_path, preview_8bit(image))
        written.append(png_path)
    return written
