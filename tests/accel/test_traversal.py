"""The traversal's slab test against a float32 numpy slab test, and its unused slots."""
import numpy as np

from gptrace.backend import Array3f, Float, dr
from gptrace.accel.bvh_traversal import _safe_rcp, _slab


def to3(a: np.ndarray) -> Array3f:
    a = np.asarray(a, dtype=np.float32)
    return Array3f(*(Float(np.ascontiguousarray(a[:, i])) for i in range(3)))


def slab(lo, hi, o, d, t_max):
    """(hit, t_near) with ``dr.minimum``/``dr.maximum`` semantics, in float32 numpy."""
    f = np.float32
    d = np.where(np.abs(d) < f(1e-20), np.copysign(f(1e-20), d), d)
    inv = f(1.0) / d
    t0, t1 = (lo - o) * inv, (hi - o) * inv
    t_near = np.maximum(np.minimum(t0, t1).max(axis=1), f(0.0))
    t_far = np.minimum(np.maximum(t0, t1).min(axis=1), t_max)
    return t_near <= t_far * f(1.0 + 4.0 * 2.0 ** -24), t_near


def rays_and_boxes(rng, n):
    o = rng.uniform(-2, 2, (n, 3))
    c = rng.uniform(-2, 2, (n, 3))
    h = rng.uniform(0, 0.5, (n, 3)) * (rng.random((n, 1)) < 0.9)  # some flat boxes
    # Rays towards the box, give or take: about half hit.
    d = (c - o + rng.normal(0, 0.2, (n, 3))).astype(np.float32)
    o = o.astype(np.float32)
    # Axis-aligned and signed-zero directions: the clamped reciprocal's cases.
    d[np.arange(n // 4), rng.integers(0, 3, n // 4)] = 0.0
    d[n // 4: n // 2, 0] = -0.0
    lo, hi = (c - h).astype(np.float32), (c + h).astype(np.float32)
    t_max = np.where(rng.random(n) < 0.5, np.inf, rng.uniform(0, 3, n)).astype(np.float32)
    return lo, hi, o, d, t_max


def test_slab_matches_min_max_slab():
    lo, hi, o, d, t_max = rays_and_boxes(np.random.default_rng(4), 20000)
    hit, t_near = _slab(to3(lo), to3(hi), to3(o), _safe_rcp(to3(d)), Float(t_max))
    ref_hit, ref_t = slab(lo, hi, o, d, t_max)
    assert 0.1 < ref_hit.mean() < 0.9
    assert np.array_equal(np.asarray(hit), ref_hit)
    assert np.array_equal(np.asarray(t_near)[ref_hit], ref_t[ref_hit])


def test_nan_box_is_never_hit():
    _, _, o, d, t_max = rays_and_boxes(np.random.default_rng(5), 4000)
    nan = np.full((len(o), 3), np.nan, np.float32)
    hit, _ = _slab(to3(nan), to3(nan), to3(o), _safe_rcp(to3(d)), Float(t_max))
    dr.eval(hit)
    assert not np.asarray(hit).any()
