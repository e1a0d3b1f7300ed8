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

from gptrace.core.fov import parse_fov

from .sensor import Sensor, transform_has_scale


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
