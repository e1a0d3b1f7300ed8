"""``cylinder``: the open tube (no end caps) of ``radius`` (default 1) about the segment
from ``p0`` (default the origin) to ``p1`` (default +z), placed by a ``to_world`` that
may rotate, scale uniformly, translate, and scale the axis apart from the radius.

Conventions (Mitsuba's ``src/shapes/cylinder.cpp``): the cylinder's own frame is the
rigid part ``Q`` (a rotation, mirrored under a mirroring ``to_world``) and ``T`` (the
translation) of ``to_world · translate(p0) ·
to_frame(Frame(p1 - p0)) · scale(r, r, |p1 - p0|)``, where Mitsuba's frame of the axis
(Duff et al.'s orthonormal basis) fixes where φ = 0; in it the tube is
``x² + y² = r²``, ``0 <= z <= L``, with ``r`` and ``L`` the scales of that polar
decomposition. With ``x`` the hit point in that frame and ``φ = atan2(x.y, x.x)`` in
[0, 2π): ``uv = (φ / 2π, x.z / L)``, ``∂p/∂u = 2π Q (-x.y, x.x, 0)``, ``∂p/∂v = Q (0, 0,
L)``, the normal ``Q (x.x, x.y, 0) / r`` (outwards: ``∂p/∂u × ∂p/∂v`` normalised where
``Q`` does not mirror) and the hit point moved along it onto the tube. Position samples are uniform by area, pdf ``1 / (2π r L)``.

A ``to_world`` that shears or scales the radius unevenly is refused: Mitsuba only warns
and renders something else than a cylinder. A mirroring one is taken as Mitsuba takes
it (``Q`` then mirrors; hits report outward normals), except that position samples
carry the normals hits report there, where Mitsuba 3.9.1's point the other way (checked:
its one-sided emission then disagrees between emitter sampling and hits).

The kernels read the declared parameters (and ``flip_normals``; literals for one
cylinder, gathered per lane for many): the columns ``q_x, q_y, q_z`` of ``Q``, the
``origin`` ``T``, ``radius``, ``length`` and ``inv_area``.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.plugin import vector
from gptrace.registry import register

from .shape import Shape, linear, linear_transposed, scalar


def axis_frame(n: np.ndarray) -> np.ndarray:
    """The 3x3 matrix with columns (s, t, n) of Mitsuba's ``Frame3f(n)`` (Duff et al.,
    "Building an Orthonormal Basis, Revisited", JCGT 2017), on the host."""
    sign = np.copysign(1.0, n[2])
    a = -1.0 / (sign + n[2])
    b = n[0] * n[1] * a
    s = [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]]
    t = [b, sign + n[1] * n[1] * a, -n[1]]
    return np.column_stack([s, t, n])


@register("shape", "cylinder")
class Cylinder(Shape):
    q_x, q_y, q_z = param.vector(), param.vector(), param.vector()
    origin = param.vector()
    radius = param.float()
    length = param.float()
    inv_area = param.float()

    def __init__(self, props):
        super().__init__(props)
        user = props.transform("to_world")
        radius = props.float("radius", 1.0)
        p0, p1 = props.vector("p0", (0, 0, 0)), props.vector("p1", (0, 0, 1))
        if radius <= 0:
            raise props.error(f"radius must be positive (got {radius})")
        length = float(np.linalg.norm(p1 - p0))
        if length == 0:
            raise props.error(f"p0 and p1 must differ (both are {p0.tolist()})")
        m = user[:3, :3] @ axis_frame((p1 - p0) / length) @ np.diag([radius, radius, length])
        # Polar decomposition m = Q P (Q a rotation, P symmetric) from the SVD.
        w, sigma, vt = np.linalg.svd(m)
        q, p = w @ vt, vt.T @ np.diag(sigma) @ vt
        off = p - np.diag(np.diag(p))
        if np.abs(off).max() > 1e-5 * sigma.max() or \
                abs(p[0, 0] - p[1, 1]) > 1e-5 * sigma.max():
            raise props.error("to_world of a cylinder may only rotate, translate, scale "
                              "uniformly and scale its axis (it shears or scales the "
                              "radius unevenly)")
        self.q_x, self.q_y, self.q_z = q.T
        self.origin = user[:3, :3] @ p0 + user[:3, 3]
        self.radius, self.length = float(p[0, 0]), float(p[2, 2])
        self.inv_area = 1.0 / self.surface_area()

    def static_key(self) -> tuple:
        return (self.flip_normals,)

    def bbox(self):
        # The box of the two end circles; along each world axis a circle of radius r
        # in the plane of Q's x and y columns extends r sqrt(q_x² + q_y²).
        q = np.column_stack([self.q_x, self.q_y, self.q_z])
        ext = self.radius * np.sqrt(q[:, 0] ** 2 + q[:, 1] ** 2)
        a, b = self.origin, self.origin + q[:, 2] * self.length
        return np.minimum(a, b) - ext, np.maximum(a, b) + ext

    def surface_area(self) -> float:
        return 2.0 * np.pi * self.radius * self.length

    def _rotation(self):
        return self.q_x, self.q_y, self.q_z

    def _local(self, p: Array3f) -> Array3f:
        return linear_transposed(self._rotation(), p - vector(self.origin))

    def ray_t(self, ray, maxt):
        """Nearest root in (0, maxt) of x² + y² = r² with 0 <= z <= L, or inf.

        The discriminant is formed from the distance of the ray's projection on the
        xy plane to the axis, as for the sphere (Haines et al., Ray Tracing Gems 2019,
        ch. 7), which keeps it accurate for distant cylinders."""
        o, d = self._local(ray.o), linear_transposed(self._rotation(), ray.d)
        r, length = scalar(self.radius), scalar(self.length)
        a = dr.fma(d.x, d.x, d.y * d.y)
        b = dr.fma(d.x, o.x, d.y * o.y)          # half of the linear coefficient
        c = dr.fma(o.x, o.x, dr.fma(o.y, o.y, -r * r))
        s = b / a
        lx, ly = dr.fma(-s, d.x, o.x), dr.fma(-s, d.y, o.y)
        disc = a * (r * r - dr.fma(lx, lx, ly * ly))
        q = -b - dr.copysign(dr.sqrt(dr.maximum(disc, 0.0)), b)
        t0, t1 = q / a, c / q
        near, far = dr.minimum(t0, t1), dr.maximum(t0, t1)

        def on_tube(t):
            z = dr.fma(d.z, t, o.z)
            return (t > 0) & (t < maxt) & (z >= 0) & (z <= length) & dr.isfinite(t)

        ok = (disc >= 0) & (a > 0)
        t = dr.select(ok & on_tube(near), near, dr.select(ok & on_tube(far), far, dr.inf))
        return t

    def surface(self, ray, t, active):
        p = ray(t)
        x = self._local(p)
        phi = dr.atan2(x.y, x.x)
        phi = dr.select(phi < 0, phi + 2.0 * dr.pi, phi)
        axes = self._rotation()
        dp_du = linear(axes, Array3f(-x.y, x.x, 0.0)) * (2.0 * dr.pi)
        dp_dv = vector(self.q_z) * scalar(self.length)
        # Outwards, Q (x, y, 0) / r: ∂p/∂u × ∂p/∂v, and under a mirroring Q (det -1, whose
        # cross products turn round) what Mitsuba's hits report there too.
        n = dr.normalize(linear(axes, Array3f(x.x, x.y, 0.0)))
        # The point is moved along the normal onto the tube, which removes most of its
        # rounding error (as Mitsuba does).
        p = dr.fma(n, scalar(self.radius) - dr.sqrt(dr.fma(x.x, x.x, x.y * x.y)), p)
        n = n * self.flip
        return dict(p=p, n=n, sh_n=n, uv=Array2f(phi / (2.0 * dr.pi), x.z / scalar(self.length)),
                    dp_du=dp_du, dp_dv=dp_dv)

    def sample_position(self, u, active):
        s, c = dr.sincos(2.0 * dr.pi * u.y)
        r = scalar(self.radius)
        axes = self._rotation()
        p = linear(axes, Array3f(c * r, s * r, u.x * scalar(self.length))) + vector(self.origin)
        n = linear(axes, Array3f(c, s, 0.0)) * self.flip
        return p, n, Array2f(u.y, u.x), Float(scalar(self.inv_area))
