"""``independent``: samples addressed by (seed, pixel, sample index, dimension), their
uniformity and independence, and a render that does not depend on its pass plan."""
import numpy as np
import pytest

from gptrace.backend import UInt32, dr
from gptrace.core.transform import look_at, scale
from gptrace.loader import load_dict, load_plugin
from gptrace.render import plan_passes, render
from gptrace.samplers.independent import IndependentSampler
from gptrace.validation.stats import chi2_sf, chi2_test

N = 1 << 16


def draw(seed=0, pixel=None, index=None, dimension=0, count=4, base_seed=0):
    """``count`` numbers (count, N) per lane from a fresh sampler: lane i is sample
    ``index[i]`` of pixel ``pixel[i]`` (by default: sample 0 of pixel i)."""
    sampler = load_plugin({"type": "independent", "seed": base_seed})
    pixel = dr.arange(UInt32, N) if pixel is None else pixel
    index = dr.zeros(UInt32, N) if index is None else index
    sampler.start(seed, pixel, index, dimension)
    out = []
    for _ in range(count // 2):
        u = sampler.next_2d()
        out += [u.x, u.y]
    if count % 2:
        out.append(sampler.next_1d())
    dr.eval(out)
    return np.array([np.asarray(x) for x in out])


def test01_create():
    """``sample_count`` (default 4, as Mitsuba) and ``seed`` (default 0) are read."""
    sampler = load_plugin({"type": "independent"})
    assert isinstance(sampler, IndependentSampler)
    assert (sampler.sample_count, sampler.base_seed) == (4, 0)
    assert load_plugin({"type": "independent", "sample_count": 16}).sample_count == 16


def test02_deterministic_and_addressable():
    """The same (seed, pixel, sample index) gives the same numbers, in next_1d and
    next_2d alike; ``start(..., dimension=k)`` continues where drawing k numbers left off,
    for any k."""
    a = draw(seed=3, count=9)
    assert np.array_equal(a, draw(seed=3, count=9))
    for k in (1, 2, 5):
        assert np.array_equal(draw(seed=3, dimension=k, count=9 - k), a[k:])
    # next_1d and next_2d draw from one stream: nine 1D draws are the same numbers.
    sampler = load_plugin({"type": "independent"})
    sampler.start(3, dr.arange(UInt32, N), dr.zeros(UInt32, N))
    ones = np.array([np.asarray(sampler.next_1d()) for _ in range(9)])
    assert np.array_equal(ones, a)


def test03_independent_of_lane_position():
    """A lane's numbers depend on its (seed, pixel, sample index), not on where in the
    pass it sits: the same samples in reverse lane order are the same numbers."""
    pixel, index = dr.arange(UInt32, N) // 4, dr.arange(UInt32, N) % 4
    a = draw(pixel=pixel, index=index)
    reverse = UInt32(np.arange(N)[::-1].copy())
    b = draw(pixel=dr.gather(UInt32, pixel, reverse), index=dr.gather(UInt32, index, reverse))
    assert np.array_equal(a, b[:, ::-1])


def test04_distinct_streams():
    """Different seeds (the call's or the plugin's), pixels or sample indices give other
    numbers: no lane's first four numbers coincide with another stream's, and the streams
    are uncorrelated (|r| < 5 / sqrt(N), five standard errors)."""
    base = draw()
    others = [draw(seed=1), draw(base_seed=1), draw(pixel=dr.arange(UInt32, N) + N),
              draw(index=dr.full(UInt32, 1, N))]
    for other in others:
        assert not np.any(np.all(other == base, axis=0))
        r = np.corrcoef(base[0], other[0])[0, 1]
        assert abs(r) < 5 / np.sqrt(N)
    # Within one stream and across neighbouring lanes too.
    assert abs(np.corrcoef(base[0], base[1])[0, 1]) < 5 / np.sqrt(N)
    assert abs(np.corrcoef(base[0][:-1], base[0][1:])[0, 1]) < 5 / np.sqrt(N)


def test05_uniform_1d_and_2d():
    """Numbers lie in [0, 1) and are uniform: χ² of 1D samples on 64 bins and of 2D
    samples (consecutive dimensions) on 16 x 16 bins, over lanes and dimensions alike."""
    u = draw(count=8)
    assert u.min() >= 0 and u.max() < 1
    expected = np.full(64, u.size / 64)
    assert chi2_test(np.histogram(u, bins=64, range=(0, 1))[0], expected)[2] > 1e-3
    H, _, _ = np.histogram2d(u[0::2].ravel(), u[1::2].ravel(), bins=16, range=[[0, 1], [0, 1]])
    assert chi2_test(H, np.full((16, 16), H.sum() / 256))[2] > 1e-3
    # The same dimension across lanes (pixels): uniform too.
    assert chi2_test(np.histogram(u[3], bins=64, range=(0, 1))[0],
                     np.full(64, N / 64))[2] > 1e-3


def test06_chi2_detects_non_uniform():
    """The uniformity test has power: squared uniform numbers are rejected."""
    u = draw(count=2) ** 2
    stat, dof, p = chi2_test(np.histogram(u, bins=64, range=(0, 1))[0],
                             np.full(64, u.size / 64))
    assert p < 1e-10 and chi2_sf(stat, dof) == p


SCENE = {
    "type": "scene",
    "sensor": {"type": "perspective", "fov": 45,
               "to_world": look_at([0, 0, 4], [0, 0, 0], [0, 1, 0]),
               "film": {"type": "hdrfilm", "width": 12, "height": 10,
                        "rfilter": {"type": "gaussian"}}},
    "integrator": {"type": "path", "max_depth": 4},
    "ball": {"type": "sphere", "radius": 0.8,
             "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.7, 0.5, 0.3]}}},
    "floor": {"type": "rectangle",
              "to_world": look_at([0, -1, 0], [0, 0, 0], [0, 0, 1]) @ scale([3, 3, 1])},
    "light": {"type": "point", "position": [1, 2, 2], "intensity": 5},
    "env": {"type": "constant", "radiance": 0.3},
}


@pytest.fixture(scope="module")
def scene():
    return load_dict(SCENE)


def test07_render_independent_of_pass_plan(scene):
    """8 spp in one pass, in four passes of 2 (the default) or in eight of 1 (a small lane
    budget) give the same image up to the order of float32 sums in the film; another seed
    gives another image."""
    W, H = 12, 10
    plans = {"one": dict(min_passes=1), "default": {}, "small": dict(max_lanes=W * H)}
    images = {}
    for name, kwargs in plans.items():
        result = render(scene, spp=8, seed=1, **kwargs)
        assert result.pass_spp == plan_passes(W, H, 8, **kwargs) and result.spp == 8
        images[name] = result.image
    assert [len(plan_passes(W, H, 8, **kw)) for kw in plans.values()] == [1, 4, 8]
    scale_ = np.abs(images["one"]).max()
    for name in ("default", "small"):
        # float32 filter weights summed in another order: a few ulp of the pixel values.
        assert np.allclose(images[name], images["one"], rtol=1e-5, atol=1e-6 * scale_), name
    other = render(scene, spp=8, seed=2).image
    assert np.abs(other - images["one"]).max() > 1e-3 * scale_
