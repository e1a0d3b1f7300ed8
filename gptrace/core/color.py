"""Colour: linear Rec. 709 / sRGB primaries (D65) throughout, as in Mitsuba's RGB mode.

sRGB-encoded textures are decoded on reading, and only the preview is encoded:
display-linear values in [0, 1] (tone mapped by :mod:`gptrace.films.tonemap`). Both
directions are the IEC 61966-2-1 sRGB transfer function as colour-science implements it.
"""
from __future__ import annotations

import numpy as np


#: Rec. 709 luminance weights of linear RGB (Mitsuba's ``luminance``, ``core/spectrum.h``).
LUMINANCE = (0.212671, 0.715160, 0.072169)

#: Linear sRGB (Rec. 709 primaries, D65) to CIE 1931 XYZ, rows X, Y, Z: Mitsuba's
#: ``srgb_to_xyz`` (``core/spectrum.h``), with which its films write XYZ. Its Y row is
#: :data:`LUMINANCE`; colour-science's sRGB matrix differs from it by at most 3e-4.
SRGB_TO_XYZ = ((0.412453, 0.357580, 0.180423),
               LUMINANCE,
               (0.019334, 0.119193, 0.950227))


def luminance(rgb):
    """Rec. 709 luminance of linear RGB: of a Dr.Jit 3-vector in a kernel, as Mitsuba
    computes it (``r w_r + g w_g + b w_b`` in float32), or of a numpy array (..., 3) in
    float64."""
    if isinstance(rgb, (np.ndarray, list, tuple)):
        return np.asarray(rgb, np.float64) @ np.asarray(LUMINANCE)
    return rgb.x * LUMINANCE[0] + rgb.y * LUMINANCE[1] + rgb.z * LUMINANCE[2]


#: The sRGB transfer function's knee (IEC 61966-2-1): linear below it, a power above.
_KNEE = 0.0031308


def _spow(x: np.ndarray, p: float) -> np.ndarray:
    """Sign-preserving power ``sign(x) |x|^p``, as colour-science's ``spow``."""
    return np.sign(x) * np.abs(x) ** p


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB encoding (IEC 61966-2-1, the inverse EOTF: linear segment below
    0.0031308) of ``linear`` clipped to [0, 1], in float64.

    The formula of colour-science's ``eotf_inverse_sRGB`` (the tests hold the two equal);
    importing colour-science costs 1 to 2.5 s (it loads scipy, and matplotlib where
    installed), which every render would pay for its PNG preview.
    """
    x = np.clip(np.asarray(linear, dtype=np.float64), 0.0, 1.0)
    return np.where(x <= _KNEE, x * 12.92, 1.055 * _spow(x, 1 / 2.4) - 0.055)


def srgb_decode(encoded: np.ndarray) -> np.ndarray:
    """The sRGB decoding (IEC 61966-2-1, the EOTF: linear segment up to the encoded
    knee, 12.92 x 0.0031308) of ``encoded``, in float64: colour-science's ``eotf_sRGB``."""
    v = np.asarray(encoded, dtype=np.float64)
    return np.where(v <= 12.92 * _KNEE, v / 12.92, _spow((v + 0.055) / 1.055, 2.4))
