"""``multijitter``: Mitsuba 3.9.1's rounding of sample_count, stratification in the 2D
cells and in both 1D projections for every run, and the error slope against Mitsuba's
(the shared properties: test_sequence.py)."""
import pytest

from gptrace.loader import load_plugin
from gptrace.samplers.multijitter import MultijitterSampler

from .sequences import check_error_slope, draw, lanes, make, one_per_box, strata_1d

SPEC = {"type": "multijitter"}


def test01_parameters_and_rounding(mi):
    """sample_count is rounded up to n_x n_y with n_y = floor(sqrt(n)) and n_x =
    ceil(n / n_y), as Mitsuba 3.9.1 rounds it, with its warning."""
    s = load_plugin(SPEC)
    assert isinstance(s, MultijitterSampler) and s.sample_count == 4 and s.use_jitter
    for n in range(1, 70):
        assert make({**SPEC, "sample_count": n}).sample_count == \
            mi.load_dict({**SPEC, "sample_count": n}).sample_count(), n
    with pytest.warns(UserWarning, match="rounded up to 6"):
        load_plugin({**SPEC, "sample_count": 5})


@pytest.mark.parametrize("n", [2, 6, 12, 16, 20])
def test02_multi_jittered(n):
    """Each run of n indices (first and later) puts one point in each cell of the
    n_x x n_y grid and one in each of the n strata of both axes; 1D draws are stratified
    into n; with jitter or without."""
    for jitter in (True, False):
        s = make({**SPEC, "sample_count": n, "jitter": jitter})
        for offset in (0, 3 * n):
            pixel, index = lanes(8, n, offset)
            u = draw(s, pixel, index, pattern="212")
            for p in range(8):
                v = u[:, p * n:(p + 1) * n]
                for x, y in ((v[0], v[1]), (v[3], v[4])):
                    assert one_per_box(x, y, s.nx, s.ny)
                    assert strata_1d(x, n) and strata_1d(y, n)
                assert strata_1d(v[2], n)


def test03_error_slope(mi):
    """Measured slope -0.79 (Mitsuba's: -0.80): the correlated shuffle gives every cell
    of a row the same sub-stratum, so on a non-separable integrand the errors of a row
    add up and the rate is n^-3/4 rather than jittered sampling's n^-1."""
    check_error_slope(SPEC, [4, 16, 64, 256, 1024], -0.9, -0.7, mi=mi)
