"""``ellipsoidsmesh``: the ellipsoids of :mod:`~gptrace.shapes.ellipsoids` (the same
parameters, data, PLY layout and attributes), each tessellated as a shell of triangles.

Conventions (Mitsuba's ``src/shapes/ellipsoidsmesh.cpp``, and its ``Mesh``):
- ``shell`` (default ``ico_sphere``, also ``default``, ``box`` or ``uv_sphere``) is a
  template around the unit sphere (:mod:`~gptrace.shapes.ellipsoid_shells`), placed per
  ellipsoid by ``c + R diag(extent s) v`` and stored in float32; a nested mesh as
  ``shell`` gives its world-space float32 vertices and faces, divided by the smallest
  norm of a vertex or a face centre so that the shell encloses the unit sphere
  (:func:`enclosing_template`);
- triangles are culled from behind (Mitsuba's filter drops hits with
  ``dot(d, cross(p1 - p0, p2 - p0)) > 0``): a ray meets a shell only from outside, so
  one that starts inside passes its own shell;
- a hit is a mesh hit without vertex normals or uvs: the point is interpolated from the
  vertices, the normal is the triangle's ``normalize(cross(p1 - p0, p2 - p0))``, shading
  and geometric alike (both negated by ``flip_normals``, which the culling ignores),
  ``uv`` the barycentrics ``(b1, b2)``, ``dp_du = p1 - p0``, ``dp_dv = p2 - p0``;
- ``face_normals`` is read and changes nothing (there are no vertex normals).

Refused as well as what ``ellipsoids`` refuses: a ``shell`` name Mitsuba does not know,
and a nested ``shell`` that is not a mesh in Mitsuba (``sphere``, ``disk``, ``rectangle``:
Mitsuba's cast to its ``Mesh`` fails there). As on ``ellipsoids``, no emitter or sensor
(Mitsuba skips its mesh's initialisation, which builds the sampling distribution).
"""
from __future__ import annotations

import numpy as np

from gptrace.accel.box_bvh import BoxBVH
from gptrace.accel.triangle import intersect_triangle
from gptrace.backend import Array2f, Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.registry import register

from .ellipsoid_shells import SHELLS
from .ellipsoids import Ellipsoids

#: Nested shapes that are meshes in Mitsuba 3.9.1 (its ``rectangle`` is analytic).
MESH_SHELLS = ("obj", "ply", "serialized", "cube")


def enclosing_template(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """float32 ``positions`` divided by the smallest norm of a vertex of ``faces`` or of
    a face centre, so that every vertex and face centre lies on or outside the unit
    sphere (Mitsuba's ``EllipsoidsMesh`` constructor, in its float32 arithmetic)."""
    v = np.asarray(positions, np.float32)
    corners = v[np.asarray(faces)]                                   # (F, 3, xyz)
    centres = (corners[:, 0] + corners[:, 1] + corners[:, 2]) / np.float32(3)
    norms = np.sqrt(np.concatenate([(corners * corners).sum(-1).reshape(-1),
                                    (centres * centres).sum(-1)]))
    return v / norms.min()


@register("shape", "ellipsoidsmesh")
class EllipsoidsMesh(Ellipsoids):
    """``count`` shells of the template's ``faces``: ``count * len(faces)`` triangles,
    ellipsoid ``i``'s face ``j`` at index ``i * len(faces) + j`` (Mitsuba's order), each
    stored as its three float32 vertices and indexed by a BVH over the triangles."""

    READS_FLIP_NORMALS = True   # Mitsuba's Mesh reads it
    NESTED_PARAMETERS = ("shell",)

    def __init__(self, props):
        shell = props.raw("shell", "default")
        if isinstance(shell, dict):
            self.template, self.faces = self._nested_shell(props, shell)
        elif shell in SHELLS:
            self.template, self.faces = SHELLS[shell]
        else:
            raise props.error(f"shell type '{shell}' is not supported; should be one of "
                              f"{', '.join(sorted(SHELLS))} or a nested mesh")
        props.bool("face_normals", False)
        super().__init__(props)

    @staticmethod
    def _nested_shell(props, d: dict):
        """(template, faces) of the nested mesh ``d``."""
        d = props.ctx.resolve(d)
        if d.get("type") not in MESH_SHELLS:
            raise props.error(f"a nested 'shell' must be a mesh ({', '.join(MESH_SHELLS)}); "
                              f"got '{d.get('type')}'")
        mesh = props.ctx.build(d, "shape", "shell")
        faces = np.asarray(mesh.data.faces, np.int64)
        return enclosing_template(mesh.data.positions, faces), faces

    def build(self, props, centers, rot, semi) -> None:
        """The shells' vertices ``c + R diag(semi) v`` for the template's ``v``, their
        triangles and the triangles' BVH."""
        placed = (np.einsum("nij,nvj->nvi", rot, semi[:, None, :] * self.template[None])
                  + centers[:, None, :]).astype(np.float32)
        triangles = placed[:, self.faces].reshape(-1, 3, 3)   # (N F, corner, xyz)
        self.lo = triangles.min(1).astype(np.float64)
        self.hi = triangles.max(1).astype(np.float64)
        self.table = device_array(Float, triangles.reshape(-1))
        self.bvh = BoxBVH(self.lo, self.hi)

    # --- kernels -----------------------------------------------------------------------
    def _triangle(self, k: UInt32, active):
        """(p0, p1 - p0, p2 - p0, cross of those) of triangle ``k``."""
        p0, p1, p2 = (dr.gather(Array3f, self.table, k * 3 + i, active) for i in range(3))
        e1, e2 = p1 - p0, p2 - p0
        return p0, e1, e2, dr.cross(e1, e2)

    def _hit_t(self, ray, k: UInt32, t_max: Float, active) -> Float:
        """Triangle ``k``'s hit in (0, t_max) if the ray meets it from its front, else
        inf."""
        p0, e1, e2, n = self._triangle(k, active)
        front = Bool(active) & (dr.dot(ray.d, n) <= 0)
        hit, t, _, _ = intersect_triangle(p0, e1, e2, n, ray.o, ray.d, t_max, front)
        return dr.select(hit, t, dr.inf)

    def surface(self, ray, t: Float, active) -> dict:
        p0, e1, e2, n = self._triangle(self.hit_prim(ray, t, active), active)
        _, _, b1, b2 = intersect_triangle(p0, e1, e2, n, ray.o, ray.d, dr.inf, active)
        n = dr.normalize(n) * self.flip
        return dict(p=p0 + e1 * b1 + e2 * b2, n=n, sh_n=n, uv=Array2f(b1, b2),
                    dp_du=e1, dp_dv=e2)
