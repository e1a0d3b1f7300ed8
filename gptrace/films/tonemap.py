"""Tone mapping of linear renders for 8-bit previews.

An operator maps scene-linear Rec. 709 RGB, already scaled by ``2^exposure``, to
display-linear RGB in [0, 1]; the sRGB transfer function (:func:`gptrace.core.color.srgb_encode`)
is applied after it. The EXR output is never tone mapped.

- ``clamp``: each channel clipped to [0, 1] (no tone mapping).
- ``reinhard``: the simple global operator of Reinhard, Stark, Shirley and Ferwerda,
  "Photographic Tone Reproduction for Digital Images", SIGGRAPH 2002, eq. 3,
  ``L_d = L / (1 + L)``, applied to the Rec. 709 luminance ``L``; the colour is scaled by
  ``L_d / L`` (hue kept), then clipped. The key scaling of eq. 2 is left to ``exposure``.
- ``aces``: Krzysztof Narkowicz's fit of the ACES RRT + ODT curve, "ACES Filmic Tone
  Mapping Curve" (2016 blog post), per channel:
  ``f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14)``, clipped. His fit expects
  inputs scaled by about 0.6 relative to the full ACES curve; that is left to ``exposure``.
- ``agx``: Troy Sobotka's AgX base as in Blender 4.0, in the analytic form of Benjamin
  Wrensch's "Minimal AgX Implementation" (2023): an inset matrix, a log2 encoding of
  [-12.47393, 4.026069] EV around 0.18 onto [0, 1], his 6th-order polynomial fit of the
  default-contrast sigmoid, the inverse (outset) matrix and a 2.2 power back to display-linear.
"""
from __future__ import annotations

import numpy as np

from gptrace.core.color import LUMINANCE

#: Finite inputs beyond this are treated as this (their squares stay finite in float64).
LARGEST = 1e30


def clamp(x: np.ndarray) -> np.ndarray:
    """Each channel clipped to [0, 1]."""
    return np.clip(x, 0.0, 1.0)


def reinhard(x: np.ndarray) -> np.ndarray:
    """Reinhard et al. 2002, eq. 3, on luminance: colour scaled by ``1 / (1 + L)``."""
    L = np.maximum(x @ np.asarray(LUMINANCE), 0.0)
    return np.clip(x / (1.0 + L)[..., None], 0.0, 1.0)


def aces(x: np.ndarray) -> np.ndarray:
    """Narkowicz's fitted ACES curve, per channel."""
    x = np.maximum(x, 0.0)
    return np.clip(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0)


#: Wrensch's AgX inset matrix, rows as written there (GLSL columns): ``rgb @ AGX_INSET``.
AGX_INSET = np.array([[0.842479062253094, 0.0423282422610123, 0.0423756549057051],
                      [0.0784335999999992, 0.878468636469772, 0.0784336],
                      [0.0792237451477643, 0.0791661274605434, 0.879142973793104]])
#: Its inverse, the outset matrix (same layout).
AGX_OUTSET = np.array([[1.19687900512017, -0.0528968517574562, -0.0529716355144438],
                       [-0.0980208811401368, 1.15190312990417, -0.0980434501171241],
                       [-0.0990297440797205, -0.0989611768448433, 1.15107367264116]])
AGX_MIN_EV, AGX_MAX_EV = -12.47393, 4.026069
#: The sigmoid's polynomial, highest power first (``np.polyval`` order).
AGX_SIGMOID = (15.5, -40.14, 31.96, -6.868, 0.4298, 0.1191, -0.00232)


def agx(x: np.ndarray) -> np.ndarray:
    """Sobotka's AgX base (Blender 4.0), Wrensch's analytic approximation."""
    v = np.maximum(x, 0.0) @ AGX_INSET
    with np.errstate(divide="ignore"):
        v = np.clip(np.log2(v), AGX_MIN_EV, AGX_MAX_EV)
    v = np.polyval(AGX_SIGMOID, (v - AGX_MIN_EV) / (AGX_MAX_EV - AGX_MIN_EV))
    v = v @ AGX_OUTSET
    return np.clip(np.maximum(v, 0.0) ** 2.2, 0.0, 1.0)


OPERATORS = {"clamp": clamp, "reinhard": reinhard, "aces": aces, "agx": agx}


def tonemap(linear: np.ndarray, operator: str = "clamp", exposure: float = 0.0) -> np.ndarray:
    """Display-linear (..., 3) RGB in [0, 1] of scene-linear RGB scaled by ``2^exposure``;
    NaN and -inf become 0, +inf the operator's white."""
    if operator not in OPERATORS:
        raise ValueError(f"unknown tone mapping {operator!r} (choose from "
                         f"{', '.join(OPERATORS)})")
    with np.errstate(over="ignore", invalid="ignore"):
        x = np.asarray(linear, np.float64) * 2.0 ** float(exposure)
    x = np.clip(np.nan_to_num(x, nan=0.0, posinf=LARGEST, neginf=0.0), -LARGEST, LARGEST)
    return OPERATORS[operator](x)
