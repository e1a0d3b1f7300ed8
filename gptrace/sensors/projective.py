"""What the projective cameras (``perspective``, ``thinlens``, ``orthographic``) share:
clip planes, the focus distance, a camera-to-world transform, and the field of view of
the perspective ones (Mitsuba's ``ProjectiveCamera`` and ``parse_fov``).

Camera frame (from ``to_world``, usually a look-at): local +z is the viewing direction,
local +x the image's *left* and local +y its top. Ray origins sit on the near plane, so
geometry closer than ``near_clip`` is invisible.
"""
from __future__ import annotations

import math

import numpy as np

from .sensor import Sensor, transform_has_scale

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


class ProjectiveCamera(Sensor):
    """A camera with clip planes, a focus distance and a transform; ``rigid``: whether
    ``to_world`` may not scale (the perspective cameras; an orthographic camera's
    scale sets its extent)."""

    rigid = True

    def __init__(self, props):
        super().__init__(props)
        near, far = props.float("near_clip", 0.01), props.float("far_clip", 10000.0)
        if not 0 < near < far:
            raise props.error(f"need 0 < near_clip < far_clip (got {near}, {far})")
        # Mitsuba's ProjectiveCamera reads it for every camera; only thinlens uses it.
        self.focus_distance = props.float("focus_distance", far)
        m = props.transform("to_world")
        if self.rigid and transform_has_scale(m):
            raise props.error(f"to_world must not scale (column norms "
                              f"{np.linalg.norm(m[:3, :3], axis=0)})")
        self.to_world = m
        self.near_clip, self.far_clip = near, far
        self.aspect = self.width / self.height

    def perspective(self, props) -> None:
        """Read the field of view of a perspective projection: ``fov_x`` (degrees) and
        ``tan_half`` = tan(fov_x / 2)."""
        self.fov_x = parse_fov(props, self.width, self.height)
        self.tan_half = math.tan(math.radians(self.fov_x) / 2)

    def film_resized(self) -> None:
        # The horizontal extent stays; the vertical one follows the new aspect ratio.
        self.aspect = self.width / self.height
