"""``volpathmis``: its parameters and the algebra of its spectral MIS weights. Media are
tested in ``tests/media/test_closed_forms.py`` (Beer–Lambert, single scattering, white
furnace) and against Mitsuba's ``volpathmis`` on the suite's ``volpathmis-*`` scenes
(``tests/test_validation.py``)."""
import numpy as np
import pytest

from gptrace.backend import Array3f, Bool, Float
from gptrace.errors import SceneError
from gptrace.integrators.common import UINT32_MAX
from gptrace.integrators.volpathmis import VolpathMisIntegrator, mis, ones, update
from gptrace.loader import load_plugin


def matrix(values) -> tuple:
    """A lane-per-row (lanes, 3, 3) array as the integrator's tuple of rows."""
    values = np.asarray(values, np.float32)
    return tuple(Array3f(*[Float(values[:, i, j]) for j in range(3)]) for i in range(3))


def as_numpy(P) -> np.ndarray:
    return np.stack([np.array(row).T for row in P], axis=1)  # (lanes, i, j)


def test01_create():
    v = load_plugin({"type": "volpathmis"})
    assert isinstance(v, VolpathMisIntegrator)
    assert (v.max_depth, v.rr_depth, v.hide_emitters) == (UINT32_MAX, 5, False)
    v = load_plugin({"type": "volpathmis", "max_depth": 4, "rr_depth": 2,
                     "hide_emitters": True})
    assert (v.max_depth, v.rr_depth, v.hide_emitters) == (4, 2, True)
    with pytest.raises(SceneError, match="max_depth must be -1"):
        load_plugin({"type": "volpathmis", "max_depth": -3})


def test02_update_multiplies_densities_over_values():
    """``P[i][j] * p[j] / f[i]``, with ratios that are not finite set to 0."""
    rng = np.random.default_rng(1)
    P0 = rng.uniform(0.1, 2.0, (16, 3, 3))
    p = rng.uniform(0.1, 2.0, (16, 3))
    f = rng.uniform(0.1, 2.0, (16, 3))
    f[0, 1] = 0.0  # a channel without contribution: its row becomes 0
    active = np.arange(16) % 4 != 3
    P = update(matrix(P0), Array3f(*[Float(p[:, j]) for j in range(3)]),
               Array3f(*[Float(f[:, i]) for i in range(3)]), Bool(active))
    with np.errstate(divide="ignore"):
        expected = P0 * p[:, None, :] / f[:, :, None]
    expected[~np.isfinite(expected)] = 0.0
    expected[~active] = P0[~active]
    np.testing.assert_allclose(as_numpy(P), expected, rtol=1e-6)
    assert np.all(as_numpy(P)[0, 1] == 0)


def test03_one_channel_density_reduces_to_the_plain_estimator():
    """Where every channel would have sampled the path with the same density p, the
    weight is f / p, the estimator of ``volpath`` for a grey medium."""
    p, f = 0.37, [0.2, 0.5, 0.9]
    P = update(ones(1), Float(p), Array3f(*f), True)
    np.testing.assert_allclose(np.array(mis(P))[:, 0], np.array(f) / p, rtol=1e-6)


def test04_two_strategy_weights_sum_to_one():
    """``mis(P, Q)`` is the balance heuristic over both strategies and all channels: the
    implied weight of each strategy, ``Σ_j P[i][j] / Σ_j (P + Q)[i][j]``, sums to 1."""
    rng = np.random.default_rng(2)
    P, Q = matrix(rng.uniform(0, 3, (32, 3, 3))), matrix(rng.uniform(0, 3, (32, 3, 3)))
    both = np.array(mis(P, Q))
    w_p = both / np.array(mis(P))
    w_q = both / np.array(mis(Q))
    np.testing.assert_allclose(w_p + w_q, 1.0, rtol=1e-5)
    zero = tuple(Array3f(0.0, 0.0, 0.0) for _ in range(3))
    assert np.all(np.array(mis(zero)) == 0)
