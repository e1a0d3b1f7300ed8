"""The field of view of a perspective projection, as Mitsuba's ``parse_fov``
(``include/mitsuba/render/sensor.h``) reads it for its cameras and its ``projector``
emitter: ``fov`` in degrees along ``fov_axis``, or a ``focal_length`` on a 35 mm frame,
turned into the horizontal field of view of an image of the given aspect ratio.
"""
from __future__ import annotations

import math

import numpy as np

FOV_AXES = ("x", "y", "diagonal", "smaller", "larger")


def x_fov(fov_deg: float, axis: str, width: int, height: int) -> float:
    """Horizontal field of view in degrees for a ``fov`` given along ``axis``
    (Mitsuba's ``parse_fov``)."""
    aspect = width / height
    if axis == "smaller":
        axis = "y" if aspect > 1 else "x"
    elif axis == "larger":
        axis = "x" if aspect > 1 else "y"
    half = math.radians(fov_deg) / 2
    if axis == "x":
        return fov_deg
    if axis == "y":
        return math.degrees(2 * math.atan(math.tan(half) * aspect))
    if axis == "diagonal":
        diagonal = 2 * math.tan(half)
        width_ = diagonal / math.sqrt(1 + 1 / (aspect * aspect))
        return math.degrees(2 * math.atan(width_ / 2))
    raise ValueError(f"fov_axis {axis!r}: expected one of {', '.join(FOV_AXES)}")


def parse_fov(props, width: int, height: int) -> float:
    """The horizontal field of view in degrees of ``fov`` (along ``fov_axis``) or of
    ``focal_length`` (default 50mm, a diagonal field of view on a 36 x 24 mm frame)."""
    if props.has("fov") and props.has("focal_length"):
        raise props.error("give either 'fov' or 'focal_length', not both")
    axis = props.string("fov_axis", "x").lower()
    if axis not in FOV_AXES:
        raise props.error(f"fov_axis '{axis}' is not one of {', '.join(FOV_AXES)}")
    if props.has("fov"):
        fov = props.float("fov")
    else:
        fl = str(props.raw("focal_length", "50mm")).strip()
        try:
            f_mm = float(fl.removesuffix("mm"))
        except ValueError:
            raise props.error(f"focal_length {fl!r} is not a length like '50mm'") from None
        fov = float(np.degrees(2 * np.arctan(np.hypot(36.0, 24.0) / (2 * f_mm))))
        axis = "diagonal"
    if not 0 < fov < 180:
        raise props.error(f"fov must lie in (0, 180) degrees (got {fov})")
    return x_fov(fov, axis, width, height)
