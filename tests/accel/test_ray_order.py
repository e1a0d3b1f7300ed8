"""Ray reordering: keys against a numpy Morton code, the rank a stable sort's, and hits of
reordered rays, moved back, equal to the hits in the original order."""
import numpy as np
import pytest

from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.accel import BVH, ray_order
from gptrace.accel.bvh_traversal import traverse_triangles


def to3(a: np.ndarray) -> Array3f:
    a = np.asarray(a, dtype=np.float32)
    return Array3f(*(Float(np.ascontiguousarray(a[:, i])) for i in range(3)))


def numpy_keys(o, d, lo, hi, origin_bits, dir_bits):
    """Octant, then origin and |d| bits interleaved from the most significant, in numpy."""
    def q(x, bits):
        return np.clip(np.floor(x * (1 << bits)), 0, (1 << bits) - 1).astype(np.int64)
    dims = [(q((o[:, i] - lo[i]) / (hi[i] - lo[i]), origin_bits), origin_bits) for i in range(3)]
    if dir_bits:
        dims += [(q(np.abs(d[:, i]), dir_bits), dir_bits) for i in range(3)]
    key = (d[:, 0] < 0) * 4 + (d[:, 1] < 0) * 2 + (d[:, 2] < 0) * 1
    for level in reversed(range(max(origin_bits, dir_bits))):
        for v, bits in dims:
            if level < bits:
                key = key * 2 + ((v >> level) & 1)
    return key


def rays(rng, n, lo=-1.0, hi=1.0):
    o = rng.uniform(lo, hi, (n, 3)).astype(np.float32)
    d = rng.normal(size=(n, 3))
    return o, (d / np.linalg.norm(d, axis=1, keepdims=True)).astype(np.float32)


@pytest.mark.parametrize("origin_bits, dir_bits", [(4, 0), (9, 0), (3, 2)])
def test_keys_are_octant_and_morton_code(origin_bits, dir_bits):
    o, d = rays(np.random.default_rng(1), 3000)
    lo, hi = o.min(0), o.max(0)
    keys = np.asarray(ray_order.ray_keys(to3(o), to3(d), lo, hi, origin_bits, dir_bits))
    ref = numpy_keys(o, d, lo, hi, origin_bits, dir_bits)
    # float32 rounding of the quantisation may move a point across a cell boundary.
    assert (keys == ref).mean() > 0.999
    assert keys.max() < 1 << ray_order.key_bits(origin_bits, dir_bits)
    assert np.array_equal(keys >> (ray_order.key_bits(origin_bits, dir_bits) - 3), ref >> (
        ray_order.key_bits(origin_bits, dir_bits) - 3))


@pytest.mark.parametrize("bits", [3, 15, 21, 30])
def test_rank_is_the_stable_sort(bits):
    # 300 distinct keys or fewer, so stability matters; 21 and 30 bits take two passes.
    rng = np.random.default_rng(bits)
    keys = rng.integers(0, 1 << bits, 300)[rng.integers(0, 300, 5000)]
    rank = np.asarray(ray_order.sort_rank(UInt32(keys.astype(np.uint32)), bits))
    order = np.argsort(keys, kind="stable")
    assert np.array_equal(np.sort(rank), np.arange(len(keys)))
    assert np.array_equal(rank[order], np.arange(len(keys)))


def test_reordered_hits_move_back_to_the_unsorted_hits():
    rng = np.random.default_rng(2)
    centre = rng.uniform(-1, 1, (1500, 1, 3))
    bvh = BVH((centre + rng.normal(0, 0.08, (1500, 3, 3))).astype(np.float32))
    o, d = rays(rng, 4096)
    go, gd = to3(o), to3(d)
    tmax = Float(np.where(rng.random(4096) < 0.3, 0.5, np.inf).astype(np.float32))
    rank = ray_order.sort_rank(ray_order.ray_keys(go, gd, o.min(0), o.max(0), 4), 15)
    so, sd, st, index = ray_order.reorder(go, gd, tmax, rank)
    assert np.array_equal(np.sort(np.asarray(index)), np.arange(4096))
    assert np.array_equal(np.asarray(so.x), o[np.asarray(index), 0])
    hits = ray_order.move(index, list(bvh.intersect(so, sd, st)))
    ref = bvh.intersect(go, gd, tmax)
    assert 0.2 < np.asarray(ref[0]).mean() < 0.9
    for a, b in zip(hits, ref):
        assert np.array_equal(np.asarray(a), np.asarray(b))
    occ = ray_order.move(index, [bvh.occluded(so, sd, st)])[0]
    assert np.array_equal(np.asarray(occ), np.asarray(bvh.occluded(go, gd, tmax)))


def test_counters_count_and_change_no_hit():
    rng = np.random.default_rng(3)
    bvh = BVH(rng.uniform(-1, 1, (800, 3, 3)).astype(np.float32))
    o, d = rays(rng, 2048)
    tmax = Float(np.full(2048, np.inf, np.float32))
    counters = []
    counted = traverse_triangles(bvh.nodes, bvh.tris, to3(o), to3(d), tmax, Bool(True), False,
                                 counters)
    plain = traverse_triangles(bvh.nodes, bvh.tris, to3(o), to3(d), tmax, Bool(True), False)
    for a, b in zip(counted, plain):
        assert np.array_equal(np.asarray(a), np.asarray(b))
    visits, tests = (np.asarray(c) for c in counters)
    assert visits.min() >= 1  # the root, at least
    hit = np.asarray(plain[0])
    assert tests[hit].min() >= 1 and visits.max() <= bvh.n_nodes
