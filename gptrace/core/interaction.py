"""Interactions: what a ray learns about the point it hits.

Conventions (Mitsuba's, ``include/mitsuba/render/interaction.h``):
- ``n`` is the geometric normal: it decides which way spawned rays are offset;
- ``sh_frame`` is the shading frame, its normal the (interpolated) shading normal and its
  ``s`` axis ``dp_du`` made orthogonal to it (Gram-Schmidt, ``initialize_sh_frame``), so
  anisotropic BSDFs and normal maps are oriented by the surface's uv parametrisation;
- ``flip_normals`` has already been applied to ``n`` and the shading frame;
- ``wi`` is in the local shading frame and points back along the incoming ray, away from
  the surface. For a ray that hits nothing the shading frame is the world frame, so
  ``wi`` is then ``-ray.d`` in world coordinates;
- ``time`` and ``wavelengths`` are the ray's (:mod:`gptrace.core.ray`), and rays spawned
  from the interaction carry them on.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..backend import Array2f, Array3f, Bool, Float, UInt32, dr
from . import variant
from .frame import Frame, coordinate_system
from .ray import Ray, spawn_ray, spawn_ray_to


@variant.carries_wavelengths
@dataclass
class Interaction:
    """A point on a surface, as a later path vertex needs it: position, normal and the
    path's time (Mitsuba's ``Interaction3f``; a time-dependent emitter lights it as at
    that time) and wavelengths."""

    p: Array3f = field(default_factory=Array3f)
    n: Array3f = field(default_factory=Array3f)
    time: Float = field(default_factory=lambda: Float(0.0))
    wavelengths: object = field(default_factory=variant.no_wavelengths)
    DRJIT_STRUCT = {"p": Array3f, "n": Array3f, "time": Float,
                    "wavelengths": None}   # the variant's Wavelength

    def spawn_ray_to(self, target: Array3f) -> Ray:
        return spawn_ray_to(self.p, self.n, target, self.time, self.wavelengths)


@variant.carries_wavelengths
@dataclass
class SurfaceInteraction:
    valid: Bool = field(default_factory=Bool)       # the ray hit a surface
    t: Float = field(default_factory=Float)         # distance along the ray
    p: Array3f = field(default_factory=Array3f)     # hit point
    n: Array3f = field(default_factory=Array3f)     # geometric normal
    sh_frame: Frame = field(default_factory=Frame)  # shading frame, normal along local +z
    uv: Array2f = field(default_factory=Array2f)    # surface (texture) coordinates
    dp_du: Array3f = field(default_factory=Array3f)  # ∂p/∂u
    dp_dv: Array3f = field(default_factory=Array3f)  # ∂p/∂v
    wi: Array3f = field(default_factory=Array3f)    # incoming direction, shading frame
    shape: UInt32 = field(default_factory=UInt32)   # index of the hit shape in the scene
    prim: UInt32 = field(default_factory=UInt32)    # triangle index within the scene's meshes
    # (or, on an instance, within its group's meshes)
    instance: UInt32 = field(default_factory=UInt32)  # the instance hit (InstanceSet index)
    time: Float = field(default_factory=lambda: Float(0.0))       # the ray's time
    wavelengths: object = field(default_factory=variant.no_wavelengths)  # the ray's
    DRJIT_STRUCT = {"valid": Bool, "t": Float, "p": Array3f, "n": Array3f,
                    "sh_frame": Frame, "uv": Array2f, "dp_du": Array3f, "dp_dv": Array3f,
                    "wi": Array3f, "shape": UInt32, "prim": UInt32, "instance": UInt32,
                    "time": Float, "wavelengths": None}   # the variant's Wavelength

    def to_world(self, v: Array3f) -> Array3f:
        return self.sh_frame.to_world(v)

    def to_local(self, v: Array3f) -> Array3f:
        return self.sh_frame.to_local(v)

    def spawn_ray(self, d: Array3f) -> Ray:
        return spawn_ray(self.p, self.n, d, self.time, self.wavelengths)

    def spawn_ray_to(self, target: Array3f) -> Ray:
        return spawn_ray_to(self.p, self.n, target, self.time, self.wavelengths)


def shading_frame(sh_n: Array3f, dp_du: Array3f) -> Frame:
    """The frame with normal ``sh_n`` whose ``s`` is ``dp_du`` orthogonalised against it,
    or Duff et al.'s frame where ``dp_du`` is zero or parallel to ``sh_n``
    (Mitsuba's ``SurfaceInteraction::initialize_sh_frame``)."""
    s = dr.fma(sh_n, -dr.dot(sh_n, dp_du), dp_du)
    length2 = dr.squared_norm(s)
    s0, _ = coordinate_system(sh_n)
    s = dr.select(length2 > 0, s * dr.rsqrt(length2), s0)
    return Frame(s, dr.cross(sh_n, s), sh_n)
