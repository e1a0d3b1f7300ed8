"""Unrolled all-triangle intersection agrees with the BVH (same hit semantics)."""
import numpy as np

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.accel import BVH, MAX_TRIANGLES, UnrolledTriangles


def test01_matches_bvh_on_random_soup():
    rng = np.random.default_rng(0)
    tris = (rng.uniform(-1, 1, (MAX_TRIANGLES, 1, 3)) +
            rng.normal(scale=0.3, size=(MAX_TRIANGLES, 3, 3))).astype(np.float32)
    n = 50000
    o = rng.uniform(-2, 2, (n, 3))
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    O, D = Array3f(*o.T), Array3f(*d.T)
    tmax = Float(rng.uniform(0.5, 4, n))
    a, b = UnrolledTriangles(tris), BVH(tris)
    ha, ta, pa, ua, va = a.intersect(O, D, tmax, Bool(True))
    hb, tb, pb, ub, vb = b.intersect(O, D, tmax, Bool(True))
    ha, hb = np.array(ha), np.array(hb)
    assert np.array_equal(ha, hb) and ha.sum() > n // 20
    assert np.allclose(np.array(ta)[ha], np.array(tb)[ha], rtol=1e-5, atol=1e-6)
    same = np.array(pa)[ha] == np.array(pb)[ha]
    assert same.mean() > 0.999  # exact ties between overlapping triangles may differ
    assert np.allclose(np.array(ua)[ha][same], np.array(ub)[ha][same], atol=1e-5)
    assert np.array_equal(np.array(a.occluded(O, D, tmax)), ha)


def test02_empty_and_limit():
    empty = UnrolledTriangles(np.zeros((0, 3, 3)))
    hit = empty.intersect(Array3f(0, 0, 0), Array3f(0, 0, 1), Float(10.0))[0]
    assert not dr.any(hit)
    try:
        UnrolledTriangles(np.zeros((MAX_TRIANGLES + 1, 3, 3)))
    except ValueError as e:
        assert "BVH" in str(e)
    else:
        raise AssertionError("accepted too many triangles")
