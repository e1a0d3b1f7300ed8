"""Image files written: linear OpenEXR (float32 channels, with header metadata), an 8-bit
sRGB PNG preview (through Pillow, tone mapped by :mod:`gptrace.films.tonemap`) and
Radiance RGBE. Reading them is :mod:`gptrace.readers.image` (:mod:`gptrace.readers.exr`
for OpenEXR).

Every writer is atomic: it writes a temporary file in the destination folder and renames
it over the destination (``os.replace``), so an interrupted or failed write leaves the
previous file, or none, under the final name, never a truncated one.
"""
from __future__ import annotations

import contextlib
import os
import tempfile

import numpy as np

from .core.color import srgb_encode

#: Prefix of the EXR header attributes that :func:`save_render` writes.
METADATA_PREFIX = "gptrace:"


def plain_file_mode() -> int:
    """The permissions ``open(path, "w")`` gives a new file (0666 less the umask):
    ``mkstemp``'s own 0600 would make a render readable by its owner only."""
    return 0o666 & ~_umask()


def _umask() -> int:
    """The process's umask, read where the system shows it (Linux's ``Umask:`` line)
    rather than set and restored: ``os.umask`` can only read it by changing it, and a
    file another thread creates in between would get mode 0666."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    umask = os.umask(0o077)   # the strictest value while it is changed
    os.umask(umask)
    return umask


@contextlib.contextmanager
def atomic_path(path):
    """A temporary path beside ``path`` to write to; on success it replaces ``path``,
    with a new file's usual permissions (:func:`plain_file_mode`); on any exception it
    is removed and ``path`` is left as it was."""
    path = os.fspath(path)
    folder, name = os.path.split(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=folder)
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, plain_file_mode())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(tmp)
        raise


def _exr_attribute(value):
    """``value`` as an EXR header attribute: int, float or str."""
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    return str(value)


def write_exr(path, channels: dict[str, np.ndarray], half: bool = False,
              metadata: dict | None = None) -> None:
    """Write (H, W) arrays as named channels of a scanline OpenEXR file (ZIP compressed),
    with ``metadata`` (name -> int, float or str) as header attributes."""
    import OpenEXR

    data = {k: np.ascontiguousarray(v, dtype=np.float16 if half else np.float32)
            for k, v in channels.items()}
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    header.update({k: _exr_attribute(v) for k, v in (metadata or {}).items()})
    with atomic_path(path) as tmp, OpenEXR.File(header, data) as f:
        f.write(tmp)


def write_png(path, pixels: np.ndarray) -> None:
    """Write a uint8 image, (H, W) grey or (H, W, C) with C = 1 (grey), 2 (grey and
    alpha), 3 (RGB) or 4 (RGBA), as PNG."""
    from PIL import Image

    img = np.ascontiguousarray(pixels, dtype=np.uint8)
    if img.ndim == 3 and img.shape[2] == 1:
        img = img[..., 0]
    with atomic_path(path) as tmp:
        Image.fromarray(img).save(tmp, format="PNG")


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
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        f.write(header + out.tobytes())


#: Rows of the preview mapped at once (:func:`preview_8bit`).
_PREVIEW_ROWS = 64


def preview_8bit(linear: np.ndarray, exposure: float = 0.0,
                 tonemap: str = "clamp") -> np.ndarray:
    """8-bit sRGB preview of a linear image: scaled by 2^exposure, tone mapped by the
    operator ``tonemap`` (:mod:`gptrace.films.tonemap`), sRGB encoded. (H, W) grey and
    (H, W, 1) images are mapped as grey RGB and keep their shape."""
    from .films.tonemap import tonemap as apply

    x = np.asarray(linear)
    grey = x.ndim == 2 or x.shape[-1] == 1
    out = np.empty(x.shape[:2] + (3,), np.uint8)
    # In blocks of rows: the operators and the encoding are per pixel, and their float64
    # temporaries of a whole 1920 x 1080 image would add 200 MB to a render's peak.
    for y in range(0, x.shape[0], _PREVIEW_ROWS):
        block = np.asarray(x[y:y + _PREVIEW_ROWS], dtype=np.float64)
        rgb = np.repeat(block.reshape(block.shape[:2] + (1,)), 3, axis=-1) if grey else block
        out[y:y + _PREVIEW_ROWS] = np.round(srgb_encode(apply(rgb, tonemap, exposure)) * 255.0)
    return out[..., 0].reshape(x.shape) if grey else out


def save_render(path, image: np.ndarray, stderr: np.ndarray | None = None,
                png: bool = True, aovs: dict | None = None, metadata: dict | None = None,
                tonemap: str = "clamp", exposure: float = 0.0,
                names: tuple = ("R", "G", "B"), preview: np.ndarray | None = None) -> list[str]:
    """Write ``image`` (H, W, 3) and its standard error as ``R, G, B, stderr.R, ...`` to an
    EXR at ``path``, linear, with the (H, W) ``aovs`` as channels of their names and
    ``metadata`` (name -> int, float or str: spp, seed, render_seconds, ...) and the gptrace
    version as ``gptrace:<name>`` header attributes; and a PNG preview beside it, tone
    mapped (``tonemap``, ``exposure`` in EV), of ``preview`` (linear RGB; ``image`` by
    default). ``names`` are the image's channels in order (a film's pixel format:
    ``X, Y, Z``, or ``Y`` alone for the first). Returns the paths written."""
    from . import __version__

    path = os.fspath(path)
    channels = {c: image[..., i] for i, c in enumerate(names)}
    if stderr is not None:
        channels.update({f"stderr.{c}": stderr[..., i] for i, c in enumerate(names)})
    channels.update(aovs or {})
    meta = {"version": __version__, **(metadata or {})}
    write_exr(path, channels, metadata={METADATA_PREFIX + k: v for k, v in meta.items()})
    written = [path]
    if png:
        png_path = os.path.splitext(path)[0] + ".png"
        write_png(png_path, preview_8bit(image if preview is None else preview, exposure,
                                         tonemap))
        written.append(png_path)
    return written
