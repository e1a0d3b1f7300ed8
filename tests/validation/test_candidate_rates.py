"""The candidate calibration (validation/calibrate.py, candidate_rates): its rates are
well formed, a gross bias is rejected as predicted, and ``gptrace render`` as a command
gives the callable's verdicts at the same seeds."""
import math

import pytest

from gptrace.validation import calibrate
from gptrace.validation.calibrate import ALPHAS, candidate_rates, mean_test_power


def test_mean_test_power_is_the_tests_size_without_bias_and_grows_with_it():
    # At bias 0 the noncentral t is the central one: power = the level α/2.
    assert mean_test_power(0.0, 0.01, 14, alpha=0.01) == pytest.approx(0.005, rel=1e-6)
    powers = [mean_test_power(b, 0.01, 14) for b in (0.01, 0.02, 0.03, 0.05, 0.08, -0.08)]
    assert powers[:5] == sorted(powers[:5]) and powers[4] > 0.99
    assert powers[5] == pytest.approx(powers[4], rel=1e-9)   # two-sided


def test_candidate_rates_runs_and_the_command_agrees_with_the_callable():
    trials = 3
    out = candidate_rates(trials=trials, scales=(1.3,), command_trials=1,
                          settings={"passes": 4})
    null = out["null"]
    assert set(null["false_rejection"]) == {str(a) for a in ALPHAS}
    for a, rate in null["false_rejection"].items():
        assert rate * trials == pytest.approx(round(rate * trials))
        assert rate == sum(p <= float(a) for p in null["p_values"]) / trials
        assert null["binomial_se"][a] == pytest.approx(math.sqrt(float(a) * (1 - float(a))
                                                                 / trials))
    # 30% too bright is some 10 standard errors at 4 passes: rejected every time, and
    # the prediction from the measured interval says so.
    p = out["power"]["1.3"]
    assert p["rejection_rate"] == 1.0 and p["predicted_by_mean_test"] > 0.99
    assert p["mean_rel_diff"] == pytest.approx(0.3, abs=0.05)
    # gptrace render in another process renders the callable's images (to float32
    # rounding in the EXR): the same p-value and verdict, and its stderr layer states
    # the variance the passes show (a ratio near 1; 4 passes leave it loose).
    c = out["command"]
    assert c["same_verdicts"] == 1 and c["max_abs_p_difference"] < 1e-4
    assert 0.5 < c["mean_stated_variance_ratio"] < 2
    assert "{out}" in calibrate.gptrace_render_template()


def test_too_many_trials_are_refused():
    with pytest.raises(ValueError, match="reference's seeds"):
        candidate_rates(trials=600, settings={"passes": 8})
    with pytest.raises(ValueError, match="command trials"):
        candidate_rates(trials=2, command_trials=3)
