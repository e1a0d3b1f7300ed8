"""``ldsampler``: Mitsuba's rounding to 4^k; every 2D draw of a run is a (0, 2k, 2)-net
and every 1D draw stratified; positions inside the strata independent across dimensions
(unlike Mitsuba 3.9.1's); the error slope against Mitsuba's (the shared properties:
test_sequence.py)."""
import numpy as np
import pytest

from gptrace.loader import load_plugin
from gptrace.samplers.ldsampler import LowDiscrepancySampler

from .sequences import check_error_slope, draw, is_net, lanes, make, strata_1d

SPEC = {"type": "ldsampler"}


def test01_parameters_and_rounding(mi):
    """sample_count rounded up to a power of two that is a square, as Mitsuba 3.9.1 does
    (with its warning)."""
    s = load_plugin(SPEC)
    assert isinstance(s, LowDiscrepancySampler) and s.sample_count == 4
    for n in range(1, 300, 7):
        assert make({**SPEC, "sample_count": n}).sample_count == \
            mi.load_dict({**SPEC, "sample_count": n}).sample_count(), n
    with pytest.warns(UserWarning, match="rounding to 64"):
        load_plugin({**SPEC, "sample_count": 17})


@pytest.mark.parametrize("n", [4, 16, 64, 256])
def test02_nets(n):
    """Each run of n = 4^k indices (first and later) is a (0, 2k, 2)-net in every 2D draw
    and stratified into n in every 1D draw."""
    m = n.bit_length() - 1
    s = make({**SPEC, "sample_count": n})
    for offset in (0, 7 * n):
        u = draw(s, *lanes(4, n, offset), pattern="2122")
        for p in range(4):
            v = u[:, p * n:(p + 1) * n]
            for a in (0, 3, 5):
                assert is_net(v[a], v[a + 1], m)
            assert strata_1d(v[2], n)


def test03_strata_positions_independent_across_dimensions(mi):
    """Whether two 1D draws both lie in the lower half of their 1/16 strata: chance 1/4.
    Mitsuba 3.9.1's ldsampler xors every 1D draw of a pixel with the same word, so the
    positions inside the strata repeat and the chance is that of one draw alone (1/2);
    here each dimension has its own shift (within 5 standard errors of 1/4 over 4096
    pixels)."""
    n, pixels = 16, 4096

    def both_low(a, b):
        return np.mean((np.mod(n * a, 1) < 0.5) & (np.mod(n * b, 1) < 0.5))

    u = draw(make({**SPEC, "sample_count": n}), *lanes(pixels, n), pattern="1111")
    # All n samples of a pixel share their shift, so pixels are the replicates.
    assert abs(both_low(u[0], u[2]) - 0.25) < 5 * np.sqrt(0.25 * 0.75 / pixels)
    ms = mi.load_dict({**SPEC, "sample_count": n})
    ms.set_samples_per_wavefront(n)
    ms.seed(0, pixels * n)
    m = [np.asarray(ms.next_1d()) for _ in range(3)]
    assert both_low(m[0], m[2]) == pytest.approx(np.mean(np.mod(n * m[0], 1) < 0.5))


def test04_error_slope(mi):
    """Measured slope -1.01 (Mitsuba's: -1.01): a random digital shift of a (0, m, 2)-net
    integrates smooth functions with error O(log n / n)."""
    check_error_slope(SPEC, [4, 16, 64, 256, 1024], -1.1, -0.9, mi=mi)
