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

From ``_PARALLEL_MIN`` primitives on, the build runs on ``threads`` threads (Dr.Jit's
count) in two phases. The top of the tree, the nodes of more than 1 / ``_TOP_SHARE`` of
the primitives, is split one node at a time with each pass shared among the threads:
each bins a slice of the node (the bins are merged: counts add, boxes take the min and
max), then moves its slice's primitives, in order, to the children's ranges of a second
buffer (a stable partition, so the order does not depend on the slicing). The
subtrees below are then built whole, one per thread at a time, and joined. The tree
does not depend on the thread count.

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
#: Fewer primitives than this are built on one thread (a thread pool costs more).
_PARALLEL_MIN = 1 << 15
#: The top of a parallel build: nodes of more than 1 / _TOP_SHARE of the primitives and
#: more than _TOP_MIN (>= 15, the largest leaf, and > _SMALL: always binned and split).
#: Below it, at least _TOP_SHARE subtrees balance the threads' loads.
_TOP_SHARE = 16
_TOP_MIN = 1024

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
        numba = _import_numba()
        for mod, fname in _KERNELS:
            g = vars(sys.modules[mod])
            if not hasattr(g[fname], "py_func"):
                g[fname] = numba.njit(cache=True, nogil=True)(g[fname])
    return module_globals[name]


def _import_numba():
    """numba, its array support loaded without ``scipy.linalg``.

    numba imports ``scipy.linalg`` (0.4 s or more) only to check whether ``np.dot`` can
    work in kernels; none uses it. Made to fail, the check says no, and ``np.dot`` is
    then unavailable to numba kernels of this process (unless scipy.linalg was loaded).
    """
    blas = "scipy.linalg.cython_blas"
    block = blas not in sys.modules
    if block:
        sys.modules[blas] = None  # its import raises ImportError
    try:
        import numba
        import numba.np.arraymath  # noqa: F401  (the check runs on this import)
    finally:
        if block:
            del sys.modules[blas]
    return numba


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
def _all_finite(rec):
    """Whether every corner of the boxes ``rec`` is finite."""
    for i in range(rec.shape[0]):
        for c in range(6):
            if not np.isfinite(rec[i, c]):
                return False
    return True


@kernel
def _copy(dst, off, src):
    """``dst[off:off + len(src)] = src``, as a loop: numba compiles an array slice
    assignment with its shape-mismatch error message, whose string formatting took
    most of a first build's compile time."""
    for c in range(len(src)):
        dst[off + c] = src[c]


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
    if count == 2:
        # Every axis splits two primitives alike, at the same cost: axis 0 (as below).
        i, j = start, start + 1
        if rec[j, 0] + rec[j, 3] < rec[i, 0] + rec[i, 3]:
            _swap(rec, ids, i, j)
        a_i = _half_area(rec[i, 0], rec[i, 1], rec[i, 2], rec[i, 3], rec[i, 4], rec[i, 5])
        a_j = _half_area(rec[j, 0], rec[j, 1], rec[j, 2], rec[j, 3], rec[j, 4], rec[j, 5])
        return np.float64(a_i) + np.float64(a_j), 1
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
            j = k - 1
            cost = (_half_area(pre[j, 0], pre[j, 1], pre[j, 2], pre[j, 3], pre[j, 4], pre[j, 5]) * k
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
def _bin(rec, start, end, boxes, nb, scale, bin_cnt, bin_box):
    """Bin ``rec[start:end]`` into ``nb`` bins per axis over the centroid box
    ``boxes[6:]`` (``_bounds``' layout): counts ``bin_cnt`` (3, nb) and boxes ``bin_box``
    (3, nb, 6); ``scale`` (3,) gets the bins per unit length on each axis (0 where the
    centroids do not spread)."""
    for a in range(3):
        e = boxes[9 + a] - boxes[6 + a]
        scale[a] = nb * (1.0 - 1e-6) / e if e > 0 else 0.0
        for b in range(nb):
            bin_cnt[a, b] = 0
            for c in range(3):
                bin_box[a, b, c] = np.inf
                bin_box[a, b, 3 + c] = -np.inf
    c0, c1, c2 = boxes[6], boxes[7], boxes[8]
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


@kernel
def _best_bin(n, nb, scale, bin_cnt, bin_box, r_area, r_cnt):
    """The best split after a bin of ``_bin``'s bins over ``n`` primitives: (cost, axis,
    bin, n_left), cost ``inf`` without one. ``r_area``, ``r_cnt``: scratch space."""
    # Branch-free sweeps: an empty bin's box is empty (inf, -inf), so growing by it
    # changes nothing (1.3-1.6x faster on nodes of 12-32 primitives than skipping it).
    q = bin_box
    best_cost, best_axis, best_bin, best_nl = np.inf, 0, -1, n // 2
    for a in range(3):
        if scale[a] == 0.0:
            continue
        # Suffix areas and counts, then a prefix sweep: split after bin b.
        lx = ly = lz = np.float32(np.inf)
        hx = hy = hz = np.float32(-np.inf)
        acc = 0
        for b in range(nb - 1, 0, -1):
            lx, ly, lz = min(lx, q[a, b, 0]), min(ly, q[a, b, 1]), min(lz, q[a, b, 2])
            hx, hy, hz = max(hx, q[a, b, 3]), max(hy, q[a, b, 4]), max(hz, q[a, b, 5])
            acc += bin_cnt[a, b]
            r_cnt[b] = acc
            r_area[b] = _half_area(lx, ly, lz, hx, hy, hz) if acc else 0.0
        lx = ly = lz = np.float32(np.inf)
        hx = hy = hz = np.float32(-np.inf)
        acc = 0
        for b in range(nb - 1):
            lx, ly, lz = min(lx, q[a, b, 0]), min(ly, q[a, b, 1]), min(lz, q[a, b, 2])
            hx, hy, hz = max(hx, q[a, b, 3]), max(hy, q[a, b, 4]), max(hz, q[a, b, 5])
            acc += bin_cnt[a, b]
            if 0 < acc < n:
                cost = _half_area(lx, ly, lz, hx, hy, hz) * acc + r_area[b + 1] * r_cnt[b + 1]
                if cost < best_cost:
                    best_cost, best_axis, best_bin, best_nl = cost, a, b, acc
    return best_cost, best_axis, best_bin, best_nl


@kernel
def _bin_sah(rec, start, end, boxes, nb, scale, bin_cnt, bin_box, r_area, r_cnt):
    """Binned SAH of ``rec[start:end]`` with box and centroid box ``boxes``:
    ``_best_bin`` of ``_bin``'s bins."""
    _bin(rec, start, end, boxes, nb, scale, bin_cnt, bin_box)
    return _best_bin(end - start, nb, scale, bin_cnt, bin_box, r_area, r_cnt)


@kernel
def _right(rec, i, a, cmin, scale, nb, split_bin):
    """Whether primitive ``i`` lies in a bin after ``split_bin`` on axis ``a``."""
    m = np.float32(0.5) * (rec[i, a] + rec[i, 3 + a])
    return min(int((m - cmin) * scale), nb - 1) > split_bin


@kernel
def _partition(rec, ids, start, end, a, cmin, scale, nb, split_bin, left, right):
    """Move the primitives of bins ``<= split_bin`` on axis ``a`` to the front; gathers
    each side's box and centroid box (as ``_bounds``) into ``left`` and ``right``."""
    # Hoare's scheme swaps only misplaced pairs, and the boxes grow in local arrays,
    # which the compiler knows do not alias rec: together 1.3-2.4x faster on a 1M
    # split (shuffled / mesh order) than swapping every right one into the outputs.
    lb, rb = np.empty(12, np.float32), np.empty(12, np.float32)
    _empty(lb)
    _empty(rb)
    i, j = start, end - 1
    while True:
        while i <= j and not _right(rec, i, a, cmin, scale, nb, split_bin):
            _grow(lb, rec, i)
            i += 1
        while i <= j and _right(rec, j, a, cmin, scale, nb, split_bin):
            _grow(rb, rec, j)
            j -= 1
        if i >= j:
            break
        _swap(rec, ids, i, j)
        _grow(lb, rec, i)
        _grow(rb, rec, j)
        i += 1
        j -= 1
    _copy(left, 0, lb)
    _copy(right, 0, rb)


@kernel
def _scatter(src, src_ids, dst, dst_ids, start, end, a, boxes, scale, nb, split_bin, li, ri, out):
    """Stable ``_partition`` of ``src[start:end]`` into ``dst``: the primitives of bins
    ``<= split_bin`` go to ``li, li + 1, ...``, the others to ``ri, ...``; their boxes
    and centroid boxes are gathered into ``out[:12]`` and ``out[12:]``. Returns the
    final (li, ri)."""
    lb, rb = np.empty(12, np.float32), np.empty(12, np.float32)
    _empty(lb)
    _empty(rb)
    cmin = boxes[6 + a]
    for i in range(start, end):
        if _right(src, i, a, cmin, scale, nb, split_bin):
            k, o = ri, rb
            ri += 1
        else:
            k, o = li, lb
            li += 1
        for c in range(6):
            dst[k, c] = src[i, c]
        dst_ids[k] = src_ids[i]
        _grow(o, src, i)
    _copy(out, 0, lb)
    _copy(out, 12, rb)
    return li, ri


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
           max_depth, small):
    """Top-down build over ``rec[start:end]`` (boxes ``[lo, hi]``, permuted in place with
    ``ids``) from a root with box and centroid box ``root_box`` at depth ``depth0``.

    Returns (box, left, right, count, first, depth) in depth-first order.
    """
    cap = 2 * (end - start)
    box = np.empty((cap, 6), np.float32)  # untouched pages cost nothing
    left = np.empty(cap, np.int32)
    right = np.empty(cap, np.int32)
    count = np.empty(cap, np.int32)
    first = np.empty(cap, np.int32)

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

        best_cost, best_axis, best_bin, best_nl = np.inf, 0, -1, cnt // 2
        if depth + 31 >= max_depth and depth + math.ceil(math.log2(cnt)) >= max_depth:
            pass  # forced median split (cnt < 2^31: the log only near the bound)
        elif cnt <= small:
            best_cost, best_nl = _sweep_small(rec, ids, s, cnt, order, pre)
        else:
            nb = min(cnt, n_bins)
            best_cost, best_axis, best_bin, best_nl = _bin_sah(
                rec, s, e, nb_box, nb, scale, bin_cnt, bin_box, r_area, r_cnt)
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
            tree_depth)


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
    rec = np.ascontiguousarray(np.concatenate([lo, hi], axis=1), dtype=np.float32)
    box, left, right, count, first, ids, depth = build_boxes(
        rec, n_bins, max_leaf, cost_trav, cost_isect, threads)
    return box[:, :3], box[:, 3:], left, right, count, first, ids, depth


def build_boxes(rec: np.ndarray, n_bins: int = 32, max_leaf: int = 4, cost_trav: float = 1.0,
                cost_isect: float = 1.0, threads: int | None = None):
    """``build_bvh`` over boxes ``rec`` (N, 6) float32 ``[lo, hi]``, which it reorders
    (and whose non-finite boxes it replaces); the node boxes come as one (M, 6) array:
    ``(box, left, right, count, first, prims, depth)``."""
    assert 1 <= max_leaf <= 15 and 2 <= n_bins and rec.dtype == np.float32
    if threads is None:
        from ..backend import dr

        threads = dr.thread_count()
    n = len(rec)
    if not compiled(globals(), "_all_finite")(rec):
        bad = ~np.isfinite(rec).all(axis=1)
        # A box with a NaN or infinite corner (a triangle no ray can hit) becomes a
        # point inside the others, so that no node box is NaN or unbounded.
        point = rec[~bad, :3].min(axis=0) if (~bad).any() else np.zeros(3, np.float32)
        rec[bad] = np.concatenate([point, point])
    ids = np.arange(n, dtype=np.int32)
    build = compiled(globals(), "_build")
    params = (int(n_bins), int(max_leaf), float(cost_trav), float(cost_isect), _MAX_DEPTH,
              _SMALL)
    root_box = np.empty(12, np.float32)
    compiled(globals(), "_bounds")(rec, 0, n, root_box)
    if n < _PARALLEL_MIN:
        box, left, right, count, first, depth = build(rec, ids, 0, n, root_box, 0, *params)
        return box, left, right, count, first, ids, int(depth)
    with ThreadPoolExecutor(threads) as pool:
        run = pool.map if threads > 1 else map
        return _parallel(rec, ids, root_box, params, threads, run)


def _slices(s: int, e: int, k: int) -> list[tuple[int, int]]:
    """``[s, e)`` cut into ``k`` contiguous slices of nearly equal size."""
    cut = [s + (e - s) * q // k for q in range(k + 1)]
    return list(zip(cut[:-1], cut[1:]))


def _parallel(rec, ids, root_box, params, threads, run):
    """``build_boxes`` on ``threads`` threads (``run``: their ``map``); see the module."""
    n = len(rec)
    n_bins, max_depth = params[0], params[4]
    top_max = max(n // _TOP_SHARE, _TOP_MIN)
    bin_, best_bin, scatter, build = (compiled(globals(), k) for k in
                                      ("_bin", "_best_bin", "_scatter", "_build"))
    bufs = ((rec, ids), (np.empty_like(rec), np.empty_like(ids)))
    # The top tree, depth-first; each node's primitives lie in bufs[buf][s:e].
    box, left, right, count, first, pending = [], [], [], [], [], []
    stack = [(0, n, -1, 0, 0, root_box, 0)]  # start, end, parent, is_right, depth, boxes, buf
    depth_top = 0
    while stack:
        s, e, parent, is_right, depth, boxes, buf = stack.pop()
        node = len(left)
        box.append(boxes[:6])
        left.append(-1)
        right.append(-1)
        count.append(e - s)
        first.append(s)
        if parent >= 0:
            (right if is_right else left)[parent] = node
        depth_top = max(depth_top, depth)
        cnt = e - s
        if cnt <= top_max or depth + math.ceil(math.log2(cnt)) >= max_depth:
            pending.append((node, depth, buf, boxes))  # built whole, as a root, by _build
            continue
        src, src_ids = bufs[buf]
        dst, dst_ids = bufs[1 - buf]
        nb = min(cnt, n_bins)
        parts = _slices(s, e, min(threads, cnt // _TOP_MIN))

        def bins(part):
            scale = np.empty(3)
            cnt_k, box_k = np.empty((3, nb), np.int64), np.empty((3, nb, 6), np.float32)
            bin_(src, part[0], part[1], boxes, nb, scale, cnt_k, box_k)
            return scale, cnt_k, box_k

        per_part = list(run(bins, parts))
        scale = per_part[0][0]  # the same in every part
        bin_cnt = np.sum([c for _, c, _ in per_part], axis=0)
        bin_box = np.concatenate([np.min([b[..., :3] for *_, b in per_part], axis=0),
                                  np.max([b[..., 3:] for *_, b in per_part], axis=0)], axis=-1)
        cost, a, b, nl = best_bin(cnt, nb, scale, bin_cnt, bin_box, np.empty(nb),
                                  np.empty(nb, np.int64))
        if b < 0:
            pending.append((node, depth, buf, boxes))  # no binned split: _build's median
            continue
        # Each part's primitives go, in order, after those of the parts before it.
        n_left = np.array([c[a, :b + 1].sum() for _, c, _ in per_part])
        li = s + np.concatenate([[0], np.cumsum(n_left)[:-1]])
        ri = s + nl + np.concatenate([[0], np.cumsum([q - p for p, q in parts] - n_left)[:-1]])
        sc = float(scale[a])

        def move(k):
            out = np.empty(24, np.float32)
            end = scatter(src, src_ids, dst, dst_ids, parts[k][0], parts[k][1], a, boxes, sc, nb,
                          b, li[k], ri[k], out)
            return end, out

        moved = list(run(move, range(len(parts))))
        assert all(end == (li[k] + n_left[k], ri[k] + parts[k][1] - parts[k][0] - n_left[k])
                   for k, (end, _) in enumerate(moved))
        out = np.stack([o for _, o in moved]).reshape(len(parts), 4, 6)
        l_box = np.concatenate([out[:, 0, :3].min(0), out[:, 0, 3:].max(0),
                                out[:, 1, :3].min(0), out[:, 1, 3:].max(0)])
        r_box = np.concatenate([out[:, 2, :3].min(0), out[:, 2, 3:].max(0),
                                out[:, 3, :3].min(0), out[:, 3, 3:].max(0)])
        stack.append((s + nl, e, node, 1, depth + 1, r_box, 1 - buf))  # right, then left
        stack.append((s, s + nl, node, 0, depth + 1, l_box, 1 - buf))

    # The subtrees, largest first (the threads finish together), on rec in place.
    pending.sort(key=lambda p: -count[p[0]])

    def subtree(task):
        node, d, buf, boxes = task
        s, e = first[node], first[node] + count[node]
        if buf:
            rec[s:e], ids[s:e] = bufs[1][0][s:e], bufs[1][1][s:e]
        return build(rec, ids, s, e, boxes, d, *params)

    subs = list(run(subtree, pending))
    # The tree: the top's nodes, then each subtree's; a subtree's root takes over its
    # stub's slot (the pending node, a leaf of the top).
    n_top = len(left)
    offsets = np.cumsum([n_top] + [len(sub[1]) - 1 for sub in subs])
    tree = (np.empty((offsets[-1], 6), np.float32), *(np.empty(offsets[-1], np.int32)
                                                     for _ in range(4)))
    tree[0][:n_top] = np.array(box, np.float32).reshape(-1, 6)
    for col, top in zip(tree[1:], (left, right, count, first)):
        col[:n_top] = top
    graft = compiled(globals(), "_graft")
    list(run(lambda k: graft(*subs[k][:5], offsets[k], pending[k][0], *tree), range(len(subs))))
    depth = max([depth_top] + [int(sub[5]) for sub in subs])
    return (*tree, ids, depth)


@kernel
def _graft(s_box, s_left, s_right, s_count, s_first, off, stub, box, left, right, count, first):
    """Copy a subtree (root at 0) into the tree's arrays: its root to node ``stub``, its
    node ``k > 0`` to ``off + k - 1``."""
    for k in range(len(s_left)):
        d = stub if k == 0 else off + k - 1
        for c in range(6):
            box[d, c] = s_box[k, c]
        left[d] = s_left[k] - 1 + off if s_left[k] > 0 else -1
        right[d] = s_right[k] - 1 + off if s_right[k] > 0 else -1
        count[d] = s_count[k]
        first[d] = s_first[k]


@kernel
def _sah(box, left, count, cost_trav, cost_isect):
    """``sah_cost`` of node boxes ``box`` (M, 6)."""
    total_inner = total_leaf = 0.0
    for k in range(len(left)):
        ex = np.float64(box[k, 3]) - box[k, 0]
        ey = np.float64(box[k, 4]) - box[k, 1]
        ez = np.float64(box[k, 5]) - box[k, 2]
        area = ex * ey + ey * ez + ez * ex
        if left[k] >= 0:
            total_inner += area
        else:
            total_leaf += area * count[k]
    ex = np.float64(box[0, 3]) - box[0, 0]
    ey = np.float64(box[0, 4]) - box[0, 1]
    ez = np.float64(box[0, 5]) - box[0, 2]
    root = max(ex * ey + ey * ez + ez * ex, 1e-30)
    return (cost_trav * total_inner + cost_isect * total_leaf) / root


def sah_cost(node_lo, node_hi, left, count, cost_trav: float = 1.0,
             cost_isect: float = 1.0) -> float:
    """SAH cost of a binary tree given as ``build_bvh``'s arrays (root at index 0).

    The cost the build minimises one split at a time: ``cost_trav`` per inner node
    and ``cost_isect`` per primitive of a leaf, each weighted by its box's area over
    the root's (the chance that a ray through the root box meets it, MacDonald &
    Booth 1990).
    """
    box = np.concatenate([node_lo, node_hi], axis=1).astype(np.float32, copy=False)
    return tree_sah_cost(box, np.asarray(left, np.int32), np.asarray(count, np.int32),
                         cost_trav, cost_isect)


def tree_sah_cost(box, left, count, cost_trav: float = 1.0, cost_isect: float = 1.0) -> float:
    """``sah_cost`` of ``build_boxes``' arrays."""
    return float(compiled(globals(), "_sah")(box, left, count, float(cost_trav),
                                            float(cost_isect)))
