r"""``tabphase``: a phase function tabulated in the cosine of the scattering angle
(Mitsuba's ``src/phase/tabphase.cpp``).

``values`` (a string, required) lists ``n ≥ 2`` non-negative numbers, separated by
commas or spaces, at evenly spaced cosines from -1 to 1 in the *physics* convention:
``μ = -dot(wi, wo) = cos θ'``, the angle to the ray's direction, so the last value is
forward scattering. The density in ``μ`` is their linear interpolant, normalised
(:class:`gptrace.core.distribution.ContinuousDistribution` on [-1, 1]), and uniform in
the azimuth::

    p(wi, wo) = q(μ) / (2π),    q = interpolant / ∫₋₁¹ interpolant dμ

Sampling inverts the CDF of ``q`` at ``u2.x`` for ``μ``, with ``φ = 2π u2.y`` about
``wi`` as the local +z axis, and ``wo = -(sin θ' cos φ, sin θ' sin φ, μ)`` in that
frame; the weight is 1 and the pdf ``q(μ) / (2π)`` of the sampled ``μ``, as Mitsuba
returns them.

Refused, as Mitsuba refuses them: a ``values`` that is not a string, an entry that is
not a number, fewer than two entries, a negative one, and entries that are all zero.
gptrace also refuses what Mitsuba takes and renders as NaN or Inf (a ``nan`` or ``inf``
entry) and an entry with trailing characters (Mitsuba reads ``0.5abc`` as 0.5).
"""
from __future__ import annotations

import math
import re

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.distribution import ContinuousDistribution
from gptrace.core.frame import Frame
from gptrace.registry import register

from .phase import PhaseFunction

INV_TWO_PI = 1.0 / (2.0 * math.pi)


def parse_values(props) -> list[float]:
    """The numbers of the string parameter ``values``."""
    text = props.raw("values")
    if text is None:
        raise props.error("missing required parameter 'values' (a string of numbers)")
    if not isinstance(text, str):
        raise props.error(f"'values' must be a string (got {text!r})")
    values = []
    for token in (t for t in re.split(r"[ ,]", text) if t):
        try:
            values.append(float(token))
        except ValueError:
            raise props.error(f"'values': could not parse {token!r} as a number") from None
    return values


@register("phase", "tabphase")
class TabulatedPhaseFunction(PhaseFunction):
    def __init__(self, props):
        values = parse_values(props)
        try:
            self.distr = ContinuousDistribution(-1.0, 1.0, values)
        except ValueError as e:
            raise props.error(f"'values' do not form a density: {e}") from None

    def static_key(self):
        return (id(self),)   # its table's size and bounds are compiled in

    def eval_pdf(self, mei, wo, active=True):
        active = Bool(active)
        p = self.distr.eval_pdf_normalized(-dr.dot(wo, mei.wi), active) * INV_TWO_PI
        p = dr.select(active, p, 0.0)
        return p, p

    def sample(self, mei, u1, u2, active=True):
        active = Bool(active)
        mu = self.distr.sample(u2.x, active)
        sin_theta = dr.safe_sqrt(1.0 - mu * mu)
        sin_phi, cos_phi = dr.sincos(2.0 * math.pi * u2.y)
        wo = -Frame.from_normal(mei.wi).to_world(
            Array3f(sin_theta * cos_phi, sin_theta * sin_phi, mu))
        pdf = dr.select(active, self.distr.eval_pdf_normalized(mu, active) * INV_TWO_PI, 0.0)
        return wo, dr.select(active, dr.full(Float, 1.0, dr.width(wo)), 0.0), pdf
