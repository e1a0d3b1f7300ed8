"""``stratified``: Mitsuba's parameters and rounding, one sample per stratum in 1D and 2D
for every run of sample_count indices, cell centres without jitter (as Mitsuba's), and
the error slope against Mitsuba's. The properties every sampler shares (addressing,
seeds, unbiasedness, renders) are tested in test_sequence.py."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.samplers.stratified import StratifiedSampler

from .sequences import check_error_slope, draw, lanes, make, one_per_box, strata_1d

SPEC = {"type": "stratified"}


def test01_parameters_and_rounding(mi):
    """Defaults (4 samples, seed 0, jitter); sample_count rounded up to a square as in
    Mitsuba 3.9.1, with a warning naming the new count; jitter must be a boolean."""
    s = load_plugin(SPEC)
    assert isinstance(s, StratifiedSampler)
    assert (s.sample_count, s.base_seed, s.use_jitter) == (4, 0, True)
    for n in range(1, 70):
        assert make({**SPEC, "sample_count": n}).sample_count == \
            mi.load_dict({**SPEC, "sample_count": n}).sample_count(), n
    with pytest.warns(UserWarning, match="rounding to 9"):
        load_plugin({**SPEC, "sample_count": 5})
    with pytest.raises(SceneError, match="sample_count"):
        load_plugin({**SPEC, "sample_count": 0})
    with pytest.raises(SceneError, match="jitter"):
        load_plugin({**SPEC, "jitter": "maybe"})


@pytest.mark.parametrize("n", [1, 4, 9, 16])
def test02_stratified_per_run(n):
    """Each run of n consecutive indices of a pixel (the first and a later one, as a
    later pass draws) puts one sample in each of n strata (1D) and of the r x r cells
    (2D), in every dimension."""
    s = make({**SPEC, "sample_count": n})
    r = int(round(n ** 0.5))
    for offset in (0, 5 * n):
        pixel, index = lanes(16, n, offset)
        u = draw(s, pixel, index, pattern="2121")
        for p in range(16):
            v = u[:, p * n:(p + 1) * n]
            assert one_per_box(v[0], v[1], r, r) and one_per_box(v[3], v[4], r, r)
            assert strata_1d(v[2], n) and strata_1d(v[5], n)


def test03_no_jitter_gives_mitsubas_cell_centres(mi):
    """jitter=false: the 1D numbers of a pixel are the n stratum centres and the 2D ones
    the cell centres, the same sets as Mitsuba's."""
    n, pixels = 9, 8
    s = make({**SPEC, "sample_count": n, "jitter": False})
    u = draw(s, *lanes(pixels, n), pattern="21")
    ms = mi.load_dict({**SPEC, "sample_count": n, "jitter": False})
    ms.set_samples_per_wavefront(n)
    ms.seed(0, pixels * n)
    m2, m1 = ms.next_2d(), ms.next_1d()
    ref = [np.asarray(m2.x), np.asarray(m2.y), np.asarray(m1)]
    for p in range(pixels):
        sl = slice(p * n, (p + 1) * n)
        for k in range(3):
            # float32 products: the centres agree to a few ulp
            np.testing.assert_allclose(np.sort(u[k, sl]), np.sort(ref[k][sl]), atol=1e-6)


def test04_error_slope(mi):
    """RMS error of a smooth 2D integral falls as n^-1 (jittered sampling's n^(-1/2 -
    1/d) in d = 2; measured -0.99), within 12% of Mitsuba's stratified sampler."""
    check_error_slope(SPEC, [4, 16, 64, 256, 1024], -1.1, -0.9, mi=mi)
