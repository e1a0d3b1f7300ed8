"""Fresnel, reflection and refraction (materials/fresnel.py) pointwise against Mitsuba's
``fresnel.h`` on random angles and indices, and against physical identities."""
import numpy as np

from gptrace.backend import Array3f, Float
from gptrace.materials.fresnel import (fresnel, fresnel_conductor,
                                       fresnel_diffuse_reflectance, reflect, refract)

N = 10_000


def _inputs(seed=0):
    rng = np.random.default_rng(seed)
    cos_i = rng.uniform(-1, 1, N)
    cos_i[:200] = np.linspace(-1, 1, 200)           # grazing, normal and 0 included
    eta = rng.choice([1.0, 1.000277, 1.33, 1.5046, 2.4, 0.66], N) * rng.uniform(0.9, 1.1, N)
    eta[:100] = 1.0                                   # index-matched
    return cos_i, eta


def test01_dielectric_matches_mitsuba(mi):
    cos_i, eta = _inputs()
    ours = [np.array(x) for x in fresnel(Float(cos_i), Float(eta))]
    ref = [np.array(x) for x in mi.fresnel(mi.Float(cos_i), mi.Float(eta))]
    for a, b in zip(ours, ref):
        # float32: the same formula, up to contraction into fused multiply-adds.
        assert np.allclose(a, b, rtol=2e-5, atol=2e-6)


def test02_dielectric_energy_and_reciprocity():
    cos_i, eta = _inputs(1)
    F, cos_t, eta_it, eta_ti = [np.array(x) for x in fresnel(Float(cos_i), Float(eta))]
    assert np.all((F >= 0) & (F <= 1))
    assert np.all(F[:100] == 0)                              # index-matched: no reflection
    assert np.allclose(eta_it * eta_ti, 1.0, rtol=1e-6)
    tir = (1 - cos_i ** 2) * eta_ti ** 2 > 1
    assert np.all(F[tir] == 1) and np.all(cos_t[tir] == 0)
    # The same interface seen from the other side gives the same F (Stokes relations).
    # Near grazing on either side the inverse map amplifies float32 rounding; stay away.
    ok = ~tir & (np.abs(cos_i) > 1e-2) & (np.abs(cos_t) > 1e-2)
    F_back = np.array(fresnel(Float(cos_t[ok]), Float(eta[ok]))[0])
    assert np.allclose(F_back, F[ok], atol=1e-4)


def test03_conductor_matches_mitsuba(mi):
    rng = np.random.default_rng(2)
    cos_i = rng.uniform(0, 1, N)
    eta, k = rng.uniform(0.05, 4, N), rng.uniform(0, 10, N)
    ours = np.array(fresnel_conductor(Float(cos_i), Float(eta), Float(k)))
    ref = np.array(mi.fresnel_conductor(mi.Float(cos_i), mi.Complex2f(mi.Float(eta), mi.Float(k))))
    assert np.allclose(ours, ref, rtol=1e-4, atol=1e-6)
    assert np.all((ours >= 0) & (ours <= 1 + 1e-6))


def test04_diffuse_reflectance_matches_mitsuba(mi):
    for eta in (0.5, 0.66, 0.9, 1.0, 1.33, 1.49, 2.0, 5.0):
        assert np.isclose(fresnel_diffuse_reflectance(eta),
                          mi.fresnel_diffuse_reflectance(mi.Float(eta))[0],
                          rtol=1e-5, atol=1e-6)  # float32 cancellation near eta = 1


def test05_reflect_and_refract_match_mitsuba(mi):
    rng = np.random.default_rng(3)
    w = rng.normal(size=(3, N))
    w /= np.linalg.norm(w, axis=0)
    m = rng.normal(size=(3, N))
    m[2] = np.abs(m[2])
    m /= np.linalg.norm(m, axis=0)
    wi, mm = Array3f(*w), Array3f(*m)
    assert np.allclose(np.array(reflect(wi)), np.array(mi.reflect(mi.Vector3f(*w))), atol=1e-6)
    assert np.allclose(np.array(reflect(wi, mm)),
                       np.array(mi.reflect(mi.Vector3f(*w), mi.Normal3f(*m))), atol=1e-5)
    F, cos_t, _, eta_ti = fresnel(Float(w[2]), Float(1.5))
    ref_t = mi.refract(mi.Vector3f(*w), mi.Float(np.array(cos_t)), mi.Float(np.array(eta_ti)))
    assert np.allclose(np.array(refract(wi, cos_t, eta_ti)), np.array(ref_t), atol=1e-6)
    # Refracted directions are unit vectors wherever light is transmitted.
    t = np.array(refract(wi, cos_t, eta_ti))
    ok = np.array(F) < 1
    assert np.allclose(np.linalg.norm(t[:, ok], axis=0), 1.0, atol=1e-5)
