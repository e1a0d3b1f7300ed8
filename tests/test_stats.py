"""The special functions and tests of validation.stats against tabulated values."""
import numpy as np

from gptrace.validation.stats import (betainc, chi2_sf, chi2_test, holm_reject, normal_sf2,
                                      t_quantile2, t_sf2, welch_t)


def test01_tail_probabilities_match_tables():
    # χ² critical values at α = 0.05 (1, 10 dof) and 0.001 (100 dof)
    assert abs(chi2_sf(3.841459, 1) - 0.05) < 1e-6
    assert abs(chi2_sf(18.30704, 10) - 0.05) < 1e-6
    assert abs(chi2_sf(149.4493, 100) - 0.001) < 1e-6
    # Student t two-sided 5 % points, and the normal limit
    assert abs(t_sf2(12.7062, 1) - 0.05) < 1e-5
    assert abs(t_sf2(2.22814, 10) - 0.05) < 1e-5
    assert abs(t_sf2(1.959964, 1e9) - normal_sf2(1.959964)) < 1e-6
    assert abs(t_quantile2(0.01, 10) - 3.169273) < 1e-5
    assert abs(betainc(2, 3, 0.4) - 0.5248) < 1e-12   # closed form 6x²(1/2 - 2x/3 + x²/4)


def test02_chi2_test_accepts_its_null_and_rejects_a_shift():
    rng = np.random.default_rng(0)
    expected = np.full(50, 2000.0)
    ps = [chi2_test(rng.poisson(expected), expected)[2] for _ in range(200)]
    assert 0.005 < np.mean(np.array(ps) < 0.05) < 0.12   # close to the nominal 5 %
    assert chi2_test(rng.poisson(expected * np.linspace(0.9, 1.1, 50)), expected)[2] < 1e-6


def test03_welch_t_is_calibrated():
    rng = np.random.default_rng(1)
    pvals = []
    for _ in range(2000):
        a, b = rng.normal(0, 1, 8), rng.normal(0, 3, 12)
        t, dof = welch_t(a.mean(), a.var(ddof=1), 8, b.mean(), b.var(ddof=1), 12)
        pvals.append(t_sf2(float(t), float(dof)))
    assert abs(np.mean(np.array(pvals) < 0.05) - 0.05) < 0.015


def test04_holm_controls_and_orders():
    p = np.array([0.001, 0.02, 0.04, 0.5])
    assert holm_reject(p, 0.05).tolist() == [True, False, False, False]
    assert holm_reject(np.array([0.001, 0.012, 0.02]), 0.05).tolist() == [True, True, True]
