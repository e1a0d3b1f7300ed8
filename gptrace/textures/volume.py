"""``volume``: a surface texture looked up in a volume at the surface point (Mitsuba's
``src/textures/volume.cpp``).

``volume`` is a nested or referenced volume plugin (``gridvolume``, ``constvolume``);
the texture at a surface point is the volume's value at that world-space point (the
volume's ``to_world`` places it), whatever the uv. A float or an ``rgb`` is refused, as
Mitsuba refuses it. The single value (``eval_1``, for a roughness, say) is Mitsuba's:
a one-channel grid's value, the luminance of a three-channel grid
(:func:`gptrace.core.color.luminance`), the channel average of a constant volume.
Mitsuba's volume texture has no ``mean`` (its plastic refuses one); here it is the
average of the grid's values, or the constant.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Bool
from gptrace.core.color import LUMINANCE, luminance
from gptrace.properties import VALUE_TYPES
from gptrace.registry import register
from gptrace.volumes.gridvolume import GridVolume

from .texture import Texture


@register("texture", "volume")
class VolumeTexture(Texture):
    def __init__(self, props):
        super().__init__(props)
        v = props.raw("volume")
        if isinstance(v, dict):
            v = props.ctx.resolve(v)
        if not isinstance(v, dict) or v.get("type") in VALUE_TYPES:
            raise props.error(f"parameter 'volume' must be a volume plugin (gridvolume, "
                              f"constvolume; got {v!r})")
        self.volume = props.ctx.build(v, "volume", "volume")
        self.constant = self.volume.constant

    def _luminance(self) -> bool:
        """Whether eval_1 is the luminance (a three-channel grid)."""
        return isinstance(self.volume, GridVolume) and self.volume.channels == 3

    def eval(self, si, active=True):
        return self.volume.eval(si.p, Bool(active))

    def eval_1(self, si, active=True):
        value = self.eval(si, active)
        if self._luminance():
            return luminance(value)
        if isinstance(self.volume, GridVolume):   # one channel, in all three
            return value.x
        return (value.x + value.y + value.z) * (1.0 / 3.0)

    def mean(self) -> np.ndarray:
        if self.constant is not None:
            return self.constant
        data = self.volume.data.reshape(-1, self.volume.channels).mean(axis=0)
        return np.broadcast_to(data, (3,)).copy()
