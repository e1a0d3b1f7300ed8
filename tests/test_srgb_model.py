"""gptrace.core.srgb_model (Jakob and Hanika 2019, the coefficient table gptrace fits)
against Mitsuba 3.9.1's ``llvm_ad_spectral``: its table ``data/srgb.coeff``, its
``srgb_model_fetch`` and ``srgb`` spectrum plugin, its ``srgb_model_eval`` and its ``d65``
plugin with a colour (the emitters' upsampling); and against colour-science's fit of the
same paper.

Measured (``python -m pytest -q tests/test_srgb_model.py``, an AVX-512 Xeon):

- the whole table (``CoefficientTable.fit_all``): entries equal Mitsuba's to a median
  relative 1.3e-6; 24 random chains (1,536 colours): spectra within 1.4e-6 (median);
  6.6% of the entries, saturated colours at the gamut's edge where the optimum is flat,
  have spectra further apart, whose colours still agree within 3.2e-3;
- 20 random colours: coefficients within 6.7e-6 (relative) of Mitsuba's fetch; spectra
  at 96 wavelengths within 1.2e-5 of Mitsuba's ``srgb`` plugin (eight random colours,
  seed 11), within 4.3e-4 at the saturated corners;
- greys: closed form, equal to Mitsuba's;
- ``srgb_model_eval`` with Mitsuba's coefficients: bit-identical on 16000 wavelengths;
- emitters (1000 x 4 random wavelengths): relative difference to Mitsuba's ``d65``
  with a colour at most 2.5e-5;
- colour-science's ``find_coefficients_Jakob2019`` (needs SciPy): its spectra for two
  colours within 8.5e-4 of gptrace's (its quadrature and optimiser differ).
"""
from pathlib import Path

import numpy as np
import pytest

from gptrace.core import spectrum
from gptrace.core.color import SRGB_TO_XYZ
from gptrace.core.srgb_model import (CoefficientTable, EmissionSpectrum, srgb_model_eval,
                                     srgb_model_fetch)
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


def mitsubas_table(mi):
    """Mitsuba's ``data/srgb.coeff``: (scale (64,), data (3, 64, 64, 64, 3))."""
    raw = (Path(mi.__file__).parent / "data" / "srgb.coeff").read_bytes()
    assert raw[:4] == b"SPEC"
    res = int(np.frombuffer(raw[4:8], np.uint32)[0])
    scale = np.frombuffer(raw[8:8 + 4 * res], np.float32)
    data = np.frombuffer(raw[8 + 4 * res:8 + 4 * res + 36 * res ** 3], np.float32)
    return scale, data.reshape(3, res, res, res, 3)


def test_table_chains_equal_mitsubas(mi_spectral):
    scale, data = mitsubas_table(mi_spectral)
    table = CoefficientTable(persist=False)
    assert np.abs(table.scale - scale).max() <= 2.4e-7          # float32 rounding
    rng = np.random.default_rng(10)
    chains = np.stack([rng.integers(0, 3, 24), rng.integers(0, 64, 24),
                       rng.integers(0, 64, 24)], axis=1)
    table.fit_chains(chains)
    l, j, i = chains.T
    mine = table.data[l, :, j, i].reshape(-1, 3)   # every brightness of each chain
    ref = data[l, :, j, i].reshape(-1, 3)
    lam = WL.ravel().astype(np.float64)

    def spectra(c):   # the model's R(λ) of many coefficients, in numpy
        v = (c[:, :1] * lam + c[:, 1:2]) * lam + c[:, 2:3]
        return 0.5 + 0.5 * v / np.sqrt(1.0 + v * v)

    a, b = spectra(mine.astype(np.float64)), spectra(ref.astype(np.float64))
    gap = np.abs(a - b).max(axis=1)
    far = gap > 1e-4
    colour_gap = np.abs(np.stack([spectrum.spectrum_to_rgb(lam, v) for v in a[far]])
                        - np.stack([spectrum.spectrum_to_rgb(lam, v) for v in b[far]]))
    assert np.median(gap) <= 1e-5                              # measured 1.4e-6
    # Saturated colours near the gamut's edge: the optimum is flat and steep-edged
    # spectra lie far apart yet have the same colour (metamers of each other).
    assert np.mean(far) <= 0.12                                # measured 0.066
    assert colour_gap.max() <= 1e-2                            # measured 3.2e-3


def test_fetch_equals_mitsubas(mi_spectral):
    mi = mi_spectral
    rgb = np.random.default_rng(1).random((20, 3))
    mine = srgb_model_fetch(rgb)
    ref = np.array([np.asarray(mi.srgb_model_fetch(mi.ScalarColor3f(*map(float, c))))
                    for c in rgb])
    assert np.abs(mine / ref - 1).max() <= 1e-4                # measured 6.7e-6


def test_colour_sciences_fit_gives_the_same_spectra():
    pytest.importorskip("scipy")
    from colour import MultiSpectralDistributions, SpectralDistribution
    from colour.recovery import find_coefficients_Jakob2019

    wl = np.linspace(spectrum.CIE_MIN, spectrum.CIE_MAX, spectrum.CIE_SAMPLES)
    cmfs = MultiSpectralDistributions(spectrum.cie1931_table().astype(np.float64).T, wl,
                                      labels=("x_bar", "y_bar", "z_bar"))
    d65 = SpectralDistribution(spectrum.cie_d65(wl), wl)
    worst = 0.0
    for rgb in ([0.8, 0.3, 0.1], [0.1, 0.5, 0.9]):
        xyz = np.asarray(SRGB_TO_XYZ) @ np.asarray(rgb)
        theirs, _ = find_coefficients_Jakob2019(xyz, cmfs, d65)
        worst = max(worst, np.abs(ours(srgb_model_fetch(rgb)) - ours(theirs)).max())
    assert worst <= 0.01                                       # measured 8.5e-4


def test_random_colours_match_mitsubas_spectra(mi_spectral):
    mi = mi_spectral
    for rgb in np.random.default_rng(11).random((8, 3)):
        mine = ours(srgb_model_fetch(rgb))
        ref = mitsubas(mi, {"type": "srgb", "color": rgb.tolist()})
        assert np.abs(mine - ref).max() <= 1e-4                # measured 1.2e-5
        assert np.abs(integrated(mine) - rgb).max() <= 8e-3    # measured 1.3e-3


@pytest.mark.parametrize("rgb", [(1, 0, 0), (0, 0, 1), (1, 1, 0)])
def test_saturated_corners_integrate_to_their_colour(mi_spectral, rgb):
    mi = mi_spectral
    mine = ours(srgb_model_fetch(rgb))
    ref = mitsubas(mi, {"type": "srgb", "color": list(rgb)})
    assert np.abs(mine - ref).max() <= 4e-3                    # measured 4.3e-4 (yellow)
    assert np.abs(integrated(mine) - rgb).max() <= 1e-2        # measured 1.8e-3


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
    assert np.abs(mine[big] / ref[big] - 1).max() <= 1e-3      # measured 2.5e-5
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
