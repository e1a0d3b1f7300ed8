"""gptrace.core.srgb_model (Jakob and Hanika 2019 through colour-science) against
Mitsuba 3.9.1's ``llvm_ad_spectral``: its ``srgb`` spectrum plugin, its
``srgb_model_eval`` and its ``d65`` plugin with a colour (the emitters' upsampling).

Measured (``python -m pytest -q tests/test_srgb_model.py``, an AVX-512 Xeon), spectra at
96 wavelengths over 360..830 nm:

- eight random sRGB colours (seed 11): gptrace's fitted spectra and Mitsuba's tabulated
  ones differ by at most 8.9e-3; the colour each spectrum integrates back to (Mitsuba's
  RGB-variant rule, :func:`gptrace.core.spectrum.spectrum_to_rgb`) is within 2.6e-3 of
  the target for gptrace's fit, 1.3e-3 for Mitsuba's table;
- the corners red, blue and yellow: the spectra differ by up to 0.21 (blue: the
  sigmoid's edge is steep and the fit's optimum shallow, so the edges lie a few nm
  apart), yet both integrate back to the corner within 3.1e-3 (gptrace) and 1.8e-3
  (Mitsuba), and to within 1.4e-3 of each other;
- greys: coefficients and spectra equal to Mitsuba's (closed form);
- ``srgb_model_eval`` with Mitsuba's coefficients: bit-identical on 16000 wavelengths;
- emitters (1000 x 4 random wavelengths): largest relative difference 1.7e-3 for rgb
  (2, 1, 0.5), 3.6e-3 for (0.2, 0.01, 0.3), 2.0e-7 for the grey 10; 1.3e-2 for the
  saturated (0.3, 5, 0.1), not tested.

A fit costs about 0.5 s, so the test fits eight random colours and three corners.
"""
import numpy as np
import pytest

from gptrace.core import spectrum
from gptrace.core.srgb_model import EmissionSpectrum, srgb_model_eval, srgb_model_fetch
from tests.spectral_mitsuba import mi_spectral, spectral_si  # noqa: F401  (fixture)

WL = np.linspace(spectrum.CIE_MIN, spectrum.CIE_MAX, 96).reshape(-1, 4)


def ours(coeff, wl=WL):
    """gptrace's R(λ) at ``wl`` (N, 4), as (N, 4)."""
    r = srgb_model_eval(coeff, wl)
    return np.array([np.asarray(r[i], np.float64) for i in range(4)]).T


def mitsubas(mi, plugin, wl=WL):
    """A Mitsuba spectrum plugin's ``eval`` at ``wl`` (N, 4), as (N, 4)."""
    return np.asarray(mi.load_dict(plugin).eval(spectral_si(mi, wl)), np.float64).T


def integrated(values):
    """The colour a reflectance spectrum at WL integrates to (Mitsuba's RGB rule)."""
    return spectrum.spectrum_to_rgb(WL.ravel(), values.ravel())


def test_random_colours_match_mitsubas_spectra(mi_spectral):
    mi = mi_spectral
    for rgb in np.random.default_rng(11).random((8, 3)):
        mine = ours(srgb_model_fetch(rgb))
        ref = mitsubas(mi, {"type": "srgb", "color": rgb.tolist()})
        assert np.abs(mine - ref).max() <= 0.03                # measured 8.9e-3
        assert np.abs(integrated(mine) - rgb).max() <= 8e-3    # measured 2.6e-3


@pytest.mark.parametrize("rgb", [(1, 0, 0), (0, 0, 1), (1, 1, 0)])
def test_saturated_corners_integrate_to_their_colour(mi_spectral, rgb):
    mi = mi_spectral
    mine = ours(srgb_model_fetch(rgb))
    ref = mitsubas(mi, {"type": "srgb", "color": list(rgb)})
    assert np.abs(mine - ref).max() <= 0.4                     # measured 0.21 (blue)
    assert np.abs(integrated(mine) - rgb).max() <= 1e-2        # measured 3.1e-3
    assert np.abs(integrated(mine) - integrated(ref)).max() <= 6e-3   # measured 1.4e-3


@pytest.mark.parametrize("g", [0.0, 0.01, 0.2, 0.5, 0.77, 0.99, 1.0])
def test_greys_equal_mitsubas(mi_spectral, g):
    mi = mi_spectral
    coeff = srgb_model_fetch([g, g, g])
    ref = np.asarray(mi.srgb_model_fetch(mi.ScalarColor3f(g, g, g)), np.float64)
    assert np.allclose(coeff, ref, rtol=1e-6, atol=0)          # measured equal
    assert np.abs(ours(coeff) - mitsubas(mi, {"type": "srgb", "color": [g] * 3})).max() <= 1e-6


def test_model_eval_matches_mitsubas(mi_spectral):
    mi = mi_spectral
    rng = np.random.default_rng(12)
    wl = rng.uniform(360, 830, (4000, 4)).astype(np.float32)
    mwl = mi.Spectrum(*(mi.Float(np.ascontiguousarray(wl[:, i])) for i in range(4)))
    coeffs = [np.asarray(mi.srgb_model_fetch(mi.ScalarColor3f(*map(float, c))), np.float64)
              for c in rng.random((4, 3))]
    coeffs += [np.array([0, 0, -np.inf]), np.array([0, 0, np.inf])]
    for c in coeffs:
        ref = np.asarray(mi.srgb_model_eval(mi.Color3f(*map(float, c)), mwl), np.float64).T
        assert np.abs(ours(c, wl) - ref).max() <= 1e-6         # measured 0
    assert np.all(ours(coeffs[-2], wl) == 0) and np.all(ours(coeffs[-1], wl) == 1)


@pytest.mark.parametrize("rgb", [(2.0, 1.0, 0.5), (0.2, 0.01, 0.3), (10.0, 10.0, 10.0)])
def test_emission_matches_mitsubas_d65_colour(mi_spectral, rgb):
    mi = mi_spectral
    rng = np.random.default_rng(13)
    wl = rng.uniform(360, 830, (1000, 4)).astype(np.float32)
    e = EmissionSpectrum(rgb)
    mine = np.array([np.asarray(v, np.float64) for v in e.eval(wl)]).T
    ref = mitsubas(mi, {"type": "d65", "color": list(rgb)}, wl)
    big = ref > 1e-3 * ref.max()
    assert np.abs(mine[big] / ref[big] - 1).max() <= 2e-2      # measured 3.6e-3
    assert e.scale == float(np.float32(2) * np.float32(max(rgb)))   # float32, as Mitsuba


def test_black_emission_is_zero():
    """(Mitsuba 3.9.1's ``d65`` plugin fails to load for black: its scaled D65 has no
    mass.)"""
    e = EmissionSpectrum([0, 0, 0])
    assert e.scale == 0
    assert all(np.all(np.asarray(v) == 0) for v in e.eval(WL))


@pytest.mark.parametrize("rgb, message", [
    ([0.5, 1.2, 0.0], r"must lie in \[0, 1\]"),
    ([-0.1, 0.5, 0.5], r"must lie in \[0, 1\]"),
    ([0.5, np.nan, 0.5], "must be finite"),
    ([0.5, 0.5], "needs 3 values"),
])
def test_bad_reflectance_colours_are_refused(rgb, message):
    with pytest.raises(ValueError, match=message):
        srgb_model_fetch(rgb)


def test_bad_emission_and_wavelengths_are_refused():
    with pytest.raises(ValueError, match="must not be negative"):
        EmissionSpectrum([1.0, -0.5, 2.0])
    with pytest.raises(ValueError, match="scale must be finite and not negative"):
        EmissionSpectrum([1.0, 0.5, 2.0], scale=-1.0)
    with pytest.raises(ValueError, match=r"wavelength 900 nm lies outside Mitsuba's range"):
        srgb_model_eval([0, 0, 0.5], [[400, 500, 600, 900]])
    with pytest.raises(ValueError, match=r"wavelength 300 nm lies outside"):
        EmissionSpectrum([1, 1, 1]).eval([[300, 500, 600, 700]])
    assert np.all(ours([0, 0, 0], [[360, 500, 700, 830]]) == 0.5)   # the ends are in range
