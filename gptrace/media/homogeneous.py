"""``homogeneous``: a medium of constant extinction (Mitsuba's ``src/media/homogeneous.cpp``).

Parameters: ``sigma_t`` (a float or RGB, default 1; an RGB in [0, 1], use ``scale`` for
larger values, as Mitsuba's RGB variants require; in the spectral variant Mitsuba's
spectrum of the value, as a texture's), ``albedo`` (a float, RGB or volume,
default 0.75, in [0, 1]), ``scale`` (default 1, multiplies ``sigma_t``),
``sample_emitters`` (default true: next-event estimation from inside the medium) and
a nested phase function (default ``isotropic``). ``σt = scale sigma_t`` is also the
majorant: every tentative collision is real (``σn = 0``), and transmittance over a
distance ``d`` is Beer–Lambert's ``exp(-σt d)``. A spatially varying ``albedo`` is
evaluated at the collision.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import dr
from gptrace.core import variant
from gptrace.plugin import f32, vector
from gptrace.registry import register
from gptrace.volumes.volume import read_volume

from .medium import Medium


@register("medium", "homogeneous")
class Homogeneous(Medium):
    variants = ("rgb", "spectral", "mono")
    homogeneous = True

    def __init__(self, props):
        super().__init__(props)
        self.albedo = read_volume(props, "albedo", 0.75)
        sigma_t = read_volume(props, "sigma_t", 1.0)
        if sigma_t.constant is None:
            raise props.error("'sigma_t' of a homogeneous medium must be constant; a "
                              "spatially varying extinction needs 'heterogeneous'")
        self.check(props, "sigma_t", sigma_t, None)
        self.check(props, "albedo", self.albedo, 1.0)
        self.sigma_t = np.float32(sigma_t.constant) * np.float32(self.scale)
        self.sigma_t_volume = sigma_t   # its spectrum, in the spectral variant

    def majorant(self, mei, active):
        if variant.variant() != "rgb":   # the value's spectrum, or its luminance
            sigma_t = self.sigma_t_volume.eval(mei.p, active, mei.wavelengths)
            sigma_t = sigma_t * f32(self.scale)
        else:
            sigma_t = vector(self.sigma_t)
        sigma_t = self.microflake_extinction(sigma_t, mei, active)
        return dr.select(active, sigma_t, 0.0)

    def coefficients(self, mei, active):
        sigma_t = self.majorant(mei, active)
        albedo = self.albedo.eval(mei.p, active, mei.wavelengths)
        return sigma_t * albedo, dr.zeros(variant.spectrum_type(), dr.width(mei.t)), sigma_t
