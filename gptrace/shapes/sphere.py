"""``sphere``: a sphere of ``radius`` (default 1) about ``center`` (default the origin),
placed by a ``to_world`` that may rotate, scale uniformly and translate.

Conventions (Mitsuba's ``src/shapes/sphere.cpp``): normals point outwards; with ``x`` the
hit point in the sphere's own frame (unit sphere), ``uv = (φ / 2π, θ / π)`` with
``φ = atan2(x.y, x.x)`` in [0, 2π) and θ the angle from +z, ``∂p/∂u = 2π (-x.y, x.x, 0)``
and ``∂p/∂v = π (x.z cos φ, x.z sin φ, -sin θ)``, both through ``to_world``.

Seen from outside, the sphere is sampled uniformly in the cone of directions it
subtends (pdf ``1 / (2π (1 - cos θmax))``, pbrt-v3 §14.2.2); from inside, uniformly by
area.

The kernels read the sphere's declared parameters (and ``flip_normals``), as literals for
one sphere or as values gathered per lane for many (``analytic_set``): ``center``,
``radius``, the columns ``r_x, r_y, r_z`` of the rotation, ``m_x, m_y, m_z`` of the
rotation times the radius, and ``inv_area``, all derived from ``center``, ``radius``
and ``to_world``.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.frame import Frame
from gptrace.core.ray import RAY_EPSILON
from gptrace.core.warp import square_to_uniform_sphere
from gptrace.plugin import vector
from gptrace.registry import register

from .shape import Shape, area_to_solid_angle, linear, linear_transposed, scalar


@register("shape", "sphere")
class Sphere(Shape):
    center = param.vector()
    radius = param.float()
    inv_area = param.float()
    r_x, r_y, r_z = param.vector(), param.vector(), param.vector()
    m_x, m_y, m_z = param.vector(), param.vector(), param.vector()
    #: Object (unit sphere) to world: the rotation and scale of ``to_world``, times the
    #: radius, then the centre.
    to_world = param.host()

    def __init__(self, props):
        super().__init__(props)
        m = props.transform("to_world")
        center, radius = props.vector("center", (0, 0, 0)), props.float("radius", 1.0)
        if radius <= 0:
            raise props.error(f"radius must be positive (got {radius})")
        lin = m[:3, :3]
        s = np.linalg.norm(lin, axis=0)
        if not np.allclose(s, s[0], rtol=1e-4) or \
                not np.allclose(lin.T @ lin, s[0] ** 2 * np.eye(3), atol=1e-4 * s[0] ** 2):
            raise props.error("to_world of a sphere may only rotate, scale uniformly and "
                              "translate")
        self.center = lin @ center + m[:3, 3]
        self.radius = radius * s[0]
        rotation = lin / s[0]
        to_world = np.eye(4)
        to_world[:3, :3] = rotation * self.radius
        to_world[:3, 3] = self.center
        self.to_world = to_world
        self.r_x, self.r_y, self.r_z = rotation.T
        self.m_x, self.m_y, self.m_z = to_world[:3, :3].T
        self.inv_area = 1.0 / self.surface_area()

    def static_key(self) -> tuple:
        return (self.flip_normals,)

    def bbox(self):
        return self.center - self.radius, self.center + self.radius

    def surface_area(self) -> float:
        return 4.0 * np.pi * self.radius ** 2

    def _c(self) -> Array3f:
        return vector(self.center)

    def _r(self):
        return scalar(self.radius)

    def ray_t(self, ray, maxt):
        """Nearest root in (0, maxt) of |o + t d - c| = r, or inf.

        The discriminant is formed from the ray's perpendicular offset from the centre,
        not from b² - 4ac, which cancels catastrophically for distant spheres (Haines et
        al., "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems 2019,
        ch. 7)."""
        c, r = self._c(), self._r()
        f = ray.o - c
        b = dr.dot(f, ray.d)                   # half of the linear coefficient (|d| = 1)
        disc = r * r - dr.squared_norm(f - b * ray.d)   # (b² - c) without cancellation
        cc = dr.squared_norm(f) - r * r
        q = -b - dr.copysign(dr.sqrt(dr.maximum(disc, 0.0)), b)  # the larger root, no cancellation
        t0, t1 = cc / q, q
        near, far = dr.minimum(t0, t1), dr.maximum(t0, t1)
        t = dr.select(near > 0, near, far)
        ok = (disc >= 0) & (t > 0) & (t < maxt) & dr.isfinite(t)
        return dr.select(ok, t, dr.inf)

    def _unit(self, outward: Array3f) -> Array3f:
        """The point of the unit sphere, in the sphere's own frame, at world normal
        ``outward``."""
        return linear_transposed((self.r_x, self.r_y, self.r_z), outward)

    @staticmethod
    def _uv(x: Array3f) -> Array2f:
        phi = dr.atan2(x.y, x.x)
        phi = dr.select(phi < 0, phi + 2.0 * dr.pi, phi)
        return Array2f(phi / (2.0 * dr.pi), dr.safe_acos(x.z) / dr.pi)

    def surface(self, ray, t, active):
        c, r = self._c(), self._r()
        outward = dr.normalize(ray(t) - c)
        x = self._unit(outward)
        rd = dr.sqrt(dr.fma(x.x, x.x, x.y * x.y))
        cos_phi = dr.select(rd > 0, x.x / rd, 1.0)
        sin_phi = dr.select(rd > 0, x.y / rd, 0.0)
        axes = (self.m_x, self.m_y, self.m_z)
        dp_du = linear(axes, Array3f(-x.y, x.x, 0.0)) * (2.0 * dr.pi)
        dp_dv = linear(axes, dr.select(rd > 0, Array3f(x.z * cos_phi, x.z * sin_phi, -rd),
                                       Array3f(1.0, 0.0, 0.0))) * dr.pi
        n = outward * self.flip
        # The point is re-projected onto the sphere, which removes most of its error.
        return dict(p=dr.fma(outward, r, c), n=n, sh_n=n, uv=self._uv(x),
                    dp_du=dp_du, dp_dv=dp_dv)

    def sample_position(self, u, active):
        n = square_to_uniform_sphere(u)
        return dr.fma(n, self._r(), self._c()), n * self.flip, self._uv(self._unit(n)), \
            Float(scalar(self.inv_area))

    def _cone(self, ref_p: Array3f):
        """(sin² θmax, cos θmax, outside) of the sphere seen from ``ref_p``.

        Points on the sphere itself count as inside for an inward-facing (flipped) sphere
        and as outside otherwise, by a relative margin of RAY_EPSILON, as in Mitsuba:
        the cone construction is meaningless there and area sampling takes over."""
        c, r = self._c(), self._r()
        dc2 = dr.squared_norm(c - ref_p)
        r_adj = r * (1.0 - self.flip * RAY_EPSILON)  # flip is -1 for flipped normals
        sin2_max = r * r / dc2
        return sin2_max, dr.safe_sqrt(1.0 - sin2_max), (dc2 > r_adj * r_adj) & (sin2_max < 1.0)

    def sample_direction(self, ref_p, u, active):
        p, n, uv, pdf = super().sample_direction(ref_p, u, active)
        c, r = self._c(), self._r()
        sin2_max, cos_max, cone = self._cone(ref_p)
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
        nc = Frame.from_normal((ref_p - c) / dc).to_world(
            Array3f(co * sin_alpha, s * sin_alpha, cos_alpha))
        p = dr.select(cone, dr.fma(nc, r, c), p)
        n = dr.select(cone, nc * self.flip, n)
        uv = dr.select(cone, self._uv(self._unit(nc)), uv)
        pdf = dr.select(cone, dr.rcp(2.0 * dr.pi * (1.0 - cos_max)), pdf)
        return p, n, uv, dr.select(dr.isfinite(pdf), pdf, 0.0)

    def pdf_direction(self, ref_p, p, n, active):
        _, cos_max, cone = self._cone(ref_p)
        pdf = dr.select(cone, dr.rcp(2.0 * dr.pi * (1.0 - cos_max)),
                        area_to_solid_angle(Float(scalar(self.inv_area)), ref_p, p, n))
        return dr.select(dr.isfinite(pdf), pdf, 0.0)
