"""A three-channel ``gridvolume`` in the spectral variant against Mitsuba 3.9.1's
``llvm_ad_spectral`` grid (``src/volumes/grid.cpp``): each texel the sRGB model's
coefficients of its colour over f = 2 max(rgb) and f, looked up at random points and
wavelengths (trilinear: the cells' spectra and f interpolated apart; nearest; each wrap
mode; black and saturated cells among them), its largest value the largest f; a raw
grid's single value, and what both refuse. RGB and mono values unchanged.

Measured (an AVX-512 Xeon): within 3.8e-5 relative of Mitsuba (the sRGB model's fits,
gptrace's table against Mitsuba's).
"""
import numpy as np
import pytest

from gptrace.backend import Array3f, Array4f, dr
from gptrace.core import variant
from gptrace.loader import load_plugin
from gptrace.readers.vol import write_vol
from tests.spectral_mitsuba import mi_spectral  # noqa: F401  (fixture)

N = 4096


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    rng = np.random.default_rng(5)
    data = rng.random((4, 3, 6, 3)) * 3.0
    data[0, 0, 0] = 0.0                      # black: f = 0
    data[1, 1, 1] = [0.2, 0.0, 0.9]          # saturated
    path = tmp_path_factory.mktemp("grid") / "three.vol"
    write_vol(path, data)
    return str(path)


def inputs(mi, n=N, seed=2):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-0.2, 1.2, (3, n))
    wl = rng.uniform(360, 830, (4, n)).astype(np.float32)
    it = dr.zeros(mi.Interaction3f, n)
    it.p, it.wavelengths = mi.Point3f(*p), mi.Spectrum(*wl)
    return Array3f(*p), Array4f(*wl), it


@pytest.mark.parametrize("kw", [{}, {"filter_type": "nearest"}, {"wrap_mode": "repeat"},
                                {"wrap_mode": "mirror", "filter_type": "nearest"}])
def test01_spectra_match_mitsuba(mi_spectral, grid, kw):
    d = {"type": "gridvolume", "filename": grid, **kw}
    theirs = mi_spectral.load_dict(d)
    p, wl, it = inputs(mi_spectral)
    with variant.using("spectral"):
        ours = load_plugin(d, "volume")
        value = np.array(ours.eval(p, True, wl))
    np.testing.assert_allclose(value, np.array(theirs.eval(it)), rtol=1e-4, atol=1e-5)
    assert ours.max() == pytest.approx(theirs.max(), rel=1e-6)


def test02_raw_grid_has_a_single_value_not_a_spectrum(mi_spectral, grid):
    d = {"type": "gridvolume", "filename": grid, "raw": True}
    theirs = mi_spectral.load_dict(d)
    p, wl, it = inputs(mi_spectral)
    with variant.using("spectral"):
        ours = load_plugin(d, "volume")
        np.testing.assert_allclose(np.array(ours.eval_1(p)), np.array(theirs.eval_1(it)),
                                   rtol=1e-6, atol=1e-6)
        with pytest.raises(ValueError, match="no spectrum"):
            ours.eval(p, True, wl)
        colour = load_plugin({"type": "gridvolume", "filename": grid}, "volume")
        with pytest.raises(ValueError, match="no single value"):
            colour.eval_1(p)
    with pytest.raises(Exception):
        theirs.eval(it)
