"""A BVH over arbitrary primitive boxes, traversed in Dr.Jit with the caller's
primitive test: the acceleration of analytic shapes (spheres, disks).

Built by :func:`~gptrace.accel.bvh_build.build_bvh` (binned SAH) and laid out in the
4-wide nodes of :mod:`~gptrace.accel.bvh_layout`; a leaf's ``first``/``count`` index
``perm``, which maps BVH order to the caller's primitive index. The primitive test is
``test(prim, t_max, active) -> t``: the distance of the primitive's nearest hit in
``(0, t_max)``, ``inf`` for none. Hits count for ``0 < t < t_max``.

Boxes are rounded outwards to float32, and the slab test's far end is widened by a few
ulps (Ize, "Robust BVH Ray Traversal", JCGT 2013), so no hit inside a box is culled.
"""
from __future__ import annotations

import numpy as np

from ..backend import Array3f, Bool, Float, UInt32, device_array, dr
from .bvh_build import build_bvh
from .bvh_layout import _layout
from .bvh_traversal import traverse


class BoxBVH:
    """Closest-hit and any-hit queries over N >= 1 primitive boxes ``lo``, ``hi`` (N, 3).

    ``max_leaf``: the largest leaf the SAH may choose (<= 15); ``cost_isect``: the cost
    of one primitive test relative to a node visit.
    """

    def __init__(self, lo: np.ndarray, hi: np.ndarray, max_leaf: int = 2,
                 cost_isect: float = 2.0):
        lo = np.nextafter(np.asarray(lo, np.float32), np.float32(-np.inf))
        hi = np.nextafter(np.asarray(hi, np.float32), np.float32(np.inf))
        self.n_prims = len(lo)
        built = build_bvh(lo, hi, max_leaf=max_leaf, cost_isect=cost_isect)
        nodes, perm, self.depth = _layout(lo, hi, built)
        self.n_nodes = len(nodes)
        self.nodes = device_array(Float, nodes)
        self.perm = device_array(UInt32, np.append(perm, 0))

    def closest(self, o: Array3f, d: Array3f, t_max: Float, test, active=True):
        """``(found, t, prim)`` of the nearest primitive hit; ``t = t_max`` where none."""
        found, t, (prim,) = self._traverse(o, d, t_max, test, active, False)
        return found, t, prim

    def any_hit(self, o: Array3f, d: Array3f, t_max: Float, test, active=True) -> Bool:
        """Whether some primitive is hit (the traversal stops at the first)."""
        return self._traverse(o, d, t_max, test, active, True)[0]

    def _traverse(self, o, d, t_max, test, active, any_hit: bool):
        perm = self.perm

        def leaf_test(j, t_best, here):
            prim = dr.gather(UInt32, perm, j, here)
            t = test(prim, t_best, here)
            return here & (t < t_best), t, (prim,)

        return traverse(self.nodes, o, d, t_max, Bool(active), any_hit, leaf_test,
                        (UInt32(0),))
