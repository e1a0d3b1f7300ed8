"""Triangle BVH: binned-SAH build on the host (numpy), closest/any-hit traversal in Dr.Jit.

Build
    Binary BVH split by the surface area heuristic (SAH, MacDonald & Booth 1990) evaluated
    over ``n_bins`` equal-width bins of the centroid bounds on each axis (binned SAH,
    Wald 2007, "On fast construction of SAH-based bounding volume hierarchies").
    The build is breadth-first: every node of one tree level is binned and split in the
    same numpy calls. Primitives stay pre-sorted by centroid on each of the three axes
    inside every node, so bins are contiguous runs (bin bounds by ``reduceat``) and a
    split is a stable partition. Nodes whose centroids all coincide, and every node
    below depth ``_SAH_DEPTH``, are split at the median instead, which bounds the depth
    (and so the traversal stack) for any input.

Device layout (flat ``Float`` buffers, read with ``Array4f`` packet gathers)
    ``nodes``: 16 floats per inner node, depth-first order, root at index 0::

        [L.lo.xyz, ref(L), L.hi.xyz, 0, R.lo.xyz, ref(R), R.hi.xyz, 0]

    ``ref`` is a ``UInt32`` bit-cast into the float slot: an inner child's node
    index, or for a leaf ``0x80000000 | count << 27 | first`` (``count`` <= 15
    triangles starting at ``first``). The root is always an inner node; with fewer
    than two triangles its unused children are empty leaves.
    ``tris``: 12 floats per triangle, in BVH order: ``[p0, 0, p1 - p0, 0, p2 - p0, 0]``.
    ``perm``: ``UInt32``, BVH triangle order -> input face index.

Queries
    Hits count for ``0 < t < tmax``. Barycentrics ``(u, v)`` give the hit point
    ``(1 - u - v) * p0 + u * p1 + v * p2`` of the input face ``prim``. The triangle test
    is Moller-Trumbore (1997) with the inside test widened by ``BARY_EPS`` so that rays
    through a shared edge or vertex hit at least one of the triangles sharing it.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Array4f, Bool, Float, UInt32, dr

#: Slack on the barycentric inside test (relative to the triangle): closes the
#: rounding gaps along shared edges of a mesh.
BARY_EPS = 1e-6
#: Traversal stack entries per ray; the build keeps the tree depth below this.
STACK_SIZE = 64
#: Tree depth bound (binary levels). Nodes that could not otherwise finish within it
#: are split at the median; 4-wide traversal then needs at most 3 * 42 / 2 = 63 stack
#: entries.
_MAX_DEPTH = 42
_LEAF_BIT = 0x80000000
_COUNT_SHIFT = 27
_FIRST_MASK = (1 << _COUNT_SHIFT) - 1
#: |d| below this is replaced by +-this in the slab test's reciprocal (no 0 * inf = NaN).
_DIR_EPS = 1e-20


def _half_area(box: np.ndarray) -> np.ndarray:
    """Half the surface area of ``[lo, -hi]`` boxes (..., 6)."""
    e = -(box[..., 3:] + box[..., :3])
    return e[..., 0] * e[..., 1] + e[..., 1] * e[..., 2] + e[..., 2] * e[..., 0]


def build_bvh(
    lo: np.ndarray,
    hi: np.ndarray,
    n_bins: int = 32,
    max_leaf: int = 4,
    cost_trav: float = 1.0,
    cost_isect: float = 1.0,
):
    """Binned-SAH BVH over boxes ``lo``, ``hi`` of shape (N, 3), N >= 1.

    Returns ``(node_lo, node_hi, left, right, count, level_base, leaf_prims,
    leaf_offset)`` in breadth-first node order: ``left``/``right`` are child node
    ids (-1 for a leaf), ``count`` the primitives under each node, and leaf ``k``
    (node id order) owns ``leaf_prims[leaf_offset[k]:leaf_offset[k] + count]``.
    """
    assert 1 <= max_leaf <= 15
    lo = np.asarray(lo, dtype=np.float32)
    hi = np.asarray(hi, dtype=np.float32)
    n_prim = len(lo)
    # [lo, -hi]: one min-reduction serves both corners.
    box = np.ascontiguousarray(np.concatenate([lo, -hi], axis=1))
    cen = (lo + hi) * 0.5
    cen_t = [np.ascontiguousarray(cen[:, a]) for a in range(3)]
    ords = [np.argsort(cen_t[a], kind="stable").astype(np.int32) for a in range(3)]
    counts = np.array([n_prim], dtype=np.int64)
    go_left = np.zeros(n_prim, dtype=bool)
    big = 4.0 * float(np.max(np.abs(box))) + 1.0

    out_box, out_left, out_right, out_count = [], [], [], []
    leaf_nodes, leaf_chunks = [], []
    level_base = [0]
    depth = 0
    while len(counts):
        n_seg = len(counts)
        base = level_base[-1]
        starts = np.zeros(n_seg, dtype=np.int64)
        np.cumsum(counts[:-1], out=starts[1:])
        m = int(counts.sum())
        segid = np.repeat(np.arange(n_seg, dtype=np.int32), counts)

        best_cost = np.full(n_seg, np.inf)
        best_axis = np.zeros(n_seg, dtype=np.int64)
        best_nl = counts // 2
        # Bins of all nodes of the level in one flat array: node k owns
        # nb[k] = min(n_bins, count) bins from boff[k]. Segmented prefix minima
        # come from one global scan after offsetting node k by k * big, which
        # keeps every node's values apart from its neighbours'.
        nb = np.minimum(counts, n_bins)
        boff = np.zeros(n_seg, dtype=np.int64)
        np.cumsum(nb[:-1], out=boff[1:])
        n_tot = int(nb.sum())
        segb = np.repeat(np.arange(n_seg), nb)
        off = (segb * big)[:, None]
        cnt_b = counts[segb]
        no_cut = np.zeros(n_tot, dtype=bool)
        no_cut[boff + nb - 1] = True  # no split after a node's last bin
        exts = []
        for a in range(3):
            o = ords[a]
            ca = cen_t[a][o]
            cmin = ca[starts]
            ext = ca[starts + counts - 1] - cmin
            exts.append(ext)
            scale = np.zeros(n_seg, dtype=np.float32)
            np.divide(nb * (1 - 1e-6), ext, out=scale, where=ext > 0)
            b = ((ca - cmin[segid]) * scale[segid]).astype(np.int64)
            np.minimum(b, nb[segid] - 1, out=b)
            key = boff[segid] + b  # non-decreasing: bins are runs of the sorted order
            rs = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
            rk = key[rs]
            bcnt = np.zeros(n_tot, dtype=np.int64)
            bcnt[rk] = np.diff(np.append(rs, m))
            bbox = np.full((n_tot, 6), np.inf)
            bbox[rk] = np.minimum.reduceat(box[o], rs, axis=0)
            # Split after bin p: left = the node's bins up to p, right = the rest.
            l_box = np.minimum.accumulate(bbox - off, axis=0) + off
            r_box = np.minimum.accumulate((bbox + off)[::-1], axis=0)[::-1] - off
            if a == 0:
                node_box = l_box[boff + nb - 1]
            n_l = np.cumsum(bcnt) - starts[segb]
            cost = np.full(n_tot, np.inf)
            with np.errstate(invalid="ignore", over="ignore"):
                cost[:-1] = (_half_area(l_box[:-1]) * n_l[:-1]
                             + _half_area(r_box[1:]) * (cnt_b[:-1] - n_l[:-1]))
            cost[no_cut | (n_l == 0) | (n_l == cnt_b)] = np.inf
            seg_min = np.minimum.reduceat(cost, boff)
            better = seg_min < best_cost
            pick = np.flatnonzero(better[segb] & (cost == seg_min[segb]))
            sb = segb[pick]
            pick = pick[np.concatenate(([True], sb[1:] != sb[:-1]))[:len(pick)]]
            k = segb[pick]
            best_cost[k] = seg_min[k]
            best_axis[k] = a
            best_nl[k] = n_l[pick]

        # Median splits from here keep every leaf at depth <= _MAX_DEPTH.
        forced = depth + np.ceil(np.log2(counts)) >= _MAX_DEPTH
        if forced.any():
            best_cost[forced] = np.inf
            best_axis[forced] = np.argmax(np.stack(exts), axis=0)[forced]
            best_nl[forced] = counts[forced] // 2
        area = np.maximum(_half_area(node_box).astype(np.float64), 1e-30)
        split_cost = cost_trav + cost_isect * best_cost / area
        is_leaf = (counts <= 1) | ((counts <= max_leaf) & (cost_isect * counts <= split_cost))
        split = ~is_leaf
        n_split = int(split.sum())
        ids = base + np.arange(n_seg)
        next_base = base + n_seg
        child = np.full(n_seg, -1, dtype=np.int64)
        child[split] = next_base + 2 * np.arange(n_split)
        out_box.append(node_box)
        out_left.append(child)
        out_right.append(np.where(split, child + 1, -1))
        out_count.append(counts)

        leaf_el = is_leaf[segid]
        if leaf_el.any():
            leaf_nodes.append(ids[is_leaf])
            leaf_chunks.append(ords[0][leaf_el])
        if n_split == 0:
            break

        # Stable partition of each axis order: the left child is the first best_nl
        # primitives of the node in best_axis order.
        rank = np.arange(m, dtype=np.int64) - starts[segid]
        nl_el = best_nl[segid]
        for a in range(3):
            sel = best_axis[segid] == a
            go_left[ords[a][sel]] = rank[sel] < nl_el[sel]
        new_counts = np.where(split, counts, 0)
        new_starts = np.zeros(n_seg, dtype=np.int64)
        np.cumsum(new_counts[:-1], out=new_starts[1:])
        keep = ~leaf_el
        seg_k = segid[keep]
        rank_k = rank[keep]
        m_new = int(new_counts.sum())
        for a in range(3):
            o = ords[a][keep]
            g = go_left[o]
            cl = np.cumsum(g, dtype=np.int64)
            cl -= g  # exclusive prefix count of left primitives
            # Kept nodes are contiguous from new_starts, so this counts the left
            # primitives before each element inside its own node.
            start_k = new_starts[seg_k]
            lefts_before = cl - cl[start_k]
            pos = start_k + np.where(g, lefts_before, best_nl[seg_k] + rank_k - lefts_before)
            new = np.empty(m_new, dtype=np.int32)
            new[pos] = o
            ords[a] = new
        nl_s = best_nl[split]
        counts = np.stack([nl_s, counts[split] - nl_s], axis=1).reshape(-1)
        level_base.append(next_base)
        depth += 1

    leaf_nodes = np.concatenate(leaf_nodes)
    leaf_prims = np.concatenate(leaf_chunks)
    count = np.concatenate(out_count)
    order = np.argsort(leaf_nodes, kind="stable")
    leaf_cnt = count[leaf_nodes]
    leaf_off_emit = np.zeros(len(leaf_nodes), dtype=np.int64)
    np.cumsum(leaf_cnt[:-1], out=leaf_off_emit[1:])
    n_nodes = int(level_base[-1] + len(out_count[-1]))
    leaf_offset = np.full(n_nodes, -1, dtype=np.int64)
    leaf_offset[leaf_nodes[order]] = leaf_off_emit[order]
    node_box = np.concatenate(out_box).astype(np.float32)
    return (
        node_box[:, :3],
        -node_box[:, 3:],
        np.concatenate(out_left),
        np.concatenate(out_right),
        count,
        np.array(level_base + [n_nodes]),
        leaf_prims,
        leaf_offset,
    )


def _layout(lo: np.ndarray, hi: np.ndarray, **build_kw):
    """Build over triangle boxes; return ``(nodes (n_nodes, 32), perm (N,), depth)``.

    The binary tree is collapsed to 4-wide nodes: a node's children are its binary
    grandchildren (a leaf child stays as it is), so node depth halves.
    """
    n_prim = len(lo)
    if n_prim <= 1:
        node = np.full((8, 4), np.nan, dtype=np.float32)
        refs = np.full(4, _LEAF_BIT, dtype=np.uint32)  # empty leaves
        if n_prim:
            node[0:3, 0], node[3:6, 0] = lo[0], hi[0]
            refs[0] |= 1 << _COUNT_SHIFT
        node[6] = refs.view(np.float32)
        node[7] = 0.0
        return node.reshape(1, 32), np.zeros(n_prim, dtype=np.int64), 1

    node_lo, node_hi, left, right, count, level_base, leaf_prims, leaf_offset = build_bvh(lo, hi, **build_kw)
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
    return nodes.reshape(-1, 32), perm, len(levels)


def _aligned(a: np.ndarray) -> np.ndarray:
    """Flat float32 copy of ``a`` on a 64-byte boundary.

    Dr.Jit adopts host memory as it is, and packet gathers (aligned vector loads)
    silently fall back to one gather per component on an unaligned buffer.
    """
    a = np.ascontiguousarray(a, dtype=np.float32).reshape(-1)
    raw = np.empty(a.size + 16, dtype=np.float32)
    start = (-raw.ctypes.data % 64) // 4
    out = raw[start:start + a.size]
    out[:] = a
    return out


def _safe_rcp(d: Array3f) -> Array3f:
    return Array3f([dr.rcp(dr.select(dr.abs(c) < _DIR_EPS, dr.copysign(_DIR_EPS, c), c)) for c in d])


def _slab(lo: Array3f, hi: Array3f, o: Array3f, inv_d: Array3f, t_max: Float):
    """(hit, t_near) of a box; every term is finite for finite ``o``, so no NaN."""
    t0x = (lo.x - o.x) * inv_d.x
    t1x = (hi.x - o.x) * inv_d.x
    t0y = (lo.y - o.y) * inv_d.y
    t1y = (hi.y - o.y) * inv_d.y
    t0z = (lo.z - o.z) * inv_d.z
    t1z = (hi.z - o.z) * inv_d.z
    t_near = dr.maximum(dr.maximum(dr.minimum(t0x, t1x), dr.minimum(t0y, t1y)),
                        dr.maximum(dr.minimum(t0z, t1z), 0.0))
    t_far = dr.minimum(dr.minimum(dr.maximum(t0x, t1x), dr.maximum(t0y, t1y)),
                       dr.minimum(dr.maximum(t0z, t1z), t_max))
    # Widen the far end by a few ulps (Ize 2013) so rounding never culls a grazing hit.
    return t_near <= t_far * (1.0 + 4.0 * 2.0 ** -24), t_near


def _triangle(tris: Float, idx: UInt32, o: Array3f, d: Array3f, t_max: Float, active: Bool):
    """Moller-Trumbore: (hit, t, u, v) of BVH triangle ``idx``; NaN compares false."""
    p0 = dr.gather(Array4f, tris, idx * 3, active)
    e1 = dr.gather(Array4f, tris, idx * 3 + 1, active)
    e2 = dr.gather(Array4f, tris, idx * 3 + 2, active)
    p0, e1, e2 = Array3f(p0.x, p0.y, p0.z), Array3f(e1.x, e1.y, e1.z), Array3f(e2.x, e2.y, e2.z)
    pv = dr.cross(d, e2)
    det = dr.dot(e1, pv)
    inv_det = dr.rcp(det)
    s = o - p0
    u = dr.dot(s, pv) * inv_det
    q = dr.cross(s, e1)
    v = dr.dot(d, q) * inv_det
    t = dr.dot(e2, q) * inv_det
    hit = (active & (det != 0.0) & (u >= -BARY_EPS) & (v >= -BARY_EPS)
           & (u + v <= 1.0 + BARY_EPS) & (t > 0.0) & (t < t_max))
    return hit, t, u, v


def _width(*args) -> int:
    return max(dr.width(a) for a in args)


def _sort2(ka, ra, kb, rb):
    swap = kb < ka
    return (dr.select(swap, kb, ka), dr.select(swap, rb, ra),
            dr.select(swap, ka, kb), dr.select(swap, ra, rb))


@dr.syntax
def _traverse(nodes: Float, tris: Float, o: Array3f, d: Array3f, tmax: Float, active: Bool,
              any_hit: bool):
    """Near-first stack traversal; returns (found, t, BVH triangle index, u, v).

    Each iteration visits one 4-wide node: all four child boxes are tested, the
    triangles of leaf children that were hit are tested at once, and the inner
    children that were hit are sorted by entry distance: the nearest is visited
    next, the others are pushed (farthest first) with their entry distance. Pops
    skip entries that start beyond the closest hit found since they were pushed.
    """
    n = _width(o, d, tmax, active)
    inv_d = _safe_rcp(d)
    stop_on_hit = Bool(any_hit)
    # Every loop variable starts at the full width (a width-1 literal next to local
    # memory breaks kernel assembly).
    stack = dr.alloc_local(UInt32, STACK_SIZE)
    stack_t = dr.alloc_local(Float, STACK_SIZE)
    cur = dr.zeros(UInt32, n)
    sp = dr.zeros(UInt32, n)
    t_best = dr.zeros(Float, n) + tmax
    tri = dr.zeros(UInt32, n)
    u_best = dr.zeros(Float, n)
    v_best = dr.zeros(Float, n)
    found = dr.zeros(Bool, n)
    alive = (dr.zeros(Bool, n) | active) & (t_best > 0.0)
    while alive:
        k = cur * 8
        lo_x = dr.gather(Array4f, nodes, k)
        lo_y = dr.gather(Array4f, nodes, k + 1)
        lo_z = dr.gather(Array4f, nodes, k + 2)
        hi_x = dr.gather(Array4f, nodes, k + 3)
        hi_y = dr.gather(Array4f, nodes, k + 4)
        hi_z = dr.gather(Array4f, nodes, k + 5)
        refs_f = dr.gather(Array4f, nodes, k + 6)
        keys = []
        refs = []
        for slot in range(4):
            hit_s, tn_s = _slab(Array3f(lo_x[slot], lo_y[slot], lo_z[slot]),
                                Array3f(hi_x[slot], hi_y[slot], hi_z[slot]), o, inv_d, t_best)
            ref_s = dr.reinterpret_array(UInt32, refs_f[slot])
            leaf_s = (ref_s & _LEAF_BIT) != 0
            # Leaf children: test their triangles now.
            j = ref_s & _FIRST_MASK
            end = dr.select(hit_s & leaf_s, j + ((ref_s >> _COUNT_SHIFT) & 0xF), j)
            while (j < end) & ~(found & stop_on_hit):
                h, tt, uu, vv = _triangle(tris, j, o, d, t_best, True)
                t_best = dr.select(h, tt, t_best)
                u_best = dr.select(h, uu, u_best)
                v_best = dr.select(h, vv, v_best)
                tri = dr.select(h, j, tri)
                found |= h
                j += 1
            keys.append(dr.select(hit_s & ~leaf_s, tn_s, dr.inf))
            refs.append(ref_s)
        # Sorting network: keys ascending, misses (inf) last.
        keys[0], refs[0], keys[1], refs[1] = _sort2(keys[0], refs[0], keys[1], refs[1])
        keys[2], refs[2], keys[3], refs[3] = _sort2(keys[2], refs[2], keys[3], refs[3])
        keys[0], refs[0], keys[2], refs[2] = _sort2(keys[0], refs[0], keys[2], refs[2])
        keys[1], refs[1], keys[3], refs[3] = _sort2(keys[1], refs[1], keys[3], refs[3])
        keys[1], refs[1], keys[2], refs[2] = _sort2(keys[1], refs[1], keys[2], refs[2])
        for slot in (3, 2, 1):
            push = keys[slot] < dr.inf
            stack.write(refs[slot], sp, push)
            stack_t.write(keys[slot], sp, push)
            sp = dr.select(push, sp + 1, sp)
        alive &= ~(found & stop_on_hit)
        descend = keys[0] < dr.inf
        cur = dr.select(descend, refs[0], cur)
        pop = alive & ~descend
        while pop:
            empty = sp == 0
            alive &= ~empty
            pop &= ~empty
            sp = dr.select(pop, sp - 1, sp)
            cur = dr.select(pop, stack.read(sp, pop), cur)
            pop &= stack_t.read(sp, pop) > t_best
    return found, t_best, tri, u_best, v_best


class BVH:
    """Triangle BVH; see the module docstring for layout and conventions."""

    def __init__(self, vertices: np.ndarray, n_bins: int = 32, max_leaf: int = 4,
                 cost_trav: float = 1.0, cost_isect: float = 1.0):
        """``vertices``: (F, 3, 3), triangle ``i`` has corners ``vertices[i, 0..2]``."""
        tri = np.asarray(vertices, dtype=np.float32).reshape(-1, 3, 3)
        self.n_tris = len(tri)
        nodes, perm, self.depth = _layout(tri.min(axis=1), tri.max(axis=1), n_bins=n_bins,
                                          max_leaf=max_leaf, cost_trav=cost_trav,
                                          cost_isect=cost_isect)
        self.n_nodes = len(nodes)
        t = tri[perm]
        buf = np.zeros((max(len(t), 1), 3, 4), dtype=np.float32)
        if len(t):
            buf[:, 0, :3] = t[:, 0]
            buf[:, 1, :3] = t[:, 1] - t[:, 0]
            buf[:, 2, :3] = t[:, 2] - t[:, 0]
        self.nodes = Float(_aligned(nodes))
        self.tris = Float(_aligned(buf))
        self.perm = UInt32(np.append(perm, 0).astype(np.uint32))
        dr.make_opaque(self.nodes, self.tris, self.perm)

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
        found, t, tri, u, v = _traverse(self.nodes, self.tris, o, d, tmax, active, False)
        prim = dr.gather(UInt32, self.perm, tri, found)
        return found, t, prim, u, v

    def occluded(self, o: Array3f, d: Array3f, tmax: Float, active: Bool = True) -> Bool:
        """Whether any triangle is hit with ``0 < t < tmax`` (stops at the first hit)."""
        return _traverse(self.nodes, self.tris, o, d, tmax, active, True)[0]
