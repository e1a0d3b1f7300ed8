"""Triangle BVH: built on the host (``bvh_build``), laid out in 4-wide nodes
(``bvh_layout``), traversed in Dr.Jit (``bvh_traversal``)."""
from __future__ import annotations

import numpy as np

from ..backend import Array3f, Bool, Float, UInt32, device_array, dr
from .bvh_build import build_bvh, sah_cost
from .bvh_layout import _layout, _triangles
from .bvh_traversal import traverse_triangles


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
        tri = np.asarray(vertices, dtype=np.float32).reshape(-1, 3, 3)
        self.n_tris = len(tri)
        lo, hi = tri.min(axis=1), tri.max(axis=1)
        built = None
        self.sah_cost = 0.0
        if len(tri):
            built = build_bvh(lo, hi, n_bins=n_bins, max_leaf=max_leaf, cost_trav=cost_trav,
                              cost_isect=cost_isect)
            self.sah_cost = sah_cost(built[0], built[1], built[2], built[4], cost_trav,
                                     cost_isect)
        nodes, perm, self.depth = _layout(lo, hi, built)
        self.n_nodes = len(nodes)
        self.nodes = device_array(Float, nodes)
        self.tris = device_array(Float, _triangles(tri[perm]))
        self.perm = device_array(UInt32, np.append(perm, 0))

    @classmethod
    def from_mesh(cls, positions: np.ndarray, faces: np.ndarray, **kw) -> "BVH":
        """BVH of an indexed mesh: ``positions`` (V, 3), ``faces`` (F, 3) vertex indices."""
        positions = np.asarray(positions, dtype=np.float32).reshape(-1, 3)
        faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
        return cls(positions[faces], **kw)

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
