"""``sobol``: the generator matrices against SciPy's Sobol' sequence (Joe–Kuo direction
numbers); every power-of-two prefix of a pixel's samples is a (0, m, 2)-net in every
dimension pair, wherever a pass starts; the error slope of each randomisation; with
``dimensions`` K, every prefix is a net of the t-value of Sobol' dimensions 0 to K - 1
in them, and integrands coupling the pixel and a later draw converge faster (the shared
properties: test_sequence.py)."""
import itertools

import numpy as np
import pytest

from gptrace.backend import UInt32, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.samplers.sobol import SobolSampler
from gptrace.samplers.sobol_matrices import MATRICES, byte_table, sobol_bits, sobol_bits_lanes

from .sequences import (SMOOTH_INTEGRAL, check_error_slope, draw, is_net, lanes, make,
                        slope, smooth, strata_1d)

SPEC = {"type": "sobol"}
RANDOMIZATIONS = ["fastowen", "owen", "permutedigits"]


def test01_matrices_match_scipy():
    """Every dimension from Joe and Kuo's numbers is SciPy's unscrambled Sobol' points
    (which SciPy enumerates in Gray-code order: its point k is index k ^ (k >> 1)), to
    SciPy's 30 bits, for the first 2^16 points, from the matrix of literals and from the
    byte tables alike."""
    qmc = pytest.importorskip("scipy.stats.qmc")
    k = np.arange(1 << 16, dtype=np.uint32)
    dims = MATRICES.shape[0]
    ref = qmc.Sobol(d=dims, scramble=False).random_base2(16)
    gray = UInt32(k ^ (k >> 1))
    literal = [sobol_bits(gray, dim) for dim in range(dims)]
    table = byte_table()
    tables = [sobol_bits_lanes(table, gray, UInt32(np.full(len(k), dim, np.uint32)))
              for dim in range(dims)]
    dr.eval(literal, tables)  # one kernel
    for dim in range(dims):
        want = np.round(ref[:, dim] * 2.0 ** 30).astype(np.uint64)
        for bits in (literal[dim], tables[dim]):
            np.testing.assert_array_equal(np.asarray(bits).astype(np.uint64) >> 2, want)


def test02_parameters():
    s = load_plugin(SPEC)
    assert isinstance(s, SobolSampler) and (s.sample_count, s.randomization) == (4, "fastowen")
    assert load_plugin({**SPEC, "randomization": "Owen"}).randomization == "owen"
    with pytest.raises(SceneError, match="randomization 'none'"):
        load_plugin({**SPEC, "randomization": "none"})
    assert load_plugin(SPEC).dimensions == 2
    for k in (1, MATRICES.shape[0] + 1):
        with pytest.raises(SceneError, match="dimensions must be in"):
            load_plugin({**SPEC, "dimensions": k})


@pytest.mark.parametrize("randomization", RANDOMIZATIONS)
def test03_every_prefix_is_a_net(randomization):
    """For 8 pixels of 256 samples: the first 2^m samples, m = 0..8, are a (0, m, 2)-net
    in each 2D draw (dimensions 0-1, 3-4, 5-6) and stratified into 2^m in the 1D draw;
    so are the 2^m samples of a pass that starts at a multiple of 2^m."""
    s = make({**SPEC, "randomization": randomization})
    spp = 256
    u = draw(s, *lanes(8, spp), pattern="2122")
    for p in range(8):
        v = u[:, p * spp:(p + 1) * spp]
        for m in range(9):
            for start in {0, (3 << m) % spp}:
                w = v[:, start:start + (1 << m)]
                for a in (0, 3, 5):
                    assert is_net(w[a], w[a + 1], m), (p, m, start, a)
                assert strata_1d(w[2], 1 << m)


def test04_later_runs_are_nets():
    """Sample indices far from 0 (a pass offset of 2^20) still give nets: the shuffle
    maps aligned blocks onto aligned blocks."""
    s = make(SPEC)
    u = draw(s, *lanes(4, 64, 1 << 20), pattern="22")
    for p in range(4):
        v = u[:, p * 64:(p + 1) * 64]
        assert is_net(v[0], v[1], 6) and is_net(v[2], v[3], 6)


def test05_error_slope():
    """Measured slope -1.39 with Owen scrambling (the scrambled-net rate n^-3/2 for
    smooth integrands, approached from above at these n) and -1.00 with the digital
    shift (permutedigits), against the independent sampler's -0.50."""
    counts = [4, 16, 64, 256, 1024]
    for randomization in ("fastowen", "owen"):
        check_error_slope({**SPEC, "randomization": randomization}, counts, -1.5, -1.3)
    check_error_slope({**SPEC, "randomization": "permutedigits"}, counts, -1.1, -0.9)
    check_error_slope({"type": "independent"}, counts, -0.55, -0.45)


def t_value(points: np.ndarray, m: int) -> int:
    """The smallest t for which the 2^m points (dimensions, 2^m) in [0, 1) are a
    (t, m, s)-net in base 2: every elementary interval of volume 2^(t - m), of every
    shape 2^-k_1 x ... x 2^-k_s, holds 2^t of them."""
    s = points.shape[0]
    for t in range(m + 1):
        ok = True
        for ks in itertools.product(range(m - t + 1), repeat=s):
            if sum(ks) != m - t:
                continue
            cell = np.zeros(points.shape[1], np.int64)
            for x, k in zip(points, ks):
                cell = (cell << k) + np.floor(x * (1 << k)).astype(np.int64)
            if np.bincount(cell, minlength=1 << (m - t)).max() != 1 << t:
                ok = False
                break
        if ok:
            return t
    return m


def sobol_points(n: int, dims: int) -> np.ndarray:
    """The first n unscrambled Sobol' points in dimensions 0 to dims - 1."""
    a = UInt32(np.arange(n, dtype=np.uint32))
    return np.array([np.asarray(sobol_bits(a, j)).astype(np.float64) / 2.0 ** 32
                     for j in range(dims)])


@pytest.mark.parametrize("dimensions,randomization", [(4, "fastowen"), (4, "owen"),
                                                      (7, "fastowen")])
def test06_joint_set_is_a_net(dimensions, randomization):
    """With ``dimensions`` K, the first 2^m samples of a pixel, and the 2^m of a pass
    that starts at a multiple of 2^m, m = 0..8, are in the draws' first K dimensions (a
    path's pattern: 2D, 2D, 1D, 2D) a net of the t-value of the unscrambled Sobol'
    points in dimensions 0 to K - 1 (a nested scramble maps elementary intervals onto
    elementary intervals), and so is each draw; the pixel pair stays a (0, m, 2)-net.
    The dimensions past K are padded: the 2D draw at K is a (0, m, 2)-net too."""
    spp = 256
    s = make({**SPEC, "randomization": randomization, "dimensions": dimensions})
    u = draw(s, *lanes(2, spp), pattern="22122")
    ref = sobol_points(spp, dimensions)
    groups = [range(dimensions), (0, 1), (2, 3), (5, 6)]
    pad = min(d for d in (0, 2, 5, 7) if d >= dimensions)  # the first padded 2D draw
    for m in range(9):
        want = [t_value(ref[[j for j in g if j < dimensions]][:, :1 << m], m)
                for g in groups if g[0] < dimensions]
        assert want[1] == 0
        for p in range(2):
            v = u[:, p * spp:(p + 1) * spp]
            for start in {0, (3 << m) % spp}:
                w = v[:, start:start + (1 << m)]
                got = [t_value(w[[j for j in g if j < dimensions]], m)
                       for g in groups if g[0] < dimensions]
                assert got == want, (m, p, start, got, want)
                assert is_net(w[pad], w[pad + 1], m), (m, p, start)


def test07_joint_error_slope():
    """An integrand of the pixel's x and the next draw's x (dimensions 0 and 2):
    padding pairs two stratified sets at random, a Latin hypercube, whose error on a
    non-separable integrand falls as n^-1/2 only (measured -0.54); the joint set of
    four dimensions stratifies them together, a (1, m, 2)-net for most m (measured
    -1.31); the pixel pair itself keeps its rate (-1.38)."""
    counts = [4, 16, 64, 256]
    pixels = 512

    def error(spec, a, b):
        out = []
        for n in counts:
            s = make({**spec, "sample_count": n})
            u = draw(s, *lanes(pixels, n), pattern="22")
            f = smooth(u[a], u[b]).reshape(pixels, n).mean(axis=1)
            out.append(np.sqrt(np.mean((f - SMOOTH_INTEGRAL) ** 2)))
        return slope(counts, out)

    assert -0.6 < error(SPEC, 0, 2) < -0.4
    assert error({**SPEC, "dimensions": 4}, 0, 2) < -1.2
    assert error({**SPEC, "dimensions": 4}, 0, 1) < -1.2
