r"""``projector``: a point light at the origin of ``to_world`` that projects the image
``irradiance`` through a perspective frustum along its local +z axis, the reciprocal of
the ``perspective`` camera (Mitsuba's ``src/emitters/projector.cpp``).

The frustum is a camera's: ``fov`` along ``fov_axis`` or ``focal_length`` (default
50mm), for an image of the texture's aspect ratio W / H (1 for a constant, an ``rgb``
or a texture without a resolution, as Mitsuba's ``Texture::resolution``). A point at
local (x, y, z), z > 0, sees the image at

    u = ½ − ½ cot(fov_x / 2) x / z,    v = ½ − ½ (W / H) cot(fov_x / 2) y / z,

local +x towards the image's left and +y its top (v = 0 the top row), and is lit only
where (u, v) lies in [0, 1]².

Normalisation (what Mitsuba divides by, and why): towards a point at distance d, θ off
the axis (local z = d cos θ), the weight is

    π · scale · irradiance(u, v) / (z² cos θ),

an intensity π scale irradiance / cos³ θ over d². A point of the plane z = 1 facing the
light receives that times cos θ: the irradiance π · scale · irradiance(u, v), so that "a
projection of a constant texture onto a plane is truly constant" (Mitsuba's
documentation; a constant intensity would fall off as cos³ θ there), and the π makes a
white Lambertian screen there show the radiance scale · irradiance(u, v), the image
itself.

Light paths (``sample_ray``, Mitsuba's) leave through a point (u, v) of the image drawn
with the direction sample, with weight ``π · scale · irradiance(u, v) · A / pdf(u, v)``,
A = 1 / (u_factor v_factor) the image plane's area at z = 1. gptrace draws (u, v)
uniformly (pdf 1), as Mitsuba does for an untextured irradiance; for a bitmap Mitsuba
draws it in proportion to the image (the same expectation, other samples).

A delta light (position): only emitter sampling reaches it, with density 1 inside the
frustum (0 outside, where the sample fails, as in Mitsuba). ``scale`` and the
irradiance must not be negative (gptrace's rule for emitted light; Mitsuba 3.9.1
accepts both and emits negative light), and ``to_world`` must not scale: Mitsuba
refuses a scale in the perspective camera's, and in the projector's it would multiply
the light by the scale.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Bool, Float, dr
from gptrace.core.fov import parse_fov
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.ray import LARGEST, Ray
from gptrace.plugin import f32, vector
from gptrace.registry import register

from .emitter import DeltaEmitter, direction_sample, lookup_at


@register("emitter", "projector")
class Projector(DeltaEmitter):
    variants = ("rgb", "spectral")
    irradiance = param.texture("irradiance", 1.0, "emission")
    position = param.vector()
    #: Rows of the world-to-local linear map: a world vector v is (x·v, y·v, z·v).
    local_x, local_y, local_z = param.vector(), param.vector(), param.vector()
    #: Columns of the local-to-world linear map (light paths leave along them).
    world_x, world_y, world_z = param.vector(), param.vector(), param.vector()
    #: ½ cot(fov_x / 2), and that times the aspect ratio W / H.
    u_factor, v_factor = param.float(), param.float()
    intensity = param.float()   # π scale
    image_area = param.float()  # of the image plane at z = 1

    def __init__(self, props):
        super().__init__(props)
        scale = props.float("scale", 1.0)
        if not (math.isfinite(scale) and scale >= 0):
            raise props.error(f"'scale' must be a non-negative number (got {scale})")
        to_world = props.transform("to_world")
        m = to_world[:3, :3]
        if not np.allclose(m.T @ m, np.eye(3), atol=1e-4):
            raise props.error("'to_world' must be a rotation and a translation (its "
                              "columns have lengths "
                              f"{np.round(np.linalg.norm(m, axis=0), 6).tolist()}): "
                              "Mitsuba would multiply the light by its scale")
        self.position = to_world[:3, 3]
        self.local_x, self.local_y, self.local_z = np.linalg.inv(to_world[:3, :3])
        self.world_x, self.world_y, self.world_z = m.T

        width, height = getattr(self.irradiance, "resolution", (1, 1))
        fov_x = parse_fov(props, width, height)
        half_cot = 0.5 / math.tan(math.radians(f32(fov_x)) / 2)
        self.u_factor = f32(half_cot)
        self.v_factor = f32(half_cot * width / height)
        self.intensity = f32(math.pi * f32(scale))
        self.image_area = f32(1.0 / (f32(half_cot) * f32(half_cot * width / height)))

    def to_local(self, v: Array3f) -> Array3f:
        return Array3f(dr.dot(vector(self.local_x), v), dr.dot(vector(self.local_y), v),
                       dr.dot(vector(self.local_z), v))

    def sample_direction(self, ref, u, active=True):
        width = dr.width(ref.p)
        p = dr.zeros(Array3f, width) + vector(self.position)
        local = self.to_local(ref.p - p)
        inv_z = dr.rcp(local.z)
        uv = Array2f(dr.fma(-self.u_factor * local.x, inv_z, 0.5),
                     dr.fma(-self.v_factor * local.y, inv_z, 0.5))
        lit = Bool(active) & (local.z > 0) & dr.all((uv >= 0) & (uv <= 1))
        # Outside the frustum the sample fails: density 0, as Mitsuba returns it.
        ds = direction_sample(ref.p, p, dr.select(lit, 1.0, 0.0), delta=True)
        E = self.irradiance.eval(lookup_at(ref.wavelengths, width, p, uv), lit)
        # cos θ = -axis · d: the axis (local +z) is the z row of the rotation's inverse.
        cos_theta = -dr.dot(vector(self.local_z), ds.d)
        return ds, dr.select(lit, E * (self.intensity / (dr.square(local.z) * cos_theta)),
                             0.0)

    def sample_ray(self, u_pos, u_dir, active=True):
        # Mitsuba's projector.cpp: through the image point uv, uniform here (pdf 1).
        uv = Array2f(u_dir)
        width = dr.width(uv.x)
        local = dr.normalize(Array3f((0.5 - uv.x) / self.u_factor,
                                     (0.5 - uv.y) / self.v_factor, 1.0))
        si = dr.zeros(SurfaceInteraction, width)
        si.p, si.uv = dr.zeros(Array3f, width) + vector(self.position), uv
        E = self.irradiance.eval(si, active)
        d = (vector(self.world_x) * local.x + vector(self.world_y) * local.y
             + vector(self.world_z) * local.z)
        return Ray(si.p, d, Float(LARGEST)), dr.select(
            Bool(active), E * (self.intensity * self.image_area), 0.0)
