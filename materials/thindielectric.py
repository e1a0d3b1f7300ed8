"""``thindielectric``: a pane of glass too thin to displace the light it lets through.

Mitsuba's ``src/bsdfs/thindielectric.cpp``. Two parallel interfaces of relative index
``eta = int_ior / ext_ior`` with single-interface reflectance ``R = fresnel(|cos θi|,
eta)``: summing the light reflected back and forth between them (R, TRT, TR³T, ...)
gives the pane's reflectance ``R' = R + T² R / (1 - R²) = 2R / (1 + R)``, ``T' = 1 - R'``.
``u1`` chooses

- reflection ``wo = (-x, -y, z)`` when ``u1 <= R'``: probability ``R'``, weight
  ``specular_reflectance``;
- transmission straight through, ``wo = -wi``, otherwise: probability ``T'``, weight
  ``specular_transmittance``. It is a *null* lobe: the ray goes on as if the pane were
  not there (no offset, ``bs.eta = 1``, and a camera ray seeing only what lies behind it
  does not count as having hit something).

The sample's ``pdf`` is the chosen lobe's probability, as in Mitsuba; ``eval`` and
``pdf`` are 0. Both sides alike.
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, dr
from gptrace.registry import register

from .bsdf import BSDFSample
from .dielectric import SmoothInterface
from .fresnel import fresnel, reflect


@register("bsdf", "thindielectric")
class ThinDielectric(SmoothInterface):
    variants = ("rgb", "spectral", "mono")
    def _reflectance(self, si) -> Float:
        r = fresnel(dr.abs(si.wi.z), self.eta)[0]
        return r * (2.0 / (1.0 + r))  # all inter-reflections, in Mitsuba's order of rounding

    def eval_null_transmission(self, si, active=True):
        return (1.0 - self._reflectance(si)) * self.specular_transmittance.eval(si, active)

    def sample(self, si, u1, u2, active=True):
        active = Bool(active)
        r = self._reflectance(si)
        reflected = active & (u1 <= r)
        passed = active & ~reflected
        weight = dr.select(reflected, self.specular_reflectance.eval(si, reflected),
                           self.specular_transmittance.eval(si, passed))
        bs = BSDFSample(wo=dr.select(reflected, reflect(si.wi), -si.wi),
                        pdf=dr.select(active, dr.select(reflected, r, 1.0 - r), 0.0),
                        delta=Bool(True), eta=Float(1.0), null=passed)
        return bs, dr.select(active, weight, 0.0)
