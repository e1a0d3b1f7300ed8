"""The volume interface, and how a medium reads a volume-valued parameter.

A volume is a field of linear RGB values over world space (Mitsuba's
``include/mitsuba/render/volume.h``), evaluated at points (``eval(p)``). It knows its
world-space bounding box and its largest value, which a heterogeneous medium takes as
its majorant. Media parameters that Mitsuba declares as volumes (``albedo``,
``sigma_t``) accept a float, an ``rgb`` or a ``spectrum`` (a :class:`ConstVolume`), or a
nested ``<volume>`` plugin.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f
from gptrace.core.transform import Transform
from gptrace.plugin import Plugin
from gptrace.properties import VALUE_TYPES


class Volume(Plugin):
    """A spatially varying RGB value in world space."""

    kind = "volume"
    #: The value where it is the same everywhere (linear RGB, (3,)), else None.
    constant: np.ndarray | None = None

    def eval(self, p: Array3f, active=True) -> Array3f:
        """Linear RGB at the world-space points ``p``."""
        raise NotImplementedError

    def max(self) -> float:
        """The largest value of any channel anywhere (Mitsuba's ``Volume::max``)."""
        raise NotImplementedError

    def min(self) -> float:
        """The smallest value of any channel anywhere (for the checks of media)."""
        raise NotImplementedError

    #: Where the unit cube of the volume's local space lies in the scene.
    to_world: Transform = Transform()

    def bbox(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) world-space corners of the box around ``to_world`` applied to
        the unit cube, the region the volume is defined on (Mitsuba's ``Volume::bbox``;
        a constant volume too)."""
        corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
        world = np.array([self.to_world.transform_point(c) for c in corners])
        return world.min(axis=0), world.max(axis=0)


def read_volume(props, name: str, default: float) -> Volume:
    """The volume given for parameter ``name`` of a medium: a nested or referenced
    ``<volume>``, or a constant volume of a float, ``rgb`` or ``spectrum`` value (RGB
    values bounded to [0, 1], as Mitsuba's RGB variants bound them)."""
    from .constvolume import ConstVolume
    v = props.d.get(name)
    if isinstance(v, dict):
        v = props.ctx.resolve(v)
        if v.get("type") not in VALUE_TYPES:
            props.read.add(name)
            return props.ctx.build(v, "volume", name)
    return ConstVolume.of(props.color(name, default, "reflectance"))
