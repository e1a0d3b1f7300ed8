"""``bsplinecurve``: round tubes along uniform cubic B-splines, of B-spline radius.

Conventions (Mitsuba's ``src/shapes/bsplinecurve.cpp``, and Embree's
``RTC_GEOMETRY_TYPE_ROUND_BSPLINE_CURVE``, which Mitsuba 3.9.1's LLVM variant traces;
checked against 3.9.1 by experiment):
- the control points ``x y z radius`` come from a curve file ``filename``
  (:mod:`gptrace.readers.curves`), at least four a curve; ``to_world`` moves the points,
  never the radii;
- a segment is the uniform cubic B-spline of four consecutive control points of a curve,
  the radius interpolated alike: ``c(u) = Σ B_i(u) p_i``, ``r(u) = Σ B_i(u) r_i``, ``u`` in
  [0, 1]; a curve of N points has N - 3 segments, the primitives, numbered along the file
  (``prim``);
- its surface is the sweep of the circle of radius ``r(u)`` about ``c(u)`` in the plane
  normal to ``c'(u)``: the points ``p`` with ``|p - c(u)| = r(u)`` and ``(p - c(u))·c'(u)
  = 0`` (Embree's sweep intersector solves these two equations; Mitsuba 3.9.1's hits
  satisfy them to 6e-7, and not the swept sphere's ``(p - c)·c' = -r r'``), open at the
  curve's ends (no caps), hit only where the ray enters it (culled from inside);
- the normal, geometric and shading, is that surface's: ``normalize((|c'|² - w·c'') w -
  r r' c')`` with ``w = p - c(u)`` (Mitsuba's, with its curvature term);
- ``uv``: Mitsuba 3.9.1 swaps the source's pair: ``u`` is the angle of ``w`` about the
  tangent ``a = c'/|c'|`` over 2π from Mitsuba's frame (``v_rot``: the unit part of +z
  orthogonal to ``a``, +y where ``a`` is ±z; ``v_rad = v_rot × a``; ``u = atan2(w·v_rot,
  w·v_rad) / 2π`` in [0, 1)), ``v = (u_seg + prim) / segments``; ``dp_du = 2π r a ×
  normalize(w)``, ``dp_dv = segments (c' + r' normalize(w))``; the shading frame's ``s``
  follows ``dp_du``.

Refused as Mitsuba refuses them: a curve file's errors and ``flip_normals`` (left
unread). Mitsuba's bsplinecurve has no surface area, so gptrace refuses an emitter or a
sensor on it; media bind as on any shape.

The intersection (float32) follows Embree's sweep intersector
(``kernels/geometry/curve_intersector_sweep.h``: Newton iteration on the ray distance
``t`` and ``u`` of the two equations above) started from ``SUBDIVISIONS`` points along the
segment, each where the ray passes closest to a chord of the curve; the nearest
converged entry within the segment wins.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.core.frame import coordinate_system
from gptrace.registry import register

from .curve_file import CurveShape, segment_starts

#: Floats per segment in the device table: its four control points' x, y, z, radius.
SEGMENT_FLOATS = 16
#: Newton starts per segment (one per chord of the curve at u = k / SUBDIVISIONS).
SUBDIVISIONS = 8
#: Newton iterations from each start, at most.
ITERATIONS = 12
#: A converged solution's residuals, relative to the segment's largest radius.
RESIDUAL = 1e-4
#: Newton stops once a step moves u and t (relative to the largest radius) less.
STEP = 1e-7


def basis(u: Float):
    """(B, B', B''): the uniform cubic B-spline's four basis functions at ``u`` and their
    derivatives."""
    v = 1.0 - u
    u2 = u * u
    b = [v * v * v / 6, (3 * u2 * u - 6 * u2 + 4) / 6,
         (-3 * u2 * u + 3 * u2 + 3 * u + 1) / 6, u2 * u / 6]
    db = [-0.5 * v * v, 1.5 * u2 - 2 * u, -1.5 * u2 + u + 0.5, 0.5 * u2]
    ddb = [v, 3 * u - 2, 1 - 3 * u, u]
    return b, db, ddb


def evaluate(cp: list, u: Float):
    """(c, c', c'', r, r') of the segment of control points ``cp`` (four (Array3f, Float))
    at ``u``."""
    b, db, ddb = basis(u)
    c, dc, ddc = (sum((w[i] * cp[i][0] for i in range(1, 4)), w[0] * cp[0][0])
                  for w in (b, db, ddb))
    r = b[0] * cp[0][1] + b[1] * cp[1][1] + b[2] * cp[2][1] + b[3] * cp[3][1]
    dr_ = db[0] * cp[0][1] + db[1] * cp[1][1] + db[2] * cp[2][1] + db[3] * cp[3][1]
    return c, dc, ddc, r, dr_


@register("shape", "bsplinecurve")
class BSplineCurve(CurveShape):
    """Cubic B-spline curves from a curve file, their segments the primitives."""

    NAME, MIN_POINTS = "bsplinecurve", 4

    def __init__(self, props):
        super().__init__(props)
        pos, radius, firsts = self.pos, self.radius, self.firsts
        start = segment_starts(firsts, len(pos), 4)
        self.count = len(start)
        cp = np.concatenate([pos, radius[:, None]], axis=1)
        table = np.concatenate([cp[start + i] for i in range(4)], axis=1)
        self.table = device_array(Float, table.astype(np.float32))
        # The segment lies in its control points' convex hull, its circles within the
        # largest radius of it.
        quad = np.stack([pos[start + i] for i in range(4)], 1).astype(np.float64)
        r = np.max(np.stack([radius[start + i] for i in range(4)], 1), 1)[:, None]
        self.build(quad.min(1) - r, quad.max(1) + r)

    # --- kernels -----------------------------------------------------------------------
    def _control_points(self, prim: UInt32, active) -> list:
        """Segment ``prim``'s four control points, each (position, radius)."""
        base = prim * SEGMENT_FLOATS
        g = [dr.gather(Float, self.table, base + i, active) for i in range(SEGMENT_FLOATS)]
        return [(Array3f(*g[4 * i:4 * i + 3]), g[4 * i + 3]) for i in range(4)]

    def _solve(self, ray, prim: UInt32, active):
        """(t, u) of the ray's entry into segment ``prim`` (t > 0; inf where none)."""
        cp = self._control_points(prim, active)
        centre = 0.25 * (cp[0][0] + cp[1][0] + cp[2][0] + cp[3][0])
        r_max = dr.maximum(dr.maximum(cp[0][1], cp[1][1]), dr.maximum(cp[2][1], cp[3][1]))
        inv_len = dr.rsqrt(dr.squared_norm(ray.d))
        d = ray.d * inv_len
        # The ray from its closest approach to the segment's centre, relative to it, so
        # that the quantities are of the segment's size, not the ray's distance.
        t_mid = dr.dot(centre - ray.o, d)
        o = dr.fma(d, t_mid, ray.o - centre)
        cp = [(p - centre, r) for p, r in cp]
        tol = RESIDUAL * r_max
        width = dr.width(prim)
        # How far a sub-curve of u-length 1/SUBDIVISIONS strays from its chord: at most
        # max |c''| / (8 SUBDIVISIONS²), c'' linear in u.
        sag = dr.maximum(dr.norm(cp[0][0] - 2 * cp[1][0] + cp[2][0]),
                         dr.norm(cp[1][0] - 2 * cp[2][0] + cp[3][0])) * \
            (1.0 / (8 * SUBDIVISIONS ** 2))

        def newton(i: UInt32, go: Bool, t: Float, u: Float):
            c, dc, ddc, r, dr_ = evaluate(cp, u)
            w = dr.fma(d, t, o) - c
            lw = dr.norm(w)
            f1, f2 = dr.dot(w, dc), lw - r
            # Jacobian of (f1, f2) in (t, u).
            j11, j12 = dr.dot(d, dc), dr.dot(w, ddc) - dr.squared_norm(dc)
            j21, j22 = dr.dot(w, d) / lw, -f1 / lw - dr_
            det = j11 * j22 - j12 * j21
            dt = (f1 * j22 - f2 * j12) / det
            du = (f2 * j11 - f1 * j21) / det
            ok = dr.isfinite(dt) & dr.isfinite(du)
            du = dr.clip(du, -1.0 / SUBDIVISIONS, 1.0 / SUBDIVISIONS)
            go = ok & ((dr.abs(dt) > STEP * r_max) | (dr.abs(du) > STEP))
            return i + 1, go, dr.select(ok, t - dt, t), dr.select(ok, dr.clip(u - du, -0.5, 1.5), u)

        def start(k: UInt32, t_best: Float, u_best: Float):
            # Newton from where the ray passes closest to the chord [c(u0), c(u1)].
            u0 = Float(k) * (1.0 / SUBDIVISIONS)
            a = evaluate(cp, u0)[0]
            e = evaluate(cp, u0 + 1.0 / SUBDIVISIONS)[0] - a
            w0 = o - a
            de, ee, dw, ew = dr.dot(d, e), dr.squared_norm(e), dr.dot(d, w0), dr.dot(e, w0)
            den = ee - de * de
            s = dr.clip(dr.select(den > 1e-12 * ee, (ew - de * dw) / den, 0.5), 0.0, 1.0)
            u = dr.fma(s, 1.0 / SUBDIVISIONS, u0)
            t = dr.dot(dr.fma(e, s, a) - o, d)
            # Skipped where the ray passes the chord farther than the sub-curve can be.
            miss2 = dr.squared_norm(dr.fma(d, t, o) - dr.fma(e, s, a))
            near = miss2 <= dr.square(r_max + sag)
            c, _, _, r, _ = evaluate(cp, u)
            t = t - dr.sqrt(dr.maximum(r * r - dr.squared_norm(dr.fma(d, t, o) - c), 0.0))
            _, _, t, u = dr.while_loop((dr.zeros(UInt32, width), near, t, u),
                                       lambda i, go, t, u: go & (i < ITERATIONS), newton)
            c, dc, ddc, r, dr_ = evaluate(cp, u)
            w = dr.fma(d, t, o) - c
            n = dr.fma(dr.squared_norm(dc) - dr.dot(w, ddc), w, -(r * dr_) * dc)
            found = near & (dr.abs(dr.norm(w) - r) < tol) & \
                (dr.abs(dr.dot(w, dc)) < tol * dr.norm(dc)) & (u >= 0) & (u <= 1) & \
                (t + t_mid > 0) & (dr.dot(n, d) < 0) & (t < t_best)
            return k + 1, dr.select(found, t, t_best), dr.select(found, u, u_best)

        _, t_best, u_best = dr.while_loop(
            (dr.zeros(UInt32, width), dr.full(Float, dr.inf, width), dr.zeros(Float, width)),
            lambda k, t_best, u_best: active & (k < SUBDIVISIONS), start)
        return (t_best + t_mid) * inv_len, u_best

    def _hit_t(self, ray, prim: UInt32, t_max: Float, active) -> Float:
        t, _ = self._solve(ray, prim, active)
        return dr.select(t < t_max, t, dr.inf)

    def _dp_dv(self, cp, dc, ddc, r, dr_, rad) -> Array3f:
        """∂p/∂v as Mitsuba 3.9.1's ``partials`` gives it: the radial direction ``rad``
        held fixed in the curve's Frenet frame (T, N, B; curvature κ, torsion τ; a frame
        about T where κ < 2⁻²⁴), not in the frame that gives u."""
        dddc = (cp[3][0] - cp[0][0]) + 3.0 * (cp[1][0] - cp[2][0])
        speed = dr.norm(dc)
        cross = dr.cross(dc, ddc)
        cross2 = dr.squared_norm(cross)
        kappa = dr.sqrt(cross2) / (speed * speed * speed)
        tau = dr.dot(dddc, cross) / cross2
        t_ = dc / speed
        n_ = dr.normalize(dr.cross(cross, dc))
        b_ = dr.normalize(dr.cross(t_, n_))
        flat = kappa < 2.0 ** -24
        s0, s1 = coordinate_system(t_)
        kappa, tau = dr.select(flat, 0.0, kappa), dr.select(flat, 0.0, tau)
        n_, b_ = dr.select(flat, s0, n_), dr.select(flat, s1, b_)
        cos_u, sin_u = dr.dot(n_, rad), dr.dot(b_, rad)
        rad_v = speed * (cos_u * (tau * b_ - kappa * t_) - sin_u * tau * n_)
        return (dc + rad * dr_ + rad_v * r) * self.count

    def surface(self, ray, t: Float, active) -> dict:
        prim = self.hit_prim(ray, t, active)
        _, u = self._solve(ray, prim, active)
        cp = self._control_points(prim, active)
        c, dc, ddc, r, dr_ = evaluate(cp, u)
        p = ray(t)
        w = p - c
        n = dr.normalize(dr.fma(dr.squared_norm(dc) - dr.dot(w, ddc), w, -(r * dr_) * dc))
        w_n = dr.normalize(w)
        a = dr.normalize(dc)
        # Mitsuba's frame about the tangent, for the angle u.
        v_rot = dr.normalize(Array3f(0, 0, 1) - a * a.z)
        v_rot = dr.select(dr.abs(a.z) == 1, Array3f(0, 1, 0), v_rot)
        v_rad = dr.cross(v_rot, a)
        angle = dr.atan2(dr.dot(v_rot, w_n), dr.dot(v_rad, w_n))
        angle = dr.select(angle < 0, angle + 2 * dr.pi, angle) * (0.5 / dr.pi)
        uv = Array2f(angle, (u + Float(prim)) / self.count)
        dp_du = dr.cross(a, w_n) * (2 * dr.pi * r)
        dp_dv = self._dp_dv(cp, dc, ddc, r, dr_, w_n)
        return dict(p=p, n=n, sh_n=n, uv=uv, dp_du=dp_du, dp_dv=dp_dv)
