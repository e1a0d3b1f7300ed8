"""Microfacet distributions (materials/microfacet.py) pointwise against Mitsuba's
``MicrofacetDistribution``, and the sampling routines against their own densities."""
import math

import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f, Float
from gptrace.loader import load_plugin
from gptrace.materials.microfacet import (BECKMANN, GGX, MicrofacetDistribution,
                                          mitsuba_visible_density)

from .pairs import local_at

CASES = [(kind, au, av, vis) for kind in (BECKMANN, GGX)
         for au, av in ((0.1, 0.1), (0.5, 0.5), (0.05, 0.4)) for vis in (True, False)]
N = 10_000


def _mitsuba(mi, kind, au, av, vis):
    t = mi.MicrofacetType.Beckmann if kind == BECKMANN else mi.MicrofacetType.GGX
    return mi.MicrofacetDistribution(t, au, av, vis)


def _directions(seed, n=N, upper=True):
    rng = np.random.default_rng(seed)
    w = rng.normal(size=(3, n))
    if upper:
        w[2] = np.abs(w[2])
    w[:, :50] = [[0.0] * 50, [0.0] * 50, [1.0] * 50]     # normal incidence
    w[:, 50:100] = [[1.0] * 50, [0.0] * 50, [1e-3] * 50]  # grazing
    return w / np.linalg.norm(w, axis=0)


@pytest.mark.parametrize("kind,au,av,vis", CASES)
def test01_matches_mitsuba(mi, kind, au, av, vis):
    """eval, G1, pdf and samples equal Mitsuba's, the densities with Mitsuba's G1 of wi
    (``mitsuba_visible_density``; test04 checks the samples' own density)."""
    ours, ref = MicrofacetDistribution(kind, au, av, vis), _mitsuba(mi, kind, au, av, vis)
    wi, m = _directions(1), _directions(2, upper=False)
    wi_o, m_o, wi_m, m_m = Array3f(*wi), Array3f(*m), mi.Vector3f(*wi), mi.Vector3f(*m)
    with mitsuba_visible_density():
        pairs = [(ours.eval(m_o), ref.eval(m_m)), (ours.smith_g1(wi_o, m_o), ref.smith_g1(wi_m, m_m)),
                 (ours.pdf(wi_o, m_o), ref.pdf(wi_m, m_m))]
        u = np.random.default_rng(3).random((2, N))
        (m1, p1), (m2, p2) = ours.sample(wi_o, Array2f(*u)), ref.sample(wi_m, mi.Point2f(*u))
    for a, b in pairs:
        # float32 with differently contracted arithmetic and transcendental functions.
        assert np.allclose(np.array(a), np.array(b), rtol=2e-4, atol=1e-5)
    close = np.all(np.abs(np.array(m1) - np.array(m2)) < 1e-3, axis=0)
    # Beckmann's Newton inversion is ill-conditioned in the far tails; elsewhere equal.
    assert close.mean() > (0.999 if kind == GGX else 0.995)
    assert np.allclose(np.array(p1)[close], np.array(p2)[close], rtol=5e-3, atol=1e-4)


CHI2_CASES = [(kind, au, av, vis) for kind in (BECKMANN, GGX)
              for au, av, vis in ((0.5, 0.5, True), (0.3, 0.6, True), (0.3, 0.6, False))]


@pytest.mark.parametrize("kind,au,av,vis", CHI2_CASES)
def test02_sample_matches_its_pdf(kind, au, av, vis):
    """Chi-square test of the sampled normals against ``pdf``. Lobes narrower than these
    need a finer grid than the test integrates accurately; there the sampler is shown
    equal to Mitsuba's pointwise (test01)."""
    from tests.chi2 import chi2_directions
    d = MicrofacetDistribution(kind, au, av, vis)
    wi = np.array([0.48, -0.3, 0.82])
    wi /= np.linalg.norm(wi)
    w = Array3f(*[float(x) for x in wi])
    # Level 0.01 over the 6 cases (Šidák): a correct sampler fails this 1% of the time.
    assert chi2_directions(lambda u: d.sample(w, u)[0], lambda m: d.pdf(w, m),
                           res=(32, 128)) > 1 - 0.99 ** (1 / 6)


def test03_visible_normals_project_to_cos_theta_i():
    """∫ G1(wi, m) max(0, wi·m) D(m) dm = cos θi: the visible normals' pdf integrates to 1
    (Heitz 2014, eq. 2) — estimated by sampling m from D cos θm."""
    for kind in (BECKMANN, GGX):
        d = MicrofacetDistribution(kind, 0.3, 0.3, sample_visible=False)
        wi = Array3f(0.6, 0.0, 0.8)
        u = np.random.default_rng(4).random((2, 400_000))
        m, pdf = d.sample(wi, Array2f(*u))
        dv = MicrofacetDistribution(kind, 0.3, 0.3, sample_visible=True)
        est = np.array(dv.pdf(wi, m) / pdf)
        assert abs(est.mean() - 1.0) < 5 * est.std() / np.sqrt(len(est))


def _albedo_and_weights(bsdf_dict: dict, theta_deg: float, n: int = 1_000_000):
    """(mean sample weight, its standard error, albedo by the midpoint rule over
    (cos θ, φ) on 1500 x 1500 cells) of a BSDF at incidence ``theta_deg``."""
    bsdf = load_plugin(bsdf_dict)
    th = np.radians(theta_deg)
    wi = np.tile([np.sin(th), 0.0, np.cos(th)], (n, 1))
    u = np.random.default_rng(1).random((3, n), np.float32)
    _, w = bsdf.sample(local_at(wi), Float(u[0]), Array2f(*u[1:]))
    w = np.asarray(w.x, np.float64)
    k = 1500
    mu, phi = [(np.arange(k) + 0.5) / k * r for r in (2.0, 2 * np.pi)]
    M, P = np.meshgrid(mu - 1, phi, indexing="ij")
    d = np.stack([np.sqrt(1 - M ** 2) * np.cos(P), np.sqrt(1 - M ** 2) * np.sin(P), M])
    value = bsdf.eval(local_at(np.tile(wi[0], (M.size, 1))),
                      Array3f(*d.reshape(3, -1).astype(np.float32)))
    albedo = np.asarray(value.x, np.float64).sum() * (2 / k) * (2 * np.pi / k)
    return w.mean(), w.std() / np.sqrt(n), albedo


def _g1_ratio(alpha: float, theta_deg: float) -> float:
    """Beckmann's exact G1 over Walter et al.'s approximation, in float64."""
    a = 1 / (alpha * math.tan(math.radians(theta_deg)))
    exact = 2 / (1 + math.erf(a) + math.exp(-a * a) / (a * math.sqrt(math.pi)))
    approx = 1.0 if a >= 1.6 else (3.535 * a + 2.181 * a * a) / (1 + 2.276 * a + 2.577 * a * a)
    return exact / approx


@pytest.mark.parametrize("bsdf, theta", [("roughconductor", 70), ("roughconductor", 80),
                                         ("roughconductor", 88), ("roughdielectric", 80)])
def test04_beckmann_visible_samples_are_weighed_by_their_density(bsdf, theta):
    """The mean weight of Beckmann visible-normal samples is the albedo (quadrature of
    eval, within 4 standard errors and 2e-4 for the rule): their density takes the exact
    G1 of wi, the sampler's. With Mitsuba's density (its approximate G1) the mean is off
    by the ratio of the two G1, as Mitsuba 3.9.1's (docs/mitsuba-findings.md, finding 14;
    measured on the Xeon, roughconductor at 80°: 0.9130 against 0.9104, ratio 1.00293)."""
    d = {"type": bsdf, "distribution": "beckmann", "alpha": 0.3}
    mean, se, albedo = _albedo_and_weights(d, theta)
    assert abs(mean - albedo) < 4 * se + 2e-4 * albedo, (mean, albedo, se)
    with mitsuba_visible_density():
        biased, se_b, _ = _albedo_and_weights(d, theta)
    ratio = _g1_ratio(0.3, theta)
    assert abs(ratio - 1) > 2.5e-3                    # these angles show the difference
    assert abs(biased - ratio * albedo) < 4 * se_b + 2e-4 * albedo, (biased, ratio, albedo)
