"""``isotropic``: scattering equally in every direction (Mitsuba's
``src/phase/isotropic.cpp``): ``p = 1 / (4π)``, sampled uniformly on the sphere with
``square_to_uniform_sphere(u2)`` (weight 1; ``u1`` is unused)."""
from __future__ import annotations

from gptrace.backend import Bool, Float, dr
from gptrace.core.warp import INV_FOUR_PI, square_to_uniform_sphere
from gptrace.registry import register

from .phase import PhaseFunction


@register("phase", "isotropic")
class Isotropic(PhaseFunction):
    def __init__(self, props):
        pass

    def eval_pdf(self, mei, wo, active=True):
        p = dr.select(Bool(active), dr.full(Float, INV_FOUR_PI, dr.width(wo)), 0.0)
        return p, p

    def sample(self, mei, u1, u2, active=True):
        active = Bool(active)
        wo = square_to_uniform_sphere(u2)
        n = dr.width(wo)
        return (wo, dr.select(active, dr.full(Float, 1.0, n), 0.0),
                dr.select(active, dr.full(Float, INV_FOUR_PI, n), 0.0))
