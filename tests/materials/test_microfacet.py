"""Microfacet distributions (materials/microfacet.py) pointwise against Mitsuba's
``MicrofacetDistribution``, and the sampling routines against their own densities."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f
from gptrace.materials.microfacet import BECKMANN, GGX, MicrofacetDistribution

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
    ours, ref = MicrofacetDistribution(kind, au, av, vis), _mitsuba(mi, kind, au, av, vis)
    wi, m = _directions(1), _directions(2, upper=False)
    wi_o, m_o, wi_m, m_m = Array3f(*wi), Array3f(*m), mi.Vector3f(*wi), mi.Vector3f(*m)
    for a, b in ((ours.eval(m_o), ref.eval(m_m)), (ours.smith_g1(wi_o, m_o), ref.smith_g1(wi_m, m_m)),
                 (ours.pdf(wi_o, m_o), ref.pdf(wi_m, m_m))):
        # float32 with differently contracted arithmetic and transcendental functions.
        assert np.allclose(np.array(a), np.array(b), rtol=2e-4, atol=1e-5)
    u = np.random.default_rng(3).random((2, N))
    (m1, p1), (m2, p2) = ours.sample(wi_o, Array2f(*u)), ref.sample(wi_m, mi.Point2f(*u))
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
