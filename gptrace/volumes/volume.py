"""The volume interface, and how a medium reads a volume-valued parameter.

A volume is a field of values over world space (Mitsuba's
``include/mitsuba/render/volume.h``), evaluated at points: the variant's spectrum
(``eval(p, active, wavelengths)``: linear RGB, or the values at the wavelengths), one
value (``eval_1(p)``) or, for a six-channel grid, six (``eval_6(p)``, the SGGX
parameters of :mod:`gptrace.phase.sggx`). It knows its world-space bounding box and its
largest value, which a heterogeneous medium takes as its majorant. Media parameters that
Mitsuba declares as volumes (``albedo``, ``sigma_t``) accept a float, an ``rgb`` or a
``spectrum`` (a :class:`ConstVolume`), or a nested ``<volume>`` plugin of one or three
channels (:func:`check_channels`).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Float
from gptrace.core.transform import Transform
from gptrace.plugin import Plugin
from gptrace.properties import VALUE_TYPES


class Volume(Plugin):
    """A spatially varying RGB value in world space."""

    kind = "volume"
    variants = ("rgb",)   # each plugin lists those it renders in
    #: The value where it is the same everywhere (linear RGB, (3,)), else None.
    constant: np.ndarray | None = None
    #: How many values each point holds (a constant volume: an RGB).
    channels = 3

    def eval(self, p: Array3f, active=True, wavelengths=None):
        """The spectrum at the world-space points ``p``: linear RGB, or in the spectral
        variant the values at ``wavelengths`` (Mitsuba's ``eval`` of an interaction)."""
        raise NotImplementedError

    def eval_1(self, p: Array3f, active=True) -> Float:
        """One value at ``p`` (Mitsuba's ``eval_1``): here the channel average, as
        Mitsuba's constant volume gives it."""
        v = self.eval(p, active)
        return (v.x + v.y + v.z) * (1.0 / 3.0)

    def eval_6(self, p: Array3f, active=True) -> list[Float]:
        """The six values of a six-channel volume at ``p`` (Mitsuba's ``eval_6``)."""
        raise NotImplementedError

    def max(self) -> float:
        """The largest value of any channel anywhere (Mitsuba's ``Volume::max``)."""
        raise NotImplementedError

    def min(self) -> float:
        """The smallest value of any channel anywhere (for the checks of media)."""
        raise NotImplementedError

    def value_range(self) -> tuple[float, float]:
        """(smallest, largest) of the values given (a medium's checks bound these, not
        :meth:`max`, which a spectral grid takes from its upsampled texels)."""
        return self.min(), self.max()

    #: Where the unit cube of the volume's local space lies in the scene.
    to_world: Transform = Transform()

    def bbox(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) world-space corners of the box around ``to_world`` applied to
        the unit cube, the region the volume is defined on (Mitsuba's ``Volume::bbox``;
        a constant volume too)."""
        corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
        world = np.array([self.to_world.transform_point(c) for c in corners])
        return world.min(axis=0), world.max(axis=0)


def check_channels(props, name: str, volume: Volume, allowed=(1, 3)) -> Volume:
    """``volume`` (parameter ``name``) if it has one of the ``allowed`` channel counts,
    else an error naming them (Mitsuba fails when rendering: "was queried for a 6D
    vector, but it has 3 channel(s)")."""
    if volume.channels not in allowed:
        counts = " or ".join(str(c) for c in allowed)
        raise props.error(f"'{name}' must be a volume of {counts} channel(s) (got "
                          f"{volume.channels})")
    return volume


def read_volume(props, name: str, default: float | None, channels=(1, 3)) -> Volume:
    """The volume given for parameter ``name`` of a medium: a nested or referenced
    ``<volume>`` of ``channels`` channels, or a constant volume of a float, ``rgb`` or
    ``spectrum`` value (RGB values bounded to [0, 1], as Mitsuba's RGB variants bound
    them; in the spectral variant the spectrum Mitsuba makes of the value, a texture's);
    ``default`` None: the parameter is required."""
    from .constvolume import ConstVolume
    v = props.d.get(name)
    if isinstance(v, dict):
        v = props.ctx.resolve(v)
        if v.get("type") not in VALUE_TYPES:
            props.read.add(name)
            return check_channels(props, name, props.ctx.build(v, "volume", name), channels)
    if v is None and default is None:
        raise props.error(f"missing required parameter '{name}' (a float, an rgb or a "
                          "volume)")
    return ConstVolume.of_property(props, name, default)
