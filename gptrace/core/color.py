"""Colour: linear Rec. 709 / sRGB primaries (D65) throughout, as in Mitsuba's RGB mode.

Only the preview is encoded: IEC 61966-2-1 sRGB transfer function, no tone mapping beyond
clipping to [0, 1].
"""
from __future__ import annotations

import numpy as np


#: Rec. 709 luminance weights of linear RGB (Mitsuba's ``luminance``, ``core/spectrum.h``).
LUMINANCE = (0.212671, 0.715160, 0.072169)


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB opto-electronic transfer function (linear segment below 0.0031308)."""
    x = np.clip(np.asarray(linear, dtype=np.float64), 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)

