"""OpenEXR files read: the one reader of them, for textures and environment maps
(:mod:`gptrace.readers.image`), ``gptrace diff`` and renders read back (``gptrace compare``,
the tests). Writing them is :mod:`gptrace.image_io`.

The first part of a file, through the ``OpenEXR`` package: each channel by its full name (a
layer's as ``stderr.R``) as an (H, W) array of the stored type (``float16``, ``float32`` or
``uint32``), and the header's attributes. The header is read first and the image's size
checked against the ``image_pixels`` limit before a pixel is read. A file that cannot be read
raises ``ValueError`` naming it and saying that it is truncated or corrupt. The ``OpenEXR``
package prints its own lines about such a file besides: its C++ code writes them to the
process's standard output and error, out of reach of Python's streams, and the package
exposes no setting that silences them.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from ..limits import check
from .damage import cut_in_signature, damaged

#: The first four bytes of every OpenEXR file.
SIGNATURE = b"v/1\x01"

# What the package raises for a file it cannot parse: RuntimeError from the library,
# UnicodeDecodeError (a ValueError) for a string attribute that is not UTF-8.
_PARSE_ERRORS = (RuntimeError, ValueError)


@dataclass
class ExrFile:
    channels: dict[str, np.ndarray]  # full channel name -> (H, W), as stored
    header: dict                     # attribute name -> value, as the package gives it

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the data window."""
        lo, hi = self.header["dataWindow"]
        return int(hi[0]) - int(lo[0]) + 1, int(hi[1]) - int(lo[1]) + 1


def read_exr_file(path, pixels: bool = True) -> ExrFile:
    """The header and (unless not ``pixels``) the channels of the OpenEXR file ``path``;
    ``ValueError`` naming the file if it is missing, not an OpenEXR file, truncated,
    corrupt or larger than the ``image_pixels`` limit."""
    import OpenEXR

    path = os.fspath(path)
    try:
        with open(path, "rb") as f:
            head, size = f.read(len(SIGNATURE)), os.fstat(f.fileno()).st_size
    except OSError as e:
        raise ValueError(f"{path}: {e.strerror or e}") from None
    if cut_in_signature(head, SIGNATURE):
        raise damaged(path, "OpenEXR", f"{size} bytes, fewer than its {len(SIGNATURE)}-byte "
                                       "signature")
    if head != SIGNATURE:
        raise ValueError(f"{path}: not an OpenEXR file (it starts with {head!r}, "
                         f"not {SIGNATURE!r})")
    try:
        with OpenEXR.File(path, header_only=True) as f:
            header = dict(f.header())  # the package clears it when the file closes
    except _PARSE_ERRORS:
        raise damaged(path, "OpenEXR", f"its header cannot be read from its {size} "
                                       "bytes") from None
    exr = ExrFile({}, header)
    if not pixels:
        return exr
    w, h = exr.size
    check("image_pixels", max(w, 0) * max(h, 0), f"{path}: OpenEXR image {w}x{h}")
    try:
        with OpenEXR.File(path, separate_channels=True) as f:
            # A part whose pixel data cannot be read is left out of ``parts`` (the package
            # prints a warning instead of raising).
            parts = f.parts
            if parts:
                exr.channels = {k: np.asarray(c.pixels) for k, c in parts[0].channels.items()}
    except _PARSE_ERRORS:
        parts = None
    if not parts:
        n = len(header.get("channels", []))
        raise damaged(path, "OpenEXR", f"the pixels of its {w}x{h} image of {n} channel"
                                       f"{'s' * (n != 1)} cannot be read from its {size} bytes")
    return exr


def read_exr(path) -> dict[str, np.ndarray]:
    """All channels of an OpenEXR file as float32 (H, W) arrays, by full name."""
    return {k: v.astype(np.float32) for k, v in read_exr_file(path).channels.items()}


def read_exr_metadata(path) -> dict:
    """The header attributes that :func:`gptrace.image_io.save_render` wrote, without their
    ``gptrace:`` prefix."""
    from ..image_io import METADATA_PREFIX

    header = read_exr_file(path, pixels=False).header
    return {k[len(METADATA_PREFIX):]: v for k, v in header.items()
            if k.startswith(METADATA_PREFIX)}
