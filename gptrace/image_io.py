"""Image files written: linear OpenEXR (float32 channels), an 8-bit sRGB PNG preview
(through Pillow) and Radiance RGBE. Reading image files is :mod:`gptrace.readers.image`."""
from __future__ import annotations

import os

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
    from .readers.image import exr_channels

    return {k: v.astype(np.float32) for k, v in exr_channels(path).items()}


def write_png(path, pixels: np.ndarray) -> None:
    """Write a uint8 image, (H, W) grey or (H, W, C) with C = 1 (grey), 2 (grey and
    alpha), 3 (RGB) or 4 (RGBA), as PNG."""
    from PIL import Image

    img = np.ascontiguousarray(pixels, dtype=np.uint8)
    if img.ndim == 3 and img.shape[2] == 1:
        img = img[..., 0]
    Image.fromarray(img).save(os.fspath(path), format="PNG")


def write_rgbe(path, rgb: np.ndarray) -> None:
    """Write linear (H, W, 3) RGB as a flat (not run-length encoded) Radiance RGBE file:
    each pixel's mantissas ``floor(c · 256 / 2^e)`` share the exponent ``e + 128``, with
    ``2^e`` the power of two just above the largest component (Walter's ``rgbe.c``); the
    format is described in :func:`gptrace.readers.image.read_rgbe`."""
    rgb = np.asarray(rgb, np.float64)
    h, w, _ = rgb.shape
    v = rgb.max(axis=2)
    mantissa, e = np.frexp(v)
    keep = v >= 1e-32
    scale = np.where(keep, mantissa * 256.0 / np.where(keep, v, 1.0), 0.0)
    out = np.zeros((h, w, 4), np.uint8)
    out[..., :3] = np.floor(rgb * scale[..., None]).clip(0, 255)
    out[..., 3] = np.where(keep, e + 128, 0)
    header = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n".encode()
    with open(path, "wb") as f:
        f.write(header + out.tobytes())


def preview_8bit(linear: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """sRGB-encoded 8-bit version of a linear image, scaled by 2^exposure."""
    x = np.nan_to_num(np.asarray(linear, dtype=np.float64) * 2.0 ** exposure)
    return np.round(srgb_encode(x) * 255.0).astype(np.uint8)


def save_render(path, image: np.ndarray, stderr: np.ndarray | None = None,
                png: bool = True, aovs: dict | None = None) -> list[str]:
    """Write ``image`` (H, W, 3) and its standard error as ``R, G, B, stderr.R, ...`` to an
    EXR at ``path``, with the (H, W) ``aovs`` as channels of their names, and an sRGB PNG
    preview beside it. Returns the paths written."""
    path = os.fspath(path)
    channels = {c: image[..., i] for i, c in enumerate("RGB")}
    if stderr is not None:
        channels.update({f"stderr.{c}": stderr[..., i] for i, c in enumerate("RGB")})
    channels.update(aovs or {})
    write_exr(path, channels)
    written = [path]
    if png:
        png_path = os.path.splitext(path)[0] + ".png"
        write_png(png_path, preview_8bit(image))
        written.append(png_path)
    return written
