"""Spectral property values reduced to linear sRGB, exactly as Mitsuba 3's RGB variants do it.

An RGB variant never renders spectrally: a ``spectrum`` property is integrated to a single
colour when the scene loads (``Properties::get_texture_impl`` in ``src/core/properties.cpp``),
through ``spectrum_list_to_srgb`` (``src/core/spectrum.cpp``). The rule, reproduced here:

- 1000 wavelengths ``w_i = 360 + i/999 * 470`` nm; those outside the spectrum's first and last
  wavelength are skipped (the spectrum is zero there, not extended);
- the spectrum is interpolated linearly between its samples;
- the CIE 1931 2-degree colour matching functions are Mitsuba's 95-entry float32 table
  (360..830 nm, 5 nm steps), interpolated linearly; reflectance-like values are weighted by
  Mitsuba's D65 table, also interpolated linearly and scaled by ``MI_CIE_D65_NORMALIZATION``;
- the sum is scaled by ``470 / 1000`` (not ``470 / 999``) and by ``MI_CIE_Y_NORMALIZATION``,
  then mapped with Mitsuba's rounded XYZ-to-sRGB matrix (``xyz_to_srgb`` in
  ``include/mitsuba/core/spectrum.h``);
- bounded results are clipped to [0, 1], unbounded ones only clamped below at 0.

Which weighting applies (``get_texture_impl``): D65 weighting for every non-emitter property
(reflectances *and* unbounded ones such as a conductor's ``eta``/``k``), none for emitters;
clipping to [0, 1] only for bounded (reflectance) properties. The conductor presets
(``material="Au"`` etc., ``include/mitsuba/render/ior.h ior_from_file``) are the exception:
their ``.spd`` data is integrated without D65 weighting, i.e. with ``kind='emission'``.

A constant spectrum is special-cased: on an emitter it becomes ``value * xyz_to_srgb(1, 1, 1)``
= ``value * (1.204794, 0.948291, 0.908916)`` (the colour of an equal-energy spectrum under a
D65 white point); anywhere else it is the plain grey ``value``, with no bound check.
"""
from __future__ import annotations

import os

import numpy as np

CIE_MIN = 360.0
CIE_MAX = 830.0
CIE_SAMPLES = 95

# include/mitsuba/core/spectrum.h
CIE_Y_NORMALIZATION = 1.0 / 106.7502593994140625
CIE_D65_NORMALIZATION = 1.0 / 98.99741751876255

# XYZ -> linear sRGB (Rec. 709 primaries, D65 white) as Mitsuba rounds it (float literals,
# include/mitsuba/core/spectrum.h xyz_to_srgb); colour-science's exact matrix differs in the
# 6th digit, so Mitsuba's is used.
XYZ_TO_SRGB = np.array([[3.240479, -1.537150, -0.498535],
                        [-0.969256, 1.875991, 0.041556],
                        [0.055648, -0.204043, 1.057311]], dtype=np.float32).astype(np.float64)

# CIE D65 relative spectral power, 360..830 nm in 5 nm steps, as tabulated by Mitsuba
# (include/mitsuba/core/spectrum.h d65_table). colour-science's D65 stops at 780 nm, so the
# table is kept here.
_D65_TABLE = np.array([
    46.6383, 49.3637, 52.0891, 51.0323, 49.9755, 52.3118, 54.6482,
    68.7015, 82.7549, 87.1204, 91.486, 92.4589, 93.4318, 90.057,
    86.6823, 95.7736, 104.865, 110.936, 117.008, 117.41, 117.812,
    116.336, 114.861, 115.392, 115.923, 112.367, 108.811, 109.082,
    109.354, 108.578, 107.802, 106.296, 104.79, 106.239, 107.689,
    106.047, 104.405, 104.225, 104.046, 102.023, 100.0, 98.1671,
    96.3342, 96.0611, 95.788, 92.2368, 88.6856, 89.3459, 90.0062,
    89.8026, 89.5991, 88.6489, 87.6987, 85.4936, 83.2886, 83.4939,
    83.6992, 81.863, 80.0268, 80.1207, 80.2146, 81.2462, 82.2778,
    80.281, 78.2842, 74.0027, 69.7213, 70.6652, 71.6091, 72.979,
    74.349, 67.9765, 61.604, 65.7448, 69.8856, 72.4863, 75.087,
    69.3398, 63.5927, 55.0054, 46.4182, 56.6118, 66.8054, 65.0941,
    63.3828, 63.8434, 64.304, 61.8779, 59.4519, 55.7054, 51.959,
    54.6998, 57.4406, 58.8765, 60.3125,
], dtype=np.float32)

KINDS = ("reflectance", "unbounded", "emission")


# CIE 1931 2-degree x̄, ȳ, z̄ at 360, 365, ..., 830 nm: colour-science's
# ``MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]`` cast to float32, which equals
# Mitsuba's ``cie1931_tbl`` (``src/core/spectrum.cpp``) entry for entry; kept here like
# the D65 table, since importing colour-science to read 285 numbers costs a scene load
# seconds (tests/test_spectrum.py checks both equalities).
_CIE1931_TABLE = np.array([
    [
        0.0001299, 0.0002321, 0.0004149, 0.0007416, 0.001368, 0.002236, 0.004243, 0.00765,
        0.01431, 0.02319, 0.04351, 0.07763, 0.13438, 0.21477, 0.2839, 0.3285, 0.34828,
        0.34806, 0.3362, 0.3187, 0.2908, 0.2511, 0.19536, 0.1421, 0.09564, 0.05795001,
        0.03201, 0.0147, 0.0049, 0.0024, 0.0093, 0.0291, 0.06327, 0.1096, 0.1655,
        0.2257499, 0.2904, 0.3597, 0.4334499, 0.5120501, 0.5945, 0.6784, 0.7621, 0.8425,
        0.9163, 0.9786, 1.0263, 1.0567, 1.0622, 1.0456, 1.0026, 0.9384, 0.8544499, 0.7514,
        0.6424, 0.5419, 0.4479, 0.3608, 0.2835, 0.2187, 0.1649, 0.1212, 0.0874, 0.0636,
        0.04677, 0.0329, 0.0227, 0.01584, 0.01135916, 0.008110916, 0.005790346,
        0.004109457, 0.002899327, 0.00204919, 0.001439971, 0.0009999493, 0.0006900786,
        0.0004760213, 0.0003323011, 0.0002348261, 0.0001661505, 0.000117413, 0.00008307527,
        0.00005870652, 0.00004150994, 0.00002935326, 0.00002067383, 0.00001455977,
        0.00001025398, 0.000007221456, 0.000005085868, 0.000003581652, 0.000002522525,
        0.000001776509, 0.000001251141,
    ],
    [
        0.000003917, 0.000006965, 0.00001239, 0.00002202, 0.000039, 0.000064, 0.00012,
        0.000217, 0.000396, 0.00064, 0.00121, 0.00218, 0.004, 0.0073, 0.0116, 0.01684,
        0.023, 0.0298, 0.038, 0.048, 0.06, 0.0739, 0.09098, 0.1126, 0.13902, 0.1693,
        0.20802, 0.2586, 0.323, 0.4073, 0.503, 0.6082, 0.71, 0.7932, 0.862, 0.9148501,
        0.954, 0.9803, 0.9949501, 1, 0.995, 0.9786, 0.952, 0.9154, 0.87, 0.8163, 0.757,
        0.6949, 0.631, 0.5668, 0.503, 0.4412, 0.381, 0.321, 0.265, 0.217, 0.175, 0.1382,
        0.107, 0.0816, 0.061, 0.04458, 0.032, 0.0232, 0.017, 0.01192, 0.00821, 0.005723,
        0.004102, 0.002929, 0.002091, 0.001484, 0.001047, 0.00074, 0.00052, 0.0003611,
        0.0002492, 0.0001719, 0.00012, 0.0000848, 0.00006, 0.0000424, 0.00003, 0.0000212,
        0.00001499, 0.0000106, 0.0000074657, 0.0000052578, 0.0000037029, 0.0000026078,
        0.0000018366, 0.0000012934, 0.00000091093, 0.00000064153, 0.00000045181,
    ],
    [
        0.0006061, 0.001086, 0.001946, 0.003486, 0.006450001, 0.01054999, 0.02005001,
        0.03621, 0.06785001, 0.1102, 0.2074, 0.3713, 0.6456, 1.0390501, 1.3856, 1.62296,
        1.74706, 1.7826, 1.77211, 1.7441, 1.6692, 1.5281, 1.28764, 1.0419, 0.8129501,
        0.6162, 0.46518, 0.3533, 0.272, 0.2123, 0.1582, 0.1117, 0.07824999, 0.05725001,
        0.04216, 0.02984, 0.0203, 0.0134, 0.008749999, 0.005749999, 0.0039, 0.002749999,
        0.0021, 0.0018, 0.001650001, 0.0014, 0.0011, 0.001, 0.0008, 0.0006, 0.00034,
        0.00024, 0.00019, 0.0001, 0.00004999999, 0.00003, 0.00002, 0.00001,
        0.00000000000000000000021175824, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    ],
], dtype=np.float32)


def cie1931_table() -> np.ndarray:
    """(3, 95) float32 CIE 1931 2-degree x̄, ȳ, z̄ at 360, 365, ..., 830 nm."""
    return _CIE1931_TABLE


def _table_lerp(table: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Mitsuba's lookup into a 95-entry 5 nm table (``cie1931_xyz``, ``cie_d65``): linear
    interpolation, 0 outside 360..830 nm."""
    t = (w - CIE_MIN) * ((CIE_SAMPLES - 1) / (CIE_MAX - CIE_MIN))
    active = (w >= CIE_MIN) & (w <= CIE_MAX)
    i0 = np.clip(np.where(active, t, 0.0).astype(np.int64), 0, CIE_SAMPLES - 2)
    w1 = t - i0
    w0 = 1.0 - w1
    v0 = table[..., i0].astype(np.float64)
    v1 = table[..., i0 + 1].astype(np.float64)
    return np.where(active, w0 * v0 + w1 * v1, 0.0)


def d65_table() -> np.ndarray:
    """(95,) float32 D65 relative spectral power at 360, 365, ..., 830 nm (unnormalised)."""
    return _D65_TABLE


def cie1931_xyz(wavelengths) -> np.ndarray:
    """CIE 1931 x̄, ȳ, z̄ at the given wavelengths (nm), shape (3, N), as Mitsuba evaluates
    them."""
    return _table_lerp(cie1931_table(), np.atleast_1d(np.asarray(wavelengths, np.float64)))


def cie_d65(wavelengths) -> np.ndarray:
    """D65 spectral power at the given wavelengths (nm), scaled by ``CIE_D65_NORMALIZATION``."""
    w = np.atleast_1d(np.asarray(wavelengths, np.float64))
    return _table_lerp(_D65_TABLE, w) * CIE_D65_NORMALIZATION


def _check_kind(kind: str) -> None:
    if kind not in KINDS:
        raise ValueError(f"spectrum kind must be one of {KINDS}, got {kind!r}")


def spectrum_to_rgb(wavelengths, values, kind: str = "reflectance") -> np.ndarray:
    """Linear sRGB (3,) float64 of a sampled spectrum, as Mitsuba's RGB variants load it.

    ``kind``: ``'reflectance'`` (bounded: D65-weighted, clipped to [0, 1]), ``'unbounded'``
    (a non-emitter such as an IOR: D65-weighted, clamped at 0 only) or ``'emission'``
    (no D65 weighting, clamped at 0 only). Wavelengths are in nm and strictly increasing;
    at least two samples are needed. Mitsuba stores the result as float32.
    """
    _check_kind(kind)
    wl = np.asarray(wavelengths, np.float64).ravel()
    val = np.asarray(values, np.float64).ravel()
    if wl.size != val.size:
        raise ValueError(f"spectrum has {wl.size} wavelengths but {val.size} values")
    if wl.size < 2:
        raise ValueError("a sampled spectrum needs at least two wavelength/value pairs")
    if np.any(np.diff(wl) <= 0):
        raise ValueError("spectrum wavelengths must be strictly increasing")
    if not (np.all(np.isfinite(wl)) and np.all(np.isfinite(val))):
        raise ValueError("spectrum contains non-finite wavelengths or values")

    steps = 1000
    w = CIE_MIN + (np.arange(steps) / float(steps - 1)) * (CIE_MAX - CIE_MIN)
    w = w[(w >= wl[0]) & (w <= wl[-1])]
    # math::find_interval: the last sample <= w, kept inside [0, n-2]
    idx = np.clip(np.searchsorted(wl, w, side="right") - 1, 0, wl.size - 2)
    w0, w1 = wl[idx], wl[idx + 1]
    v0, v1 = val[idx], val[idx + 1]
    v = ((w - w1) * v0 + (w0 - w) * v1) / (w0 - w1)
    weight = v * cie_d65(w) if kind != "emission" else v
    xyz = (cie1931_xyz(w) * weight).sum(axis=1)
    xyz *= (CIE_MAX - CIE_MIN) / steps * CIE_Y_NORMALIZATION
    rgb = XYZ_TO_SRGB @ xyz
    if kind == "reflectance":
        return np.clip(rgb, 0.0, 1.0)
    return np.maximum(rgb, 0.0)


def constant_spectrum_to_rgb(value: float, kind: str = "reflectance") -> np.ndarray:
    """Linear sRGB (3,) of a constant ``spectrum`` (``{'type': 'spectrum', 'value': c}``).

    Emitters get ``c * xyz_to_srgb(1, 1, 1)``; other properties the grey ``(c, c, c)``
    (Mitsuba makes a ``uniform`` texture and does not bound-check it).
    """
    _check_kind(kind)
    c = float(value)
    if kind == "emission":
        return c * (XYZ_TO_SRGB @ np.ones(3))
    return np.full(3, c)


def d65_to_rgb(scale: float = 1.0, color=None) -> np.ndarray:
    """Linear sRGB (3,) of Mitsuba's ``d65`` spectrum plugin in RGB variants.

    Without ``color`` it is a uniform ``scale`` (white, since sRGB's white point is D65); with
    ``color`` it is that colour (``src/spectra/d65.cpp``), times ``scale``.
    """
    if color is None:
        return np.full(3, float(scale))
    return np.asarray(color, np.float64).reshape(3) * float(scale)


def uniform_to_rgb(value) -> np.ndarray:
    """Linear sRGB (3,) of Mitsuba's ``uniform`` spectrum plugin in RGB variants: the grey
    ``value`` for every kind of property, an emitter's too (unlike a constant
    ``spectrum`` property), with no bound check."""
    if np.ndim(value) != 0:
        raise ValueError(f"a uniform spectrum's value must be a float (got {value!r})")
    return np.full(3, float(value))


def srgb_to_rgb(color, unbounded: bool = False) -> np.ndarray:
    """Linear sRGB (3,) of Mitsuba's ``srgb`` spectrum plugin in RGB variants: ``color``
    itself, which must lie in [0, 1] unless ``unbounded`` (for emitters too)."""
    rgb = np.asarray(color, np.float64).reshape(-1)
    if rgb.size != 3:
        raise ValueError(f"an srgb spectrum's color needs 3 values (got {color!r})")
    if not unbounded and (np.any(rgb < 0) or np.any(rgb > 1)):
        raise ValueError(f"an srgb spectrum's color must lie in [0, 1] unless unbounded "
                         f"is true (got {np.round(rgb, 6).tolist()})")
    return rgb


#: Spectrum plugins that Mitsuba's RGB variants load but cannot evaluate.
NOT_IN_RGB = ("blackbody", "regular", "irregular")


def unsupported_spectrum(plugin: str) -> ValueError:
    """Error for spectrum plugins that Mitsuba's RGB variants cannot evaluate either.

    ``blackbody``, ``regular`` and ``irregular`` load in RGB variants but raise
    "not implemented for non-spectral modes" when evaluated.
    """
    return ValueError(f"spectrum plugin {plugin!r} cannot be evaluated in an RGB variant "
                      "(Mitsuba raises 'not implemented' for it too); use a 'spectrum' "
                      "property with wavelength:value pairs, an rgb, or a float")


def parse_spectrum_string(text: str, number=float):
    """Parse a ``<spectrum value="...">`` attribute.

    Returns a float for a single number (a constant spectrum), else ``(wavelengths, values)``
    float64 arrays from ``"w1:v1, w2:v2, ..."`` pairs (separated by spaces and/or commas),
    following ``Properties::Spectrum(std::string_view)``. ``number`` converts one number and
    raises ``ValueError`` on a bad one. Raises ``ValueError`` naming the offending entry.
    """
    def num(s: str, what: str) -> float:
        try:
            return number(s)
        except ValueError:
            raise ValueError(f'could not parse {what} "{s}"') from None

    tokens = text.replace(",", " ").split()
    if len(tokens) == 1 and ":" not in tokens[0]:
        return num(tokens[0], "spectrum value")
    wl, val = [], []
    for tok in tokens:
        pair = tok.split(":")
        if len(pair) != 2:
            raise ValueError(f'invalid spectrum entry "{tok}" (expected wavelength:value)')
        wl.append(num(pair[0], "wavelength"))
        val.append(num(pair[1], "spectrum value"))
    wl_a, val_a = np.asarray(wl, np.float64), np.asarray(val, np.float64)
    if wl_a.size < 2:
        raise ValueError("a sampled spectrum needs at least two wavelength:value pairs")
    # Not np.diff: inf - inf is nan, which would let equal infinite wavelengths through.
    if np.any(wl_a[1:] <= wl_a[:-1]):
        raise ValueError("spectrum wavelengths must increase strictly")
    return wl_a, val_a


def read_spd(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a ``.spd`` spectral data file: one ``wavelength value`` pair per line.

    Lines starting with ``#`` and empty lines are skipped, as in
    ``Properties::Spectrum(const fs::path &)``; a line must start with two numbers (anything
    after them is ignored, as there). Returns float64 ``(wavelengths, values)``.
    """
    path = os.fspath(path)
    wl, val = [], []
    try:
        with open(path, "r", encoding="utf-8", errors="replace") as f:
            lines = f.readlines()
    except OSError as e:
        raise OSError(f"spectrum file {path!r}: {e.strerror or e}") from e
    for lineno, line in enumerate(lines, 1):
        if line[:1] in ("#", "\n", "\r", ""):
            continue
        parts = line.split()
        if not parts:
            continue
        try:
            w = float(parts[0])
        except ValueError:
            raise ValueError(f"{path}:{lineno}: could not extract a wavelength from "
                             f"{line.strip()!r}") from None
        try:
            v = float(parts[1])
        except (IndexError, ValueError):
            raise ValueError(f"{path}:{lineno}: could not extract a value from "
                             f"{line.strip()!r}") from None
        wl.append(w)
        val.append(v)
    wl_a, val_a = np.asarray(wl, np.float64), np.asarray(val, np.float64)
    if wl_a.size < 2:
        raise ValueError(f"{path}: a spectrum file needs at least two wavelength/value lines")
    if np.any(np.diff(wl_a) <= 0):
        raise ValueError(f"{path}: wavelengths must be strictly increasing")
    return wl_a, val_a
