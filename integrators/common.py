"""Pieces shared by the integrators."""
from __future__ import annotations

from gptrace.backend import Float, dr

UINT32_MAX = 2 ** 32 - 1


def mis_weight(pdf_a: Float, pdf_b: Float) -> Float:
    """Power heuristic with β = 2 (Veach 1997, eq. 9.13), for one sample per strategy:
    ``w_a = p_a² / (p_a² + p_b²)``; 0 where it is not finite (both densities zero)."""
    a2, b2 = pdf_a * pdf_a, pdf_b * pdf_b
    w = a2 / (a2 + b2)
    return dr.select(dr.isfinite(w), w, 0.0)


def parse_depth(name: str, value, minimum: int) -> int:
    """Mitsuba's depth parameters: -1 means unbounded (stored as 2³² - 1)."""
    value = int(value)
    if value == -1 and name == "max_depth":
        return UINT32_MAX
    if value < minimum:
        raise ValueError(f"{name} must be -1 (unbounded) or >= {minimum} (got {value})"
                         if name == "max_depth" else f"{name} must be >= {minimum} (got {value})")
    return value
