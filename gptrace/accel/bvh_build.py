"""Binary BVH build over primitive boxes on the host (numpy): binned SAH.

The binary BVH is split by the surface area heuristic (SAH, MacDonald & Booth 1990),
evaluated at the boundaries of up to ``n_bins`` equal-width bins over each node's
centroid bounds on each axis (binned SAH, Wald 2007, "On fast construction of
SAH-based bounding volume hierarchies"). The build is breadth-first: all nodes of
one tree level are binned and split by the same numpy calls (nodes of at most
``_SMALL`` primitives are swept over every split position). Primitives stay sorted
by centroid on each axis inside every node, so a bin is a contiguous run and a split
is a stable partition. A node whose centroids all coincide is split at the median,
and so is every node that could otherwise end deeper than ``_MAX_DEPTH`` levels;
this bounds the traversal stack for any input.
"""
from __future__ import annotations

import numpy as np

#: Tree depth bound (binary levels). Nodes that could not otherwise finish within it
#: are split at the median; 4-wide traversal then needs at most 3 * 42 / 2 = 63 stack
#: entries (``bvh_traversal.STACK_SIZE``).
_MAX_DEPTH = 42
#: Nodes with at most this many primitives are swept exactly instead of binned.
_SMALL = 8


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


def sah_cost(node_lo, node_hi, left, count, cost_trav: float = 1.0,
             cost_isect: float = 1.0) -> float:
    """SAH cost of a binary tree given as ``build_bvh``'s arrays (root at index 0).

    The cost the build minimises one split at a time: ``cost_trav`` per inner node
    and ``cost_isect`` per primitive of a leaf, each weighted by its box's area over
    the root's (the chance that a ray through the root box meets it, MacDonald &
    Booth 1990).
    """
    box = np.concatenate([node_lo, -np.asarray(node_hi)], axis=1).astype(np.float64)
    area = _half_area(box) / max(float(_half_area(box[0])), 1e-30)
    inner = np.asarray(left) >= 0
    return float(cost_trav * area[inner].sum() + cost_isect * (area * count)[~inner].sum())
