"""A texture's single value as Mitsuba 3.9.1's ``Texture::mean`` gives it, per variant:
the average of its RGB channels' means in rgb; in spectral, its spectrum's mean; in
mono, its luminance. ``plastic`` steers its lobes by it and a ``volume`` texture's
single value is it."""
from __future__ import annotations

import numpy as np

from gptrace.core import variant
from gptrace.core.spectral_value import record_mean

from .sampled_spectrum import SampledSpectrum
from .texture import ConstantTexture


def texture_mean(texture) -> float:
    """A texture's mean as Mitsuba's ``Texture::mean`` gives it in the current variant: the
    average of its RGB channels' means in rgb; in spectral, its spectrum's mean: a
    constant's at 16 wavelengths spread evenly over 360..830 nm (``srgb_model_mean``; a
    uniform spectrum's is its value), a sampled spectrum's integral over the width of its
    range (``irregular``); a texture's own ``mean`` otherwise (a bitmap's is already its
    spectra's)."""
    if variant.is_mono() and isinstance(texture, ConstantTexture):
        return variant.mono_value(texture.constant)   # Mitsuba's mono mean: the value
    if variant.is_spectral():
        if isinstance(texture, ConstantTexture) and texture.spectral is not None:
            return float(record_mean(texture.spectral)[0])
        if isinstance(texture, SampledSpectrum):
            w, v = np.asarray(texture.wavelengths), np.asarray(texture.values)
            return float(np.trapezoid(v, w) / (w[-1] - w[0]))
    return float(np.mean(texture.mean()))
