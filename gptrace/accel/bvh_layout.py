"""Device layout of a BVH: the binary tree collapsed to 4-wide nodes, in flat buffers.

The 4-wide tree takes a node's binary grandchildren as its children (a leaf child is
kept as it is), which halves the number of dependent node fetches per ray. The
buffers are flat ``Float`` arrays on 64-byte boundaries, read by packet gathers (a
node as four 8-float rows, a triangle as three 4-float rows):

``nodes``: 32 floats per 4-wide node, depth-first order, root at index 0, as eight
rows of four (one column per child slot)::

    [lo.x[4], lo.y[4], lo.z[4], hi.x[4], hi.y[4], hi.z[4], ref[4], 0[4]]

``ref`` is a ``UInt32`` bit-cast into the float slot: an inner child's node index, or
for a leaf ``0x80000000 | count << 27 | first`` (``count`` <= 15 triangles from
``first``). Unused slots hold NaN boxes, which the slab test never reports as hit
(``dr.minimum``/``dr.maximum`` propagate NaN), and an empty leaf.

``tris``: 12 floats per triangle, in BVH order::

    [p0.xyz, n.x, e1.xyz, n.y, e2.xyz, n.z]   e1 = p1 - p0, e2 = p2 - p0, n = e1 x e2

``perm``: ``UInt32``, BVH triangle order -> input face index.
"""
from __future__ import annotations

import numpy as np

from .bvh_build import compiled, kernel

_LEAF_BIT = 0x80000000
_COUNT_SHIFT = 27
_FIRST_MASK = (1 << _COUNT_SHIFT) - 1


@kernel
def _collapse(left, right, count, first, box, max_stack):
    """4-wide nodes of a binary tree: (lo, hi, refs) with shapes (M, 3, 4) and (M, 4).

    A 4-wide node takes its binary node's grandchildren as children; a leaf child is
    kept as it is. Nodes are numbered in depth-first order; slots keep the binary
    left-to-right order, used slots first; unused slots have NaN boxes.
    """
    n_inner = 0
    for k in range(len(left)):
        if left[k] >= 0:
            n_inner += 1
    lo = np.full((n_inner, 3, 4), np.nan, np.float32)
    hi = np.full((n_inner, 3, 4), np.nan, np.float32)
    refs = np.full((n_inner, 4), _LEAF_BIT, np.uint32)
    # Stack of (binary node, 4-wide parent, slot) still to be made 4-wide nodes.
    st = np.empty((max_stack, 3), np.int64)
    st[0, 0], st[0, 1], st[0, 2] = 0, -1, 0
    sp = 1
    n4 = 0
    kids = np.empty(4, np.int64)
    while sp:
        sp -= 1
        b, parent, slot = st[sp, 0], st[sp, 1], st[sp, 2]
        w = n4
        n4 += 1
        if parent >= 0:
            refs[parent, slot] = w
        n_kids = 0
        for c in (left[b], right[b]):
            if left[c] >= 0:
                kids[n_kids], kids[n_kids + 1] = left[c], right[c]
                n_kids += 2
            else:
                kids[n_kids] = c
                n_kids += 1
        for q in range(n_kids):
            c = kids[q]
            for a in range(3):
                lo[w, a, q] = box[c, a]
                hi[w, a, q] = box[c, 3 + a]
            if left[c] < 0:
                refs[w, q] = _LEAF_BIT | (count[c] << _COUNT_SHIFT) | first[c]
        for q in range(n_kids - 1, -1, -1):  # the first inner child is made next
            if left[kids[q]] >= 0:
                st[sp, 0], st[sp, 1], st[sp, 2] = kids[q], w, q
                sp += 1
    return lo[:n4], hi[:n4], refs[:n4]


def _layout(lo: np.ndarray, hi: np.ndarray, built):
    """4-wide ``(nodes (n_nodes, 32), perm (N,), binary tree depth)`` of a build.

    ``built``: ``build_bvh(lo, hi)`` over the N triangle boxes ``lo``, ``hi``, or
    ``None`` for N = 0.
    """
    n_prim = len(lo)
    if built is None or built[2][0] < 0:
        # No inner node (0 triangles, or a single leaf): one node whose first slot
        # holds all triangles; the other slots stay empty.
        node = np.full((8, 4), np.nan, dtype=np.float32)
        refs = np.full(4, _LEAF_BIT, dtype=np.uint32)
        if n_prim:
            node[0:3, 0], node[3:6, 0] = lo.min(axis=0), hi.max(axis=0)
            refs[0] |= n_prim << _COUNT_SHIFT
        node[6] = refs.view(np.float32)
        node[7] = 0.0
        perm = built[6] if n_prim else np.zeros(0, dtype=np.int64)
        return node.reshape(1, 32), perm, 0

    node_lo, node_hi, left, right, count, first, prims, depth = built
    box = np.concatenate([node_lo, node_hi], axis=1)
    # Each 4-wide node pushes at most 3 children and spans 2 binary levels.
    w_lo, w_hi, refs = compiled(globals(), "_collapse")(
        left, right, count.astype(np.uint32), first.astype(np.uint32), box,
        3 * (depth // 2 + 1) + 1)
    nodes = np.zeros((len(refs), 8, 4), dtype=np.float32)
    nodes[:, 0:3] = w_lo
    nodes[:, 3:6] = w_hi
    nodes[:, 6] = refs.view(np.float32)
    return nodes.reshape(-1, 32), prims, depth


@kernel
def _triangle_rows(tri, buf):
    """Fill ``buf`` (F, 3, 4) from triangles (F, 3, 3): see ``tris`` above."""
    for i in range(tri.shape[0]):
        for c in range(3):
            buf[i, 0, c] = tri[i, 0, c]
            buf[i, 1, c] = tri[i, 1, c] - tri[i, 0, c]
            buf[i, 2, c] = tri[i, 2, c] - tri[i, 0, c]
        # The normal from float64 edges (exact differences of float32 corners).
        ax = np.float64(tri[i, 1, 0]) - tri[i, 0, 0]
        ay = np.float64(tri[i, 1, 1]) - tri[i, 0, 1]
        az = np.float64(tri[i, 1, 2]) - tri[i, 0, 2]
        bx = np.float64(tri[i, 2, 0]) - tri[i, 0, 0]
        by = np.float64(tri[i, 2, 1]) - tri[i, 0, 1]
        bz = np.float64(tri[i, 2, 2]) - tri[i, 0, 2]
        buf[i, 0, 3] = ay * bz - az * by
        buf[i, 1, 3] = az * bx - ax * bz
        buf[i, 2, 3] = ax * by - ay * bx


def _triangles(tri: np.ndarray) -> np.ndarray:
    """``tris`` rows (max(F, 1), 3, 4) of triangles (F, 3, 3) in BVH order."""
    buf = np.zeros((max(len(tri), 1), 3, 4), dtype=np.float32)
    if len(tri):
        compiled(globals(), "_triangle_rows")(np.ascontiguousarray(tri, dtype=np.float32), buf)
    return buf
