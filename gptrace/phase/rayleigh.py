r"""``rayleigh``: scattering by particles much smaller than the wavelength, unpolarised
(Mitsuba's ``src/phase/rayleigh.cpp``; Chandrasekhar, *Radiative Transfer*, 1960, §17).

With the conventions of :mod:`gptrace.phase.phase` (``cos θ = dot(wi, wo)``)::

    p(cos θ) = 3 / (16π) (1 + cos² θ)

symmetric in ``cos θ``, so forward and backward scattering are alike. It has no
parameters. Sampling inverts the CDF of ``cos θ``, ``F(μ) = (μ³ + 3μ + 4) / 8``: the
real root of ``μ³ + 3μ - z = 0`` with ``z = 4 (2u - 1)``, by Cardano's formula
``μ = ∛(z/2 + √(z²/4 + 1)) + ∛(z/2 - √(z²/4 + 1))``, with ``u = u2.x`` and
``φ = 2π u2.y``, about ``wi`` as the local +z axis as Mitsuba samples it; the weight is
1.
"""
from __future__ import annotations

import math

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.frame import Frame
from gptrace.registry import register

from .phase import PhaseFunction


@register("phase", "rayleigh")
class RayleighPhaseFunction(PhaseFunction):
    def __init__(self, props):
        pass

    @staticmethod
    def _p(cos_theta: Float) -> Float:
        return (3.0 / (16.0 * math.pi)) * (1.0 + cos_theta * cos_theta)

    def eval_pdf(self, mei, wo, active=True):
        p = dr.select(Bool(active), self._p(dr.dot(wo, mei.wi)), 0.0)
        return p, p

    def sample(self, mei, u1, u2, active=True):
        active = Bool(active)
        half_z = 2.0 * (2.0 * u2.x - 1.0)          # z / 2
        root = dr.sqrt(half_z * half_z + 1.0)
        cos_theta = dr.cbrt(half_z + root) + dr.cbrt(half_z - root)
        sin_theta = dr.safe_sqrt(1.0 - cos_theta * cos_theta)
        sin_phi, cos_phi = dr.sincos(2.0 * math.pi * u2.y)
        wo = Frame.from_normal(mei.wi).to_world(
            Array3f(sin_theta * cos_phi, sin_theta * sin_phi, cos_theta))
        pdf = dr.select(active, self._p(cos_theta), 0.0)
        return wo, dr.select(active, dr.full(Float, 1.0, dr.width(wo)), 0.0), pdf
