r"""``hg``: the Henyey–Greenstein phase function (Mitsuba's ``src/phase/hg.cpp``).

Henyey and Greenstein, "Diffuse radiation in the galaxy", ApJ 93, 1941; with the
conventions of :mod:`gptrace.phase.phase` (``cos θ = dot(wi, wo)``, forward is ``-1``)::

    p(cos θ) = (1 - g²) / (4π (1 + g² + 2 g cos θ)^{3/2})

so ``g > 0`` scatters forward, ``g < 0`` backward, and ``g`` is the mean cosine between
the ray's direction and the scattered one. ``g`` must lie in (-1, 1). Sampling inverts
the CDF in ``cos θ'`` (the angle to the ray's direction ``-wi``, pbrt-v4 §11.3.1):
``cos θ' = -(1 + g² - ((1 - g²) / (1 - g + 2 g u))²) / (2g)``, or ``1 - 2u`` when
``|g| < ε``, with ``u = u2.x`` and ``φ = 2π u2.y``; the weight is 1.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.frame import Frame
from gptrace.core.warp import INV_FOUR_PI
from gptrace.plugin import f32
from gptrace.registry import register

from .phase import PhaseFunction

EPSILON = float(np.finfo(np.float32).eps) / 2  # Dr.Jit's Epsilon<float>


@register("phase", "hg")
class HenyeyGreenstein(PhaseFunction):
    def __init__(self, props):
        g = props.float("g", 0.8)
        if not -1 < g < 1:
            raise props.error(f"the asymmetry parameter g must lie in (-1, 1) (got {g})")
        self.g = f32(g)

    def static_key(self):
        return (self.g,)

    def _p(self, cos_theta: Float) -> Float:
        g = self.g
        temp = 1.0 + g * g + 2.0 * g * cos_theta
        return INV_FOUR_PI * (1.0 - g * g) / (temp * dr.sqrt(temp))

    def eval_pdf(self, mei, wo, active=True):
        p = dr.select(Bool(active), self._p(dr.dot(wo, mei.wi)), 0.0)
        return p, p

    def sample(self, mei, u1, u2, active=True):
        active = Bool(active)
        g = self.g
        if abs(g) < EPSILON:
            cos_theta = 1.0 - 2.0 * u2.x
        else:
            sqr_term = (1.0 - g * g) / (1.0 - g + 2.0 * g * u2.x)
            cos_theta = (1.0 + g * g - sqr_term * sqr_term) / (2.0 * g)
        sin_theta = dr.safe_sqrt(1.0 - cos_theta * cos_theta)
        sin_phi, cos_phi = dr.sincos(2.0 * math.pi * u2.y)
        wo = Frame.from_normal(mei.wi).to_world(
            Array3f(sin_theta * cos_phi, sin_theta * sin_phi, -cos_theta))
        pdf = dr.select(active, self._p(-cos_theta), 0.0)
        return wo, dr.select(active, dr.full(Float, 1.0, dr.width(wo)), 0.0), pdf
