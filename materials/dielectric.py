"""``dielectric``: a smooth interface between two dielectrics (glass, water), two delta lobes.

Mitsuba's ``src/bsdfs/dielectric.cpp``. The relative index is ``eta = int_ior / ext_ior``
(the normal points to the exterior). With ``F = fresnel(cos θi, eta)``
(:mod:`materials.fresnel`, which inverts the index for light arriving from the interior,
``wi.z < 0``), ``u1`` chooses

- reflection ``wo = (-x, -y, z)`` when ``u1 <= F``: probability ``F``, weight
  ``specular_reflectance``, ``bs.eta = 1``;
- refraction by Snell's law otherwise: probability ``1 - F``, weight
  ``specular_transmittance · eta_ti²`` and ``bs.eta = eta_it``. The factor ``eta_ti²`` is
  radiance's change of solid angle across the interface (Veach 1997, §5.2), which
  Mitsuba applies when tracing radiance; tracing importance the weight is
  ``specular_transmittance`` (:func:`materials.bsdf.radiance_scale`).

The sample's ``pdf`` is the chosen lobe's probability, as in Mitsuba. ``eval`` and ``pdf``
are 0: no direction is hit by chance. :class:`GlassInterface` is what the glass BSDFs
share, :class:`SmoothInterface` what the delta ones share.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.core import variant
from gptrace.registry import register

from .bsdf import BSDF, BSDFSample, radiance_scale
from .fresnel import fresnel, reflect, refract
from .ior import dielectric_ior

class GlassInterface(BSDF):
    """What the glass BSDFs share: ``eta``, ``int_ior`` (default bk7) over ``ext_ior``
    (default air), numbers or names, and the two factors (textures, default 1).
    ``distinct``: the indices must differ (a rough interface between equal indices has
    no half-vector for refraction)."""

    eta = param.float()
    specular_reflectance = param.texture("specular_reflectance", 1.0, "reflectance")
    specular_transmittance = param.texture("specular_transmittance", 1.0, "reflectance")

    def __init__(self, props, distinct: bool = False):
        super().__init__(props)
        int_ior = np.float32(dielectric_ior(props, "int_ior", "bk7"))
        ext_ior = np.float32(dielectric_ior(props, "ext_ior", "air"))
        if distinct and int_ior == ext_ior:
            raise props.error(f"'int_ior' and 'ext_ior' must differ (both {float(int_ior):g})")
        # The quotient in float32, as Mitsuba computes it from its float32 indices.
        self.eta = float(np.float32(int_ior / ext_ior))


class SmoothInterface(GlassInterface):
    """A glass interface of delta lobes only (``dielectric``, ``thindielectric``)."""

    smooth = False

    def eval_pdf(self, si, wo, active=True):
        """(0, 0) on every lane: no direction is hit by chance."""
        n = dr.width(si.wi)
        return dr.zeros(variant.spectrum_type(), n), dr.zeros(Float, n)


@register("bsdf", "dielectric")
class Dielectric(SmoothInterface):
    variants = ("rgb", "spectral", "mono")
    def sample(self, si, u1, u2, active=True):
        active = Bool(active)
        r, cos_t, eta_it, eta_ti = fresnel(si.wi.z, self.eta)
        reflected = active & (u1 <= r)
        refracted = active & ~reflected
        weight = dr.select(reflected, self.specular_reflectance.eval(si, reflected),
                           self.specular_transmittance.eval(si, refracted) * radiance_scale(eta_ti))
        bs = BSDFSample(wo=dr.select(reflected, reflect(si.wi), refract(si.wi, cos_t, eta_ti)),
                        pdf=dr.select(active, dr.select(reflected, r, 1.0 - r), 0.0),
                        delta=Bool(True), eta=dr.select(reflected, 1.0, eta_it),
                        null=Bool(False))
        return bs, dr.select(active, weight, 0.0)
