"""``area``: a shape that emits constant radiance ``L`` from its front side.

The front side is where the (flipped) shading normal points. Direction sampling follows
Mitsuba: spheres seen from outside are sampled uniformly in the cone they subtend (pdf
``1 / (2π (1 - cos θmax))``, pbrt-v3 §14.2.2); every other shape, and spheres seen from
inside, uniformly by area, converted to solid angle with ``pdf_Ω = pdf_A d² / |cos θl|``.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, UInt32, dr
from gptrace.frame import Frame
from gptrace.geometry import SPHERE
from gptrace.ray import RAY_EPSILON


class AreaLight:
    name = "area"
    delta = False

    def __init__(self, radiance=(1.0, 1.0, 1.0)):
        self.radiance = np.broadcast_to(np.asarray(radiance, dtype=np.float64), (3,)).copy()
        self.shape = -1  # set when attached to its shape

    @staticmethod
    def _cone(geometry, shape: UInt32, ref_p: Array3f, active: Bool):
        """(centre, radius, sin² θmax, cos θmax, outside) of a sphere seen from ``ref_p``.

        Points on the sphere itself count as inside for an inward-facing (flipped) sphere
        and as outside otherwise, by a relative margin of RAY_EPSILON, as in Mitsuba:
        the cone construction is meaningless there and area sampling takes over."""
        c = dr.gather(Array3f, geometry.sphere_center, shape, active)
        r = dr.gather(Float, geometry.sphere_radius, shape, active)
        flip = dr.gather(Float, geometry.flip, shape, active)
        dc2 = dr.squared_norm(c - ref_p)
        r_adj = r * (1.0 - flip * RAY_EPSILON)  # flip is -1 for flipped normals
        outside = dc2 > r_adj * r_adj
        sin2_max = r * r / dc2
        cos_max = dr.safe_sqrt(1.0 - sin2_max)
        return c, r, sin2_max, cos_max, outside & (sin2_max < 1.0)

    @staticmethod
    def sample_direction(geometry, shape: UInt32, ref_p: Array3f, u: Array2f, active: Bool):
        """(p, n, pdf_Ω) of a sampled point on ``shape`` as seen from ``ref_p``."""
        p, n, pdf_a = geometry.sample_position(shape, u, active)
        d = p - ref_p
        dist2 = dr.squared_norm(d)
        pdf = pdf_a * dist2 / dr.abs(dr.dot(d, n) * dr.rsqrt(dist2))
        if SPHERE in geometry.kind:
            is_sphere = active & _is_kind(geometry, shape, SPHERE, active)
            c, r, sin2_max, cos_max, cone = AreaLight._cone(geometry, shape, ref_p, is_sphere)
            cone &= is_sphere
            # Uniform direction in the cone, then the point it meets on the sphere, found
            # from the angle alpha at the centre (pbrt-v3, Sphere::Sample(ref, u)). For
            # cones narrower than 1.5° sin² θ is expanded to first order, which avoids the
            # cancellation in 1 - cos² θ (as Mitsuba does).
            dc = dr.norm(c - ref_p)
            sin2_theta = dr.select(sin2_max > 0.00068523,
                                   1.0 - dr.square(dr.fma(cos_max - 1.0, u.x, 1.0)),
                                   sin2_max * u.x)
            cos_theta = dr.safe_sqrt(1.0 - sin2_theta)
            inv_sin_max = dc / r
            cos_alpha = sin2_theta * inv_sin_max + cos_theta * dr.safe_sqrt(
                1.0 - sin2_theta * inv_sin_max * inv_sin_max)
            sin_alpha = dr.safe_sqrt(1.0 - cos_alpha * cos_alpha)
            s, co = dr.sincos(2.0 * dr.pi * u.y)
            frame = Frame.from_normal((ref_p - c) / dc)
            nc = frame.to_world(Array3f(co * sin_alpha, s * sin_alpha, cos_alpha))
            pc = dr.fma(nc, r, c)
            nc = nc * dr.gather(Float, geometry.flip, shape, cone)
            p = dr.select(cone, pc, p)
            n = dr.select(cone, nc, n)
            pdf = dr.select(cone, dr.rcp(2.0 * dr.pi * (1.0 - cos_max)), pdf)
        return p, n, dr.select(dr.isfinite(pdf), pdf, 0.0)

    @staticmethod
    def pdf_direction(geometry, shape: UInt32, ref_p: Array3f, p: Array3f, n: Array3f,
                      active: Bool) -> Float:
        """Solid-angle density with which ``sample_direction`` from ``ref_p`` yields the
        point ``p`` (normal ``n``) on ``shape``."""
        d = p - ref_p
        dist2 = dr.squared_norm(d)
        pdf_a = dr.gather(Float, geometry.inv_area, shape, active)
        pdf = pdf_a * dist2 / dr.abs(dr.dot(d, n) * dr.rsqrt(dist2))
        if SPHERE in geometry.kind:
            is_sphere = active & _is_kind(geometry, shape, SPHERE, active)
            _, _, _, cos_max, cone = AreaLight._cone(geometry, shape, ref_p, is_sphere)
            cone &= is_sphere
            pdf = dr.select(cone, dr.rcp(2.0 * dr.pi * (1.0 - cos_max)), pdf)
        return dr.select(active & dr.isfinite(pdf), pdf, 0.0)


def _is_kind(geometry, shape: UInt32, kind: int, active: Bool) -> Bool:
    return dr.gather(UInt32, geometry.kind_buffer, shape, active) == kind
