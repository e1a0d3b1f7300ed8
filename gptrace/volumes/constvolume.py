"""``constvolume``: the same value everywhere (Mitsuba's ``src/volumes/const.cpp``);
``value`` is a float, an ``rgb`` or a ``spectrum`` (default 1, as Mitsuba 3.9.1 gives it;
its documentation says 0.75); in the spectral variant its spectrum is Mitsuba's of the
value (a constant texture's, ``Properties::get_texture_impl``). Its ``to_world`` only
places its bounding box (the region a heterogeneous medium of it fills)."""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Float, dr
from gptrace.core import variant
from gptrace.core.interaction import Interaction
from gptrace.core.transform import Transform
from gptrace.plugin import vector
from gptrace.registry import register
from gptrace.textures.mean import texture_mean

from .volume import Volume


@register("volume", "constvolume")
class ConstVolume(Volume):
    variants = ("rgb", "spectral", "mono")
    #: In the spectral and mono variants, the constant texture of the value (Mitsuba's
    #: ``props.texture("value")``), which gives its spectrum; None in RGB.
    texture = None

    def __init__(self, props):
        self._read(props, "value", 1.0)
        self.to_world = Transform(props.transform("to_world"))

    @classmethod
    def of(cls, rgb) -> "ConstVolume":
        v = cls.__new__(cls)
        v.constant = np.asarray(rgb, np.float64).reshape(3)
        return v

    @classmethod
    def of_property(cls, props, name: str, default) -> "ConstVolume":
        """The constant volume of parameter ``name``'s value (a float, rgb, spectrum)."""
        v = cls.__new__(cls)
        v._read(props, name, default)
        return v

    def _read(self, props, name: str, default) -> None:
        if variant.variant() != "rgb":
            self.texture = props.texture(name, default, "reflectance")
            self.constant = np.asarray(self.texture.mean(), np.float64).reshape(3)
        else:
            self.constant = props.color(name, default, "reflectance")

    def eval(self, p, active=True, wavelengths=None):
        if self.texture is not None and variant.variant() != "rgb":
            at = Interaction(p, Array3f(0.0), Float(0.0), wavelengths)
            return dr.select(active, self.texture.eval(at, active), 0.0)
        return dr.select(active, vector(self.constant), Array3f(0.0))

    def eval_1(self, p, active=True):
        """Its single value, as Mitsuba's ``m_value->eval_1``: the RGB average; in the
        spectral variant the spectrum's mean, in mono the luminance."""
        if self.texture is not None and variant.variant() != "rgb":
            return dr.select(active, Float(texture_mean(self.texture)), 0.0)
        return super().eval_1(p, active)

    def max(self):
        return float(np.max(np.float32(self.constant)))

    def min(self):
        return float(np.min(np.float32(self.constant)))
