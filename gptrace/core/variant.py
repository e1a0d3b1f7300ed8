"""The colour representation of a render: Mitsuba's ``rgb``, ``spectral`` and ``mono``
variants.

A variant decides what a *spectrum* is on a lane (``Spectrum``: a radiance, a
reflectance, a path's throughput) and what a path carries to evaluate one
(``Wavelength``, the type of the ``wavelengths`` of rays and interactions):

=========  ==================================  ======================================
variant    ``Spectrum``                        ``Wavelength``
=========  ==================================  ======================================
rgb        ``Array3f``, linear sRGB             ``Array0f`` (nothing is carried)
spectral   ``Array4f``, the values at a path's  ``Array4f``, the four wavelengths in nm
           four wavelengths                     (:mod:`gptrace.core.wavelengths`)
mono       ``Array1f``, luminance               ``Array0f``
=========  ==================================  ======================================

as Mitsuba's ``Color3f``, ``Spectrum<Float, 4>`` and ``Color1f``
(``include/mitsuba/core/spectrum.h``). The film always receives linear sRGB: a spectral
sample through ``spectrum_to_srgb``, a mono one as the grey ``(L, L, L)``, as Mitsuba's
``render_sample`` does.

The variant is process state, set with :func:`set_variant` before a scene is loaded
(Mitsuba's ``mi.set_variant``); kernels read it when they are traced, so that scenes of
different variants can be rendered in one process one after the other. Structures whose
lanes carry wavelengths register with :func:`carries_wavelengths`, which keeps the type
their ``DRJIT_STRUCT`` declares for the field in step with the variant.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array0f, Array1f, Array3f, Array4f
from gptrace.core.color import luminance

#: The variants, in Mitsuba's names (``llvm_ad_rgb``, ``llvm_ad_spectral``, ``llvm_ad_mono``).
VARIANTS = ("rgb", "spectral", "mono")

_SPECTRUM = {"rgb": Array3f, "spectral": Array4f, "mono": Array1f}
_WAVELENGTH = {"rgb": Array0f, "spectral": Array4f, "mono": Array0f}

_current = "rgb"
_structs: list[type] = []


def set_variant(name: str) -> None:
    """Make ``name`` (one of :data:`VARIANTS`) the variant of the scenes loaded and the
    kernels traced from now on; a ``ValueError`` names any other."""
    global _current
    if name not in VARIANTS:
        raise ValueError(f"unknown variant '{name}' (expected one of {', '.join(VARIANTS)})")
    _current = name
    for cls in _structs:
        cls.DRJIT_STRUCT["wavelengths"] = _WAVELENGTH[name]


def variant() -> str:
    """The current variant's name."""
    return _current


def is_spectral() -> bool:
    return _current == "spectral"


def is_mono() -> bool:
    return _current == "mono"


def spectrum_type() -> type:
    """The current variant's ``Spectrum`` type (see the module's table)."""
    return _SPECTRUM[_current]


def wavelength_type() -> type:
    """The current variant's ``Wavelength`` type (see the module's table)."""
    return _WAVELENGTH[_current]


def channels() -> int:
    """The number of channels of a spectrum: 3, 4 or 1."""
    return {"rgb": 3, "spectral": 4, "mono": 1}[_current]


def no_wavelengths():
    """An empty ``wavelengths`` value of the current variant (a structure's default)."""
    return wavelength_type()()


def mono_value(rgb) -> float:
    """A constant's value in the mono variant: the luminance of its RGB, in float32
    (Mitsuba's ``Properties::get_texture_impl`` makes every value a ``uniform`` of the
    luminance of the colour the RGB variant has; a sampled spectrum's is its reduction to
    RGB's)."""
    return float(np.float32(luminance(np.asarray(rgb, np.float64))))


def carries_wavelengths(cls: type) -> type:
    """Class decorator: ``cls.DRJIT_STRUCT['wavelengths']`` follows the variant."""
    _structs.append(cls)
    cls.DRJIT_STRUCT["wavelengths"] = _WAVELENGTH[_current]
    return cls


class using:
    """``with variant.using('spectral'): ...``: the variant within a block, restored
    after it (for tests and for comparing variants in one process)."""

    def __init__(self, name: str):
        self.name, self.before = name, None

    def __enter__(self):
        self.before = _current
        set_variant(self.name)
        return self

    def __exit__(self, *exc):
        set_variant(self.before)
        return False


__all__ = ["VARIANTS", "set_variant", "variant", "is_spectral", "is_mono", "spectrum_type",
           "wavelength_type", "channels", "no_wavelengths", "carries_wavelengths", "using",
           "Array0f", "Array1f"]
