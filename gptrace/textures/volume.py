"""``volume``: a surface texture looked up in a volume at the surface point (Mitsuba's
``src/textures/volume.cpp``).

``volume`` is a nested or referenced volume plugin (``gridvolume``, ``constvolume``);
the texture at a surface point is the volume's value at that world-space point (the
volume's ``to_world`` places it), whatever the uv; it has one or three channels. A float
or an ``rgb`` is refused, as Mitsuba refuses it. The single value (``eval_1``, for a
roughness, say) is the volume's (:meth:`gptrace.volumes.volume.Volume.eval_1`, Mitsuba's):
a one-channel grid's value, the luminance of a three-channel grid, the channel average
of a constant volume.
Mitsuba's volume texture has no ``mean`` (its plastic refuses one); here it is the
average of the grid's values, or the constant.

In the spectral and mono variants the value is the volume's at the interaction's
wavelengths (a one-channel grid's value at every wavelength; a constant volume's
spectrum; in mono a three-channel grid's luminance); Mitsuba's constant volume gives as
its single value its spectrum's mean in spectral (``srgb_model_mean`` of an ``rgb``:
``(0.1, 0.2, 0.3)`` is 0.1649, not 0.2) and its luminance in mono, and so does the
texture here. A constant volume is then evaluated as a varying texture (its spectrum is
its volume's, not a record of the texture's own).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Bool
from gptrace.core import variant
from gptrace.properties import VALUE_TYPES
from gptrace.registry import register
from gptrace.volumes.volume import check_channels

from .texture import Texture


@register("texture", "volume")
class VolumeTexture(Texture):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        super().__init__(props)
        v = props.raw("volume")
        if isinstance(v, dict):
            v = props.ctx.resolve(v)
        if not isinstance(v, dict) or v.get("type") in VALUE_TYPES:
            raise props.error(f"parameter 'volume' must be a volume plugin (gridvolume, "
                              f"constvolume; got {v!r})")
        self.volume = check_channels(props, "volume", props.ctx.build(v, "volume", "volume"))
        if variant.variant() == "rgb":
            self.constant = self.volume.constant

    def eval(self, si, active=True):
        return self.volume.eval(si.p, Bool(active), si.wavelengths)

    def eval_1(self, si, active=True):
        # A constant volume's is Mitsuba's in each variant (ConstVolume.eval_1).
        return self.volume.eval_1(si.p, Bool(active))

    def mean(self) -> np.ndarray:
        if self.volume.constant is not None:
            return self.volume.constant
        data = self.volume.data.reshape(-1, self.volume.channels).mean(axis=0)
        return np.broadcast_to(data, (3,)).copy()
