r"""``spot``: a point light at the origin of ``to_world`` that shines along its local +z
axis with radiant intensity ``intensity`` (W/sr), cut off at ``cutoff_angle``.

Mitsuba's ``src/emitters/spot.cpp``. Towards a direction at angle θ from the axis, with
local coordinates (x, y, z), the intensity is ``I · falloff(θ) · T(uv)``:

    falloff(θ) = 1                                      where cos θ ≥ cos(beam_width),
                 (cutoff − θ) / (cutoff − beam_width)   else where cos θ > cos(cutoff),
                 0                                      beyond the cutoff,

linear in the angle (radians), and ``T`` the optional projected ``texture``, looked up at
``uv = ½ + ½ (x, y) / (z tan(cutoff))`` so that the cutoff cone spans the unit square.
The angles are given in degrees; ``beam_width`` defaults to ¾ ``cutoff_angle``. A
``beam_width`` wider than the cutoff gives a hard edge at the cutoff (Mitsuba accepts it
and computes the same).

A delta light: it is reached only by emitter sampling, and the irradiance it delivers
at distance ``d`` is ``I falloff T / d²``. As in Mitsuba, ``intensity`` must be the same
everywhere and ``texture``, when given, must vary (a constant belongs in ``intensity``).
Light paths (``sample_ray``, Mitsuba's) leave in directions uniform in the cutoff cone
(``square_to_uniform_cone`` of the position sample), with weight ``I falloff T / pdf``.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Bool, Float, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.ray import LARGEST, Ray
from gptrace.core.warp import square_to_uniform_cone, square_to_uniform_cone_pdf
from gptrace.textures.texture import ConstantTexture
from gptrace.plugin import f32, vector
from gptrace.registry import register

from .emitter import DeltaEmitter, direction_sample, is_uniform, lookup_at, sample_emission


@register("emitter", "spot")
class SpotLight(DeltaEmitter):
    variants = ("rgb", "spectral", "mono")
    intensity = param.texture("intensity", 1.0, "emission")
    texture = param.texture()   # read only where given (see __init__)
    position = param.vector()
    #: Rows of the world-to-local linear map: a world vector v is (x·v, y·v, z·v).
    local_x, local_y, local_z = param.vector(), param.vector(), param.vector()
    #: Columns of the local-to-world linear map (light paths leave along them).
    world_x, world_y, world_z = param.vector(), param.vector(), param.vector()
    cutoff, cos_cutoff, cos_beam = param.float(), param.float(), param.float()
    inv_transition, uv_factor = param.float(), param.float()

    def __init__(self, props):
        super().__init__(props)
        to_world = props.transform("to_world")
        self.position = to_world[:3, 3]
        self.local_x, self.local_y, self.local_z = np.linalg.inv(to_world[:3, :3])
        self.world_x, self.world_y, self.world_z = to_world[:3, :3].T

        if not is_uniform(self.intensity):
            raise props.error("'intensity' cannot be spatially varying; project a "
                              "texture with the 'texture' parameter instead")
        self.texture = ConstantTexture(1.0)
        #: Mitsuba multiplies by the texture only where it varies (its default, D65,
        #: would otherwise enter the spectral variant twice).
        self.textured = props.has("texture")
        if self.textured:
            self.texture = props.texture("texture", 1.0, "emission")
            if is_uniform(self.texture):
                raise props.error("'texture' must be spatially varying (a texture plugin); "
                                  "a constant belongs in 'intensity'")

        cutoff_deg = props.float("cutoff_angle", 20.0)
        beam_deg = props.float("beam_width", cutoff_deg * 3.0 / 4.0)
        cutoff, beam = math.radians(f32(cutoff_deg)), math.radians(f32(beam_deg))
        self.cutoff = f32(cutoff)
        self.cos_cutoff, self.cos_beam = f32(math.cos(cutoff)), f32(math.cos(beam))
        # Equal angles: the ramp is empty and never evaluated, its slope infinite.
        self.inv_transition = f32(1.0 / (cutoff - beam)) if cutoff != beam else math.inf
        self.uv_factor = f32(math.tan(cutoff))

    def static_key(self) -> tuple:
        return (self.textured,)

    def to_local(self, v: Array3f) -> Array3f:
        return Array3f(dr.dot(vector(self.local_x), v), dr.dot(vector(self.local_y), v),
                       dr.dot(vector(self.local_z), v))

    def falloff(self, local: Array3f) -> Float:
        """The falloff profile towards the local direction ``local`` (any length)."""
        cos_theta = dr.normalize(local).z
        ramp = (self.cutoff - dr.acos(cos_theta)) * self.inv_transition
        inside = dr.select(cos_theta >= self.cos_beam, 1.0, ramp)
        return dr.select(cos_theta > self.cos_cutoff, inside, 0.0)

    def texture_uv(self, local: Array3f) -> Array2f:
        """Where the projected texture is looked up for the local direction ``local``."""
        scale = 0.5 / (local.z * self.uv_factor)
        return Array2f(dr.fma(local.x, scale, 0.5), dr.fma(local.y, scale, 0.5))

    def sample_direction(self, ref, u, active=True):
        width = dr.width(ref.p)
        p = dr.zeros(Array3f, width) + vector(self.position)
        ds = direction_sample(ref.p, p, Float(1.0), delta=True)
        local = self.to_local(-ds.d)
        falloff = self.falloff(local)
        lit = Bool(active) & (falloff > 0)  # outside the cone uv is meaningless
        si = lookup_at(ref.wavelengths, width, p, self.texture_uv(local))
        I = self.intensity.eval(si, lit)
        if self.textured:
            I = I * self.texture.eval(si, lit)
        return ds, dr.select(lit, I * falloff / dr.square(ds.dist), 0.0)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's spot.cpp: a direction uniform in the cutoff cone, drawn with the
        # position sample, weight I T(uv) falloff / pdf_cone; in the spectral variant
        # I / p(λ), the wavelengths drawn from the intensity, T at them.
        local = square_to_uniform_cone(u_pos, self.cos_cutoff)
        pdf = square_to_uniform_cone_pdf(local, self.cos_cutoff)
        width = dr.width(local.x)
        si = dr.zeros(SurfaceInteraction, width)
        si.p, si.uv = dr.zeros(Array3f, width) + vector(self.position), self.texture_uv(local)
        lit = Bool(active)
        d = (vector(self.world_x) * local.x + vector(self.world_y) * local.y
             + vector(self.world_z) * local.z)
        ray = Ray(si.p, d, Float(LARGEST))
        if wavelength_u is None:
            I = self.intensity.eval(si, lit) * self.texture.eval(si, lit)
        else:
            si.wavelengths, I = sample_emission(self.intensity, si, wavelength_u, lit)
            ray.wavelengths = si.wavelengths
            if self.textured:
                I = I * self.texture.eval(si, lit)
        return ray, dr.select(lit, I * (self.falloff(local) / pdf), 0.0)
