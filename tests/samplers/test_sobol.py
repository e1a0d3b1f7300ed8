"""``sobol``: the generator matrices against SciPy's Sobol' sequence (Joe–Kuo direction
numbers); every power-of-two prefix of a pixel's samples is a (0, m, 2)-net in every
dimension pair, wherever a pass starts; the error slope of each randomisation (the
shared properties: test_sequence.py)."""
import numpy as np
import pytest

from gptrace.backend import UInt32
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.samplers.sobol import SobolSampler
from gptrace.samplers.sobol_matrices import MATRICES, sobol_bits

from .sequences import check_error_slope, draw, is_net, lanes, make, strata_1d

SPEC = {"type": "sobol"}
RANDOMIZATIONS = ["fastowen", "owen", "permutedigits"]


def test01_matrices_match_scipy():
    """Dimensions 0 and 1 from Joe and Kuo's numbers are SciPy's unscrambled Sobol'
    points (which SciPy enumerates in Gray-code order: its point k is index k ^ (k >> 1)),
    to SciPy's 30 bits, for the first 2^16 points."""
    qmc = pytest.importorskip("scipy.stats.qmc")
    k = np.arange(1 << 16, dtype=np.uint32)
    ref = qmc.Sobol(d=2, scramble=False).random_base2(16)
    gray = UInt32(k ^ (k >> 1))
    for dim in range(MATRICES.shape[0]):
        bits = np.asarray(sobol_bits(gray, dim)).astype(np.uint64)
        np.testing.assert_array_equal(bits >> 2, np.round(ref[:, dim] * 2.0 ** 30).astype(np.uint64))


def test02_parameters():
    s = load_plugin(SPEC)
    assert isinstance(s, SobolSampler) and (s.sample_count, s.randomization) == (4, "fastowen")
    assert load_plugin({**SPEC, "randomization": "Owen"}).randomization == "owen"
    with pytest.raises(SceneError, match="randomization 'none'"):
        load_plugin({**SPEC, "randomization": "none"})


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
