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

from ..backend import Array3f, Array4f, Bool, Float, UInt32, device_array, dr
from .bvh_build import build_bvh
from .bvh_layout import _COUNT_SHIFT, _FIRST_MASK, _LEAF_BIT, _layout

#: Traversal stack entries per ray (the build bounds the tree depth, ``bvh_build``).
STACK_SIZE = 64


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
        return _traverse(self.nodes, self.perm, o, d, t_max, Bool(active), test, False)

    def any_hit(self, o: Array3f, d: Array3f, t_max: Float, test, active=True) -> Bool:
        """Whether some primitive is hit (the traversal stops at the first)."""
        return _traverse(self.nodes, self.perm, o, d, t_max, Bool(active), test, True)[0]


def _reciprocal(d: Array3f) -> Array3f:
    """1 / d, with components of |d| < 1e-20 replaced by ±1e-20 first, so that the slab
    distances stay finite and never form 0 * inf."""
    return Array3f([dr.rcp(dr.select(dr.abs(c) < 1e-20, dr.copysign(1e-20, c), c))
                    for c in d])


def _box_entry(lo: Array3f, hi: Array3f, o: Array3f, inv_d: Array3f, t_max: Float):
    """(hit, entry distance) of the box [lo, hi] for distances in [0, t_max]. An unused
    slot (NaN box) is never hit."""
    a, b = (lo - o) * inv_d, (hi - o) * inv_d
    near3, far3 = dr.minimum(a, b), dr.maximum(a, b)
    near = dr.maximum(dr.maximum(near3.x, near3.y), dr.maximum(near3.z, 0.0))
    far = dr.minimum(dr.minimum(far3.x, far3.y), dr.minimum(far3.z, t_max))
    return ~dr.isnan(lo.x) & (near <= far * (1.0 + 2.0 ** -21)), near


def _ordered(x, y):
    """Two (entry distance, node) pairs, the nearer first."""
    swap = y[0] < x[0]
    return ((dr.select(swap, y[0], x[0]), dr.select(swap, y[1], x[1])),
            (dr.select(swap, x[0], y[0]), dr.select(swap, x[1], y[1])))


def _push_far(stack, stack_t, children, sp):
    """Push the hit children 3, 2, 1 of a sorted node (the farthest first); new ``sp``."""
    for key, ref in children[:0:-1]:
        hit = key < dr.inf
        stack.write(ref, sp, hit)
        stack_t.write(key, sp, hit)
        sp = dr.select(hit, sp + 1, sp)
    return sp


@dr.syntax
def _traverse(nodes: Float, perm: UInt32, o: Array3f, d: Array3f, t_max: Float,
              active: Bool, test, any_hit: bool):
    """Near-first stack traversal: ``(found, t, prim)``.

    A step visits one 4-wide node: its four child boxes are tested, the primitives of
    the leaf children that were hit are tested (one per lane and inner step), the inner
    children that were hit are sorted by entry distance, the nearest is visited next and
    the others are pushed. A pop skips nodes entered beyond the closest hit so far.
    """
    n = max(dr.width(o), dr.width(d), dr.width(t_max), dr.width(active))
    inv_d = _reciprocal(d)
    stop_at_hit = Bool(any_hit)
    stack = dr.alloc_local(UInt32, STACK_SIZE)
    stack_t = dr.alloc_local(Float, STACK_SIZE)
    # Full-width loop state (a width-1 literal beside local memory breaks the kernel).
    node = dr.zeros(UInt32, n)
    sp = dr.zeros(UInt32, n)
    t_best = dr.zeros(Float, n) + t_max
    prim = dr.zeros(UInt32, n)
    found = dr.zeros(Bool, n)
    alive = (dr.zeros(Bool, n) | active) & (t_best > 0.0)
    while alive:
        row = [dr.gather(Array4f, nodes, node * 8 + r) for r in range(7)]
        leaves = dr.zeros(UInt32, n)  # bit s: leaf child s was hit
        children = []
        for slot in range(4):
            hit, near = _box_entry(Array3f(row[0][slot], row[1][slot], row[2][slot]),
                                   Array3f(row[3][slot], row[4][slot], row[5][slot]), o, inv_d,
                                   t_best)
            ref = dr.reinterpret_array(UInt32, row[6][slot])
            leaf = (ref & _LEAF_BIT) != 0
            leaves |= dr.select(hit & leaf, UInt32(1 << slot), UInt32(0))
            children.append((dr.select(hit & ~leaf, near, dr.inf), ref))
        refs = [child[1] for child in children]
        j = dr.zeros(UInt32, n)
        end = dr.zeros(UInt32, n)
        while ((j < end) | (leaves != 0)) & ~(found & stop_at_hit):
            # Where the current leaf is used up, go on to the lowest hit leaf left.
            next_leaf = (j >= end) & (leaves != 0)
            lowest = dr.tzcnt(leaves)
            leaf_ref = dr.select(lowest == 0, refs[0], dr.select(
                lowest == 1, refs[1], dr.select(lowest == 2, refs[2], refs[3])))
            j = dr.select(next_leaf, leaf_ref & _FIRST_MASK, j)
            end = dr.select(next_leaf, j + ((leaf_ref >> _COUNT_SHIFT) & 0xF), end)
            leaves = dr.select(next_leaf, leaves & (leaves - 1), leaves)
            here = j < end
            k = dr.gather(UInt32, perm, j, here)
            t = test(k, t_best, here)
            closer = here & (t < t_best)
            t_best = dr.select(closer, t, t_best)
            prim = dr.select(closer, k, prim)
            found |= closer
            j += 1
        # Sorting network over the four children: nearest first, misses (inf) last.
        c0, c1, c2, c3 = children
        c0, c1 = _ordered(c0, c1)
        c2, c3 = _ordered(c2, c3)
        c0, c2 = _ordered(c0, c2)
        c1, c3 = _ordered(c1, c3)
        c1, c2 = _ordered(c1, c2)
        if c1[0] < dr.inf:
            sp = _push_far(stack, stack_t, (c0, c1, c2, c3), sp)
        alive &= ~(found & stop_at_hit)
        descend = c0[0] < dr.inf
        node = dr.select(descend, c0[1], node)
        pop = alive & ~descend
        while pop:
            empty = sp == 0
            alive &= ~empty
            pop &= ~empty
            sp = dr.select(pop, sp - 1, sp)
            node = dr.select(pop, stack.read(sp, pop), node)
            pop &= stack_t.read(sp, pop) > t_best
    return found, t_best, prim
