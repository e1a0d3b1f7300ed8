"""The texture interface, and the constant texture every plain value becomes.

Every BSDF and emitter parameter that Mitsuba accepts as a texture is a :class:`Texture`
here, evaluated at a :class:`~gptrace.core.interaction.SurfaceInteraction` (its ``uv``).
A float, an ``rgb`` or a ``spectrum`` becomes a :class:`ConstantTexture`; a texture
plugin (``<texture type="...">``) is built by the registry. The per-lane dispatch packs
constant textures of many instances into one buffer (``Texture.constant``) and runs
varying ones on their own lanes (:class:`gptrace.plugin.GatheredTexture`).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Float
from gptrace.plugin import Plugin


class Texture(Plugin):
    """A spatially varying RGB (or float) value on a surface."""

    kind = "texture"
    #: The value where it is the same everywhere (linear RGB, (3,)), else None.
    constant: np.ndarray | None = None

    def eval(self, si, active=True) -> Array3f:
        """Linear RGB at ``si``."""
        raise NotImplementedError

    def eval_1(self, si, active=True) -> Float:
        """A single value at ``si``, for parameters that take one: the average of the
        channels, as Mitsuba's RGB variants define it for RGB textures."""
        v = self.eval(si, active)
        return (v.x + v.y + v.z) * (1.0 / 3.0)

    def mean(self) -> np.ndarray:
        """The average over the texture's domain (linear RGB)."""
        raise NotImplementedError


class ConstantTexture(Texture):
    """The same value everywhere; it enters kernels as a literal."""

    name = "uniform"

    def __init__(self, value):
        self.constant = np.broadcast_to(np.asarray(value, np.float64), (3,)).copy()

    def eval(self, si, active=True) -> Array3f:
        return Array3f(*[float(np.float32(c)) for c in self.constant])

    def eval_1(self, si, active=True) -> Float:
        return Float(float(np.float32(self.constant.mean())))

    def mean(self) -> np.ndarray:
        return self.constant

    def __repr__(self) -> str:
        return f"ConstantTexture({self.constant.tolist()})"
