"""Triangle BVH: built on the host (``bvh_build``), laid out in 4-wide nodes
(``bvh_layout``), traversed in Dr.Jit (``bvh_traversal``)."""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ..backend import Array3f, Bool, Float, UInt32, device_array, dr
from . import bvh_cache
from .bvh_build import build_boxes, compiled, kernel, tree_sah_cost
from .bvh_layout import _layout, _triangles
from .bvh_traversal import traverse_triangles


@kernel
def _soup_boxes(tri, rec):
    """``rec[i]`` = ``[lo, hi]`` of triangle ``tri[i]`` (F, 3, 3); NaN where a corner is."""
    for i in range(tri.shape[0]):
        for c in range(3):
            a, b, d = tri[i, 0, c], tri[i, 1, c], tri[i, 2, c]
            nan = not (a == a and b == b and d == d)
            rec[i, c] = np.nan if nan else min(a, b, d)
            rec[i, 3 + c] = np.nan if nan else max(a, b, d)


@kernel
def _mesh_boxes(pos, faces, rec):
    """``_soup_boxes`` of the triangles ``pos[faces]`` without gathering them."""
    for i in range(faces.shape[0]):
        i0, i1, i2 = faces[i, 0], faces[i, 1], faces[i, 2]
        for c in range(3):
            a, b, d = pos[i0, c], pos[i1, c], pos[i2, c]
            nan = not (a == a and b == b and d == d)
            rec[i, c] = np.nan if nan else min(a, b, d)
            rec[i, 3 + c] = np.nan if nan else max(a, b, d)


@kernel
def _mesh_corners(pos, faces, perm, out):
    """``out[k]`` = ``pos[faces[perm[k]]]``: the triangles in BVH order."""
    for k in range(perm.shape[0]):
        f = perm[k]
        for j in range(3):
            v = faces[f, j]
            for c in range(3):
                out[k, j, c] = pos[v, c]


class BVH:
    """Triangle BVH with closest-hit (``intersect``) and any-hit (``occluded``) queries.

    Hits count for ``0 < t < tmax``. ``prim`` is the input face index, and the
    barycentrics ``(u, v)`` give the hit point ``(1 - u - v) * p0 + u * p1 + v * p2``.

    Build parameters: ``n_bins`` SAH bins per axis, ``max_leaf`` (<= 15) the largest
    leaf the SAH may choose, ``cost_trav``/``cost_isect`` the SAH's node-visit and
    triangle-test costs. Attributes: ``n_tris``, ``n_nodes`` (4-wide nodes),
    ``depth`` (of the binary tree), ``sah_cost`` (of the binary tree, with the build's
    costs; 0 without triangles), and the device buffers ``nodes``, ``tris``, ``perm``
    (see ``bvh_layout``).
    """

    def __init__(self, vertices: np.ndarray, n_bins: int = 32, max_leaf: int = 4,
                 cost_trav: float = 1.0, cost_isect: float = 1.0):
        """``vertices``: (F, 3, 3), triangle ``i`` has corners ``vertices[i, 0..2]``."""
        tri = np.ascontiguousarray(vertices, dtype=np.float32).reshape(-1, 3, 3)
        rec = np.empty((len(tri), 6), np.float32)
        if len(tri):
            compiled(globals(), "_soup_boxes")(tri, rec)
        self._upload(self._build(rec, lambda perm: tri[perm], n_bins, max_leaf, cost_trav,
                                 cost_isect))

    @classmethod
    def from_mesh(cls, positions: np.ndarray, faces: np.ndarray, **kw) -> "BVH":
        """BVH of an indexed mesh: ``positions`` (V, 3), ``faces`` (F, 3) vertex indices
        in ``[0, V)``. The same BVH as of ``positions[faces]``, without that copy; read
        from the BVH cache (``bvh_cache``) where it holds this mesh's."""
        pos = np.ascontiguousarray(positions, dtype=np.float32).reshape(-1, 3)
        faces = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
        if faces.size and (faces.min() < 0 or faces.max() >= len(pos)):
            raise IndexError(f"face vertex index outside [0, {len(pos)})")
        bvh = cls.__new__(cls)
        name = bvh_cache.key((pos, faces), kw) if bvh_cache.enabled() else None
        entry = bvh_cache.load(name) if name else None
        if entry is None:
            entry = bvh._build_mesh(pos, faces, **kw)
            if name:
                bvh_cache.store(name, entry)
        bvh._upload(entry)
        return bvh

    def _build_mesh(self, pos, faces, **kw) -> dict:
        rec = np.empty((len(faces), 6), np.float32)
        if len(faces):
            compiled(globals(), "_mesh_boxes")(pos, faces, rec)

        def corners(perm):
            out = np.empty((len(perm), 3, 3), np.float32)
            compiled(globals(), "_mesh_corners")(pos, faces, perm, out)
            return out

        return self._build(rec, corners, **kw)

    def _build(self, rec, corners, n_bins=32, max_leaf=4, cost_trav=1.0,
               cost_isect=1.0) -> dict:
        """Build over the triangle boxes ``rec`` (F, 6); ``corners(perm)``: the
        (F, 3, 3) triangles of the faces ``perm``. Returns the host arrays and scalars
        of ``bvh_cache.ARRAYS`` and ``SCALARS``."""
        built, sah = None, [0.0]
        if len(rec):
            box, left, right, count, first, prims, depth = build_boxes(
                rec, n_bins, max_leaf, cost_trav, cost_isect)
            built = (box[:, :3], box[:, 3:], left, right, count, first, prims, depth)
        perm = built[6] if built else np.zeros(0, np.int32)

        def rows():  # the triangle rows and the SAH cost, on a thread beside the layout
            if built:
                sah[0] = tree_sah_cost(box, left, count, cost_trav, cost_isect)
            return _triangles(corners(perm) if len(perm) else np.zeros((0, 3, 3), np.float32))

        with ThreadPoolExecutor(1) as pool:
            tris = pool.submit(rows)
            # rec is in BVH order now; _layout reads only its overall bounds.
            nodes, _, depth = _layout(rec[:, :3], rec[:, 3:], built)
            tris = tris.result()
        return {"nodes": nodes, "tris": tris, "perm": np.asarray(perm, np.uint32),
                "depth": int(depth), "sah_cost": float(sah[0])}

    def _upload(self, entry: dict) -> None:
        """Take a build's host arrays (``_build``) as the device buffers."""
        self.n_tris = len(entry["perm"])
        self.n_nodes = len(entry["nodes"])
        self.depth, self.sah_cost = int(entry["depth"]), float(entry["sah_cost"])
        self.nodes = device_array(Float, entry["nodes"])
        self.tris = device_array(Float, entry["tris"])
        self.perm = device_array(UInt32, np.append(entry["perm"], 0))

    def intersect(self, o: Array3f, d: Array3f, tmax: Float, active: Bool = True):
        """Closest hit with ``0 < t < tmax``: ``(hit, t, prim, u, v)``, ``prim`` the input face.

        Misses return ``t = tmax``; ``prim``, ``u``, ``v`` are 0 there.
        """
        found, t, tri, u, v = traverse_triangles(self.nodes, self.tris, o, d, tmax, active, False)
        prim = dr.gather(UInt32, self.perm, tri, found)
        return found, t, prim, u, v

    def occluded(self, o: Array3f, d: Array3f, tmax: Float, active: Bool = True) -> Bool:
        """Whether any triangle is hit with ``0 < t < tmax`` (stops at the first hit)."""
        return traverse_triangles(self.nodes, self.tris, o, d, tmax, active, True)[0]
