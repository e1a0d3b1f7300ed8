"""gptrace.core.wavelengths against Mitsuba 3.9.1's ``llvm_ad_spectral``: a path's four
wavelengths, their density and weights, and the spectral film's conversion to sRGB.

Measured (``python -m pytest -q tests/test_wavelengths.py``, an AVX-512 Xeon): the
wavelengths and weights of 20000 samples equal the sensor's ``sample_wavelengths``
bit for bit, and the density Mitsuba's ``pdf_rgb_spectrum``; ``spectrum_to_srgb`` of
20000 random spectra differs from Mitsuba's by at most 4.7e-9 absolutely (1.4e-6
relative to components above 1e-3). The tolerances leave a factor of 10 or more.
"""
import numpy as np
import pytest

from gptrace.backend import Array4f, Float
from gptrace.core import spectrum
from gptrace.core.wavelengths import (check_wavelengths, pdf_rgb_spectrum, sample_shifted,
                                      sample_wavelengths, spectrum_to_srgb)
from gptrace.validation.stats import chi2_test
from tests.spectral_mitsuba import mi_spectral  # noqa: F401  (fixture)

N = 20000


def columns(a, n):
    """A Dr.Jit n-vector as an (n, N) float64 array."""
    return np.array([np.asarray(a[i], np.float64) for i in range(n)])


def uniform(n=N, seed=3):
    u = np.random.default_rng(seed).random(n).astype(np.float32)
    u[:6] = [0.0, 1.0, 0.25, 0.75, 0.5, np.nextafter(np.float32(1), np.float32(0))]
    return u


def test_wavelengths_and_weights_match_the_sensors(mi_spectral):
    mi = mi_spectral
    import drjit as dr

    u = uniform()
    w, weight = sample_wavelengths(Float(u))
    sensor = mi.load_dict({"type": "perspective"})
    mw, mweight = sensor.sample_wavelengths(dr.zeros(mi.SurfaceInteraction3f), mi.Float(u))
    w, weight = columns(w, 4), columns(weight, 4)
    mw, mweight = np.asarray(mw, np.float64), np.asarray(mweight, np.float64)
    assert np.abs(w - mw).max() <= 1e-4               # nm; measured 0
    assert np.abs(weight / mweight - 1).max() <= 1e-5  # measured 0
    assert w.min() >= spectrum.CIE_MIN and w.max() <= spectrum.CIE_MAX


def test_density_matches_mitsubas_and_inverts_the_weight(mi_spectral):
    mi = mi_spectral
    rng = np.random.default_rng(4)
    lam = rng.uniform(340, 850, N).astype(np.float32)
    lam[:4] = [spectrum.CIE_MIN, spectrum.CIE_MAX, 359.99, 830.01]
    p = np.asarray(pdf_rgb_spectrum(Float(lam)), np.float64)
    mp = np.asarray(mi.pdf_rgb_spectrum(mi.Float(lam)), np.float64)
    assert np.array_equal(p == 0, mp == 0) and np.all((p == 0) == ((lam < 360) | (lam > 830)))
    assert np.abs(p[mp > 0] / mp[mp > 0] - 1).max() <= 1e-5
    w, weight = sample_wavelengths(Float(uniform()))
    pw = columns(Array4f(*(pdf_rgb_spectrum(w[i]) for i in range(4))), 4)
    assert np.abs(pw * columns(weight, 4) - 1).max() <= 1e-4


def test_shifted_samples_stratify_the_unit_interval():
    u = uniform()
    s = columns(sample_shifted(Float(u)), 4)
    assert s.min() >= 0 and s.max() <= 1
    # Wavelength k's number is u + k/4 modulo 1 (1 itself is kept, as Mitsuba wraps
    # only above 1) ...
    assert np.abs((s - u) % 1 - np.arange(4)[:, None] / 4).max() <= 1e-6
    # ... so away from the quarters' edges each quarter holds one of the four.
    inner = np.all(np.abs(s * 4 - np.round(s * 4)) > 1e-4, axis=0)
    assert inner.sum() > 0.99 * N
    quarter = np.floor(s[:, inner] * 4)
    assert np.all(np.sort(quarter, axis=0) == np.arange(4)[:, None])


def test_sampled_wavelengths_follow_the_density():
    """χ² of all four wavelengths of 20000 paths (each is distributed by the density)
    on 47 cells of 10 nm, expected counts from the density integrated numerically."""
    w, _ = sample_wavelengths(Float(np.random.default_rng(5).random(N).astype(np.float32)))
    w = columns(w, 4).ravel()
    edges = np.linspace(spectrum.CIE_MIN, spectrum.CIE_MAX, 48)
    H, _ = np.histogram(w, edges)
    fine = np.linspace(spectrum.CIE_MIN, spectrum.CIE_MAX, 47 * 64 + 1)
    pdf = np.asarray(pdf_rgb_spectrum(Float(fine.astype(np.float32))), np.float64)
    cell = (pdf[:-1] + pdf[1:]) / 2 * np.diff(fine)
    mass = cell.reshape(47, 64).sum(axis=1)
    assert abs(mass.sum() - 1) < 1e-3      # the density integrates to 1 on [360, 830]
    assert chi2_test(H, mass / mass.sum() * w.size)[2] > 1e-3


def test_spectrum_to_srgb_matches_mitsubas(mi_spectral):
    mi = mi_spectral
    rng = np.random.default_rng(6)
    w, _ = sample_wavelengths(Float(uniform(seed=7)))
    w = columns(w, 4)
    w[:, :8] = rng.uniform(360, 830, (4, 8))      # any wavelengths, not only sampled ones
    value = rng.uniform(-0.5, 4.0, (4, N)).astype(np.float32)
    wl = Array4f(*(Float(x.astype(np.float32)) for x in w))
    rgb = columns(spectrum_to_srgb(Array4f(*(Float(v) for v in value)), wl), 3)
    ref = np.asarray(mi.spectrum_to_srgb(mi.Spectrum(*(mi.Float(v) for v in value)),
                                         mi.Spectrum(*(mi.Float(x.astype(np.float32))
                                                       for x in w))), np.float64)
    d = np.abs(rgb - ref)
    assert d.max() <= 1e-7
    big = np.abs(ref) > 1e-3
    assert (d[big] / np.abs(ref[big])).max() <= 2e-5


def test_spectrum_to_srgb_is_the_cie_estimate_in_srgb():
    """The film's conversion is XYZ_TO_SRGB of the mean of x̄, ȳ, z̄ times the value, over
    the four wavelengths (gptrace.core.spectrum's tables, in float64)."""
    rng = np.random.default_rng(8)
    w = rng.uniform(360, 830, (64, 4))
    value = rng.uniform(0, 2, (64, 4))
    rgb = columns(spectrum_to_srgb(value, w), 3).T
    xyz = np.stack([spectrum.cie1931_xyz(wi) @ vi / 4 for wi, vi in zip(w, value)])
    ref = xyz @ spectrum.XYZ_TO_SRGB.T * spectrum.CIE_Y_NORMALIZATION
    assert np.abs(rgb - ref).max() <= 1e-6


@pytest.mark.parametrize("bad", [359.5, 830.5, np.nan, -np.inf])
def test_wavelengths_outside_mitsubas_range_are_refused(bad):
    w = np.array([[500.0, 600.0, bad, 700.0]])
    with pytest.raises(ValueError, match=r"wavelength .* outside Mitsuba's range \[360, 830\]"):
        check_wavelengths(w)
    with pytest.raises(ValueError, match=f"wavelength {bad:g} nm"):
        spectrum_to_srgb(np.ones((1, 4)), w)
    with pytest.raises(ValueError, match=f"wavelength {bad:g} nm"):
        pdf_rgb_spectrum(w)


@pytest.mark.parametrize("bad", [-0.1, 1.5, np.nan])
def test_samples_outside_the_unit_interval_are_refused(bad):
    with pytest.raises(ValueError, match=f"wavelength sample {bad:g} lies outside"):
        sample_wavelengths([0.5, bad])
