"""Reconstruction filters: weights against Mitsuba's, and standard errors that stay right
when the weights go negative (mitchell, catmullrom, lanczos)."""
import numpy as np
import pytest

from gptrace.backend import Float
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.render.accumulator import Accumulator
from gptrace.render.passes import PassSpec, PassSums

FILTERS = [{"type": "box"}, {"type": "tent", "radius": 1.5}, {"type": "mitchell"},
           {"type": "mitchell", "B": 0.2, "C": 0.7}, {"type": "catmullrom"},
           {"type": "lanczos"}, {"type": "lanczos", "lobes": 2}]


def _filter(d):
    return load_plugin({"type": "hdrfilm", "width": 4, "height": 4, "rfilter": d}).rfilter


@pytest.mark.parametrize("d", FILTERS, ids=lambda d: "-".join(map(str, d.values())))
def test01_weights_match_mitsuba(mi, d):
    """w(x) and the radius on random x in [-3.5, 3.5] and at the lobe ends. Largest
    difference 1.8e-6 (mitchell B=0.2, C=0.7: Mitsuba folds the cubic's terms in another
    order), the others 0; measured on an AMD EPYC (AVX2), znver3 code and the forced
    GPTRACE_LLVM_TARGET=avx2 alike (not measured on AVX-512)."""
    x = np.concatenate([[0.0, 0.5, 1.0, 2.0, -2.0, 3.0, 1e-9],
                        np.random.default_rng(1).uniform(-3.5, 3.5, 20000)])
    ours, theirs = _filter(d), mi.load_dict(d)
    assert ours.radius == theirs.radius()
    np.testing.assert_allclose(np.array(ours.eval(Float(x))),
                               np.array(theirs.eval(mi.Float(x))), rtol=0, atol=1e-5)


def test02_negative_lobes_exist():
    """The three filters are negative where their theory says: mitchell and catmullrom
    between 1 and 2, lanczos(3) between 1 and 2 and positive again between 2 and 3."""
    x = Float([1.5, 2.5])
    assert np.all(np.array(_filter({"type": "mitchell"}).eval(x))[:1] < 0)
    assert np.all(np.array(_filter({"type": "catmullrom"}).eval(x))[:1] < 0)
    lz = np.array(_filter({"type": "lanczos"}).eval(x))
    assert lz[0] < 0 < lz[1]


def test03_bad_lobes_rejected():
    with pytest.raises(SceneError, match=r"rfilter 'lanczos'.*lobes must be >= 1 \(got 0\)"):
        _filter({"type": "lanczos", "lobes": 0})


def test04_stderr_of_ratio_from_pass_sums():
    """The accumulator's standard error is the ratio estimator's, computed from the
    passes' sums: sqrt(N / (N - Σn²/N) Σ_k (A_k - R B_k)²) / |ΣB|, here on passes of
    unequal spp whose weight sums B_k come near 0 and below (as negative lobes allow)."""
    film = load_plugin({"type": "hdrfilm", "width": 3, "height": 2,
                        "rfilter": {"type": "lanczos"}})
    rng = np.random.default_rng(3)
    spp = [3, 5, 2, 7, 4]
    acc = Accumulator(film, 1)
    A, B = [], []
    for k, n in enumerate(spp):
        w = rng.normal(0.3 * n, 0.8, (6, 1))
        a = w * 2.0 + rng.normal(0.0, 1.0, (6, 3))
        A.append(a), B.append(w)
        buf = np.concatenate([a, w], axis=1).astype(np.float32).reshape(1, -1)
        acc.add(PassSums(PassSpec(k, 0, n, sum(spp[:k])), buf, np.zeros((3, 6), np.uint32)))
    A, B = np.array(A, np.float32).astype(np.float64), np.array(B, np.float32).astype(np.float64)
    R = A.sum(0) / B.sum(0)
    N, n2 = sum(spp), sum(n * n for n in spp)
    se = np.sqrt(N / (N - n2 / N) * ((A - R * B) ** 2).sum(0)) / np.abs(B.sum(0))
    np.testing.assert_allclose(acc.image().reshape(6, 3), R, rtol=1e-12)
    np.testing.assert_allclose(acc.stderr().reshape(6, 3), se, rtol=1e-4)


def _scene(rfilter):
    """A 12 x 12 image of an emitting and a diffuse sphere in front of a constant sky:
    edges, where a filter's negative lobes matter."""
    return {"type": "scene", "integrator": {"type": "path", "max_depth": 3},
            "sensor": {"type": "perspective", "fov": 45,
                       "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 4],
                                             [0, 0, 0, 1.0]]),
                       "film": {"type": "hdrfilm", "width": 12, "height": 12,
                                "rfilter": rfilter},
                       "sampler": {"type": "independent"}},
            "sky": {"type": "constant", "radiance": {"type": "rgb", "value": 0.5}},
            "lamp": {"type": "sphere", "radius": 0.5, "center": [0.6, 0.3, 0.0],
                     "emitter": {"type": "area", "radiance": {"type": "rgb", "value": 4.0}}},
            "ball": {"type": "sphere", "radius": 0.7, "center": [-0.5, -0.2, 0.3]}}


@pytest.mark.parametrize("rfilter", ["box", "mitchell", "catmullrom", "lanczos"])
def test05_stderr_matches_spread_of_independent_renders(rfilter):
    """The mean squared standard error a render reports matches the variance of the
    pixel across 48 independent renders (8 spp in 4 passes each), pooled over the
    pixels that vary. Measured (AMD EPYC, AVX2; the same with the forced avx2 target):
    ratios 0.94 to 0.97 for the four filters;
    the spread of pass images, the estimator before, gave 2.26 with lanczos (24 renders).
    The bounds allow for the noise of 48 renders and the delta method's bias at 2 spp a
    pass."""
    scene = load_dict(_scene({"type": rfilter}))
    runs = [render(scene, spp=8, seed=k, min_passes=4) for k in range(48)]
    images = np.stack([r.image for r in runs])
    reported = (np.stack([r.stderr for r in runs]) ** 2).mean(axis=0)
    spread = images.var(axis=0, ddof=1)
    varies = spread > 1e-6
    ratio = reported[varies].sum() / spread[varies].sum()
    assert varies.sum() > 100 and 0.7 < ratio < 1.3, ratio
