"""Scene geometry on the device: ray intersection and uniform area sampling of shapes.

Shapes come in two families. Triangle meshes (``obj``, ``ply``, ``serialized``,
``rectangle``, ``cube``) are merged into one vertex/face buffer in world space and
indexed by one BVH (``gptrace.bvh``), or, for at most ``unrolled.MAX_TRIANGLES``
triangles, tested all at once with their data compiled in (``gptrace.unrolled``).
Analytic shapes (``sphere``, ``disk``) are few in practice and are tested one by one
against every ray, their parameters compiled in.

Conventions (Mitsuba's, ``src/shapes``):
- mesh geometric normal: ``normalize(cross(p1 - p0, p2 - p0))`` (winding order); shading
  normal: barycentric interpolation of vertex normals, or the geometric one without them;
- sphere: normals point outwards; disk: the unit disk at z = 0 of its ``to_world``, normal
  ``+z`` transformed as a normal;
- ``flip_normals`` negates both normals.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .backend import Array2f, Array3f, Array3u, Bool, Float, UInt32, device_array, dr
from .bvh import BVH
from .unrolled import MAX_TRIANGLES, UnrolledTriangles
from .frame import Frame
from .interaction import SurfaceInteraction
from .ray import Ray
from .warp import square_to_uniform_disk_concentric, square_to_uniform_sphere, \
    square_to_uniform_triangle

MESH, SPHERE, DISK = 0, 1, 2


@dataclass
class ShapeDesc:
    """A shape in world space, as the loader produces it."""

    kind: int
    where: str = ""
    flip_normals: bool = False
    # meshes (world space): positions (V,3), faces (F,3), normals (V,3) or None
    positions: np.ndarray | None = None
    faces: np.ndarray | None = None
    normals: np.ndarray | None = None
    # spheres
    center: np.ndarray = field(default_factory=lambda: np.zeros(3))
    radius: float = 1.0
    # disks
    to_world: np.ndarray = field(default_factory=lambda: np.eye(4))

    def triangle_areas(self) -> np.ndarray:
        """Area of each triangle of a mesh."""
        p, f = self.positions, self.faces
        return 0.5 * np.linalg.norm(np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]),
                                    axis=1)

    def surface_area(self) -> float:
        if self.kind == MESH:
            return float(self.triangle_areas().sum())
        if self.kind == SPHERE:
            return 4.0 * np.pi * self.radius ** 2
        m = self.to_world
        return float(np.pi * np.linalg.norm(np.cross(m[:3, 0], m[:3, 1])))


def _f(a) -> Float:
    return device_array(Float, a)


def _u(a) -> UInt32:
    return device_array(UInt32, a)


def _gather3(buf: Float, i: UInt32, active=True) -> Array3f:
    return dr.gather(Array3f, buf, i, active)


class Geometry:
    """Device-side buffers of every shape, with intersection and sampling kernels."""

    def __init__(self, shapes: list[ShapeDesc]):
        self.shapes = shapes
        n = len(shapes)
        self.kind = [s.kind for s in shapes]
        self.kind_buffer = _u(self.kind or [0])
        self.area = np.array([s.surface_area() for s in shapes], dtype=np.float64)

        # ---- merged triangle meshes ------------------------------------------------
        pos, nrm, faces, tri_shape = [], [], [], []
        tri_offset = np.zeros(n, dtype=np.int64)
        tri_count = np.zeros(n, dtype=np.int64)
        v_base, f_base = 0, 0
        has_normals = np.zeros(n, dtype=np.uint32)
        for k, s in enumerate(shapes):
            if s.kind != MESH:
                continue
            nv, nf = len(s.positions), len(s.faces)
            pos.append(np.asarray(s.positions, dtype=np.float64))
            if s.normals is not None:
                has_normals[k] = 1
                nrm.append(np.asarray(s.normals, dtype=np.float64))
            else:
                nrm.append(np.zeros((nv, 3)))
            faces.append(np.asarray(s.faces, dtype=np.int64) + v_base)
            tri_shape.append(np.full(nf, k, dtype=np.uint32))
            tri_offset[k], tri_count[k] = f_base, nf
            v_base += nv
            f_base += nf
        P = np.concatenate(pos) if pos else np.zeros((0, 3))
        N = np.concatenate(nrm) if nrm else np.zeros((0, 3))
        F = np.concatenate(faces) if faces else np.zeros((0, 3), dtype=np.int64)
        self.n_triangles = len(F)
        # Few triangles: test them all with their data compiled in; else a BVH.
        tris = P[F].astype(np.float32) if len(F) else np.zeros((0, 3, 3), np.float32)
        self.bvh = UnrolledTriangles(tris) if len(F) <= MAX_TRIANGLES else BVH(tris)
        self.positions = _f(P)
        self.normals = _f(N)
        self.faces = _u(F)
        self.tri_shape = _u(np.concatenate(tri_shape) if tri_shape else np.zeros(0))
        self.has_normals = _u(has_normals)
        self.flip = _f([-1.0 if s.flip_normals else 1.0 for s in shapes])

        # Per-mesh triangle CDF by area, for uniform area sampling (pbrt-v4 §6.5.4:
        # choose a triangle proportionally to its area, then a uniform point in it).
        cdf = np.zeros(max(len(F), 1), dtype=np.float64)
        for k, s in enumerate(shapes):
            if s.kind == MESH and tri_count[k] > 0:
                c = np.cumsum(s.triangle_areas())
                cdf[tri_offset[k]:tri_offset[k] + tri_count[k]] = c / c[-1]
        self.tri_cdf = _f(cdf)
        self.tri_offset = _u(tri_offset)
        self.tri_count = _u(tri_count)
        self.max_tri_count = int(tri_count.max()) if n else 0
        self.inv_area = _f(np.where(self.area > 0, 1.0 / np.maximum(self.area, 1e-300), 0.0))

        # ---- analytic shapes ---------------------------------------------------------
        self.analytic = [k for k, s in enumerate(shapes) if s.kind in (SPHERE, DISK)]
        self.sphere_center = _f([s.center for s in shapes])
        self.sphere_radius = _f([s.radius for s in shapes])

    # ---------------------------------------------------------------------------------
    # Intersection
    # ---------------------------------------------------------------------------------

    # Parameters of analytic shape k, as kernel literals: the loops over analytic shapes
    # are unrolled at trace time, so constants cost no memory gathers (as in unrolled.py).
    def _center(self, k: int) -> Array3f:
        return Array3f(*[float(np.float32(x)) for x in self.shapes[k].center])

    def _radius(self, k: int) -> float:
        return float(np.float32(self.shapes[k].radius))

    def _disk_rows(self, k: int, inverse: bool) -> list:
        m = np.asarray(self.shapes[k].to_world, dtype=np.float64)
        m = np.linalg.inv(m) if inverse else m
        return [[float(np.float32(x)) for x in m[i]] for i in range(3)]

    def _disk_normal(self, k: int) -> Array3f:
        m = np.asarray(self.shapes[k].to_world, dtype=np.float64)
        nz = np.linalg.inv(m[:3, :3]).T @ np.array([0.0, 0.0, 1.0])
        return Array3f(*[float(np.float32(x)) for x in nz / np.linalg.norm(nz)])

    def _sphere_t(self, k: int, ray: Ray, maxt: Float) -> Float:
        """Nearest root in (0, maxt) of |o + t d - c| = r, or inf.

        The discriminant is formed from the ray's perpendicular offset from the centre,
        not from b² - 4ac, which cancels catastrophically for distant spheres (Haines et
        al., "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems 2019,
        ch. 7)."""
        c, r = self._center(k), self._radius(k)
        f = ray.o - c
        b = dr.dot(f, ray.d)                   # half of the linear coefficient (|d| = 1)
        perp = f - b * ray.d
        disc = r * r - dr.squared_norm(perp)   # (b² - c) without cancellation
        cc = dr.squared_norm(f) - r * r
        sq = dr.sqrt(dr.maximum(disc, 0.0))
        q = -b - dr.copysign(sq, b)            # the root of larger magnitude, no cancellation
        t0 = cc / q
        t1 = q
        near, far = dr.minimum(t0, t1), dr.maximum(t0, t1)
        t = dr.select(near > 0, near, far)
        ok = (disc >= 0) & (t > 0) & (t < maxt) & dr.isfinite(t)
        return dr.select(ok, t, dr.inf)

    def _disk_t(self, k: int, ray: Ray, maxt: Float) -> Float:
        rows = self._disk_rows(k, inverse=True)
        o = Array3f(*[r[0] * ray.o.x + r[1] * ray.o.y + r[2] * ray.o.z + r[3] for r in rows])
        d = Array3f(*[r[0] * ray.d.x + r[1] * ray.d.y + r[2] * ray.d.z for r in rows])
        t = -o.z / d.z
        x, y = dr.fma(d.x, t, o.x), dr.fma(d.y, t, o.y)
        ok = (t > 0) & (t < maxt) & (x * x + y * y <= 1.0) & dr.isfinite(t)
        return dr.select(ok, t, dr.inf)

    def _analytic_t(self, k: int, ray: Ray, maxt: Float) -> Float:
        return self._sphere_t(k, ray, maxt) if self.kind[k] == SPHERE else \
            self._disk_t(k, ray, maxt)

    def intersect(self, ray: Ray, active=True) -> SurfaceInteraction:
        """Closest hit along ``ray`` within (0, ray.maxt)."""
        active = Bool(active)
        if self.n_triangles > 0:
            hit, t, prim, b1, b2 = self.bvh.intersect(ray.o, ray.d, ray.maxt, active)
            t = dr.select(hit, t, dr.inf)
            shape = dr.gather(UInt32, self.tri_shape, prim, hit)
        else:
            hit, t, prim = Bool(False), Float(dr.inf), UInt32(0)
            b1, b2, shape = Float(0.0), Float(0.0), UInt32(0)
        is_tri = Bool(hit)
        for k in self.analytic:
            tk = self._analytic_t(k, ray, dr.minimum(t, ray.maxt))
            closer = active & (tk < t)
            t = dr.select(closer, tk, t)
            shape = dr.select(closer, k, shape)
            is_tri &= ~closer
        valid = active & dr.isfinite(t)
        return self._interaction(ray, valid, t, shape, is_tri & valid, prim, b1, b2)

    def occluded(self, ray: Ray, active=True) -> Bool:
        """Whether anything lies along ``ray`` within (0, ray.maxt)."""
        active = Bool(active)
        blocked = Bool(False)
        if self.n_triangles > 0:
            blocked = self.bvh.occluded(ray.o, ray.d, ray.maxt, active)
        for k in self.analytic:
            blocked |= active & dr.isfinite(self._analytic_t(k, ray, ray.maxt))
        return blocked

    def _interaction(self, ray: Ray, valid: Bool, t: Float, shape: UInt32, is_tri: Bool,
                     prim: UInt32, b1: Float, b2: Float) -> SurfaceInteraction:
        t = dr.select(valid, t, dr.inf)
        p = ray(dr.select(valid, t, 0.0))
        n = Array3f(0.0, 0.0, 1.0)
        sh_n = Array3f(0.0, 0.0, 1.0)
        if self.n_triangles > 0:
            idx = dr.gather(Array3u, self.faces, prim, is_tri)
            p0 = _gather3(self.positions, idx.x, is_tri)
            p1 = _gather3(self.positions, idx.y, is_tri)
            p2 = _gather3(self.positions, idx.z, is_tri)
            b0 = 1.0 - b1 - b2
            p_tri = p0 * b0 + p1 * b1 + p2 * b2     # barycentric point: exact on the plane
            ng = dr.normalize(dr.cross(p1 - p0, p2 - p0))
            smooth = is_tri & (dr.gather(UInt32, self.has_normals, shape, is_tri) != 0)
            ns = dr.normalize(_gather3(self.normals, idx.x, smooth) * b0 +
                              _gather3(self.normals, idx.y, smooth) * b1 +
                              _gather3(self.normals, idx.z, smooth) * b2)
            p = dr.select(is_tri, p_tri, p)
            n = dr.select(is_tri, ng, n)
            sh_n = dr.select(is_tri, dr.select(smooth, ns, ng), sh_n)
        for k in self.analytic:
            here = valid & ~is_tri & (shape == k)
            if self.kind[k] == SPHERE:
                c, r = self._center(k), self._radius(k)
                nk = dr.normalize(p - c)
                pk = dr.fma(nk, r, c)               # re-projected onto the sphere
            else:
                nk = self._disk_normal(k)
                pk = p
            p = dr.select(here, pk, p)
            n = dr.select(here, nk, n)
            sh_n = dr.select(here, nk, sh_n)
        flip = dr.gather(Float, self.flip, shape, valid)
        n, sh_n = n * flip, sh_n * flip
        frame = Frame.from_normal(sh_n)
        return SurfaceInteraction(valid=valid, t=t, p=p, n=n, sh_frame=frame,
                                  wi=frame.to_local(-ray.d), shape=dr.select(valid, shape, 0))

    # ---------------------------------------------------------------------------------
    # Uniform area sampling (for area emitters)
    # ---------------------------------------------------------------------------------

    def _lower_bound(self, start: UInt32, count: UInt32, x: Float, active: Bool) -> UInt32:
        """First index j in [start, start + count) with tri_cdf[j] > x (the triangle that
        x selects), by a binary search unrolled to the longest mesh's depth."""
        first, n = UInt32(start), UInt32(count)
        for _ in range(max(self.max_tri_count, 1).bit_length()):
            step = n >> 1
            mid = first + step
            go_right = (n > 0) & (dr.gather(Float, self.tri_cdf, mid, active & (n > 0)) <= x)
            first = dr.select(go_right, mid + 1, first)
            n = dr.select(go_right, n - step - 1, step)
        return dr.minimum(first, start + dr.maximum(count, 1) - 1)

    def sample_position(self, shape: UInt32, u: Array2f, active=True):
        """A point uniformly distributed by area on ``shape`` (per lane).

        Returns (p, n, pdf_area) with n the (flipped) shading normal at p, which is the
        normal Mitsuba uses for the solid-angle conversion of area lights."""
        active = Bool(active)
        p = Array3f(0.0)
        n = Array3f(0.0, 0.0, 1.0)
        kinds = set(self.kind)
        if MESH in kinds and self.n_triangles > 0:
            is_mesh = active & (dr.gather(UInt32, self.tri_count, shape, active) > 0)
            start = dr.gather(UInt32, self.tri_offset, shape, is_mesh)
            count = dr.gather(UInt32, self.tri_count, shape, is_mesh)
            prim = self._lower_bound(start, count, u.x, is_mesh)
            off = prim - start
            lo = dr.gather(Float, self.tri_cdf, prim - 1, is_mesh & (off > 0))
            hi = dr.gather(Float, self.tri_cdf, prim, is_mesh)
            ux = dr.clip((u.x - dr.select(off > 0, lo, 0.0)) / (hi - dr.select(off > 0, lo, 0.0)),
                         0.0, float(np.nextafter(np.float32(1), np.float32(0))))
            b = square_to_uniform_triangle(Array2f(ux, u.y))
            idx = dr.gather(Array3u, self.faces, prim, is_mesh)
            p0 = _gather3(self.positions, idx.x, is_mesh)
            p1 = _gather3(self.positions, idx.y, is_mesh)
            p2 = _gather3(self.positions, idx.z, is_mesh)
            b0 = 1.0 - b.x - b.y
            pm = p0 * b0 + p1 * b.x + p2 * b.y
            ng = dr.normalize(dr.cross(p1 - p0, p2 - p0))
            smooth = is_mesh & (dr.gather(UInt32, self.has_normals, shape, is_mesh) != 0)
            ns = dr.normalize(_gather3(self.normals, idx.x, smooth) * b0 +
                              _gather3(self.normals, idx.y, smooth) * b.x +
                              _gather3(self.normals, idx.z, smooth) * b.y)
            p = dr.select(is_mesh, pm, p)
            n = dr.select(is_mesh, dr.select(smooth, ns, ng), n)
        for k in self.analytic:
            here = active & (shape == k)
            if self.kind[k] == SPHERE:
                nk = square_to_uniform_sphere(u)
                pk = dr.fma(nk, self._radius(k), self._center(k))
            else:
                q = square_to_uniform_disk_concentric(u)
                rows = self._disk_rows(k, inverse=False)
                pk = Array3f(*[r_[0] * q.x + r_[1] * q.y + r_[3] for r_ in rows])
                nk = self._disk_normal(k)
            p = dr.select(here, pk, p)
            n = dr.select(here, nk, n)
        n = n * dr.gather(Float, self.flip, shape, active)
        pdf = dr.gather(Float, self.inv_area, shape, active)
        return p, n, pdf

