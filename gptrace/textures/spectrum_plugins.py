"""The spectrum plugins that only the spectral variant evaluates, given as such in a scene
(``{"type": "irregular", "wavelengths": "400, 500", "values": "0.1, 0.9"}``): Mitsuba's
``irregular`` (``wavelengths``, ``values``), ``regular`` (``wavelength_min``,
``wavelength_max``, ``values``: evenly spaced) and ``blackbody`` (``temperature``).
Values are strings of numbers separated by commas or spaces, or lists.
"""
from __future__ import annotations

import re

import numpy as np

from gptrace.core.spectrum import spectrum_to_rgb

from .blackbody import Blackbody
from .sampled_spectrum import SampledSpectrum

#: The parameters each plugin takes.
PARAMETERS = {"irregular": ("wavelengths", "values"),
              "regular": ("wavelength_min", "wavelength_max", "values"),
              "blackbody": ("temperature",)}


def _numbers(v, what: str) -> np.ndarray:
    if isinstance(v, str):
        parts = [p for p in re.split(r"[,\s]+", v.strip()) if p]
        try:
            return np.array([float(p) for p in parts])
        except ValueError:
            raise ValueError(f"'{what}' must be numbers (got {v!r})") from None
    return np.asarray(v, np.float64).ravel()


def spectrum_plugin(v: dict, kind: str):
    """The texture of the plugin dict ``v`` (``kind`` as in :mod:`gptrace.core.spectrum`,
    for the colour a sampled spectrum reduces to in its ``mean``)."""
    t = v["type"]
    unknown = sorted(k for k in v if k not in ("type", "id") + PARAMETERS[t]
                     and not k.startswith("__"))
    if unknown:
        raise ValueError(f"{t}: unsupported parameter(s) {unknown}")
    missing = [k for k in PARAMETERS[t] if k not in v]
    if missing:
        raise ValueError(f"{t}: missing parameter(s) {missing}")
    if t == "blackbody":
        return Blackbody(float(v["temperature"]))
    values = _numbers(v["values"], "values")
    if t == "regular":
        lo, hi = float(v["wavelength_min"]), float(v["wavelength_max"])
        if not hi > lo or values.size < 2:
            raise ValueError(f"regular: needs wavelength_min < wavelength_max and two values "
                             f"or more (got {lo:g}, {hi:g} and {values.size})")
        wavelengths = np.linspace(lo, hi, values.size)
    else:
        wavelengths = _numbers(v["wavelengths"], "wavelengths")
        if wavelengths.size != values.size:
            raise ValueError(f"irregular: 'wavelengths' and 'values' differ in size "
                             f"({wavelengths.size} and {values.size})")
    texture = SampledSpectrum(wavelengths, values)
    texture.rgb = spectrum_to_rgb(wavelengths, values, kind)
    return texture
