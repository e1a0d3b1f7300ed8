"""``constant``: an environment of uniform radiance ``radiance`` in every direction.

Sampled uniformly over the sphere of directions (pdf ``1 / 4π``); the sampled emitter
point lies beyond all geometry, at twice the radius of the scene's bounding sphere, or
of the sphere about its centre through the reference point where that point lies
outside it (Mitsuba's ``src/emitters/constant.cpp``).

Light paths (``sample_ray``) start uniformly on the scene's bounding sphere, padded by a
relative ``RayEpsilon`` as Mitsuba's ``set_scene`` pads it, cosine-distributed inwards:
weight ``Le · 4πR² · π``.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.core.frame import Frame
from gptrace.core.ray import LARGEST, Ray
from gptrace.core.warp import (square_to_cosine_hemisphere, square_to_uniform_sphere,
                               square_to_uniform_sphere_pdf)
from gptrace.plugin import vector
from gptrace.registry import register

from .emitter import (Emitter, direction_sample, is_uniform, lookup_at,
                      padded_bounding_sphere, path_emission,
                      sample_emission)


@register("emitter", "constant")
class ConstantLight(Emitter):
    environment = True
    variants = ("rgb", "spectral", "mono")
    radiance = param.texture("radiance", 1.0, "emission")

    def __init__(self, props):
        super().__init__(props)
        if not is_uniform(self.radiance):
            raise props.error("'radiance' must be uniform (a spectrum, an rgb or a number); "
                              "for a textured environment use 'envmap'")
        self.bsphere_radius = 1.0
        self.bsphere_center = np.zeros(3)
        self.ray_sphere = (np.zeros(3), 1.0)   # (centre, radius) of sample_ray's sphere

    def set_scene(self, bbox):
        lo, hi = bbox
        valid = np.all(hi >= lo)
        r = float(np.linalg.norm(hi - lo) / 2) if valid else 1.0
        self.bsphere_radius = max(r, 1e-3)
        self.bsphere_center = (lo + hi) / 2 if valid else np.zeros(3)
        self.ray_sphere = padded_bounding_sphere(bbox)

    def eval(self, si, active=True):
        miss = Bool(active) & ~si.valid
        return dr.select(miss, self.radiance.eval(si, miss), 0.0)

    def sample_direction(self, ref, u, active=True):
        d = square_to_uniform_sphere(u)
        pdf = square_to_uniform_sphere_pdf(d)
        radius = dr.maximum(self.bsphere_radius, dr.norm(ref.p - vector(self.bsphere_center)))
        ds = direction_sample(ref.p, dr.fma(d, 2.0 * radius, ref.p), pdf, False)
        Le = self.radiance.eval(lookup_at(ref.wavelengths, dr.width(ref.p)), active)
        return ds, dr.select(Bool(active), Le / pdf, 0.0)

    def pdf_direction(self, ref, si, active=True):
        return dr.select(Bool(active) & ~si.valid, square_to_uniform_sphere_pdf(si.wi), 0.0)

    def sample_wavelengths(self, si, wavelength_u, active=True):
        return sample_emission(self.radiance, si, wavelength_u, active)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's constant.cpp: a uniform point of the sphere, a cosine-weighted
        # direction about its inward normal; in the spectral variant Le / p(λ), the
        # wavelengths drawn from the radiance.
        center, radius = self.ray_sphere
        v0 = square_to_uniform_sphere(u_pos)
        o = dr.fma(v0, radius, vector(center))
        d = Frame.from_normal(-v0).to_world(square_to_cosine_hemisphere(u_dir))
        r = np.float32(radius)
        ray = Ray(o, d, Float(LARGEST))
        Le = path_emission(self.radiance, ray, active, wavelength_u)
        weight = Le * float(np.float32(4.0 * np.pi * r * r) * np.float32(np.pi))
        return ray, dr.select(Bool(active), weight, 0.0)
