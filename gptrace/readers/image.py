"""Image files that scenes name (textures, environment maps), read as Mitsuba's
``Bitmap`` reads them (``src/core/bitmap.cpp``).

Formats, told apart by their first bytes as Mitsuba does: PNG, JPEG, BMP and TGA through
Pillow; OpenEXR by :mod:`gptrace.readers.exr` (its first part); Radiance RGBE (``.hdr``)
by :func:`read_rgbe` here, as no light, well-kept package reads it. A file that ends early
or whose bytes are damaged is a ``ValueError`` naming it that says so
(:func:`gptrace.readers.damage.damaged`).

An :class:`Image` keeps the pixels as the file stores them: (H, W, C), row 0 at the top,
in the file's component type (``uint8`` or ``uint16`` for 8- and 16-bit files, ``float16``
or ``float32`` for EXR, ``float32`` for RGBE), with Mitsuba's name for the channel layout
(``Y``, ``YA``, ``RGB``, ``RGBA``, ``XYZ``, ``XYZA``) and whether the values are sRGB
encoded (the 8- and 16-bit formats; EXR and RGBE hold linear values). :meth:`Image.linear`
gives what Mitsuba's ``Bitmap::convert`` to float RGB or Y gives: sRGB decoded, XYZ turned
into linear sRGB, alpha dropped (not divided out: EXR alpha is premultiplied, that of
8-bit files is not, and Mitsuba drops both alike).

Differences from Mitsuba: a 16-bit colour PNG is an error, since Pillow reduces it to
8 bits (16-bit grey PNGs are read); PFM, PPM and chroma-subsampled EXR files are not read.
"""
from __future__ import annotations

import os
import re
import struct
import zlib
from dataclasses import dataclass

import numpy as np

from ..core.color import srgb_decode
from ..limits import check, check_file_size
from .damage import cut_in_signature, damaged
from .exr import SIGNATURE as EXR_SIGNATURE
from .exr import read_exr_file


#: CIE XYZ to linear sRGB (Mitsuba's ``xyz_to_srgb``, ``core/spectrum.h``).
XYZ_TO_SRGB = np.array([[3.240479, -1.537150, -0.498535],
                        [-0.969256, 1.875991, 0.041556],
                        [0.055648, -0.204043, 1.057311]])


@dataclass
class Image:
    pixels: np.ndarray  # (H, W, C), as stored
    layout: str         # Y, YA, RGB, RGBA, XYZ or XYZA
    srgb: bool          # values are sRGB encoded (8- and 16-bit files)
    path: str

    @property
    def width(self) -> int:
        return self.pixels.shape[1]

    @property
    def height(self) -> int:
        return self.pixels.shape[0]

    @property
    def integer(self) -> bool:
        """8- or 16-bit components (normalised by 255 or 65535 when decoded)."""
        return self.pixels.dtype.kind == "u"

    def colour(self) -> np.ndarray:
        """The colour channels (alpha dropped) as stored: (H, W, 1) or (H, W, 3)."""
        return self.pixels[..., :1] if self.layout in ("Y", "YA") else self.pixels[..., :3]

    def normalised(self) -> np.ndarray:
        """The colour channels (float64), integer data scaled to [0, 1] (by the float32
        reciprocal of 255 or 65535, as Mitsuba's conversion scales them)."""
        c = self.colour()
        if self.integer:
            scale = np.float32(1) / np.iinfo(c.dtype).max
            return (c.astype(np.float32) * scale).astype(np.float64)
        return c.astype(np.float64)

    def decode_table(self, raw: bool = False) -> np.ndarray:
        """Integer data only: the float32 value :meth:`linear` gives each code 0 .. 255
        (or 65535), sRGB decoded unless ``raw``."""
        top = np.iinfo(self.pixels.dtype).max
        v = (np.arange(top + 1, dtype=np.float32) * (np.float32(1) / top)).astype(np.float64)
        return (srgb_decode(v) if self.srgb and not raw else v).astype(np.float32)

    def linear(self, raw: bool = False) -> np.ndarray:
        """Linear float32 values, (H, W, 1) for grey images, else (H, W, 3) RGB: sRGB
        decoded unless ``raw``, XYZ turned into RGB."""
        if self.integer and not self.layout.startswith("XYZ"):
            # Each code decoded once, then looked up: the same values, without float64
            # copies of the image.
            return self.decode_table(raw)[self.colour()]
        v = self.normalised()
        if self.srgb and not raw:
            v = srgb_decode(v)
        if self.layout.startswith("XYZ"):
            v = v @ XYZ_TO_SRGB.T
        return v.astype(np.float32)

    def histogram(self) -> np.ndarray:
        """Integer data only: how many texels hold each code, (channels, 256 or 65536)
        int64 counts of the colour channels."""
        c = self.colour()
        counts = np.zeros((c.shape[2], np.iinfo(c.dtype).max + 1), np.int64)
        rows = max(1, (1 << 20) // max(1, c.shape[1]))  # bincount makes int64 copies
        for y in range(0, c.shape[0], rows):
            block = c[y:y + rows].reshape(-1, c.shape[2])
            for k in range(c.shape[2]):
                counts[k] += np.bincount(block[:, k], minlength=counts.shape[1])
        return counts


#: The first bytes of the formats told apart by them (a TGA file has none; Pillow reads
#: whatever the others are not).
SIGNATURES = {"OpenEXR": EXR_SIGNATURE, "Radiance RGBE": b"#?", "PNG": b"\x89PNG\r\n\x1a\n",
              "JPEG": b"\xff\xd8\xff", "BMP": b"BM"}


def read_image(path) -> Image:
    """The image stored at ``path``; ``ValueError`` naming the file if it is missing,
    unreadable, truncated, corrupt or of a layout that Mitsuba's ``Bitmap`` does not read."""
    path = os.fspath(path)
    check_file_size(path, "image file")
    try:
        with open(path, "rb") as f:
            head = f.read(64)
    except OSError as e:
        raise ValueError(f"image file '{path}': {e.strerror or e}") from None
    fmt = next((name for name, sig in SIGNATURES.items() if head.startswith(sig)), None)
    cut = [name for name, sig in SIGNATURES.items() if cut_in_signature(head, sig)]
    if fmt is None and cut:  # too short to hold the signature it begins
        raise damaged(path, cut[0] if len(cut) == 1 else "image",
                      f"{len(head)} bytes, fewer than its signature" if head else "empty")
    try:
        if fmt == "OpenEXR":
            return read_exr_image(path)
        if fmt == "Radiance RGBE":
            return read_rgbe(path)
        return _read_pillow(path, head, fmt)
    except ValueError as e:
        msg = str(e)
        if path in msg:
            raise
        raise ValueError(f"image file '{path}': {msg}") from None


# --- PNG, JPEG, BMP, TGA ---------------------------------------------------------------

#: Pillow modes read as they are: mode -> (layout, component type).
_PILLOW_MODES = {"L": ("Y", np.uint8), "LA": ("YA", np.uint8), "RGB": ("RGB", np.uint8),
                 "RGBA": ("RGBA", np.uint8), "I;16": ("Y", np.uint16),
                 "I;16B": ("Y", np.uint16), "I;16L": ("Y", np.uint16)}

#: What Pillow raises for data it cannot decode: a stream that ends early ("image file is
#: truncated", "Truncated File Read"), a broken PNG chunk (SyntaxError), bad compressed data
#: and the plugins' own parsing errors.
_PILLOW_DECODE_ERRORS = (OSError, EOFError, SyntaxError, ValueError, IndexError, KeyError,
                         TypeError, struct.error, zlib.error)


def _read_pillow(path: str, head: bytes, fmt: str | None) -> Image:
    from PIL import Image as PILImage

    if fmt == "PNG" and len(head) > 25 and head[24] == 16 and head[25] in (2, 4, 6):
        # IHDR: bit depth 16 with colour type RGB, grey + alpha or RGBA.
        raise ValueError("16-bit colour PNG files are not supported (Pillow reads them as "
                         "8-bit); store the texture as an 8-bit PNG or an OpenEXR file")
    try:
        im = PILImage.open(path)
    except PILImage.DecompressionBombError as e:  # past Pillow's own pixel limit
        raise ValueError(str(e)) from None
    except (OSError, SyntaxError, ValueError):
        if fmt is not None:
            raise damaged(path, fmt, "its header cannot be read") from None
        raise ValueError("not an image file gptrace reads (PNG, JPEG, BMP, TGA, OpenEXR or "
                         "Radiance RGBE), or one whose first bytes are corrupt") from None
    with im:
        w, h = im.size
        check("image_pixels", w * h, f"image {w}x{h}")
        if im.format not in ("PNG", "JPEG", "BMP", "TGA"):
            raise ValueError(f"unsupported image format {im.format} (gptrace reads PNG, "
                             "JPEG, BMP, TGA, OpenEXR and Radiance RGBE)")
        mode = im.mode
        if mode == "1":
            mode = "L"
        elif mode in ("P", "PA"):  # a palette: its colours (Mitsuba expands it too)
            mode = "RGBA" if mode == "PA" or "transparency" in im.info else "RGB"
        elif mode == "I" and im.format == "PNG":  # 16-bit grey in older Pillows
            mode = "I;16"
        if mode not in _PILLOW_MODES:
            raise ValueError(f"unsupported {im.format} pixel format '{mode}' (Mitsuba reads "
                             "grey, grey + alpha, RGB and RGBA)")
        layout, dtype = _PILLOW_MODES[mode]
        try:
            decoded = im.convert(mode) if im.mode in ("1", "P", "PA") else im
            pixels = np.asarray(decoded).astype(dtype)
        except _PILLOW_DECODE_ERRORS:
            raise damaged(path, im.format, f"the pixels of its {w}x{h} image cannot be "
                                           "decoded") from None
    if pixels.ndim == 2:
        pixels = pixels[..., None]
    return Image(np.ascontiguousarray(pixels), layout, True, path)


# --- OpenEXR ------------------------------------------------------------------------------

#: EXR channel names (in storage order) of each layout Mitsuba recognises.
_EXR_LAYOUTS = {("R", "G", "B", "A"): "RGBA", ("R", "G", "B"): "RGB", ("Y", "A"): "YA",
                ("Y",): "Y", ("X", "Y", "Z", "A"): "XYZA", ("X", "Y", "Z"): "XYZ"}


def read_exr_image(path: str) -> Image:
    """The first part of an OpenEXR file (:mod:`gptrace.readers.exr`) in one of Mitsuba's
    layouts."""
    channels = read_exr_file(path).channels
    if len({n.rpartition(".")[0] for n in channels}) == 1:
        # One layer ("diffuse.R", ...): its channels by their own names.
        channels = {n.rpartition(".")[2]: c for n, c in channels.items()}
    for order, layout in _EXR_LAYOUTS.items():
        if sorted(channels) == sorted(order):
            break
    else:
        raise ValueError(f"unsupported OpenEXR channels {sorted(channels)} (Mitsuba reads "
                         "Y[A], RGB[A] and XYZ[A])")
    arrays = [channels[n] for n in order]
    if any(a.dtype.kind not in "f" for a in arrays):
        raise ValueError("integer OpenEXR channels are not supported")
    if len({a.shape for a in arrays}) > 1:
        raise ValueError("subsampled OpenEXR channels are not supported")
    dtype = np.float16 if all(a.dtype == np.float16 for a in arrays) else np.float32
    pixels = np.stack([a.astype(dtype) for a in arrays], axis=-1)
    return Image(pixels, layout, False, path)


# --- Radiance RGBE ------------------------------------------------------------------------

_RESOLUTION = re.compile(rb"([-+])Y\s+(\d+)\s+([-+])X\s+(\d+)")


def read_rgbe(path) -> Image:
    """A Radiance RGBE (``.hdr``) file: float32 RGB, or XYZ for ``32-bit_rle_xyze``.

    The format (Ward, "Real pixels", Graphics Gems II, 1991; the Radiance file format
    notes): a header of ``KEY=VALUE`` lines after ``#?RADIANCE`` (or any ``#?`` program
    name) and before an empty line; a resolution line ``-Y H +X W`` (a ``+`` flips that
    axis); then each scanline, either flat (4 bytes per pixel: mantissas R, G, B and a
    shared exponent E) or, for 8 <= W < 32768, run-length encoded: the bytes 2, 2 and W
    (16-bit, big-endian), then each of the four components over the row as runs (a count
    byte c > 128 repeats the next byte c - 128 times; otherwise c literal bytes follow).
    A pixel is ``m · 2^(E - 136)``, 0 where E = 0 (Walter's ``rgbe.c``, which Mitsuba uses;
    ``EXPOSURE`` is not applied, as in Mitsuba).
    """
    path = os.fspath(path)
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(b"#?"):
        raise ValueError("not a Radiance RGBE file (it does not start with '#?')")
    end = data.find(b"\n\n")
    if end < 0:
        raise damaged(path, "Radiance RGBE", "no empty line ends its header")
    fmt = b"32-bit_rle_rgbe"
    for line in data[:end].split(b"\n")[1:]:
        if line.startswith(b"FORMAT="):
            fmt = line[len(b"FORMAT="):].strip()
    if fmt not in (b"32-bit_rle_rgbe", b"32-bit_rle_xyze"):
        raise ValueError(f"unsupported RGBE format {fmt.decode(errors='replace')!r}")
    eol = data.find(b"\n", end + 2)
    if eol < 0:
        raise damaged(path, "Radiance RGBE", "it ends in its resolution line")
    m = _RESOLUTION.fullmatch(data[end + 2:eol].strip())
    if m is None:
        raise ValueError("unsupported RGBE resolution line (expected '-Y H +X W')")
    flip_y, h, flip_x, w = m.group(1) == b"+", int(m.group(2)), m.group(3) == b"-", int(m.group(4))
    check("image_pixels", h * w, f"RGBE image {w}x{h}")
    # A scanline takes at least 4 bytes a pixel flat, or its run-length header and one
    # run of at most 127 pixels a byte pair per component: refuse sizes the file cannot hold.
    least = h * min(4 * w, 4 + 8 * -(-w // 127))
    if len(data) - eol - 1 < least:
        raise damaged(path, "Radiance RGBE", f"its {w}x{h} pixels need at least {least} "
                                             f"bytes, {len(data) - eol - 1} follow its header")
    rgbe = _rgbe_scanlines(path, np.frombuffer(data, np.uint8, offset=eol + 1), h, w)
    if flip_y:
        rgbe = rgbe[::-1]
    if flip_x:
        rgbe = rgbe[:, ::-1]
    # In float32, as rgbe.c (its factor is a float): m · 2^(E - 136) is exact there, down
    # to 2^-135 (a subnormal), so no float64 copies of the image are needed.
    e = rgbe[..., 3]
    factor = np.ldexp(np.float32(1), e.astype(np.int32) - 136)
    factor[e == 0] = 0
    pixels = rgbe[..., :3] * factor[..., None]
    return Image(pixels, "XYZ" if fmt.endswith(b"xyze") else "RGB", False, path)


def _rgbe_scanlines(path: str, b: np.ndarray, h: int, w: int) -> np.ndarray:
    """(h, w, 4) RGBE bytes of the scanlines in ``b``, the data of the file ``path``."""
    def ends_early(y: int) -> ValueError:
        return damaged(path, "Radiance RGBE", f"scanline {y} of {h} ends early")

    out = np.empty((h, w, 4), np.uint8)
    pos = 0
    for y in range(h):
        rle = (8 <= w < 32768 and pos + 4 <= len(b) and b[pos] == 2 and b[pos + 1] == 2
               and (int(b[pos + 2]) << 8 | int(b[pos + 3])) == w)
        if not rle:  # flat from here on (Walter's reader falls back the same way)
            rest = b[pos:pos + (h - y) * w * 4]
            if len(rest) < (h - y) * w * 4:
                raise ends_early(y)
            out[y:] = rest.reshape(h - y, w, 4)
            return out
        pos += 4
        for c in range(4):
            x = 0
            while x < w:
                if pos >= len(b):
                    raise ends_early(y)
                n = int(b[pos])
                run = n > 128
                if run:
                    n -= 128
                if n == 0 or x + n > w:
                    raise damaged(path, "Radiance RGBE", f"a bad run length in scanline {y}")
                if pos + (2 if run else 1 + n) > len(b):
                    raise ends_early(y)
                if run:
                    out[y, x:x + n, c] = b[pos + 1]
                    pos += 2
                else:
                    out[y, x:x + n, c] = b[pos + 1:pos + 1 + n]
                    pos += 1 + n
                x += n
    return out
