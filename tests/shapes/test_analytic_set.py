"""Many analytic shapes: the BVH over their boxes finds what testing every shape finds,
and their kernels with parameters gathered per lane equal each shape's own kernel."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate
from gptrace.loader import load_plugin
from gptrace.shapes.analytic_set import SURFACE_FIELDS, AnalyticSet

from ..adapters import array3, random_rays, unit

N_SPHERES, N_DISKS, N_CYLINDERS, N_RAYS = 40, 20, 20, 3000


@pytest.fixture(scope="module")
def shapes():
    """Spheres, disks and cylinders (a quarter flipped) scattered in [-1, 1]³,
    overlapping."""
    rng = np.random.default_rng(3)
    out = []
    for k in range(N_SPHERES):
        out.append(load_plugin({"type": "sphere", "center": rng.uniform(-1, 1, 3).tolist(),
                                "radius": float(rng.uniform(0.05, 0.3)),
                                "flip_normals": bool(k % 4 == 0)}))
    for k in range(N_DISKS):
        m = (translate(rng.uniform(-1, 1, 3)) @ rotate(unit(rng.normal(size=3)),
                                                          float(rng.uniform(0, 180))) @
             scale(float(rng.uniform(0.1, 0.4)))).matrix
        out.append(load_plugin({"type": "disk", "to_world": m, "flip_normals": bool(k % 4 == 1)}))
    for k in range(N_CYLINDERS):
        p0 = rng.uniform(-1, 1, 3)
        out.append(load_plugin({"type": "cylinder", "p0": p0.tolist(),
                                "p1": (p0 + rng.uniform(-0.5, 0.5, 3)).tolist(),
                                "radius": float(rng.uniform(0.05, 0.2)),
                                "flip_normals": bool(k % 4 == 2)}))
    return out


def rays(n=N_RAYS):
    o, d = random_rays(n, [-1.0] * 3, [1.0] * 3, seed=5)
    # A third of the rays start inside the cloud of shapes.
    o[: n // 3] = np.random.default_rng(6).uniform(-1, 1, (n // 3, 3))
    return Ray(array3(o), array3(d), dr.full(Float, dr.inf, n))


def test01_bvh_finds_what_testing_every_shape_finds(shapes):
    """Closest hit (distance and shape) and any hit through the BVH equal the unrolled
    test of every shape, for rays from outside and inside, bounded and unbounded."""
    ids = list(range(3, 3 + len(shapes)))   # scene indices after three other shapes
    bvh = AnalyticSet(shapes, ids, len(ids) + 3)
    every = AnalyticSet(shapes, ids, len(ids) + 3, unroll_max=len(shapes))
    assert bvh.bvh is not None and every.bvh is None
    ray = rays()
    ray.maxt = Float(np.random.default_rng(7).uniform(0.5, 4.0, N_RAYS).astype(np.float32))
    start = (dr.full(Float, dr.inf, N_RAYS), dr.zeros(UInt32, N_RAYS), True)
    t_b, s_b, hit_b = bvh.intersect(ray, *start)
    t_e, s_e, hit_e = every.intersect(ray, *start)
    assert 0.1 < np.mean(hit_e) < 0.95
    assert np.array_equal(hit_b, hit_e) and np.array_equal(s_b, s_e)
    assert np.array_equal(np.asarray(t_b), np.asarray(t_e))
    assert np.array_equal(bvh.occluded(ray, True), every.occluded(ray, True))
    assert np.array_equal(bvh.occluded(ray, True), hit_e)


def test02_gathered_kernels_equal_each_shapes_own(shapes):
    """Surface interactions, direction samples and their densities of shapes addressed
    per lane (parameters gathered) equal each shape's kernel with literal parameters
    (checked on every fifth shape, spheres, disks and cylinders, flipped or not)."""
    n = len(shapes)
    group = AnalyticSet(shapes, list(range(n)), n)
    ray = rays()
    t, shape, hit = group.intersect(ray, dr.full(Float, dr.inf, N_RAYS),
                                    dr.zeros(UInt32, N_RAYS), True)
    ts = dr.select(hit, t, 0.0)
    rng = np.random.default_rng(8)
    pick = UInt32(rng.integers(0, n, N_RAYS).astype(np.uint32))
    ref_p = array3(rng.uniform(-2, 2, (N_RAYS, 3)))
    u = Array2f(*rng.uniform(0, 1, (2, N_RAYS)).astype(np.float32))
    si = group.surface(shape, ray, ts, hit)
    sample = group.sample_direction(pick, ref_p, u, True)
    pdf = group.pdf_direction(pick, ref_p, sample[0], sample[1], True)
    gathered = [si[key] for key in SURFACE_FIELDS] + list(sample) + [pdf]
    own = [dr.zeros(type(v), N_RAYS) for v in gathered]
    checked = list(range(0, n, 5))
    for k in checked:
        s = shapes[k]
        at, mine = hit & (shape == k), pick == k
        f = s.surface(ray, ts, at)
        values = [f[key] for key in SURFACE_FIELDS]
        values += list(s.sample_direction(ref_p, u, mine))
        values.append(s.pdf_direction(ref_p, sample[0], sample[1], mine))
        masks = [at] * len(SURFACE_FIELDS) + [mine] * 5
        own = [dr.select(m, v, o) for m, v, o in zip(masks, values, own)]
    dr.eval(gathered, own)
    at = np.asarray(hit) & np.isin(np.asarray(shape), checked)
    mine = np.isin(np.asarray(pick), checked)
    assert at.sum() > 100 and mine.sum() > 100
    for k, (a, b) in enumerate(zip(gathered, own)):
        lanes = at if k < len(SURFACE_FIELDS) else mine
        assert np.allclose(_np(a)[lanes], _np(b)[lanes], rtol=2e-6, atol=2e-6), k


def _np(x) -> np.ndarray:
    """A kernel value as an (N, channels) numpy array."""
    if isinstance(x, Float):
        return np.asarray(x)[:, None]
    return np.stack([np.asarray(c) for c in x], axis=1)
