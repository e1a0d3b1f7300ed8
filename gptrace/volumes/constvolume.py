"""``constvolume``: the same value everywhere (Mitsuba's ``src/volumes/const.cpp``);
``value`` is a float, an ``rgb`` or a ``spectrum`` (default 1, as Mitsuba 3.9.1 gives it;
its documentation says 0.75). Its ``to_world`` only
places its bounding box (the region a heterogeneous medium of it fills)."""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, dr
from gptrace.core.transform import Transform
from gptrace.plugin import vector
from gptrace.registry import register

from .volume import Volume


@register("volume", "constvolume")
class ConstVolume(Volume):
    def __init__(self, props):
        self.constant = props.color("value", 1.0, "reflectance")
        self.to_world = Transform(props.transform("to_world"))

    @classmethod
    def of(cls, rgb) -> "ConstVolume":
        v = cls.__new__(cls)
        v.constant = np.asarray(rgb, np.float64).reshape(3)
        return v

    def eval(self, p, active=True):
        return dr.select(active, vector(self.constant), Array3f(0.0))

    def max(self):
        return float(np.max(np.float32(self.constant)))

    def min(self):
        return float(np.min(np.float32(self.constant)))
