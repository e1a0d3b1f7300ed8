"""Ray–shape intersection and area sampling, pointwise against Mitsuba and analytic facts."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f, Float, UInt32
from gptrace.loader import load_dict
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate

SHAPES = {
    "ball": {"type": "sphere", "center": [0.3, -0.2, 0.1], "radius": 0.7},
    "flipped": {"type": "sphere", "radius": 0.3, "flip_normals": True,
                "to_world": translate([-1.2, 0.8, 0.4]) @ scale(0.9)},
    "disk": {"type": "disk", "to_world": translate([1.0, 1.0, -0.5]) @ rotate([1, 0, 0], 35)
             @ scale([0.8, 0.5, 1.0])},
    "rect": {"type": "rectangle", "to_world": translate([0, -1.2, 0]) @ rotate([1, 0, 0], -90)
             @ scale(1.5)},
    "cube": {"type": "cube", "to_world": translate([-0.9, -0.4, -0.8]) @ rotate([0, 1, 1], 30)
             @ scale([0.3, 0.5, 0.4])},
}


def random_rays(n, seed=0):
    rng = np.random.default_rng(seed)
    o = rng.uniform(-3, 3, (n, 3))
    target = rng.uniform(-1.2, 1.2, (n, 3))
    d = target - o
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return o, d


@pytest.fixture(scope="module")
def scenes(mi):
    def to_mi(d):
        d = dict(d)
        if "to_world" in d:
            d["to_world"] = mi.ScalarTransform4f(d["to_world"].matrix.tolist())
        return d
    ours = load_dict({"type": "scene", **SHAPES})
    theirs = mi.load_dict({"type": "scene", **{k: to_mi(v) for k, v in SHAPES.items()}})
    return ours, theirs


def test01_closest_hits_match_mitsuba(mi, scenes):
    ours, theirs = scenes
    o, d = random_rays(20000)
    si = ours.ray_intersect(Ray(Array3f(*o.T), Array3f(*d.T), Float(np.full(len(o), 1e30))))
    ref = theirs.ray_intersect(mi.Ray3f(mi.Point3f(*o.T), mi.Vector3f(*d.T)))
    valid, valid_ref = np.array(si.valid), np.array(ref.is_valid())
    assert (valid == valid_ref).mean() > 0.9995
    both = valid & valid_ref
    assert both.sum() > 5000
    t, t_ref = np.array(si.t)[both], np.array(ref.t)[both]
    agree = np.abs(t - t_ref) < 1e-4 * np.maximum(1, t_ref)
    assert agree.mean() > 0.9995
    for ours_n, ref_n in ((si.n, ref.n), (si.sh_frame.n, ref.sh_frame.n)):
        a = np.array(ours_n).T[both][agree]
        b = np.array(ref_n).T[both][agree]
        assert np.mean(np.sum(a * b, axis=1) > 0.9999) > 0.999


def test02_occlusion_equals_any_hit(scenes):
    ours, _ = scenes
    o, d = random_rays(5000, seed=1)
    tmax = np.random.default_rng(2).uniform(0.5, 6, len(o))
    ray = Ray(Array3f(*o.T), Array3f(*d.T), Float(tmax))
    si = ours.ray_intersect(ray)
    assert np.array_equal(np.array(ours.ray_test(ray)), np.array(si.valid))


def test03_spawned_rays_do_not_self_intersect(scenes):
    """Rays leaving a surface in any non-grazing direction never re-hit the point they left
    (a legitimate nearby hit on the same shape has a different normal, e.g. across a cube
    edge)."""
    ours, _ = scenes
    o, d = random_rays(20000, seed=3)
    si = ours.ray_intersect(Ray(Array3f(*o.T), Array3f(*d.T), Float(np.full(len(o), 1e30))))
    rng = np.random.default_rng(4)
    w = rng.normal(size=(len(o), 3))
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    si2 = ours.ray_intersect(si.spawn_ray(Array3f(*w.T)), si.valid)
    n1, n2 = np.array(si.n).T, np.array(si2.n).T
    dist = np.linalg.norm(np.array(si2.p).T - np.array(si.p).T, axis=1)
    bad = (np.array(si.valid & si2.valid) & (np.array(si.shape) == np.array(si2.shape)) &
           (dist < 1e-3) & (np.sum(n1 * n2, axis=1) > 0.99) &
           (np.abs(np.sum(w * n1, axis=1)) > 1e-2))
    assert bad.sum() == 0


def test04_area_sampling_is_uniform_and_on_the_surface(scenes):
    """E[1/pdf] over uniform area samples equals the surface area; points lie on the shape
    and normals and uvs match what an intersection reports there (a textured emitter
    shows the same texture to emitter sampling and to rays that hit it)."""
    ours, _ = scenes
    g = ours.shapes
    n = 200_000
    rng = np.random.default_rng(5)
    for k, shape in enumerate(g.shapes):
        u = rng.random((2, n))
        p, nrm, uv, pdf = g.sample_position(UInt32(np.full(n, k, np.uint32)), Array2f(*u))
        assert np.allclose(np.array(pdf), 1.0 / g.area[k], rtol=1e-5)
        # Re-find each point by a short ray towards it along -normal.
        o = p + nrm * 1e-2
        si = ours.ray_intersect(Ray(o, -nrm, Float(np.full(n, 2e-2))))
        hit = np.array(si.valid & (si.shape == k))
        assert hit.mean() > 0.995
        assert np.allclose(np.array(si.p).T[hit], np.array(p).T[hit], atol=1e-4)
        duv = np.abs(np.array(si.uv).T[hit] - np.array(uv).T[hit])
        duv = np.minimum(duv, 1.0 - duv)  # the sphere's and disk's angle wraps around
        # A sphere's u is ill-conditioned at its poles, a disk's v at its centre.
        assert np.mean(np.all(duv < 1e-3, axis=1)) > 0.999
