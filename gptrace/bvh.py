"""Triangle BVH: binned-SAH build on the host (numpy), closest/any-hit traversal in Dr.Jit.

Build
    A binary BVH split by the surface area heuristic (SAH, MacDonald & Booth 1990),
    evaluated at the boundaries of up to ``n_bins`` equal-width bins over each node's
    centroid bounds on each axis (binned SAH, Wald 2007, "On fast construction of
    SAH-based bounding volume hierarchies"). The build is breadth-first: all nodes of
    one tree level are binned and split by the same numpy calls (nodes of at most
    ``_SMALL`` primitives are swept over every split position). Primitives stay sorted
    by centroid on each axis inside every node, so a bin is a contiguous run and a split
    is a stable partition. A node whose centroids all coincide is split at the median,
    and so is every node that could otherwise end deeper than ``_MAX_DEPTH`` levels;
    this bounds the traversal stack for any input. The binary tree is then collapsed
    into 4-wide nodes (a node's children are its binary grandchildren; a leaf child is
    kept as it is), which halves the number of dependent node fetches per ray.

Device layout (flat ``Float`` buffers on 64-byte boundaries, read by ``Array4f``
packet gathers)
    ``nodes``: 32 floats per 4-wide node, depth-first order, root at
    index 0, as eight rows of four (one column per child slot)::

        [lo.x[4], lo.y[4], lo.z[4], hi.x[4], hi.y[4], hi.z[4], ref[4], 0[4]]

    ``ref`` is a ``UInt32`` bit-cast into the float slot: an inner child's node index,
    or for a leaf ``0x80000000 | count << 27 | first`` (``count`` <= 15 triangles from
    ``first``). Unused slots hold NaN boxes, which the slab test never reports as hit
    (``dr.minimum``/``dr.maximum`` propagate NaN), and an empty leaf.
    ``tris``: 12 floats per triangle, in BVH order::

        [p0.xyz, n.x, e1.xyz, n.y, e2.xyz, n.z]   e1 = p1 - p0, e2 = p2 - p0, n = e1 x e2

    ``perm``: ``UInt32``, BVH triangle order -> input face index.

Queries
    Hits count for ``0 < t < tmax``. ``prim`` is the input face index, and the
    barycentrics ``(u, v)`` give the hit point ``(1 - u - v) * p0 + u * p1 + v * p2``.
    The triangle test is ``gptrace.triangle.intersect_triangle`` (Moller-Trumbore with
    the stored normal, edges widened by ``BARY_EPS`` so closed meshes do not leak).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Array4f, Bool, Float, UInt32, device_array, dr
from gptrace.triangle import intersect_triangle

#: Slack on the barycentric inside test (relative to the triangle): closes the
#: rounding gaps along shared edges of a mesh.
#: Traversal stack entries per ray; the build keeps the tree depth below this.
STACK_SIZE = 64
#: Tree depth bound (binary levels). Nodes that could not otherwise finish within it
#: are split at the median; 4-wide traversal then needs at most 3 * 42 / 2 = 63 stack
#: entries.
_MAX_DEPTH = 42
#: Nodes with at most this many primitives are swept exactly instead of binned.
_SMALL = 8
_LEAF_BIT = 0x80000000
_COUNT_SHIFT = 27
_FIRST_MASK = (1 << _COUNT_SHIFT) - 1
#: |d| below this is replaced by +-this in the slab test's reciprocal (no 0 * inf = NaN).
_DIR_EPS = 1e-20


def _half_area(box: np.ndarray) -> np.ndarray:
    """Half the surface area of ``[lo, -hi]`` boxes (..., 6)."""
    e = -(box[..., 3:] + box[..., :3])
    return e[..., 0] * e[..., 1] + e[..., 1] * e[..., 2] + e[..., 2] * e[..., 0]


def _sweep_small(box, order, start, count):
    """SAH over every split of nodes of at most ``_SMALL`` primitives.

    Returns (cost, n_left, node box) per node; ``box`` rows are ``[lo, -hi]``.
    """
    j = np.arange(_SMALL)
    idx = start[None, :] + np.minimum(j[:, None], count[None, :] - 1)
    # (_SMALL, nodes, 6), each node padded with repeats of its last primitive.
    pre = np.take(box, order[idx], axis=0).astype(np.float64)
    suf = pre.copy()
    for q in range(1, _SMALL):
        np.minimum(pre[q - 1], pre[q], out=pre[q])
        np.minimum(suf[_SMALL - q], suf[_SMALL - q - 1], out=suf[_SMALL - q - 1])
    n_l = j[:-1, None] + 1
    with np.errstate(invalid="ignore", over="ignore"):
        cost = _half_area(pre[:-1]) * n_l + _half_area(suf[1:]) * (count[None, :] - n_l)
    cost[n_l >= count[None, :]] = np.inf
    k = np.argmin(cost, axis=0)
    return cost[k, np.arange(len(k))], k + 1, pre[-1]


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
    box_t = np.ascontiguousarray(box.T, dtype=np.float64)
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

        # Nodes with more than _SMALL primitives are binned. The bins of all of
        # them form one flat array: node k owns nb[k] = min(n_bins, count) bins
        # from boff[k]. Segmented prefix minima come from one global scan after
        # offsetting node k by k * big, which keeps every node's values apart from
        # its neighbours'. Smaller nodes are swept over every split position.
        sm = np.flatnonzero(counts <= _SMALL)
        bg = np.flatnonzero(counts > _SMALL)
        cnt_g = counts[bg]
        start_g = np.zeros(len(bg), dtype=np.int64)
        np.cumsum(cnt_g[:-1], out=start_g[1:])
        m_g = int(cnt_g.sum())
        seg_g = np.repeat(np.arange(len(bg), dtype=np.int32), cnt_g)
        el_g = np.repeat(starts[bg] - start_g, cnt_g) + np.arange(m_g)  # level positions
        nb = np.minimum(cnt_g, n_bins)
        boff = np.zeros(len(bg), dtype=np.int64)
        np.cumsum(nb[:-1], out=boff[1:])
        n_tot = int(nb.sum())
        segb = np.repeat(np.arange(len(bg)), nb)
        off = segb * big
        cnt_b = cnt_g[segb]
        no_cut = np.zeros(n_tot, dtype=bool)
        no_cut[boff + nb - 1] = True  # no split after a node's last bin

        def sah_axis(a):
            ca_all = cen_t[a][ords[a]]
            ext = ca_all[starts + counts - 1] - ca_all[starts]
            seg_min = np.full(n_seg, np.inf)
            nl = counts // 2
            node_box = np.empty((n_seg, 6))
            if len(sm):
                seg_min[sm], nl[sm], node_box[sm] = _sweep_small(box, ords[a], starts[sm], counts[sm])
            if not len(bg):
                return seg_min, nl, ext, node_box
            o = ords[a][el_g]
            ca = ca_all[el_g]
            cmin = ca[start_g]
            scale = np.zeros(len(bg), dtype=np.float32)
            np.divide(nb * (1 - 1e-6), ext[bg], out=scale, where=ext[bg] > 0)
            b = ((ca - cmin[seg_g]) * scale[seg_g]).astype(np.int64)
            np.minimum(b, nb[seg_g] - 1, out=b)
            key = boff[seg_g] + b
            bcnt = np.bincount(key, minlength=n_tot)
            b_t = np.take(box_t, o, axis=1)
            bbox = np.full((6, n_tot), np.inf)
            for c in range(6):  # one 1-D scatter-min per coordinate: numpy's fast path
                np.minimum.at(bbox[c], key, b_t[c])
            # Split after bin p: left = the node's bins up to p, right = the rest.
            l_box = np.minimum.accumulate(bbox - off, axis=1) + off
            r_box = np.minimum.accumulate((bbox + off)[:, ::-1], axis=1)[:, ::-1] - off
            n_l = np.cumsum(bcnt) - start_g[segb]
            cost = np.full(n_tot, np.inf)
            with np.errstate(invalid="ignore", over="ignore"):
                cost[:-1] = (_half_area(l_box[:, :-1].T) * n_l[:-1]
                             + _half_area(r_box[:, 1:].T) * (cnt_b[:-1] - n_l[:-1]))
            cost[no_cut | (n_l == 0) | (n_l == cnt_b)] = np.inf
            g_min = np.minimum.reduceat(cost, boff)
            pick = np.flatnonzero((cost == g_min[segb]) & np.isfinite(cost))
            sb = segb[pick]
            pick = pick[np.concatenate(([True], sb[1:] != sb[:-1]))[:len(pick)]]
            nl_g = cnt_g // 2
            nl_g[segb[pick]] = n_l[pick]
            seg_min[bg], nl[bg], node_box[bg] = g_min, nl_g, l_box[:, boff + nb - 1].T
            return seg_min, nl, ext, node_box

        res = [sah_axis(a) for a in range(3)]
        node_box = res[0][3]
        costs = np.stack([r[0] for r in res])
        best_axis = np.argmin(costs, axis=0)
        cols = np.arange(n_seg)
        best_cost = costs[best_axis, cols]
        best_nl = np.stack([r[1] for r in res])[best_axis, cols]
        exts = [r[2] for r in res]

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

        def partition(a):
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
            return new

        ords = [partition(a) for a in range(3)]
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
    """Build over triangle boxes: ``(nodes (n_nodes, 32), perm (N,), binary tree depth)``.

    The binary tree is collapsed to 4-wide nodes: a node's children are its binary
    grandchildren (a leaf child stays as it is), so node depth halves.
    """
    n_prim = len(lo)
    built = build_bvh(lo, hi, **build_kw) if n_prim else None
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


def _safe_rcp(d: Array3f) -> Array3f:
    return Array3f([dr.rcp(dr.select(dr.abs(c) < _DIR_EPS, dr.copysign(_DIR_EPS, c), c)) for c in d])


def _slab(lo: Array3f, hi: Array3f, o: Array3f, inv_d: Array3f, t_max: Float):
    """(hit, t_near) of a box.

    With the clamped reciprocal every term is finite for a finite ray and box, so
    min/max see no NaN; an unused slot's NaN box propagates through them to a miss.
    """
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
    """The stored triangle ``idx`` against the ray: (hit, t, u, v)."""
    a = dr.gather(Array4f, tris, idx * 3, active)
    b = dr.gather(Array4f, tris, idx * 3 + 1, active)
    c = dr.gather(Array4f, tris, idx * 3 + 2, active)
    return intersect_triangle(Array3f(a.x, a.y, a.z), Array3f(b.x, b.y, b.z),
                              Array3f(c.x, c.y, c.z), Array3f(a.w, b.w, c.w), o, d, t_max,
                              active)


def _width(*args) -> int:
    return max(dr.width(a) for a in args)


def _sort2(ka, ra, kb, rb):
    """Compare-exchange of (key, ref) pairs: the smaller key first."""
    swap = kb < ka
    return (dr.select(swap, kb, ka), dr.select(swap, rb, ra),
            dr.select(swap, ka, kb), dr.select(swap, ra, rb))


def _next_leaf(j, end, pending, refs):
    """Where ``[j, end)`` is used up, move on to the lowest pending leaf slot."""
    nxt = (j >= end) & (pending != 0)
    s = dr.tzcnt(pending)
    ref = dr.select(s == 0, refs[0], dr.select(s == 1, refs[1], dr.select(s == 2, refs[2], refs[3])))
    first = ref & _FIRST_MASK
    j = dr.select(nxt, first, j)
    end = dr.select(nxt, first + ((ref >> _COUNT_SHIFT) & 0xF), end)
    pending = dr.select(nxt, pending & (pending - 1), pending)
    return j, end, pending


def _push(stack, stack_t, keys, refs, sp):
    """Push children 3, 2, 1 (the hit ones, farthest first); returns the new ``sp``.

    A plain function: inside the ``@dr.syntax`` conditional, the Python loop counter
    would count as conditional state and be rejected for changing value.
    """
    for slot in (3, 2, 1):
        push = keys[slot] < dr.inf
        stack.write(refs[slot], sp, push)
        stack_t.write(keys[slot], sp, push)
        sp = dr.select(push, sp + 1, sp)
    return sp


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
        pending = dr.zeros(UInt32, n)  # bit s: leaf child s was hit
        for slot in range(4):
            hit_s, tn_s = _slab(Array3f(lo_x[slot], lo_y[slot], lo_z[slot]),
                                Array3f(hi_x[slot], hi_y[slot], hi_z[slot]), o, inv_d, t_best)
            ref_s = dr.reinterpret_array(UInt32, refs_f[slot])
            leaf_s = (ref_s & _LEAF_BIT) != 0
            pending |= dr.select(hit_s & leaf_s, 1 << slot, 0)
            keys.append(dr.select(hit_s & ~leaf_s, tn_s, dr.inf))
            refs.append(ref_s)
        # Triangles of all hit leaf children in one loop, one triangle per lane and
        # step, so lanes hitting different leaves do not wait for each other.
        j = dr.zeros(UInt32, n)
        end = dr.zeros(UInt32, n)
        while ((j < end) | (pending != 0)) & ~(found & stop_on_hit):
            j, end, pending = _next_leaf(j, end, pending, refs)
            h, tt, uu, vv = _triangle(tris, j, o, d, t_best, j < end)
            t_best = dr.select(h, tt, t_best)
            u_best = dr.select(h, uu, u_best)
            v_best = dr.select(h, vv, v_best)
            tri = dr.select(h, j, tri)
            found |= h
            j += 1
        # Sorting network: keys ascending, misses (inf) last.
        keys[0], refs[0], keys[1], refs[1] = _sort2(keys[0], refs[0], keys[1], refs[1])
        keys[2], refs[2], keys[3], refs[3] = _sort2(keys[2], refs[2], keys[3], refs[3])
        keys[0], refs[0], keys[2], refs[2] = _sort2(keys[0], refs[0], keys[2], refs[2])
        keys[1], refs[1], keys[3], refs[3] = _sort2(keys[1], refs[1], keys[3], refs[3])
        keys[1], refs[1], keys[2], refs[2] = _sort2(keys[1], refs[1], keys[2], refs[2])
        # Pushes sit behind a branch: most visits descend into a single child.
        push_any = keys[1] < dr.inf
        if push_any:
            sp = _push(stack, stack_t, keys, refs, sp)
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
    """Triangle BVH; see the module docstring for layout and conventions.

    Build parameters: ``n_bins`` SAH bins per axis, ``max_leaf`` (<= 15) the largest
    leaf the SAH may choose, ``cost_trav``/``cost_isect`` the SAH's node-visit and
    triangle-test costs. Attributes: ``n_tris``, ``n_nodes`` (4-wide nodes),
    ``depth`` (of the binary tree), and the device buffers ``nodes``, ``tris``,
    ``perm``.
    """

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
            t64 = t.astype(np.float64)
            buf[:, :, 3] = np.cross(t64[:, 1] - t64[:, 0], t64[:, 2] - t64[:, 0])
        self.nodes = device_array(Float, nodes)
        self.tris = device_array(Float, buf)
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
        found, t, tri, u, v = _traverse(self.nodes, self.tris, o, d, tmax, active, False)
        prim = dr.gather(UInt32, self.perm, tri, found)
        return found, t, prim, u, v

    def occluded(self, o: Array3f, d: Array3f, tmax: Float, active: Bool = True) -> Bool:
        """Whether any triangle is hit with ``0 < t < tmax`` (stops at the first hit)."""
        return _traverse(self.nodes, self.tris, o, d, tmax, active, True)[0]
