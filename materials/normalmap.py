"""``normalmap``: a nested BSDF in the shading frame a normal map gives (Mitsuba 3.9.1's
``src/bsdfs/normalmap.cpp``).

The ``normalmap`` texture (RGB, required) encodes the perturbed normal in the shading
frame of the interaction (``s`` along ``dp_du``, the shading normal ``n``):
``n' = 2 rgb - 1``, so ``(0.5, 0.5, 1)`` leaves the surface as it is. The frame built on
``n'``, the side checks, ``flip_invalid_normals`` and ``use_shadowing_function`` are
those of :class:`~.composite.PerturbedBSDF`.

The three numbers are Mitsuba's ``Texture::eval_3`` of the texture, which the spectral
and mono variants take as they are, not as a colour (measured against its
``llvm_ad_spectral`` and ``llvm_ad_mono`` plugins):

- a bitmap's channels (linear; raw ones as stored); in spectral only a ``raw`` one, whose
  texels are not converted to the sRGB model's coefficients at load;
- a float ``f``: ``(f, f, f)``; in mono an ``rgb``: its luminance three times;
- in spectral an ``rgb``: the sRGB model's three coefficients of the colour, which is
  what Mitsuba's ``srgb`` spectrum returns there (so ``(0.7, 0.35, 0.8)`` is about
  ``(1e-4, -0.13, 34.5)``, a normal near ``n``).

Mitsuba refuses the other textures in those variants (a grey bitmap, a spectrum, a
checkerboard: ``eval_3`` is not implemented), and so does gptrace, when loading. In the
RGB variant the texture's ``eval`` is the normal, any texture's.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Array3f, Array4f, Bool, Float, dr
from gptrace.core import variant
from gptrace.registry import register
from gptrace.textures.bitmap import Bitmap
from gptrace.textures.texture import ConstantTexture

from .composite import PerturbedBSDF, read_nested


def _three(texture) -> bool:
    """Whether Mitsuba's ``eval_3`` of ``texture`` exists in the spectral or mono variant."""
    if isinstance(texture, ConstantTexture):
        return not variant.is_spectral() or texture.spectral is not None
    return (isinstance(texture, Bitmap) and texture.channels == 3
            and not (variant.is_spectral() and texture.spectral))


def _constant_three(record: Array4f) -> Array3f:
    """A spectral record's ``eval_3``: a uniform spectrum's value three times, an ``srgb``
    one's coefficients (:mod:`gptrace.core.spectral_value`: c₂ = +∞ marks the uniform)."""
    return dr.select(dr.isinf(record[2]), Array3f(record[3]),
                     Array3f(record[0], record[1], record[2]))


def eval_3(texture, si, active) -> Array3f:
    """Mitsuba's ``eval_3`` of a normal map's texture in the spectral and mono variants
    (the module's list), per lane also where the textures of several normal maps are
    gathered."""
    if isinstance(texture, Bitmap):
        c = texture._lookup(si, active)
        return Array3f(c[0], c[1], c[2])
    if isinstance(texture, ConstantTexture):
        if variant.is_mono():
            return Array3f(variant.mono_value(texture.constant))
        return _constant_three(Array4f(*[float(np.float32(c)) for c in texture.spectral[:4]]))
    active = Bool(active)   # a GatheredTexture: the constants' slots, then the images'
    if variant.is_mono():
        value = Array3f(dr.gather(Float, texture.mono, texture.slot, active))
    else:
        value = _constant_three(dr.gather(Array4f, texture.spectral[0], texture.slot, active))
    for k, t in texture.varying:
        here = active & (texture.slot == k)
        value = dr.select(here, eval_3(t, si, here), value)
    return value


@register("bsdf", "normalmap")
class NormalMap(PerturbedBSDF):
    variants = ("rgb", "spectral", "mono")
    normalmap = param.texture()

    def __init__(self, props):
        super().__init__(props)
        if not props.has("normalmap"):
            raise props.error("missing required parameter 'normalmap' (an RGB texture)")
        # Its channels are coordinates, not reflectances: a bitmap read raw may hold any
        # value, and Mitsuba checks none.
        self.normalmap = props.texture("normalmap", None, "unbounded")
        if variant.variant() != "rgb" and not _three(self.normalmap):
            raise props.error(
                f"the normal map {self.normalmap!r} has no three channels to read in the "
                f"{variant.variant()} variant (Mitsuba's eval_3 refuses it there: give a "
                "colour bitmap, raw in spectral, or a constant)")
        (bsdf,), _ = read_nested(props, 1, skip=("normalmap",))
        self.read_common(props, bsdf)

    def perturbation(self, si, active):
        if variant.variant() == "rgb":
            return self.normalmap.eval(si, active) * 2.0 - 1.0
        return eval_3(self.normalmap, si, active) * 2.0 - 1.0
