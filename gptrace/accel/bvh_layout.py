"""Device layout of a BVH: the binary tree collapsed to 4-wide nodes, in flat buffers.

The 4-wide tree takes a node's binary grandchildren as its children (a leaf child is
kept as it is), which halves the number of dependent node fetches per ray. The
buffers are flat ``Float`` arrays on 64-byte boundaries, read by ``Array4f`` packet
gathers:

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

_LEAF_BIT = 0x80000000
_COUNT_SHIFT = 27
_FIRST_MASK = (1 << _COUNT_SHIFT) - 1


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

    node_lo, node_hi, left, right, count, level_base, leaf_prims, leaf_offset = built
    n_nodes = len(left)
    inner = left >= 0
    levels = [(int(level_base[k]), int(level_base[k + 1])) for k in range(len(level_base) - 1)]
    size = np.zeros(n_nodes, dtype=np.int64)  # binary inner nodes in each subtree
    for b, e in reversed(levels):
        v = b + np.flatnonzero(inner[b:e])
        size[v] = 1 + size[left[v]] + size[right[v]]
    pre = np.zeros(n_nodes, dtype=np.int64)  # binary depth-first index
    toff = np.zeros(n_nodes, dtype=np.int64)  # first triangle in BVH order
    wide = np.zeros(n_nodes, dtype=bool)  # inner nodes that become 4-wide nodes
    wide[0] = True
    for b, e in levels:
        v = b + np.flatnonzero(inner[b:e])
        pre[left[v]] = pre[v] + 1
        pre[right[v]] = pre[v] + 1 + size[left[v]]
        toff[left[v]] = toff[v]
        toff[right[v]] = toff[v] + count[left[v]]
        wide[left[v]] = ~wide[v]
        wide[right[v]] = ~wide[v]
    wide &= inner
    # Depth-first order of the 4-wide tree = binary depth-first order restricted to it.
    by_pre = np.flatnonzero(inner)[np.argsort(pre[inner])]
    idx4 = np.full(n_nodes, -1, dtype=np.int64)
    idx4[by_pre[wide[by_pre]]] = np.arange(int(wide.sum()))

    v = np.flatnonzero(wide)
    slots = np.full((len(v), 4), -1, dtype=np.int64)
    for half, c in enumerate((left[v], right[v])):
        ci = inner[c]
        slots[:, 2 * half] = np.where(ci, left[np.maximum(c, 0)], c)
        slots[:, 2 * half + 1] = np.where(ci, right[np.maximum(c, 0)], -1)
    # Pack each node's used slots to the front (a leaf child leaves a gap).
    slots = np.take_along_axis(slots, np.argsort(slots < 0, axis=1, kind="stable"), axis=1)
    used = slots >= 0
    c = np.maximum(slots, 0)
    leaf_ref = _LEAF_BIT | (count[c] << _COUNT_SHIFT) | toff[c]
    refs = np.where(inner[c], idx4[c], leaf_ref)
    refs = np.where(used, refs, _LEAF_BIT).astype(np.uint32)
    nodes = np.zeros((len(v), 8, 4), dtype=np.float32)
    row = idx4[v]
    # Unused slots get NaN boxes: the slab test never reports a hit for them.
    nodes[row, 0:3] = np.where(used[:, None, :], node_lo[c].transpose(0, 2, 1), np.nan)
    nodes[row, 3:6] = np.where(used[:, None, :], node_hi[c].transpose(0, 2, 1), np.nan)
    nodes[row, 6] = refs.view(np.float32)
    leaves = np.flatnonzero(~inner)
    perm = np.empty(n_prim, dtype=np.int64)
    perm[np.arange(n_prim) + np.repeat(toff[leaves] - leaf_offset[leaves], count[leaves])] = leaf_prims
    return nodes.reshape(-1, 32), perm, len(levels) - 1


def _triangles(tri: np.ndarray) -> np.ndarray:
    """``tris`` rows (max(F, 1), 3, 4) of triangles (F, 3, 3) in BVH order."""
    buf = np.zeros((max(len(tri), 1), 3, 4), dtype=np.float32)
    if len(tri):
        buf[:, 0, :3] = tri[:, 0]
        buf[:, 1, :3] = tri[:, 1] - tri[:, 0]
        buf[:, 2, :3] = tri[:, 2] - tri[:, 0]
        t64 = tri.astype(np.float64)
        buf[:, :, 3] = np.cross(t64[:, 1] - t64[:, 0], t64[:, 2] - t64[:, 0])
    return buf
