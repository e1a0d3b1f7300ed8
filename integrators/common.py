"""The integrator interface and the pieces the integrators share."""
from __future__ import annotations

from gptrace.backend import Float, dr
from gptrace.plugin import Plugin

UINT32_MAX = 2 ** 32 - 1


class Integrator(Plugin):
    """An integrator: ``sample(scene, sampler, ray)`` estimates the radiance along each
    ray and returns ``(L, valid)``."""

    kind = "integrator"

    def sample(self, scene, sampler, ray, active=True):
        raise NotImplementedError


def mis_weight(pdf_a: Float, pdf_b: Float) -> Float:
    """Power heuristic with β = 2 (Veach 1997, eq. 9.13), for one sample per strategy:
    ``w_a = p_a² / (p_a² + p_b²)``; 0 where it is not finite (both densities zero)."""
    a2, b2 = pdf_a * pdf_a, pdf_b * pdf_b
    w = a2 / (a2 + b2)
    return dr.select(dr.isfinite(w), w, 0.0)


def balance_weight(pdf_a: Float, pdf_b: Float) -> Float:
    """Balance heuristic (Veach 1997, eq. 9.4): ``w_a = p_a / (p_a + p_b)``; 0 where it is
    not finite."""
    w = pdf_a / (pdf_a + pdf_b)
    return dr.select(dr.isfinite(w), w, 0.0)


#: The MIS heuristics by name, for integrators' ``mis`` parameter.
HEURISTICS = {"power": mis_weight, "balance": balance_weight}


def parse_depth(props, name: str, default: int, minimum: int) -> int:
    """Mitsuba's depth parameters: -1 means unbounded (stored as 2³² - 1)."""
    value = props.int(name, default)
    if value == -1 and name == "max_depth":
        return UINT32_MAX
    if value < minimum:
        raise props.error(f"{name} must be -1 (unbounded) or >= {minimum} (got {value})"
                          if name == "max_depth" else
                          f"{name} must be >= {minimum} (got {value})")
    return value
