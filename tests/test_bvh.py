"""BVH build and traversal against a numpy brute force."""
import numpy as np
import pytest

from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.accel import BVH
from gptrace.accel import bvh_build
from gptrace.accel.bvh_build import _MAX_DEPTH, build_bvh, sah_cost
from gptrace.accel.triangle import BARY_EPS

INF = np.float32(np.inf)


def to3(a: np.ndarray) -> Array3f:
    a = np.asarray(a, dtype=np.float32)
    return Array3f(*(Float(np.ascontiguousarray(a[:, i])) for i in range(3)))


def from3(v: Array3f) -> np.ndarray:
    return np.stack([np.asarray(c) for c in v], axis=1)


def brute(tri: np.ndarray, o: np.ndarray, d: np.ndarray, tmax: np.ndarray, all_t=False):
    """Closest hit per ray (float64 Moller-Trumbore, same inside slack): hit, t, prim, u, v.

    With ``all_t``, also the (rays, triangles) hit distances (inf for a miss).
    """
    tri = tri.astype(np.float64)
    o, d = o.astype(np.float64), d.astype(np.float64)
    p0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    with np.errstate(all="ignore"):
        pv = np.cross(d[:, None], e2[None])
        det = (e1[None] * pv).sum(-1)
        inv = 1.0 / det
        s = o[:, None] - p0[None]
        u = (s * pv).sum(-1) * inv
        q = np.cross(s, e1[None])
        v = (d[:, None] * q).sum(-1) * inv
        t = (e2[None] * q).sum(-1) * inv
        ok = ((det != 0) & (u >= -BARY_EPS) & (v >= -BARY_EPS) & (u + v <= 1 + BARY_EPS)
              & (t > 0) & (t < tmax[:, None]))
    t = np.where(ok, t, np.inf)
    t_all = t
    i = np.argmin(t, axis=1) if len(tri) else np.zeros(len(o), dtype=np.int64)
    r = np.arange(len(o))
    hit = ok.any(axis=1)
    if not len(tri):
        return hit, tmax, i, np.zeros(len(o)), np.zeros(len(o))
    out = hit, np.where(hit, t[r, i], tmax), i, u[r, i], v[r, i]
    return out + (t_all,) if all_t else out


def query(bvh: BVH, o, d, tmax):
    hit, t, prim, u, v = bvh.intersect(to3(o), to3(d), Float(tmax))
    occ = bvh.occluded(to3(o), to3(d), Float(tmax))
    dr.eval(hit, t, prim, u, v, occ)
    return (np.asarray(hit), np.asarray(t), np.asarray(prim), np.asarray(u),
            np.asarray(v), np.asarray(occ))


def compare(tri, o, d, tmax, bvh=None, min_agree=0.999):
    bvh = bvh or BVH(tri)
    hit, t, prim, u, v, occ = query(bvh, o, d, tmax)
    bh, bt, bp, bu, bv, bt_all = brute(tri, o, d, tmax, all_t=True)
    assert np.all(np.isfinite(t[hit]))
    assert (hit == bh).mean() >= min_agree
    assert np.array_equal(occ, hit), "any hit must agree with closest-hit existence"
    both = hit & bh
    assert np.allclose(t[both], bt[both], rtol=2e-4, atol=1e-5)
    same = both & (prim == bp)
    # A different prim is only acceptable as a tie in t (overlapping triangles).
    tie = np.isclose(bt_all[np.arange(len(o)), np.minimum(prim, len(tri) - 1)], bt, rtol=1e-5)
    assert (same | (both & tie)).sum() >= 0.999 * both.sum()
    assert np.allclose(u[same], bu[same], atol=2e-4) and np.allclose(v[same], bv[same], atol=2e-4)
    # The hit point from (prim, u, v) lies on the ray at t.
    p = (1 - u - v)[:, None] * tri[prim, 0] + u[:, None] * tri[prim, 1] + v[:, None] * tri[prim, 2]
    assert np.allclose(p[hit], (o + t[:, None] * d)[hit], atol=1e-3)
    assert np.all(t[hit] < tmax[hit]) and np.all(t[hit] > 0)
    return hit


def random_rays(rng, n, lo, hi):
    o = rng.uniform(lo, hi, (n, 3)).astype(np.float32)
    d = rng.normal(size=(n, 3))
    d = (d / np.linalg.norm(d, axis=1, keepdims=True)).astype(np.float32)
    return o, d


def cube_sphere(n: int, bumpy: bool = False):
    """Closed cube-sphere mesh, n x n quads per face: (positions, faces)."""
    g = np.linspace(-1.0, 1.0, n + 1)
    a, b = np.meshgrid(g, g, indexing="ij")
    one = np.ones_like(a)
    quad = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    q00, q10, q01, q11 = quad[:-1, :-1], quad[1:, :-1], quad[:-1, 1:], quad[1:, 1:]
    t = np.stack([np.stack([q00, q10, q11], -1), np.stack([q00, q11, q01], -1)]).reshape(-1, 3)
    pos, idx = [], []
    for k, (x, y, z) in enumerate([(one, a, b), (-one, b, a), (b, one, a), (a, -one, b),
                                   (a, b, one), (b, a, -one)]):
        pos.append(np.stack([x, y, z], -1).reshape(-1, 3))
        idx.append(t + k * (n + 1) ** 2)
    pos, idx = np.concatenate(pos), np.concatenate(idx)
    _, first, inv = np.unique(np.round(pos * n * 4).astype(np.int64), axis=0,
                              return_index=True, return_inverse=True)
    pos, idx = pos[first], inv.reshape(-1)[idx]
    if bumpy:
        r = pos / np.linalg.norm(pos, axis=1, keepdims=True)
        pos = r * (1 + 0.1 * np.sin(5 * r[:, :1]) * np.cos(4 * r[:, 1:2]))
    return pos.astype(np.float32), idx


def test_random_soup_matches_brute_force():
    rng = np.random.default_rng(1)
    c = rng.uniform(-1, 1, (400, 1, 3))
    tri = (c + rng.normal(0, 0.15, (400, 3, 3))).astype(np.float32)
    o, d = random_rays(rng, 4000, -1.5, 1.5)
    tmax = np.where(rng.random(4000) < 0.5, INF, rng.uniform(0.1, 2.0, 4000)).astype(np.float32)
    hit = compare(tri, o, d, tmax)
    assert 0.2 < hit.mean() < 0.95


def test_closed_mesh_outside_and_inside():
    pos, faces = cube_sphere(6, bumpy=True)
    tri = pos[faces]
    rng = np.random.default_rng(2)
    bvh = BVH.from_mesh(pos, faces)
    o, d = random_rays(rng, 3000, -2.0, 2.0)
    compare(tri, o, d, np.full(3000, INF), bvh)
    # From inside a closed surface every ray hits, whatever its direction.
    o_in, d_in = random_rays(rng, 3000, -0.5, 0.5)
    hit = compare(tri, o_in, d_in, np.full(3000, INF), bvh, min_agree=1.0)
    assert hit.all()


def test_axis_aligned_and_degenerate_directions():
    pos, faces = cube_sphere(3)
    bvh = BVH.from_mesh(pos, faces)
    axes = np.concatenate([np.eye(3), -np.eye(3)]).astype(np.float32)
    o = np.tile(np.array([[0.1, -0.2, 0.3]], np.float32), (6, 1))
    hit, t, *_ = query(bvh, o, axes, np.full(6, INF))
    assert hit.all() and np.all(np.isfinite(t))
    # A zero direction hits nothing and yields no NaN.
    hit, t, _, u, v, occ = query(bvh, o[:1], np.zeros((1, 3), np.float32), np.full(1, INF))
    assert not hit.any() and not occ.any() and not np.isnan(u).any()
    # Axis-parallel rays between the planes of an axis-aligned quad's slab.
    sq = np.array([[[0, 0, 0], [1, 0, 0], [1, 1, 0]], [[0, 0, 0], [1, 1, 0], [0, 1, 0]]], np.float32)
    o = np.array([[0.3, 0.6, 1.0], [0.3, 0.6, -1.0], [2.0, 0.5, 0.0]], np.float32)
    d = np.array([[0, 0, -1], [0, 0, 1], [-1, 0, 0]], np.float32)
    hit, t, *_ = query(BVH(sq), o, d, np.full(3, INF))
    assert hit[:2].all() and np.allclose(t[:2], 1.0) and not hit[2]


def test_empty_and_single_triangle():
    rng = np.random.default_rng(3)
    o, d = random_rays(rng, 100, -1, 1)
    hit, t, prim, u, v, occ = query(BVH(np.zeros((0, 3, 3))), o, d, np.full(100, 5.0, np.float32))
    assert not hit.any() and not occ.any() and np.all(t == 5.0)
    one = np.array([[[-1, -1, 0], [1, -1, 0], [0, 1, 0]]], np.float32)
    o = np.array([[0, 0, 1], [0, 0, -1], [3, 0, 1]], np.float32)
    d = np.array([[0, 0, -1], [0, 0, 1], [0, 0, -1]], np.float32)
    hit, t, prim, u, v, occ = query(BVH(one), o, d, np.full(3, INF))
    assert hit.tolist() == [True, True, False] and np.allclose(t[:2], 1.0)
    assert np.allclose(u[:2], 0.25) and np.allclose(v[:2], 0.5)


def test_degenerate_input_builds():
    rng = np.random.default_rng(4)
    base = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    same = np.repeat(base[None], 300, axis=0)  # identical centroids
    flat = np.repeat(rng.uniform(-1, 1, (200, 1, 3)), 3, axis=1)  # zero-area points
    line = np.stack([rng.uniform(-1, 1, (200, 3))] * 2 + [rng.uniform(-1, 1, (200, 3))], 1)
    tri = np.concatenate([same, flat, line]).astype(np.float32)
    bvh = BVH(tri)
    assert bvh.depth <= _MAX_DEPTH
    o = np.array([[0.2, 0.2, 1.0]], np.float32)
    hit, t, prim, *_ = query(bvh, o, np.array([[0, 0, -1]], np.float32), np.full(1, INF))
    assert hit[0] and np.isclose(t[0], 1.0) and prim[0] < 300
    o, d = random_rays(rng, 2000, -1.2, 1.2)
    compare(tri, o, d, np.full(2000, INF), bvh, min_agree=0.995)


def test_skewed_sizes_bound_the_depth():
    # Nested triangles with geometric sizes push SAH towards a deep, one-sided tree.
    k = np.arange(3000)
    s = (1.004 ** k)[:, None, None]
    base = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float64)
    tri = (base[None] * s + np.array([0, 0, 1e-3])[None, None] * k[:, None, None]).astype(np.float32)
    bvh = BVH(tri)
    assert bvh.depth <= _MAX_DEPTH
    rng = np.random.default_rng(5)
    o = rng.uniform(0, 20, (1000, 3)).astype(np.float32)
    o[:, 2] = 10.0
    d = np.tile(np.array([[0, 0, -1]], np.float32), (1000, 1))
    compare(tri, o, d, np.full(1000, INF), bvh)


def test_shared_edges_and_vertices_do_not_leak():
    """Rays through the edges and corners of a closed cube mesh always hit it."""
    pos, faces = cube_sphere(2)  # the unit cube [-1, 1]^3, 48 triangles, no bumps
    bvh = BVH.from_mesh(pos, faces)
    edges = np.unique(np.sort(np.stack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
                              .reshape(-1, 2), axis=1), axis=0)
    targets = np.concatenate([pos, 0.5 * (pos[edges[:, 0]] + pos[edges[:, 1]])])
    rng = np.random.default_rng(6)
    n_rep = 200
    tgt = np.repeat(targets, n_rep, axis=0)
    for origins in (rng.normal(size=(len(tgt), 3)) * 3.0, rng.uniform(-0.9, 0.9, (len(tgt), 3))):
        outside = np.abs(origins).max(axis=1) > 1.05
        inside = np.abs(origins).max(axis=1) < 0.95
        keep = outside | inside
        o = origins[keep].astype(np.float32)
        d = tgt[keep] - o
        d = (d / np.linalg.norm(d, axis=1, keepdims=True)).astype(np.float32)
        hit, t, *_ = query(bvh, o, d, np.full(len(o), INF))
        assert hit.all(), f"{(~hit).sum()} of {len(o)} rays leaked through an edge or vertex"


@dr.syntax
def _bounce(bvh: BVH, normals: Float, o: Array3f, d: Array3f, n_bounce: UInt32, light: Array3f):
    """Specular bounces inside a closed mesh with a shadow query per bounce."""
    n = dr.width(o)
    i = dr.zeros(UInt32, n)
    code = dr.zeros(UInt32, n)
    lit = dr.zeros(UInt32, n)
    alive = dr.full(Bool, True, n)
    while alive & (i < n_bounce):
        hit, t, prim, u, v = bvh.intersect(o, d, dr.zeros(Float, n) + dr.inf, alive)
        alive &= hit
        nrm = dr.gather(Array3f, normals, prim, alive)
        p = o + t * d
        d = dr.select(alive, d - 2.0 * dr.dot(d, nrm) * nrm, d)
        o = dr.select(alive, p - 1e-4 * nrm, o)  # inward: the light is inside
        if alive:
            to_l = light - o
            occ = bvh.occluded(o, dr.normalize(to_l), dr.norm(to_l))
            lit += dr.select(occ, 0, 1)
        code = dr.select(alive, code * 31 + prim + 1, code)
        i += 1
    return code, lit, o


def test_intersect_inside_caller_loop():
    pos, faces = cube_sphere(4, bumpy=True)
    tri = pos[faces].astype(np.float64)
    nrm = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    nrm *= np.sign((nrm * tri.mean(1)).sum(1))[:, None]  # outward
    bvh = BVH.from_mesh(pos, faces)
    normals = Float(nrm.astype(np.float32).ravel())
    rng = np.random.default_rng(7)
    o0, d0 = random_rays(rng, 2000, -0.3, 0.3)
    light = Array3f(0.05, 0.1, -0.05)
    n_bounce = dr.opaque(UInt32, 4)
    code, lit, o_end = _bounce(bvh, normals, to3(o0), to3(d0), n_bounce, light)
    dr.eval(code, lit, o_end)

    # The same bounces, one evaluated top-level query at a time.
    o, d = to3(o0), to3(d0)
    ref_code = np.zeros(2000, np.int64)
    ref_lit = np.zeros(2000, np.int64)
    alive = np.ones(2000, bool)
    for _ in range(4):
        hit, t, prim, u, v = bvh.intersect(o, d, Float(np.full(2000, INF)), Bool(alive))
        dr.eval(hit, t, prim)
        hit, t, prim = np.asarray(hit), np.asarray(t), np.asarray(prim)
        alive &= hit
        on, dn = from3(o).astype(np.float64), from3(d).astype(np.float64)
        nn = nrm[prim]
        p = on + t[:, None] * dn
        dn = np.where(alive[:, None], dn - 2 * (dn * nn).sum(1, keepdims=True) * nn, dn)
        on = np.where(alive[:, None], p - 1e-4 * nn, on)
        to_l = np.array([0.05, 0.1, -0.05]) - on
        dist = np.linalg.norm(to_l, axis=1)
        occ = np.asarray(bvh.occluded(to3(on), to3(to_l / dist[:, None]), Float(dist.astype(np.float32))))
        ref_lit += alive & ~occ
        ref_code = np.where(alive, (ref_code * 31 + prim + 1) % 2**32, ref_code)
        o, d = to3(on), to3(dn)
    # Bounce chains are chaotic, so float rounding may split a few of them.
    assert (np.asarray(code) == ref_code).mean() > 0.98
    assert (np.asarray(lit) == ref_lit).mean() > 0.98
    assert np.asarray(lit).sum() > 0


def test_perm_maps_to_input_faces():
    pos, faces = cube_sphere(5, bumpy=True)
    tri = pos[faces]
    bvh = BVH.from_mesh(pos, faces)
    perm = np.asarray(bvh.perm)[:len(faces)]
    assert np.array_equal(np.sort(perm), np.arange(len(faces)))
    # Rays at each face's centroid along its normal hit that face.
    c = tri.mean(axis=1)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    o = (c + 1e-2 * n).astype(np.float32)
    hit, t, prim, *_ = query(bvh, o, (-n).astype(np.float32), np.full(len(c), INF))
    assert hit.all() and (prim == np.arange(len(c))).mean() > 0.99


@pytest.mark.parametrize("n_bins", [4, 32])
def test_bins_and_leaf_sizes(n_bins):
    rng = np.random.default_rng(8)
    tri = (rng.uniform(-1, 1, (600, 1, 3)) + rng.normal(0, 0.1, (600, 3, 3))).astype(np.float32)
    o, d = random_rays(rng, 1500, -1.2, 1.2)
    for max_leaf in (1, 8):
        compare(tri, o, d, np.full(1500, INF), BVH(tri, n_bins=n_bins, max_leaf=max_leaf))


def median_tree(lo: np.ndarray, hi: np.ndarray, max_leaf: int = 4):
    """Object-median splits on the widest centroid axis: ``sah_cost``'s arrays."""
    rows = []

    def node(ids):
        k = len(rows)
        rows.append(None)
        left = -1
        if len(ids) > max_leaf:
            c = lo[ids] + hi[ids]
            ids = ids[np.argsort(c[:, np.argmax(np.ptp(c, axis=0))], kind="stable")]
            left = node(ids[:len(ids) // 2])
            node(ids[len(ids) // 2:])
        rows[k] = (lo[ids].min(axis=0), hi[ids].max(axis=0), left, len(ids))
        return k

    node(np.arange(len(lo)))
    return [np.array(col) for col in zip(*rows)]


def test_sah_cost_below_median_split():
    # Clusters of small triangles: SAH cuts the empty space between them, medians do not.
    rng = np.random.default_rng(9)
    tri = rng.uniform(-1, 1, (20, 1, 1, 3)) + rng.normal(0, 0.02, (20, 100, 3, 3))
    tri = tri.reshape(-1, 3, 3).astype(np.float32)
    median = sah_cost(*median_tree(tri.min(axis=1), tri.max(axis=1)))
    assert BVH(tri).sah_cost < 0.5 * median
    assert BVH(tri[:1]).sah_cost == 1.0  # a single leaf: one triangle test
    assert BVH(np.zeros((0, 3, 3))).sah_cost == 0.0


def sweep_tree(lo, hi, max_leaf=4, cost_trav=1.0, cost_isect=1.0):
    """Reference build: top-down SAH over every split position on each axis (full
    sweep), with the builder's leaf rule; ``sah_cost``'s arrays."""
    rows = []

    def half_area(b_lo, b_hi):
        e = b_hi - b_lo
        return e[..., 0] * e[..., 1] + e[..., 1] * e[..., 2] + e[..., 2] * e[..., 0]

    def node(ids):
        k = len(rows)
        rows.append(None)
        b_lo, b_hi = lo[ids].min(axis=0), hi[ids].max(axis=0)
        n, left, best = len(ids), -1, (np.inf, None)
        for a in range(3):
            s = ids[np.argsort(lo[ids, a] + hi[ids, a], kind="stable")]
            pl = half_area(np.minimum.accumulate(lo[s]), np.maximum.accumulate(hi[s]))[:-1]
            sl = half_area(np.minimum.accumulate(lo[s][::-1]), np.maximum.accumulate(hi[s][::-1]))
            sl = sl[::-1][1:]
            cost = pl * np.arange(1, n) + sl * np.arange(n - 1, 0, -1)
            j = int(np.argmin(cost)) if n > 1 else 0
            if n > 1 and cost[j] < best[0]:
                best = (cost[j], (s[:j + 1], s[j + 1:]))
        split = cost_trav + cost_isect * best[0] / max(half_area(b_lo, b_hi), 1e-30)
        if n > 1 and not (n <= max_leaf and cost_isect * n <= split):
            left = node(best[1][0])
            node(best[1][1])
        rows[k] = (b_lo, b_hi, left, n)
        return k

    node(np.arange(len(lo)))
    return [np.array(col) for col in zip(*rows)]


def check_tree(built, lo, hi, max_leaf):
    """The invariants of ``build_bvh``'s arrays for boxes ``lo``, ``hi``."""
    node_lo, node_hi, left, right, count, first, prims, depth = built
    n = len(lo)
    assert np.isfinite(node_lo).all() and np.isfinite(node_hi).all()
    assert np.array_equal(np.sort(prims), np.arange(n))
    assert count[0] == n and first[0] == 0 and depth <= _MAX_DEPTH
    inner = left >= 0
    assert np.array_equal(inner, right >= 0)
    li, ri = left[inner], right[inner]
    # Children split their parent's contiguous primitive range.
    assert np.array_equal(count[li] + count[ri], count[inner])
    assert np.array_equal(first[li], first[inner])
    assert np.array_equal(first[ri], first[inner] + count[li])
    # Every node but the root is a child exactly once: the arrays form one tree.
    assert np.array_equal(np.sort(np.concatenate([li, ri])), np.arange(1, len(left)))
    leaf = np.flatnonzero(~inner)
    assert count[leaf].min() >= 1 and count[leaf].max() <= max_leaf
    # Leaf boxes are exactly their primitives' bounds; inner boxes those of the children.
    owner = np.repeat(leaf, count[leaf])
    p = prims[np.concatenate([np.arange(f, f + c) for f, c in zip(first[leaf], count[leaf])])]
    exp_lo = np.full((len(left), 3), np.inf, np.float32)
    exp_hi = np.full((len(left), 3), -np.inf, np.float32)
    np.minimum.at(exp_lo, owner, lo[p])
    np.maximum.at(exp_hi, owner, hi[p])
    assert np.array_equal(node_lo[leaf], exp_lo[leaf]) and np.array_equal(node_hi[leaf], exp_hi[leaf])
    assert np.array_equal(node_lo[inner], np.minimum(node_lo[li], node_lo[ri]))
    assert np.array_equal(node_hi[inner], np.maximum(node_hi[li], node_hi[ri]))
    # depth is the deepest leaf's level.
    frontier, levels = np.array([0]), -1
    while len(frontier):
        levels += 1
        frontier = frontier[inner[frontier]]
        frontier = np.concatenate([left[frontier], right[frontier]])
    assert depth == levels


def soups(rng):
    """Boxes of random triangle sets: uniform, clustered, skewed sizes, a closed mesh."""
    uni = rng.uniform(-1, 1, (700, 1, 3)) + rng.normal(0, 0.05, (700, 3, 3))
    clus = rng.uniform(-1, 1, (12, 1, 1, 3)) + rng.normal(0, 0.03, (12, 60, 3, 3))
    skew = rng.uniform(-1, 1, (500, 1, 3)) + rng.normal(0, 1, (500, 3, 3)) * rng.pareto(2, (500, 1, 1)) * 0.02
    pos, faces = cube_sphere(9, bumpy=True)
    for tri in (uni, clus.reshape(-1, 3, 3), skew, pos[faces]):
        tri = np.asarray(tri, np.float32)
        yield tri.min(axis=1), tri.max(axis=1)


def test_from_mesh_is_the_bvh_of_the_gathered_triangles():
    pos, faces = cube_sphere(7, bumpy=True)
    a, b = BVH.from_mesh(pos, faces), BVH(pos[faces])
    for buf in ("nodes", "tris", "perm"):
        bits = [np.asarray(getattr(x, buf)).view(np.uint32) for x in (a, b)]  # NaN slots
        assert np.array_equal(*bits)
    assert a.sah_cost == b.sah_cost
    with pytest.raises(IndexError):
        BVH.from_mesh(pos, np.where(faces == 5, len(pos), faces))


@pytest.mark.parametrize("max_leaf", [1, 4, 15])
def test_build_invariants(max_leaf):
    rng = np.random.default_rng(10)
    for lo, hi in soups(rng):
        check_tree(build_bvh(lo, hi, max_leaf=max_leaf, threads=1), lo, hi, max_leaf)


def test_build_degenerate_inputs(monkeypatch):
    monkeypatch.setattr(bvh_build, "_PARALLEL_MIN", 0)  # the threaded path too
    monkeypatch.setattr(bvh_build, "_TOP_MIN", 16)
    rng = np.random.default_rng(11)
    for n in (1, 2, 3, 9, 300):
        lo = np.zeros((n, 3), np.float32)
        hi = np.ones((n, 3), np.float32)  # all centroids equal
        for max_leaf in (1, 4):
            built = build_bvh(lo, hi, max_leaf=max_leaf, threads=2)
            check_tree(built, lo, hi, max_leaf)
            # Median splits: as shallow as a balanced tree.
            assert built[7] == int(np.ceil(np.log2(max(1, -(-n // max_leaf)))))
    # Non-finite corners: the boxes of the tree stay finite.
    lo = rng.uniform(-1, 0, (50, 3)).astype(np.float32)
    hi = lo + 0.1
    lo[3, 1], hi[7, 2], lo[9] = np.nan, np.inf, -np.inf
    node_lo, node_hi = build_bvh(lo, hi, threads=1)[:2]
    assert np.isfinite(node_lo).all() and np.isfinite(node_hi).all()


def test_build_does_not_depend_on_threads(monkeypatch):
    # A top of several levels split by the threads together (slices of each node).
    monkeypatch.setattr(bvh_build, "_PARALLEL_MIN", 0)
    monkeypatch.setattr(bvh_build, "_TOP_MIN", 16)
    monkeypatch.setattr(bvh_build, "_TOP_SHARE", 32)
    rng = np.random.default_rng(12)
    lo, hi = list(soups(rng))[3]
    one = build_bvh(lo, hi, threads=1)
    for threads in (2, 3, 5):
        many = build_bvh(lo, hi, threads=threads)
        check_tree(many, lo, hi, 4)
        # The same tree, numbered otherwise: the same leaves and primitive order.
        assert np.array_equal(one[6], many[6]) and one[7] == many[7]
        leaves = [np.sort(t[5][t[2] < 0]) for t in (one, many)]
        assert np.array_equal(*leaves)
        assert np.isclose(sah_cost(*one[:3], one[4]), sah_cost(*many[:3], many[4]), rtol=1e-12)


def test_sah_cost_near_full_sweep():
    # 32 bins lose little against sweeping every split position (Wald 2007).
    rng = np.random.default_rng(13)
    for lo, hi in soups(rng):
        ref = sah_cost(*sweep_tree(lo, hi))
        built = build_bvh(lo, hi, threads=1)
        assert sah_cost(*built[:3], built[4]) <= 1.03 * ref
