"""Binary BVH build over primitive boxes on the host: binned SAH, compiled with numba.

The binary BVH is split by the surface area heuristic (SAH, MacDonald & Booth 1990),
evaluated at the boundaries of up to ``n_bins`` equal-width bins over each node's
centroid bounds on each axis (binned SAH, Wald 2007, "On fast construction of
SAH-based bounding volume hierarchies"); nodes of at most ``_SMALL`` primitives are
swept over every split position instead. The build is top-down, as in Wald's paper:
one pass bins a node's primitives on all three axes, a second partitions them in place
and gathers both children's boxes and centroid boxes. A node whose centroids all
coincide is split at the median, and so is every node that could otherwise end deeper
than ``_MAX_DEPTH`` levels; this bounds the traversal stack for any input.

From ``_PARALLEL_MIN`` primitives on, the top of the tree is built on one thread until
every open node holds at most 1 / (4 * threads) of the primitives; those subtrees are
then built on ``threads`` threads (Dr.Jit's count) and joined. The tree does not depend
on the thread count.

The kernels are compiled by numba (``kernel``) on the first build of a process and
cached on disk, so importing gptrace does not import numba.
"""
from __future__ import annotations

import math
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

#: Tree depth bound (binary levels). Nodes that could not otherwise finish within it
#: are split at the median; 4-wide traversal then needs at most 3 * 42 / 2 = 63 stack
#: entries (``bvh_traversal.STACK_SIZE``, ``bvh_layout``).
_MAX_DEPTH = 42
#: Nodes with at most this many primitives are swept exactly instead of binned.
_SMALL = 8
#: The parallel build hands out subtrees of at most this share of the primitives per
#: thread (more, smaller subtrees balance the threads' loads).
_TASKS_PER_THREAD = 4
#: Fewer primitives than this are built on one thread (a thread pool costs more).
_PARALLEL_MIN = 1 << 15

_KERNELS: list[tuple[str, str]] = []


def kernel(fn):
    """Mark a module-level function as a numba kernel (compiled by ``compiled``)."""
    _KERNELS.append((fn.__module__, fn.__name__))
    return fn


def compiled(module_globals: dict, name: str):
    """The compiled kernel ``name`` of a module; compiles every marked kernel once.

    numba resolves the kernels that a kernel calls through its module's globals, so
    all of them are replaced by their compiled versions before the first one runs.
    """
    if not hasattr(module_globals[name], "py_func"):
        import numba

        for mod, fname in _KERNELS:
            g = vars(sys.modules[mod])
            if not hasattr(g[fname], "py_func"):
                g[fname] = numba.njit(cache=True, nogil=True)(g[fname])
    return module_globals[name]


@kernel
def _half_area(lx, ly, lz, hx, hy, hz):
    ex, ey, ez = hx - lx, hy - ly, hz - lz
    return ex * ey + ey * ez + ez * ex


@kernel
def _bounds(rec, start, end, out):
    """``out[:6]`` = box, ``out[6:]`` = centroid box (``[lo, hi]``) of ``rec[start:end]``."""
    _empty(out)
    for i in range(start, end):
        _grow(out, rec, i)


@kernel
def _empty(out):
    """``out``: an empty box and centroid box (``[lo, hi]`` rows of 6)."""
    for c in range(3):
        out[c] = out[6 + c] = np.inf
        out[3 + c] = out[9 + c] = -np.inf


@kernel
def _grow(out, rec, i):
    """Grow the box and centroid box ``out`` by primitive ``i``."""
    for c in range(3):
        lo, hi = rec[i, c], rec[i, 3 + c]
        m = np.float32(0.5) * (lo + hi)
        out[c] = min(out[c], lo)
        out[3 + c] = max(out[3 + c], hi)
        out[6 + c] = min(out[6 + c], m)
        out[9 + c] = max(out[9 + c], m)


@kernel
def _swap(rec, ids, i, j):
    for c in range(6):
        t = rec[i, c]
        rec[i, c] = rec[j, c]
        rec[j, c] = t
    t_id = ids[i]
    ids[i] = ids[j]
    ids[j] = t_id


@kernel
def _select(rec, ids, start, end, k, a):
    """Reorder ``[start, end)`` so that its first ``k`` primitives have the smallest
    centroids on axis ``a`` (Hoare's quickselect)."""
    lo, hi, k = start, end - 1, start + k
    while lo < hi:
        mid = (lo + hi) // 2
        pivot = rec[mid, a] + rec[mid, 3 + a]
        i, j = lo, hi
        while i <= j:
            while rec[i, a] + rec[i, 3 + a] < pivot:
                i += 1
            while rec[j, a] + rec[j, 3 + a] > pivot:
                j -= 1
            if i <= j:
                _swap(rec, ids, i, j)
                i += 1
                j -= 1
        if k <= j:
            hi = j
        elif k >= i:
            lo = i
        else:
            break


@kernel
def _sweep_small(rec, ids, start, count, order, pre):
    """Exact SAH over every split of a node of at most ``_SMALL`` primitives.

    Returns (cost, n_left) of the best split (cost ``inf`` without one) and leaves the
    node's primitives sorted by centroid along its axis.
    """
    best_cost, best_axis, best_nl = np.inf, 0, count // 2
    for a in range(3):
        # Insertion sort by centroid: stable, and fast for a handful of primitives.
        for k in range(count):
            order[k] = start + k
        for k in range(1, count):
            o = order[k]
            key = rec[o, a] + rec[o, 3 + a]
            j = k - 1
            while j >= 0 and rec[order[j], a] + rec[order[j], 3 + a] > key:
                order[j + 1] = order[j]
                j -= 1
            order[j + 1] = o
        # pre[k]: the box of the first k + 1 primitives in this order.
        for k in range(count):
            for c in range(3):
                lo, hi = rec[order[k], c], rec[order[k], 3 + c]
                if k:
                    lo, hi = min(lo, pre[k - 1, c]), max(hi, pre[k - 1, 3 + c])
                pre[k, c], pre[k, 3 + c] = lo, hi
        lx = ly = lz = np.float32(np.inf)
        hx = hy = hz = np.float32(-np.inf)
        for k in range(count - 1, 0, -1):
            i = order[k]
            lx, ly, lz = min(lx, rec[i, 0]), min(ly, rec[i, 1]), min(lz, rec[i, 2])
            hx, hy, hz = max(hx, rec[i, 3]), max(hy, rec[i, 4]), max(hz, rec[i, 5])
            p = pre[k - 1]
            cost = (_half_area(p[0], p[1], p[2], p[3], p[4], p[5]) * k
                    + _half_area(lx, ly, lz, hx, hy, hz) * (count - k))
            # Ties (equal boxes) go to the more even split: a shallower tree.
            even = abs(2 * k - count) < abs(2 * best_nl - count)
            if cost < best_cost or (cost == best_cost and even):
                best_cost, best_axis, best_nl = cost, a, k
    # The same stable sort along the best axis, by swaps that keep rec and ids together.
    a = best_axis
    for k in range(start + 1, start + count):
        j = k
        while j > start and rec[j - 1, a] + rec[j - 1, 3 + a] > rec[j, a] + rec[j, 3 + a]:
            _swap(rec, ids, j - 1, j)
            j -= 1
    return best_cost, best_nl


@kernel
def _bin_sah(rec, start, end, cb, nb, scale, bin_cnt, bin_box, r_area, r_cnt):
    """Binned SAH of ``rec[start:end]`` with centroid box ``cb``: (cost, axis, bin,
    n_left) of the best split after a bin (cost ``inf`` without one). The other
    arguments are scratch space; ``scale`` keeps the bins' scale per axis."""
    for a in range(3):
        e = cb[3 + a] - cb[a]
        scale[a] = nb * (1.0 - 1e-6) / e if e > 0 else 0.0
        for b in range(nb):
            bin_cnt[a, b] = 0
            for c in range(3):
                bin_box[a, b, c] = np.inf
                bin_box[a, b, 3 + c] = -np.inf
    c0, c1, c2 = cb[0], cb[1], cb[2]
    s0, s1, s2 = scale[0], scale[1], scale[2]
    for i in range(start, end):
        l0, l1, l2, h0, h1, h2 = rec[i, 0], rec[i, 1], rec[i, 2], rec[i, 3], rec[i, 4], rec[i, 5]
        b0 = min(int((np.float32(0.5) * (l0 + h0) - c0) * s0), nb - 1)
        b1 = min(int((np.float32(0.5) * (l1 + h1) - c1) * s1), nb - 1)
        b2 = min(int((np.float32(0.5) * (l2 + h2) - c2) * s2), nb - 1)
        for a, b in ((0, b0), (1, b1), (2, b2)):
            bin_cnt[a, b] += 1
            bin_box[a, b, 0] = min(bin_box[a, b, 0], l0)
            bin_box[a, b, 1] = min(bin_box[a, b, 1], l1)
            bin_box[a, b, 2] = min(bin_box[a, b, 2], l2)
            bin_box[a, b, 3] = max(bin_box[a, b, 3], h0)
            bin_box[a, b, 4] = max(bin_box[a, b, 4], h1)
            bin_box[a, b, 5] = max(bin_box[a, b, 5], h2)
    n = end - start
    best_cost, best_axis, best_bin, best_nl = np.inf, 0, -1, n // 2
    for a in range(3):
        if scale[a] == 0.0:
            continue
        # Suffix areas and counts, then a prefix sweep: split after bin b.
        for side in range(2):
            lx = ly = lz = np.float32(np.inf)
            hx = hy = hz = np.float32(-np.inf)
            acc = 0
            for q in range(nb - 1):
                b = nb - 1 - q if side == 0 else q
                if bin_cnt[a, b]:
                    bx = bin_box[a, b]
                    lx, ly, lz = min(lx, bx[0]), min(ly, bx[1]), min(lz, bx[2])
                    hx, hy, hz = max(hx, bx[3]), max(hy, bx[4]), max(hz, bx[5])
                acc += bin_cnt[a, b]
                area = _half_area(lx, ly, lz, hx, hy, hz) if acc else 0.0
                if side == 0:
                    r_cnt[b], r_area[b] = acc, area
                elif 0 < acc < n:
                    cost = area * acc + r_area[b + 1] * r_cnt[b + 1]
                    if cost < best_cost:
                        best_cost, best_axis, best_bin, best_nl = cost, a, b, acc
    return best_cost, best_axis, best_bin, best_nl


@kernel
def _partition(rec, ids, start, end, a, cmin, scale, nb, split_bin, left, right):
    """Move the primitives of bins ``<= split_bin`` on axis ``a`` to the front; gathers
    each side's box and centroid box (as ``_bounds``) into ``left`` and ``right``."""
    _empty(left)
    _empty(right)
    i, j = start, end - 1
    while i <= j:
        m = np.float32(0.5) * (rec[i, a] + rec[i, 3 + a])
        if min(int((m - cmin) * scale), nb - 1) > split_bin:
            _swap(rec, ids, i, j)
            k, out = j, right
            j -= 1
        else:
            k, out = i, left
            i += 1
        _grow(out, rec, k)


@kernel
def _push(st_i, st_b, sp, start, end, parent, is_right, depth, boxes):
    """Push a task onto ``_build``'s stack; returns the new stack size."""
    st_i[sp, 0], st_i[sp, 1], st_i[sp, 2] = start, end, parent
    st_i[sp, 3], st_i[sp, 4] = is_right, depth
    for c in range(12):
        st_b[sp, c] = boxes[c]
    return sp + 1


@kernel
def _build(rec, ids, start, end, root_box, depth0, n_bins, max_leaf, cost_trav, cost_isect,
           max_depth, small, open_max):
    """Top-down build over ``rec[start:end]`` (boxes ``[lo, hi]``, permuted in place with
    ``ids``) from a root with box and centroid box ``root_box`` at depth ``depth0``.

    A node of at most ``open_max`` primitives (other than the root) is left open: it is
    made a leaf here and listed in ``pending`` as (node, depth) for a later build.
    Returns (box, left, right, count, first, depth, pending) in depth-first order.
    """
    cap = 2 * (end - start)
    box = np.empty((cap, 6), np.float32)  # untouched pages cost nothing
    left = np.empty(cap, np.int32)
    right = np.empty(cap, np.int32)
    count = np.empty(cap, np.int32)
    first = np.empty(cap, np.int32)
    pending = np.empty((cap if open_max else 0, 2), np.int64)
    n_pending = 0

    # Task stack: (start, end, parent, is_right, depth) and box + centroid box. The
    # right child is pushed first, so nodes are numbered in depth-first order and the
    # stack holds at most one pending sibling per level.
    st_i = np.empty((max_depth + 2, 5), np.int64)
    st_b = np.empty((max_depth + 2, 12), np.float32)
    sp = _push(st_i, st_b, 0, start, end, -1, 0, depth0, root_box)

    bin_cnt = np.zeros((3, n_bins), np.int64)
    bin_box = np.empty((3, n_bins, 6), np.float32)
    scale = np.empty(3, np.float64)
    r_area = np.empty(n_bins, np.float64)
    r_cnt = np.empty(n_bins, np.int64)
    nb_box = np.empty(12, np.float32)
    order = np.empty(small, np.int64)
    pre = np.empty((small, 6), np.float32)
    l_box = np.empty(12, np.float32)
    r_box = np.empty(12, np.float32)
    n_nodes = 0
    tree_depth = 0
    while sp:
        sp -= 1
        s, e, parent = st_i[sp, 0], st_i[sp, 1], st_i[sp, 2]
        is_right, depth = st_i[sp, 3], st_i[sp, 4]
        for c in range(12):
            nb_box[c] = st_b[sp, c]
        node = n_nodes
        n_nodes += 1
        left[node] = right[node] = -1
        if parent >= 0:
            if is_right:
                right[parent] = node
            else:
                left[parent] = node
        cnt = e - s
        for c in range(6):
            box[node, c] = nb_box[c]
        count[node] = cnt
        first[node] = s
        tree_depth = max(tree_depth, depth)
        if cnt <= 1:
            continue
        if node > 0 and cnt <= open_max:
            pending[n_pending, 0], pending[n_pending, 1] = node, depth
            n_pending += 1
            continue

        best_cost, best_axis, best_bin, best_nl = np.inf, 0, -1, cnt // 2
        if depth + math.ceil(math.log2(cnt)) >= max_depth:
            pass  # forced median split
        elif cnt <= small:
            best_cost, best_nl = _sweep_small(rec, ids, s, cnt, order, pre)
        else:
            nb = min(cnt, n_bins)
            best_cost, best_axis, best_bin, best_nl = _bin_sah(
                rec, s, e, nb_box[6:], nb, scale, bin_cnt, bin_box, r_area, r_cnt)
        area = _half_area(nb_box[0], nb_box[1], nb_box[2], nb_box[3], nb_box[4], nb_box[5])
        split_cost = cost_trav + cost_isect * best_cost / max(area, 1e-30)
        if cnt <= max_leaf and cost_isect * cnt <= split_cost:
            continue
        mid = s + best_nl
        if best_bin >= 0:
            _partition(rec, ids, s, e, best_axis, nb_box[6 + best_axis], scale[best_axis],
                       min(cnt, n_bins), best_bin, l_box, r_box)
        else:
            if best_cost == np.inf:
                # Median on the widest centroid axis (all centroids equal: any split).
                e0, e1, e2 = nb_box[9] - nb_box[6], nb_box[10] - nb_box[7], nb_box[11] - nb_box[8]
                a = 0 if e0 >= e1 and e0 >= e2 else (1 if e1 >= e2 else 2)
                _select(rec, ids, s, e, best_nl, a)
            _bounds(rec, s, mid, l_box)
            _bounds(rec, mid, e, r_box)
        sp = _push(st_i, st_b, sp, mid, e, node, 1, depth + 1, r_box)  # right, then left
        sp = _push(st_i, st_b, sp, s, mid, node, 0, depth + 1, l_box)
    return (box[:n_nodes], left[:n_nodes], right[:n_nodes], count[:n_nodes], first[:n_nodes],
            tree_depth, pending[:n_pending])


def build_bvh(
    lo: np.ndarray,
    hi: np.ndarray,
    n_bins: int = 32,
    max_leaf: int = 4,
    cost_trav: float = 1.0,
    cost_isect: float = 1.0,
    threads: int | None = None,
):
    """Binned-SAH BVH over boxes ``lo``, ``hi`` of shape (N, 3), N >= 1.

    Returns ``(node_lo, node_hi, left, right, count, first, prims, depth)``, root at
    index 0: ``left``/``right`` are child node ids (-1 for a leaf), ``count`` the
    primitives under each node, ``prims[first:first + count]`` their input indices
    (every subtree's primitives are contiguous), ``depth`` the deepest leaf's level.
    ``threads`` defaults to Dr.Jit's thread count.
    """
    assert 1 <= max_leaf <= 15 and 2 <= n_bins
    if threads is None:
        from ..backend import dr

        threads = dr.thread_count()
    rec = np.ascontiguousarray(np.concatenate([lo, hi], axis=1), dtype=np.float32)
    n = len(rec)
    bad = ~np.isfinite(rec).all(axis=1)
    if bad.any():
        # A box with a NaN or infinite corner (a triangle no ray can hit) becomes a
        # point inside the others, so that no node box is NaN or unbounded.
        point = rec[~bad, :3].min(axis=0) if (~bad).any() else np.zeros(3, np.float32)
        rec[bad] = np.concatenate([point, point])
    ids = np.arange(n, dtype=np.int32)
    build = compiled(globals(), "_build")
    bounds = compiled(globals(), "_bounds")
    params = (int(n_bins), int(max_leaf), float(cost_trav), float(cost_isect), _MAX_DEPTH,
              _SMALL)
    root_box = np.empty(12, np.float32)
    bounds(rec, 0, n, root_box)
    open_max = n // (_TASKS_PER_THREAD * threads) if threads > 1 and n >= _PARALLEL_MIN else 0
    box, left, right, count, first, depth, pending = build(rec, ids, 0, n, root_box, 0,
                                                           *params, open_max)
    if len(pending):
        def subtree(task):
            node, d = task
            s, e = int(first[node]), int(first[node] + count[node])
            sub_box = np.empty(12, np.float32)
            bounds(rec, s, e, sub_box)
            return build(rec, ids, s, e, sub_box, d, *params, 0)

        with ThreadPoolExecutor(threads) as pool:
            subs = list(pool.map(subtree, pending))
        box, left, right, count, first, depth = _join(box, left, right, count, first, depth,
                                                      pending[:, 0], subs)
    return box[:, :3], box[:, 3:], left, right, count, first, ids, int(depth)


def _join(box, left, right, count, first, depth, stubs, subs):
    """The tree with the subtree ``subs[k]`` grafted in place of node ``stubs[k]``.

    A subtree's root takes over its stub's slot; its other nodes are appended.
    """
    parts = [(box, left, right, count, first)]
    off = len(left)
    left, right = left.copy(), right.copy()
    for stub, (s_box, s_left, s_right, s_count, s_first, s_depth, _) in zip(stubs, subs):
        remap = lambda c: np.where(c > 0, c - 1 + off, -1)  # noqa: E731 (root -> stub)
        left[stub], right[stub] = remap(s_left[:1])[0], remap(s_right[:1])[0]
        parts.append((s_box[1:], remap(s_left[1:]), remap(s_right[1:]), s_count[1:],
                      s_first[1:]))
        off += len(s_left) - 1
        depth = max(depth, s_depth)
    parts[0] = (box, left, right, count, first)
    return (*(np.concatenate(col) for col in zip(*parts)), depth)


def sah_cost(node_lo, node_hi, left, count, cost_trav: float = 1.0,
             cost_isect: float = 1.0) -> float:
    """SAH cost of a binary tree given as ``build_bvh``'s arrays (root at index 0).

    The cost the build minimises one split at a time: ``cost_trav`` per inner node
    and ``cost_isect`` per primitive of a leaf, each weighted by its box's area over
    the root's (the chance that a ray through the root box meets it, MacDonald &
    Booth 1990).
    """
    e = np.asarray(node_hi, np.float64) - np.asarray(node_lo, np.float64)
    area = e[:, 0] * e[:, 1] + e[:, 1] * e[:, 2] + e[:, 2] * e[:, 0]
    area = area / max(float(area[0]), 1e-30)
    inner = np.asarray(left) >= 0
    return float(cost_trav * area[inner].sum() + cost_isect * (area * count)[~inner].sum())
