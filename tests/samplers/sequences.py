"""Checks shared by the tests of the stratified and low-discrepancy samplers: drawing
points by address, stratification, independence of seeds, unbiasedness, error slopes
and renders that do not depend on the pass plan."""
import warnings

import numpy as np

from gptrace.backend import UInt32, dr
from gptrace.core.transform import look_at, scale
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render


def make(spec: dict, film=None):
    """The sampler of ``spec`` (rounding warnings silenced), told the film size."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sampler = load_plugin(spec)
    if film is not None:
        sampler.set_film_size(*film)
    return sampler


def lanes(pixels: int, spp: int, offset: int = 0):
    """(pixel, sample index) of ``spp`` samples from ``offset`` on for each pixel, in
    pixel-major order."""
    i = np.arange(pixels * spp)
    return i // spp, i % spp + offset


def draw(sampler, pixel, index, seed=0, dimension=0, pattern="222") -> np.ndarray:
    """The numbers (count, lanes) of ``pattern`` ('2': next_2d, '1': next_1d)."""
    sampler.start(seed, UInt32(np.asarray(pixel, np.uint32)),
                  UInt32(np.asarray(index, np.uint32)), dimension)
    out = []
    for c in pattern:
        if c == "2":
            u = sampler.next_2d()
            out += [u.x, u.y]
        else:
            out.append(sampler.next_1d())
    dr.eval(out)
    return np.array([np.asarray(x, np.float64) for x in out])


def one_per_box(x, y, nx: int, ny: int) -> bool:
    """Whether the nx * ny points fall one in each box of the nx x ny grid."""
    cells = np.floor(x * nx).astype(np.int64) * ny + np.floor(y * ny).astype(np.int64)
    return len(x) == nx * ny and len(np.unique(cells)) == nx * ny


def is_net(x, y, m: int) -> bool:
    """Whether 2^m points form a (0, m, 2)-net in base 2: one in every elementary
    interval of area 2^-m, of every shape 2^-i x 2^-(m-i)."""
    return all(one_per_box(x, y, 1 << i, 1 << (m - i)) for i in range(m + 1))


def strata_1d(x, n: int) -> bool:
    """Whether the n numbers fall one in each of n equal strata."""
    return one_per_box(x, np.zeros_like(x), n, 1)


# ---------------------------------------------------------------------- addressing
def check_addressing(spec, film=None, pixels=64, spp=8):
    """Determinism; ``start(..., dimension=k)`` continues where k numbers left off;
    a lane's numbers do not depend on its position; the plugin's ``seed`` acts as an
    offset of the pass seed."""
    s = make(spec, film)
    pixel, index = lanes(pixels, spp)
    a = draw(s, pixel, index, seed=3, pattern="21212")
    assert np.array_equal(a, draw(s, pixel, index, seed=3, pattern="21212"))
    assert np.array_equal(draw(s, pixel, index, seed=3, dimension=2, pattern="1212"), a[2:])
    assert np.array_equal(draw(s, pixel, index, seed=3, dimension=3, pattern="212"), a[3:])
    rev = np.arange(len(pixel))[::-1]
    b = draw(s, pixel[rev], index[rev], seed=3, pattern="21212")
    assert np.array_equal(b[:, rev], a)
    shifted = make({**spec, "seed": 1}, film)
    assert np.array_equal(draw(shifted, pixel, index, seed=2, pattern="21212"), a)
    assert a.min() >= 0 and a.max() < 1


def check_seeds_independent(spec, film=None, pixels=256, spp=16):
    """Another seed is another randomisation: the numbers at the same addresses differ.
    Without a film size, lanes are independent replicates, and two seeds' numbers are
    uncorrelated over them (|r| < 5 / sqrt(n)). With one, a seed randomises the whole
    film, whose lanes are then related, so the replicates are seeds: at each of 32
    addresses, the numbers of seeds k and k + 1 are uncorrelated over 128 seeds
    (|r| < 5 / sqrt(128))."""
    s = make(spec, film)
    pixel, index = lanes(pixels, spp)
    if film is None:
        a = draw(s, pixel, index, seed=0, pattern="2121")
        b = draw(s, pixel, index, seed=1, pattern="2121")
        for k in range(a.shape[0]):
            assert np.mean(a[k] == b[k]) < 0.01
            assert abs(np.corrcoef(a[k], b[k])[0, 1]) < 5 / np.sqrt(a.shape[1]), k
        return
    pick = np.linspace(0, len(pixel) - 1, 32).astype(int)
    u = np.stack([draw(s, pixel[pick], index[pick], seed=k, pattern="2121")
                  for k in range(128)])            # (seeds, dims, addresses)
    assert np.mean(u[1:] == u[:-1]) < 0.01
    for k in range(u.shape[1]):
        for i in range(len(pick)):
            assert abs(np.corrcoef(u[1:, k, i], u[:-1, k, i])[0, 1]) < 5 / np.sqrt(128)


# ---------------------------------------------------------------------- statistics
def integrands(u: np.ndarray) -> dict:
    """Test functions of six numbers u[0..5] (per lane) with known means: each u_k (1/2),
    each product u_j u_k (1/4), the product of all 2 u_k (1), and, for each pair, the
    chance that both fall in the lower half of their 1/16 strata (1/4), which catches
    numbers whose positions inside their strata repeat from one dimension to another."""
    out, truth = {}, {}
    for k in range(6):
        out[f"u{k}"], truth[f"u{k}"] = u[k], 0.5
        for j in range(k):
            out[f"u{j}u{k}"], truth[f"u{j}u{k}"] = u[j] * u[k], 0.25
            low = (np.mod(16 * u[j], 1) < 0.5) & (np.mod(16 * u[k], 1) < 0.5)
            out[f"low{j}{k}"], truth[f"low{j}{k}"] = low, 0.25
    out["prod"], truth["prod"] = np.prod(2 * u[:6], axis=0), 1.0
    return out, truth


def check_unbiased(spec, film=None, seeds=48, pixels=64, spp=16, sigmas=5.5):
    """The mean over seeds of every estimate of :func:`integrands` agrees with the truth
    within ``sigmas`` standard errors (estimated from the spread between seeds, which
    are the independent replicates); returns the largest |z|."""
    s = make(spec, film)
    pixel, index = lanes(pixels, spp)
    per_seed = []
    for seed in range(seeds):
        u = draw(s, pixel, index, seed=seed, pattern="2121")
        values, truth = integrands(u)
        per_seed.append({k: float(np.mean(v)) for k, v in values.items()})
    worst = 0.0
    for k, t in truth.items():
        est = np.array([p[k] for p in per_seed])
        se = est.std(ddof=1) / np.sqrt(seeds)
        z = abs(est.mean() - t) / max(se, 1e-12)
        assert z < sigmas, f"{k}: mean {est.mean():.6f} vs {t} (se {se:.2e}, z {z:.1f})"
        worst = max(worst, z)
    return worst


def smooth(x, y):
    """A smooth, non-separable integrand on [0, 1)^2 with integral e - 2."""
    return x * np.exp(x * y)


SMOOTH_INTEGRAL = np.e - 2


def rmse(spec, counts, film=None, pixels=1024, dimension=0, seeds=1) -> np.ndarray:
    """RMS error of the estimate of :func:`smooth` with n samples per pixel (the 2D draw
    at ``dimension``), over ``pixels`` pixels and ``seeds`` seeds, for every n in
    ``counts``. Pixels are independent replicates for per-pixel sequences; for those
    spread over the image, which one seed randomises as a whole, average over seeds."""
    out = []
    for n in counts:
        s = make({**spec, "sample_count": n}, film)
        pixel, index = lanes(pixels, n)
        err = []
        for seed in range(seeds):
            x, y = draw(s, pixel, index, seed=seed, dimension=dimension, pattern="2")
            err.append(smooth(x, y).reshape(pixels, n).mean(axis=1) - SMOOTH_INTEGRAL)
        out.append(np.sqrt(np.mean(np.square(err))))
    return np.array(out)


def slope(counts, errors) -> float:
    """The exponent of a power law fitted to errors(counts), in log-log."""
    return float(np.polyfit(np.log(counts), np.log(errors), 1)[0])


def mitsuba_rmse(mi, name, counts, pixels=1024, dimension=0) -> np.ndarray:
    """:func:`rmse` for Mitsuba's sampler ``name`` (lane i: sample i % n of pixel i // n)."""
    out = []
    for n in counts:
        s = mi.load_dict({"type": name, "sample_count": n})
        s.set_samples_per_wavefront(s.sample_count())
        s.seed(0, pixels * s.sample_count())
        for _ in range(dimension // 2):
            s.next_2d()
        u = s.next_2d()
        m = s.sample_count()
        x, y = np.asarray(u.x).reshape(pixels, m), np.asarray(u.y).reshape(pixels, m)
        out.append(np.sqrt(np.mean((smooth(x, y).mean(axis=1) - SMOOTH_INTEGRAL) ** 2)))
    return np.array(out)


def check_error_slope(spec, counts, low, high, film=None, mi=None, tolerance=0.12,
                      pixels=1024, seeds=1):
    """The error slope of :func:`rmse` lies in (low, high) in the first and in a later
    dimension pair; with ``mi``, the errors are within ``tolerance`` of those of
    Mitsuba's sampler of the same name at every n (1024 replicates give each RMS error
    a relative standard error of about 3%). Returns the two slopes."""
    slopes = []
    for dimension in (0, 2):
        e = rmse(spec, counts, film, pixels, dimension, seeds)
        slopes.append(slope(counts, e))
        assert low < slopes[-1] < high, (dimension, slopes[-1], e)
        if mi is not None and dimension == 0:
            ratio = e / mitsuba_rmse(mi, spec["type"], counts)
            assert np.all(np.abs(ratio - 1) < tolerance), ratio
    return slopes


# ---------------------------------------------------------------------- rendering
def scene(sampler_spec: dict) -> dict:
    """A small scene (8 x 6 pixels, depth 4) rendered with ``sampler_spec``."""
    return {
        "type": "scene",
        "sensor": {"type": "perspective", "fov": 45,
                   "to_world": look_at([0, 0, 4], [0, 0, 0], [0, 1, 0]),
                   "film": {"type": "hdrfilm", "width": 8, "height": 6,
                            "rfilter": {"type": "box"}},
                   "sampler": sampler_spec},
        "integrator": {"type": "path", "max_depth": 4},
        "ball": {"type": "sphere", "radius": 0.8,
                 "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.7, 0.5, 0.3]}}},
        "floor": {"type": "rectangle",
                  "to_world": look_at([0, -1, 0], [0, 0, 0], [0, 0, 1]) @ scale([3, 3, 1])},
        "lamp": {"type": "sphere", "center": [1, 2, 1], "radius": 0.3,
                 "emitter": {"type": "area", "radiance": 20}},
    }


def check_render_pass_plan(spec):
    """A render with the sampler inside the path integrator's loop: 16 spp in one pass,
    in four passes of 4 or in sixteen of 1 give the same image (float32 film sums in
    another order), as the sample indices continue across passes; another seed
    another image."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sc = load_dict(scene({**spec, "sample_count": 16}))
    sc.sampler.set_film_size(*sc.film.size)
    one = render(sc, spp=16, seed=1, min_passes=1).image
    assert np.all(np.isfinite(one)) and one.max() > 0
    for kwargs in ({}, {"max_lanes": 8 * 6}):
        other = render(sc, spp=16, seed=1, **kwargs).image
        assert np.allclose(other, one, rtol=1e-5, atol=1e-6 * one.max()), kwargs
    assert np.abs(render(sc, spp=16, seed=2, min_passes=1).image - one).max() > 1e-3 * one.max()
