"""Colour: linear Rec. 709 / sRGB primaries (D65) throughout, as in Mitsuba's RGB mode.

sRGB-encoded textures are decoded on reading, and only the preview is encoded:
display-linear values in [0, 1] (tone mapped by :mod:`gptrace.films.tonemap`). Both
directions are the IEC 61966-2-1 sRGB transfer function as colour-science implements it.
"""
from __future__ import annotations

import numpy as np


#: Rec. 709 luminance weights of linear RGB (Mitsuba's ``luminance``, ``core/spectrum.h``).
LUMINANCE = (0.212671, 0.715160, 0.072169)


def luminance(rgb):
    """Rec. 709 luminance of linear RGB: of a Dr.Jit 3-vector in a kernel, as Mitsuba
    computes it (``r w_r + g w_g + b w_b`` in float32), or of a numpy array (..., 3) in
    float64."""
    if isinstance(rgb, (np.ndarray, list, tuple)):
        return np.asarray(rgb, np.float64) @ np.asarray(LUMINANCE)
    return rgb.x * LUMINANCE[0] + rgb.y * LUMINANCE[1] + rgb.z * LUMINANCE[2]


def _colour():
    import warnings

    with warnings.catch_warnings():
        # colour-science warns on import that matplotlib, which gptrace does not use,
        # is missing.
        warnings.simplefilter("ignore")
        import colour
    return colour


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB encoding (IEC 61966-2-1, the inverse EOTF: linear segment below
    0.0031308) of ``linear`` clipped to [0, 1], by ``colour.cctf_encoding``."""
    x = np.clip(np.asarray(linear, dtype=np.float64), 0.0, 1.0)
    return np.asarray(_colour().cctf_encoding(x, function="sRGB"), np.float64)


def srgb_decode(encoded: np.ndarray) -> np.ndarray:
    """The sRGB decoding (IEC 61966-2-1, the EOTF: linear segment below 0.04045) of
    ``encoded``, by ``colour.cctf_decoding``, in float64."""
    v = np.asarray(encoded, dtype=np.float64)
    return np.asarray(_colour().cctf_decoding(v, function="sRGB"), np.float64)

