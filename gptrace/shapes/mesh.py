"""Triangle meshes: the shape every mesh plugin builds, and the merged set of them that
the scene's rays traverse.

Mesh plugins (``obj``, ``ply``, ``serialized``, ``rectangle``, ``cube``) each read or
generate a :class:`~gptrace.readers.mesh.MeshData` in object space; :class:`Mesh` applies
Mitsuba's load-time semantics (``gptrace.readers.mesh.finalize``). All meshes of a scene
are merged into one world-space vertex/face buffer (:class:`MeshSet`), indexed by one BVH
or, for at most ``accel.MAX_TRIANGLES`` triangles, tested all at once with their data
compiled in.

Conventions (Mitsuba's ``src/render/mesh.cpp``):
- geometric normal ``normalize(cross(p1 - p0, p2 - p0))`` (winding order); shading
  normal the barycentric interpolation of vertex normals, or the geometric one;
- ``uv`` the interpolated vertex uvs, or the barycentrics ``(b1, b2)`` without them;
- ``dp_du``, ``dp_dv`` from the uv parametrisation of the triangle; without uvs, the
  edges ``p1 - p0`` and ``p2 - p0`` (the derivatives along the barycentric uv); with
  uvs of zero parametric area, Duff et al.'s tangents of the geometric normal;
- ``flip_normals`` negates both normals, at intersection and in position samples.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from gptrace.accel import BVH, MAX_TRIANGLES, UnrolledTriangles
from gptrace.backend import Array2f, Array3f, Array3u, Bool, Float, UInt32, device_array, dr
from gptrace.core.frame import coordinate_system
from gptrace.core.warp import square_to_uniform_triangle
from gptrace.readers.mesh import MeshData, finalize

from .shape import Shape


def triangle_areas(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    p, f = positions, faces
    return 0.5 * np.linalg.norm(np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]),
                                axis=1)


class Mesh(Shape):
    """A triangle mesh shape. Subclasses provide :meth:`read` (object-space data)."""

    is_mesh = True
    #: Mitsuba's default of ``flip_tex_coords`` for the format (None: no such property).
    FLIP_TEX_COORDS: bool | None = None

    def __init__(self, props):
        super().__init__(props)
        to_world = props.transform("to_world")
        self.face_normals = face_normals = props.bool("face_normals", False)
        flip_uv = False
        if self.FLIP_TEX_COORDS is not None:
            flip_uv = props.bool("flip_tex_coords", self.FLIP_TEX_COORDS)
        try:
            data = self.read(props)
        except (OSError, ValueError, EOFError) as e:
            raise props.error(str(e)) from None
        if data.face_count == 0:
            raise props.error("the mesh has no triangles")
        self.data = finalize(data, to_world, face_normals, self.flip_normals, flip_uv)

    def read(self, props) -> MeshData:
        raise NotImplementedError

    def bbox(self):
        return self.data.positions.min(0), self.data.positions.max(0)

    def triangle_areas(self) -> np.ndarray:
        return triangle_areas(self.data.positions, np.asarray(self.data.faces))

    def surface_area(self) -> float:
        return float(self.triangle_areas().sum())


def mesh_file(props) -> str:
    """The ``filename`` of a mesh plugin, which must exist."""
    fn = props.string("filename")
    if not Path(fn).is_file():
        raise props.error(f"mesh file '{fn}' not found")
    return fn


def _merged_attributes(meshes: list[Mesh], shape_ids: list[int], shape_count: int) -> dict:
    """Each mesh attribute any mesh has, merged like the vertices and faces: name ->
    (values: 3 floats per merged vertex or face, its first ``dim`` channels the
    attribute's and the rest 0; dims: UInt32 per scene shape, 0 where the shape has no
    such attribute)."""
    names = sorted(set().union(*(m.data.attributes for m in meshes)))
    out = {}
    for name in names:
        vertex = name.startswith("vertex_")
        dims = np.zeros(max(shape_count, 1), np.uint32)
        parts = []
        for mesh, k in zip(meshes, shape_ids):
            n = mesh.data.vertex_count if vertex else mesh.data.face_count
            part = np.zeros((n, 3), np.float32)
            a = mesh.data.attributes.get(name)
            if a is not None:
                dims[k] = a.shape[1]
                part[:, :min(a.shape[1], 3)] = a[:, :3]
            parts.append(part)
        out[name] = (device_array(Float, np.concatenate(parts)), device_array(UInt32, dims))
    return out


def _gather3(buf: Float, i: UInt32, active=True) -> Array3f:
    return dr.gather(Array3f, buf, i, active)


class MeshSet:
    """Every mesh of a scene in one world-space buffer, with its kernels.

    ``shape_ids[k]`` is the scene index of mesh ``k``; triangle ``prim`` of the merged
    buffer belongs to scene shape ``tri_shape[prim]``."""

    def __init__(self, meshes: list[Mesh], shape_ids: list[int], shape_count: int):
        pos, nrm, uvs, faces, tri_shape = [], [], [], [], []
        tri_offset = np.zeros(max(shape_count, 1), np.int64)
        tri_count = np.zeros(max(shape_count, 1), np.int64)
        has_normals = np.zeros(max(shape_count, 1), np.uint32)
        has_uvs = np.zeros(max(shape_count, 1), np.uint32)
        flip = np.ones(max(shape_count, 1))
        v_base = f_base = 0
        cdf = []
        for mesh, k in zip(meshes, shape_ids):
            d = mesh.data
            nv, nf = d.vertex_count, d.face_count
            pos.append(d.positions)
            nrm.append(d.normals if d.normals is not None else np.zeros((nv, 3)))
            uvs.append(d.uvs if d.uvs is not None else np.zeros((nv, 2)))
            has_normals[k] = d.normals is not None
            has_uvs[k] = d.uvs is not None
            flip[k] = mesh.flip
            faces.append(np.asarray(d.faces, np.int64) + v_base)
            tri_shape.append(np.full(nf, k, np.uint32))
            tri_offset[k], tri_count[k] = f_base, nf
            # Uniform area sampling picks a triangle by its area, then a uniform point
            # in it (pbrt-v4 §6.5.4).
            c = np.cumsum(mesh.triangle_areas())
            cdf.append(c / c[-1])
            v_base += nv
            f_base += nf
        P = np.concatenate(pos) if pos else np.zeros((0, 3))
        F = np.concatenate(faces) if faces else np.zeros((0, 3), np.int64)
        self.n_triangles = len(F)
        self.shape_ids = list(shape_ids)
        if self.n_triangles:
            self.accel = (UnrolledTriangles(P[F].astype(np.float32)) if len(F) <= MAX_TRIANGLES
                          else BVH.from_mesh(P, F))
        self.positions = device_array(Float, P if len(P) else np.zeros(3))
        self.normals = device_array(Float, np.concatenate(nrm) if nrm else np.zeros(3))
        self.uvs = device_array(Float, np.concatenate(uvs) if uvs else np.zeros(2))
        self.faces = device_array(UInt32, F if len(F) else np.zeros(3))
        self.tri_shape = device_array(UInt32, np.concatenate(tri_shape) if tri_shape else [0])
        self.has_normals = device_array(UInt32, has_normals)
        self.has_uvs = device_array(UInt32, has_uvs)
        self.flip = device_array(Float, flip)
        self.tri_cdf = device_array(Float, np.concatenate(cdf) if cdf else [1.0])
        self.tri_offset = device_array(UInt32, tri_offset)
        self.tri_count = device_array(UInt32, tri_count)
        self.max_tri_count = int(tri_count.max()) if len(tri_count) else 0
        self.attributes = _merged_attributes(meshes, shape_ids, shape_count)

    # --- intersection ----------------------------------------------------------------
    def intersect(self, ray, active):
        """(hit, t, prim, b1, b2, shape) of the closest triangle hit in (0, ray.maxt)."""
        hit, t, prim, b1, b2 = self.accel.intersect(ray.o, ray.d, ray.maxt, active)
        return hit, dr.select(hit, t, dr.inf), prim, b1, b2, \
            dr.gather(UInt32, self.tri_shape, prim, hit)

    def occluded(self, ray, active) -> Bool:
        return self.accel.occluded(ray.o, ray.d, ray.maxt, active)

    def _triangle(self, prim: UInt32, active):
        idx = dr.gather(Array3u, self.faces, prim, active)
        return idx, [_gather3(self.positions, i, active) for i in (idx.x, idx.y, idx.z)]

    def _interpolated_normal(self, shape, idx, b0, b1, b2, ng, active):
        smooth = active & (dr.gather(UInt32, self.has_normals, shape, active) != 0)
        ns = dr.normalize(_gather3(self.normals, idx.x, smooth) * b0 +
                          _gather3(self.normals, idx.y, smooth) * b1 +
                          _gather3(self.normals, idx.z, smooth) * b2)
        return dr.select(smooth, ns, ng)

    def surface(self, shape: UInt32, prim: UInt32, b1: Float, b2: Float, active) -> dict:
        """The interaction at barycentrics (b1, b2) of triangle ``prim``."""
        idx, (p0, p1, p2) = self._triangle(prim, active)
        b0 = 1.0 - b1 - b2
        dp0, dp1 = p1 - p0, p2 - p0
        ng = dr.normalize(dr.cross(dp0, dp1))
        sh_n = self._interpolated_normal(shape, idx, b0, b1, b2, ng, active)
        uv = Array2f(b1, b2)
        dp_du, dp_dv = dp0, dp1
        textured = active & (dr.gather(UInt32, self.has_uvs, shape, active) != 0)
        uv0, uv1, uv2 = [dr.gather(Array2f, self.uvs, i, textured) for i in (idx.x, idx.y, idx.z)]
        duv0, duv1 = uv1 - uv0, uv2 - uv0
        det = dr.fma(duv0.x, duv1.y, -duv0.y * duv1.x)
        inv_det = dr.rcp(det)
        param = textured & (det != 0)
        uv = dr.select(textured, uv0 * b0 + uv1 * b1 + uv2 * b2, uv)
        s, t = coordinate_system(ng)
        dp_du = dr.select(param, (dp0 * duv1.y - dp1 * duv0.y) * inv_det,
                          dr.select(textured, s, dp_du))
        dp_dv = dr.select(param, (dp1 * duv0.x - dp0 * duv1.x) * inv_det,
                          dr.select(textured, t, dp_dv))
        flip = dr.gather(Float, self.flip, shape, active)
        # The barycentric point lies exactly on the triangle's plane.
        return dict(p=p0 * b0 + p1 * b1 + p2 * b2, n=ng * flip, sh_n=sh_n * flip, uv=uv,
                    dp_du=dp_du, dp_dv=dp_dv)

    # --- sampling ----------------------------------------------------------------------
    def _lower_bound(self, start: UInt32, count: UInt32, x: Float, active) -> UInt32:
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

    def sample_position(self, shape: UInt32, u: Array2f, active):
        """(p, n, uv): p uniform by area on mesh ``shape`` (pdf 1 / area), n its
        (flipped) shading normal, the normal Mitsuba converts area densities with, and
        its uv as an intersection would report it."""
        start = dr.gather(UInt32, self.tri_offset, shape, active)
        count = dr.gather(UInt32, self.tri_count, shape, active)
        prim = self._lower_bound(start, count, u.x, active)
        first = prim == start
        lo = dr.select(first, 0.0, dr.gather(Float, self.tri_cdf, prim - 1, active & ~first))
        hi = dr.gather(Float, self.tri_cdf, prim, active)
        ux = dr.clip((u.x - lo) / (hi - lo), 0.0, float(np.nextafter(np.float32(1), np.float32(0))))
        b = square_to_uniform_triangle(Array2f(ux, u.y))
        idx, (p0, p1, p2) = self._triangle(prim, active)
        b0 = 1.0 - b.x - b.y
        ng = dr.normalize(dr.cross(p1 - p0, p2 - p0))
        n = self._interpolated_normal(shape, idx, b0, b.x, b.y, ng, active)
        textured = active & (dr.gather(UInt32, self.has_uvs, shape, active) != 0)
        uv0, uv1, uv2 = [dr.gather(Array2f, self.uvs, i, textured) for i in (idx.x, idx.y, idx.z)]
        uv = dr.select(textured, uv0 * b0 + uv1 * b.x + uv2 * b.y, b)
        return p0 * b0 + p1 * b.x + p2 * b.y, n * dr.gather(Float, self.flip, shape, active), uv
