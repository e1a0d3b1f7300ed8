"""validation.stats against tabulated values, and against the values of the hand-written
incomplete gamma and beta functions it replaced, so that verdicts stay as they were."""
import numpy as np
import pytest

from gptrace.validation import compare
from gptrace.validation.stats import (chi2_sf, chi2_test, holm_reject, normal_sf2, t_quantile2,
                                      t_sf2, welch_t)

# Recorded from the former implementation (series and Lentz continued fractions,
# Numerical Recipes 3rd ed. §6.2, §6.4) on these inputs.
T_VALUES = [0.0, 0.5, 1.96, 3.0, 4.5, 8.0, 25.0]
T_SF2 = {
    1.0: [1.0, 0.7048327646991337, 0.30034289177603324, 0.20483276469913328,
          0.1392089745461278, 0.07916684832113102, 0.02545122269598365],
    2.5: [1.0, 0.6576979198697148, 0.16294756447281394, 0.0725760955490318,
          0.029894059008733986, 0.00765664413104344, 0.0004585938547406075],
    7.0: [1.0, 0.6324071356892842, 0.09081969536818126, 0.019942126131992553,
          0.0027983300778426307, 9.114921170875379e-05, 4.17969711765944e-08],
    30.0: [1.0, 0.62072300488513, 0.059342312896050096, 0.005389964065651914,
           9.519359392112404e-05, 6.265822475700733e-09, 1.209182238128693e-21],
    211.7: [1.0, 0.6175943958890378, 0.05130793877099775, 0.003023510779535733,
            1.1206551031752354e-05, 8.063689008324106e-14, 4.2147199986079985e-65],
    1e6: [1.0, 0.6170751876610314, 0.0499960675583576, 0.0026998625399801465,
          6.796110501032957e-06, 1.245506342664429e-15, 6.742358163844614e-138],
}
CHI2_VALUES = [0.5, 3.0, 12.0, 40.0, 150.0]
CHI2_SF = {
    1: [0.4795001221869536, 0.0832645166635503, 0.0005320055051392492,
        2.539628589470863e-10, 1.7336432457178417e-34],
    4: [0.9735009788392561, 0.5578254003710746, 0.01735126523666451,
        4.328422607120966e-08, 2.0357640909741525e-31],
    10: [0.999993388289439, 0.9814240637778593, 0.2850565003166312,
         1.694474393006736e-05, 3.727485055062531e-27],
    50: [1.0, 1.0, 0.9999999941124801, 0.8432273781737634, 6.315223256933963e-12],
    100: [1.0, 1.0, 1.0, 0.9999999875410739, 0.0009039320423539931],
}
T_QUANTILE2 = {(0.01, 3.0): 5.840909309733355, (0.01, 30.0): 2.7499956535672228,
               (1e-5, 15.0): 6.501746289709452, (0.05, 1e6): 1.959966356600101}
# compare.two_sample on seeded synthetic passes: (seed, scale) -> (p_value, p_image,
# min_p_block, passed, rel_ci99, rejected_blocks).
COMPARE = {
    (11, 1.0): (1.0, 0.6270725776807498, 0.028077487854867977, True,
                0.01115237342790041, 0),
    (12, 1.01): (0.5433193138247341, 0.27165965691236704, 0.008812300795445125, True,
                 0.014846762989813453, 0),
    (13, 1.03): (5.01385024366535e-07, 2.506925121832675e-07, 4.708036558992927e-05,
                 False, 0.01142296182007634, 1),
}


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
    assert t_sf2(np.inf, 3) == 0.0 and t_sf2(-2.0, 5) == t_sf2(2.0, 5)


def test02_values_of_the_former_implementation():
    for dof, ps in T_SF2.items():
        np.testing.assert_allclose(t_sf2(np.array(T_VALUES), dof), ps, rtol=1e-8, atol=0)
    for dof, ps in CHI2_SF.items():
        np.testing.assert_allclose(chi2_sf(np.array(CHI2_VALUES), dof), ps, rtol=1e-10)
    for (p, dof), q in T_QUANTILE2.items():
        assert t_quantile2(p, dof) == pytest.approx(q, rel=1e-9)


def test03_verdicts_of_the_former_implementation():
    def passes(rng, K, scale=1.0):
        base = 1.0 + np.linspace(0, 1, 24 * 40 * 3).reshape(24, 40, 3)
        return base * rng.gamma(2.0, 0.5, size=(K, 24, 40, 3)) * scale

    for (seed, scale), (p, p_image, min_p, passed, ci, rejected) in COMPARE.items():
        rng = np.random.default_rng(seed)
        c = compare.two_sample(passes(rng, 16, scale), passes(rng, 20))
        assert (c.passed, c.rejected_blocks) == (passed, rejected)
        np.testing.assert_allclose([c.p_value, c.p_image, c.min_p_block, c.rel_ci99],
                                   [p, p_image, min_p, ci], rtol=1e-9)


def test05_chi2_test_accepts_its_null_and_rejects_a_shift():
    rng = np.random.default_rng(0)
    expected = np.full(50, 2000.0)
    ps = [chi2_test(rng.poisson(expected), expected)[2] for _ in range(200)]
    assert 0.005 < np.mean(np.array(ps) < 0.05) < 0.12   # close to the nominal 5 %
    assert chi2_test(rng.poisson(expected * np.linspace(0.9, 1.1, 50)), expected)[2] < 1e-6


def test06_welch_t_is_calibrated():
    rng = np.random.default_rng(1)
    a, b = rng.normal(0, 1, (2000, 8)), rng.normal(0, 3, (2000, 12))
    t, dof = welch_t(a.mean(1), a.var(1, ddof=1), 8, b.mean(1), b.var(1, ddof=1), 12)
    assert abs(np.mean(t_sf2(t, dof) < 0.05) - 0.05) < 0.015


def test07_holm_controls_and_orders():
    p = np.array([0.001, 0.02, 0.04, 0.5])
    assert holm_reject(p, 0.05).tolist() == [True, False, False, False]
    assert holm_reject(np.array([0.001, 0.012, 0.02]), 0.05).tolist() == [True, True, True]
