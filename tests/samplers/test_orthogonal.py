"""``orthogonal``: Mitsuba's rounding to a prime squared and its strength parameter; the
orthogonal-array stratification of every projection (Bose, strength 2; Bush, strength
3) in every group of columns; the error slope against Mitsuba's (the shared
properties: test_sequence.py)."""
import itertools

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.samplers.orthogonal import OrthogonalSampler

from .sequences import check_error_slope, draw, lanes, make, one_per_box, strata_1d

SPEC = {"type": "orthogonal"}


def test01_parameters_and_rounding(mi):
    """sample_count becomes the square of the smallest prime p >= 2 with p^2 >= n, as in
    Mitsuba 3.9.1 (with its warning); strength defaults to 2 and must be >= 1."""
    s = load_plugin(SPEC)
    assert isinstance(s, OrthogonalSampler) and (s.sample_count, s.strength, s.p) == (4, 2, 2)
    for n in range(1, 130, 3):
        assert make({**SPEC, "sample_count": n}).sample_count == \
            mi.load_dict({**SPEC, "sample_count": n}).sample_count(), n
    with pytest.warns(UserWarning, match="rounding to 121"):
        load_plugin({**SPEC, "sample_count": 64})
    for bad in (0, -2):
        with pytest.raises(SceneError, match="strength"):
            load_plugin({**SPEC, "strength": bad})


def cells(v, p, axes):
    """The cell of each point in the p^len(axes) grid of those axes."""
    c = np.zeros(v.shape[1], np.int64)
    for a in axes:
        c = c * p + np.floor(v[a] * p).astype(np.int64)
    return c


@pytest.mark.parametrize("p", [2, 3, 5])
def test02_bose_strength_2(p):
    """Strength 2: in each run of p^2 samples, every dimension is stratified into p^2 and
    every pair of dimensions of one group of p + 1 columns into the p x p grid (also in
    the next group, drawn past the first)."""
    n = p * p
    s = make({**SPEC, "sample_count": n})
    dims = 2 * (p + 1)
    for offset in (0, 2 * n):
        u = draw(s, *lanes(6, n, offset), pattern="1" * dims)
        for q in range(6):
            v = u[:, q * n:(q + 1) * n]
            for d in range(dims):
                assert strata_1d(v[d], n)
            for group in (range(p + 1), range(p + 1, dims)):
                for a, b in itertools.combinations(group, 2):
                    assert one_per_box(v[a], v[b], p, p), (a, b)


def test03_bush_strength_3():
    """Strength 3 (p = 3, 27 rows): every triple of the p columns of a group falls one
    per cell of the 3 x 3 x 3 grid, and each dimension into 27 strata, over a run of 27."""
    p, rows = 3, 27
    s = make({**SPEC, "sample_count": 9, "strength": 3})
    assert (s.sample_count, s.rows) == (9, rows)
    u = draw(s, *lanes(4, rows), pattern="1" * 6)
    for q in range(4):
        v = u[:, q * rows:(q + 1) * rows]
        for d in range(6):
            assert strata_1d(v[d], rows)
        for group in (range(3), range(3, 6)):
            assert len(np.unique(cells(v, p, list(group)))) == rows


def test04_error_slope(mi):
    """Measured slope -0.80 on the smooth integrand (Mitsuba's: -0.80): correlated
    multi-jittering in the OA's projections, with the rate of multijitter."""
    check_error_slope(SPEC, [4, 9, 25, 49, 121, 361, 961], -0.9, -0.7, mi=mi)
