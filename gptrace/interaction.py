"""Surface interactions: what a ray learns about the point it hits.

``n`` is the geometric normal (it decides which way spawned rays are offset), ``sh_n`` the
shading normal (it defines the local frame of BSDFs and the front side of area emitters).
``flip_normals`` has already been applied to both. ``wi`` is in the local shading frame
and points back along the incoming ray, away from the surface.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .backend import Array3f, Bool, Float, UInt32
from .frame import Frame
from .ray import Ray, spawn_ray, spawn_ray_to


@dataclass
class Interaction:
    """A point on a surface, as a later path vertex needs it: position and normal."""

    p: Array3f = field(default_factory=Array3f)
    n: Array3f = field(default_factory=Array3f)
    DRJIT_STRUCT = {"p": Array3f, "n": Array3f}


@dataclass
class SurfaceInteraction:
    valid: Bool = field(default_factory=Bool)      # the ray hit a surface
    t: Float = field(default_factory=Float)         # distance along the ray
    p: Array3f = field(default_factory=Array3f)       # hit point
    n: Array3f = field(default_factory=Array3f)       # geometric normal
    sh_frame: Frame = field(default_factory=Frame)  # shading frame, normal along local +z
    wi: Array3f = field(default_factory=Array3f)      # incoming direction in the shading frame
    shape: UInt32 = field(default_factory=UInt32)    # index of the hit shape in the scene's shape list
    DRJIT_STRUCT = {"valid": Bool, "t": Float, "p": Array3f, "n": Array3f,
                    "sh_frame": Frame, "wi": Array3f, "shape": UInt32}

    def to_world(self, v: Array3f) -> Array3f:
        return self.sh_frame.to_world(v)

    def to_local(self, v: Array3f) -> Array3f:
        return self.sh_frame.to_local(v)

    def spawn_ray(self, d: Array3f) -> Ray:
        return spawn_ray(self.p, self.n, d)

    def spawn_ray_to(self, target: Array3f) -> Ray:
        return spawn_ray_to(self.p, self.n, target)

