"""Phase functions: pointwise against Mitsuba's (eval, pdf, and sample on the same
uniform numbers, 10⁴ random inputs), χ² of sampling against the density, and the
bounds of ``hg``'s g; ``rayleigh``'s sampled cosines against its CDF."""
import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin

from ..adapters import (array3, assert_phase_matches_mitsuba, chi2_p_value, frame_towards,
                        medium_interactions, numpy3, random_directions, uniform)
from ..adapters import ALPHA

PHASES = [{"type": "isotropic"}, {"type": "hg", "g": 0.7}, {"type": "hg", "g": -0.4},
          {"type": "rayleigh"}, {"type": "hg", "g": 0.0}]
N = 10_000


@pytest.mark.parametrize("d", PHASES, ids=lambda d: f"{d['type']}{d.get('g', '')}")
def test01_pointwise_against_mitsuba(mi, d):
    """eval and pdf at random (wi, wo), and sample at random (wi, u1, u2): the same
    direction, weight and pdf as Mitsuba's plugin."""
    assert_phase_matches_mitsuba(mi, load_plugin(d), mi.load_dict(d), random_directions(N, 1))


def phase_samples(phase, wi, n=200_000, seed=5):
    u1, u2 = uniform(n, seed)
    wo, _, _ = phase.sample(medium_interactions(np.broadcast_to(wi, (n, 3)))[0], u1, u2)
    dr.eval(wo)
    return numpy3(wo)


def phase_pdf(phase, wi):
    return lambda w: phase.eval_pdf(
        medium_interactions(np.broadcast_to(wi, (dr.width(w), 3)))[0], w)[1]


WI = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
#: Bins in (φ, cos θ) about -wi, fine in cos θ where hg's density is steep.
RES = (24, 48)


@pytest.mark.parametrize("d", PHASES[:4], ids=lambda d: f"{d['type']}{d.get('g', '')}")
def test02_sampling_chi2(d):
    """Sampled directions follow the density, for one incident direction, histogrammed
    about -wi (where hg concentrates)."""
    phase = load_plugin(d)
    assert chi2_p_value(phase_samples(phase, WI), phase_pdf(phase, WI), RES,
                        frame=frame_towards(-WI), what=d["type"]) > ALPHA


def test02b_chi2_power():
    """The test tells g = 0.7 from g = 0.65."""
    samples = phase_samples(load_plugin({"type": "hg", "g": 0.7}), WI)
    wrong = phase_pdf(load_plugin({"type": "hg", "g": 0.65}), WI)
    assert chi2_p_value(samples, wrong, RES, frame=frame_towards(-WI)) < 1e-6


def test03_normalised():
    """∫ p dω = 1 (a Riemann sum in (φ, cos θ) about -wi) for strongly peaked g."""
    for g in (0.9, -0.9):
        phase = load_plugin({"type": "hg", "g": g})
        mu = np.linspace(-1, 1, 4001)
        wo = np.stack([np.sqrt(1 - mu ** 2), np.zeros_like(mu), mu], axis=1)
        up = medium_interactions(np.tile([0, 0, 1.0], (len(mu), 1)))[0]
        p = np.asarray(phase.eval_pdf(up, array3(wo))[0])
        assert abs(2 * np.pi * np.trapezoid(p, mu) - 1) < 1e-3


def test04_bad_g(mi):
    """g outside (-1, 1) is an error naming the plugin and the value, as in Mitsuba;
    the default g is Mitsuba's."""
    for g in (1.0, -1.0, 1.5):
        with pytest.raises(SceneError, match=rf"phase 'hg': .*g must lie in \(-1, 1\) \(got {g}\)"):
            load_plugin({"type": "hg", "g": g})
    assert float(np.float32(load_plugin({"type": "hg"}).g)) == pytest.approx(
        float(mi.traverse(mi.load_dict({"type": "hg"}))["g"][0]))


def test05_rayleigh_cosines_invert_its_cdf():
    """Cardano's root is the inverse of F(μ) = (μ³ + 3μ + 4) / 8 to float32 precision on
    a grid of u (measured: 1.6e-7, AMD EPYC with AVX2), it stays in [-1, 1], and the
    density integrates to 1."""
    from gptrace.backend import Array2f

    phase = load_plugin({"type": "rayleigh"})
    u = np.linspace(0.0, 1.0, 10_001, dtype=np.float32)
    wi = np.tile([0.0, 0.0, 1.0], (len(u), 1))
    wo, weight, pdf = phase.sample(medium_interactions(wi)[0], Float(u),
                                   Array2f(Float(u), Float(0.25)))
    mu = numpy3(wo)[:, 2]
    assert np.all(np.abs(mu) <= 1.0)
    assert np.max(np.abs((mu ** 3 + 3 * mu + 4) / 8 - u)) < 2e-6
    assert np.all(np.asarray(weight) == 1.0)
    np.testing.assert_allclose(np.asarray(pdf), 3 / (16 * np.pi) * (1 + mu ** 2), rtol=1e-6)
    grid = np.linspace(-1, 1, 4001)
    w = np.stack([np.sqrt(1 - grid ** 2), np.zeros_like(grid), grid], axis=1)
    up = medium_interactions(np.tile([0, 0, 1.0], (len(grid), 1)))[0]
    p = np.asarray(phase.eval_pdf(up, array3(w))[0])
    assert abs(2 * np.pi * np.trapezoid(p, grid) - 1) < 1e-6
