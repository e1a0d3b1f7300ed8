"""``linearcurve``: tubes along polylines, of radius linear along each segment.

Conventions (Mitsuba's ``src/shapes/linearcurve.cpp``, and Embree's
``RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE``, which Mitsuba 3.9.1's LLVM variant traces):
- the control points ``x y z radius`` come from a curve file ``filename``
  (:mod:`gptrace.readers.curves`); ``to_world`` moves the points, never the radii;
- a segment joins consecutive control points of a curve; it is the sweep of a sphere
  whose centre and radius are linear between theirs: the convex hull of the two end
  spheres, a cone tangent to both, with spherical caps. Segments are the primitives,
  numbered along the file (``prim``). Each owns the cone and its end sphere beyond the
  circles where the sphere touches its cone and the next segment's (the joint's sphere
  is its earlier segment's, as Mitsuba reports it); the first of a curve owns its start
  sphere too;
- hits are culled from inside, as Embree culls them: a segment is hit only where the
  ray enters it, and a joint's sphere only where the ray enters both its segments;
- at a hit ``p`` on segment ``prim`` (control points ``p0``, ``p1``), ``c = p0 + s (p1 -
  p0)`` is the centre of the swept sphere that touches ``p`` (``s`` in [0, 1]: 0 and 1 on
  the caps), and the normal, geometric and shading, is ``normalize(p - c)``;
- ``uv``: ``u`` the angle of the normal about the axis ``a`` of the segment, over 2π,
  from Mitsuba's frame (``v_rot``: the unit part of +z orthogonal to ``a``, +y where
  ``a`` is ±z; ``v_rad = v_rot × a``; ``u = atan2(n·v_rot, n·v_rad) / 2π`` in [0, 1));
  ``v = (s + prim) / segments``. Mitsuba 3.9.1 reports ``dp_du`` and ``dp_dv`` as zero, so
  the shading frame is Duff et al.'s about the normal; gptrace reports the same.

Refused as Mitsuba refuses them: a curve file's errors (:mod:`gptrace.readers.curves`)
and ``flip_normals`` (which Mitsuba leaves unread). Mitsuba's linearcurve has no surface
area (its ``surface_area`` and sampling throw), so gptrace refuses an emitter or a
sensor on it; media bind as on any shape (a medium inside is never entered: rays from
inside pass the surface).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.registry import register

from .curve_file import CurveShape, segment_starts

#: Floats per segment in the device table: p0, r0, p1, r1, the next control point's
#: p2, r2 (p1, r1 for a curve's last), 1 if it begins a curve, 1 if it ends one.
SEGMENT_FLOATS = 14
#: How far (relative to its radius) a cap reaches past the circle where it touches the
#: cone: caps and cone overlap there, so a rounding error leaves no gap between them.
CAP_OVERLAP = 1e-4


def segments(points: np.ndarray, firsts: np.ndarray):
    """(index of each segment's first control point (S,), whether it begins a curve,
    whether it ends one) of curves starting at control points ``firsts``, in the file's
    order."""
    start = segment_starts(firsts, len(points), 2)
    ends = np.append(firsts[1:], len(points))
    return start, np.isin(start, firsts), np.isin(start + 2, ends)


@register("shape", "linearcurve")
class LinearCurve(CurveShape):
    """Linear curves from a curve file, their segments the primitives."""

    NAME, MIN_POINTS = "linearcurve", 2

    def __init__(self, props):
        super().__init__(props)
        pos, radius, firsts = self.pos, self.radius, self.firsts
        start, first, last = segments(pos, firsts)
        self.count = len(start)
        cp = np.concatenate([pos, radius[:, None]], axis=1)
        after = np.where(last, start + 1, start + 2)
        table = np.concatenate([cp[start], cp[start + 1], cp[after], first[:, None],
                                last[:, None]], axis=1)
        self.table = device_array(Float, table.astype(np.float32))
        r = np.stack([radius[start], radius[start + 1]], 1).astype(np.float64)
        p0, p1 = pos[start].astype(np.float64), pos[start + 1].astype(np.float64)
        self.build(np.minimum(p0 - r[:, :1], p1 - r[:, 1:]),
                   np.maximum(p0 + r[:, :1], p1 + r[:, 1:]))

    # --- kernels -----------------------------------------------------------------------
    def _segment(self, prim: UInt32, active, n: int = SEGMENT_FLOATS) -> list:
        """The first ``n`` (8 or all) of segment ``prim``'s p0, r0, p1, r1, p2, r2, first,
        last."""
        base = prim * SEGMENT_FLOATS
        g = [dr.gather(Float, self.table, base + i, active) for i in range(n)]
        own = [Array3f(*g[0:3]), g[3], Array3f(*g[4:7]), g[7]]
        return own + ([Array3f(*g[8:11]), g[11], g[12] > 0.5, g[13] > 0.5] if n > 8 else [])

    @staticmethod
    def _geometry(p0, r0, p1, r1):
        """(axis a, length L, sin φ = Δr / L, cos² φ) of a segment: its cone's points
        satisfy ``cos φ ρ - sin φ z = r0`` at distance ρ from the axis and z along it
        from p0."""
        e = p1 - p0
        length = dr.norm(e)
        sin_phi = (r1 - r0) / length
        return e / length, length, sin_phi, 1.0 - sin_phi * sin_phi

    @staticmethod
    def _entry(a: Float, b: Float, c: Float):
        """(whether it exists, the root where ``a t² + 2 b t + c`` turns negative): the
        smaller of the two roots for a > 0, computed without cancellation."""
        discr = b * b - a * c
        q = -(b + dr.copysign(dr.sqrt(dr.maximum(discr, 0.0)), b))
        return discr >= 0, dr.select(b >= 0, q / a, c / q)

    def _sphere_entry(self, o: Array3f, d: Array3f, dd: Float, center: Array3f, r: Float):
        """(exists, t) of the ray's entry into a sphere; the discriminant from the
        distance of the closest approach (Ray Tracing Gems II, ch. 7)."""
        f = o - center
        b = dr.dot(f, d)
        perp = f - (b / dd) * d
        discr = dd * (r * r - dr.squared_norm(perp))
        q = -(b + dr.copysign(dr.sqrt(dr.maximum(discr, 0.0)), b))
        return discr >= 0, dr.select(b >= 0, q / dd, (dr.squared_norm(f) - r * r) / q)

    def _hit_t(self, ray, prim: UInt32, t_max: Float, active) -> Float:
        """The distance where the ray enters segment ``prim`` (its cone between the
        circles where it touches the spheres, its end sphere beyond, and its start
        sphere if it begins a curve), if in (0, t_max), else inf."""
        p0, r0, p1, r1, p2, r2, first, last = self._segment(prim, active)
        a, length, sin_phi, cos2 = self._geometry(p0, r0, p1, r1)
        a_next, _, sin_next, _ = self._geometry(p1, r1, p2, r2)
        d = ray.d
        dd = dr.squared_norm(d)
        # The ray from its closest approach to the segment's midpoint, so that the
        # quadratics' coefficients are of the segment's size, not the ray's distance.
        t_mid = dr.dot(0.5 * (p0 + p1) - ray.o, d) / dd
        o = dr.fma(d, t_mid, ray.o)

        # Cone: cos² φ ρ² = (r0 + z sin φ)² with ρ, z of the point o + t d - p0.
        w = o - p0
        zo, zd = dr.dot(w, a), dr.dot(d, a)
        wp, dp = w - zo * a, d - zd * a
        h = r0 + zo * sin_phi
        ok, t = self._entry(cos2 * dr.squared_norm(dp) - sin_phi * sin_phi * zd * zd,
                            cos2 * dr.dot(wp, dp) - sin_phi * zd * h,
                            cos2 * dr.squared_norm(wp) - h * h)
        # Where the cone touches the spheres: s in [0, 1] along the segment.
        s = (dr.fma(zd, t, zo) + r0 * sin_phi) / (length * cos2)
        t_best = Float(dr.inf)
        hit = Bool(active) & ok & (cos2 > 0) & (s >= 0) & (s <= 1) & (t + t_mid > 0)
        t_best = dr.select(hit, t, t_best)

        # End sphere, beyond the circles where it touches this cone and the next one.
        ok, t = self._sphere_entry(o, d, dd, p1, r1)
        q = dr.fma(d, t, o) - p1
        beyond_next = last | (dr.dot(q, a_next) <= -r1 * (sin_next - CAP_OVERLAP))
        hit = Bool(active) & ok & (dr.dot(q, a) >= -r1 * (sin_phi + CAP_OVERLAP)) & \
            beyond_next & (t + t_mid > 0)
        t_best = dr.select(hit & (t < t_best), t, t_best)

        # Start sphere, for the first segment of a curve only.
        ok, t = self._sphere_entry(o, d, dd, p0, r0)
        z = dr.dot(dr.fma(d, t, o) - p0, a)
        hit = Bool(active) & first & ok & (z <= -r0 * (sin_phi - CAP_OVERLAP)) & \
            (t + t_mid > 0)
        t_best = dr.select(hit & (t < t_best), t, t_best)

        t_best = t_best + t_mid
        return dr.select(t_best < t_max, t_best, dr.inf)

    def surface(self, ray, t: Float, active) -> dict:
        prim = self.hit_prim(ray, t, active)
        p0, r0, p1, r1 = self._segment(prim, active, 8)
        a, length, sin_phi, cos2 = self._geometry(p0, r0, p1, r1)
        p = ray(t)
        # The swept sphere touching p: on the cone, where its normal -sin φ a + cos φ e
        # meets the axis; 0 or 1 on the caps.
        s = dr.clip((dr.dot(p - p0, a) + r0 * sin_phi) / (length * cos2), 0.0, 1.0)
        s = dr.select(cos2 > 0, s, dr.select(sin_phi > 0, 1.0, 0.0))
        n = dr.normalize(p - dr.fma(p1 - p0, s, p0))
        # Mitsuba's frame about the axis, for u.
        v_rot = dr.normalize(Array3f(0, 0, 1) - a * a.z)
        v_rot = dr.select(dr.abs(a.z) == 1, Array3f(0, 1, 0), v_rot)
        v_rad = dr.cross(v_rot, a)
        u = dr.atan2(dr.dot(v_rot, n), dr.dot(v_rad, n))
        u = dr.select(u < 0, u + 2 * dr.pi, u) * (0.5 / dr.pi)
        v = (s + Float(prim)) / self.count
        zero = Array3f(0.0)
        return dict(p=p, n=n, sh_n=n, uv=Array2f(u, v), dp_du=zero, dp_dv=zero)
