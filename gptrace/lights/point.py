"""``point``: an isotropic point light of radiant intensity ``intensity`` (W/sr), at
``position`` or at the origin of ``to_world``.

A delta light: it is reached only by emitter sampling, never by a BSDF-sampled ray, and
its irradiance at distance ``d`` is ``I / d²``.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.ray import LARGEST, Ray
from gptrace.core.warp import square_to_uniform_sphere
from gptrace.plugin import vector
from gptrace.registry import register

from .emitter import DeltaEmitter, direction_sample, is_uniform, lookup_at, path_emission


@register("emitter", "point")
class PointLight(DeltaEmitter):
    variants = ("rgb", "spectral", "mono")
    intensity = param.texture("intensity", 1.0, "emission")
    position = param.vector()

    def __init__(self, props):
        if props.has("position") and props.has("to_world"):
            raise props.error("give either 'position' or 'to_world', not both")
        super().__init__(props)
        self.position = props.vector("position") if props.has("position") \
            else props.transform("to_world")[:3, 3]
        if not is_uniform(self.intensity):
            raise props.error("'intensity' must be uniform (a spectrum, an rgb or a number): "
                              "a point light has no surface to map a texture on")

    def sample_direction(self, ref, u, active=True):
        p = dr.zeros(Array3f, dr.width(ref.p)) + vector(self.position)
        ds = direction_sample(ref.p, p, Float(1.0), delta=True)
        I = self.intensity.eval(lookup_at(ref.wavelengths, dr.width(ref.p)), active)
        return ds, dr.select(Bool(active), I / dr.square(ds.dist), 0.0)  # I / d²

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's point.cpp: a uniform direction (pdf 1 / 4π), weight 4π I; in the
        # spectral variant 4π I / p(λ), the wavelengths drawn from the intensity.
        d = square_to_uniform_sphere(u_dir)
        o = dr.zeros(Array3f, dr.width(d.x)) + vector(self.position)
        ray = Ray(o, d, Float(LARGEST))
        I = path_emission(self.intensity, ray, active, wavelength_u)
        return ray, dr.select(Bool(active), I * (4.0 * dr.pi), 0.0)
