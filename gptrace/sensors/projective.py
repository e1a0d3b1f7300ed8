"""What the projective cameras (``perspective``, ``thinlens``, ``orthographic``) share:
clip planes, the focus distance, a camera-to-world transform, and the field of view of
the perspective ones (Mitsuba's ``ProjectiveCamera`` and ``parse_fov``).

Camera frame (from ``to_world``, usually a look-at): local +z is the viewing direction,
local +x the image's *left* and local +y its top. Ray origins sit on the near plane, so
geometry closer than ``near_clip`` is invisible.

For a light tracer, :meth:`ProjectiveCamera.connect` links a point ``p`` to a point of
the lens (the pinhole, or a point of the thin lens's aperture): the image position where
the line through them meets the focal plane, seen from the pinhole, and the importance
``We = 1 / (A cos³θ)`` per unit solid angle and film area (``A`` the image plane's area
at distance 1, θ the angle of the line to the optical axis), divided by the squared
distance, as Mitsuba's ``sample_direction`` and ``importance`` give them. (A thin lens's
importance at a lens point is that over the lens area, which dividing by the density of
the uniformly drawn lens point cancels.)
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, dr
from gptrace.core.fov import parse_fov
from gptrace.lights.emitter import DirectionSample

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

    def connect(self, p: Array3f, lens: Array3f, lens_pdf: Float | None, active=True):
        """(DirectionSample from ``p`` to the local lens point ``lens`` (z = 0) drawn
        with density ``lens_pdf`` per unit area (None: the pinhole, a delta), its pdf
        per solid angle at ``p`` (``lens_pdf d² / cos θ``; 1 for the pinhole) or 0 where
        the camera does not see ``p``; the image position in pixels of the crop window;
        We / d²), as the module docstring says."""
        m = self.to_world
        inv = np.linalg.inv(m)
        q = p - Array3f(float(m[0, 3]), float(m[1, 3]), float(m[2, 3]))
        local = Array3f(*(float(inv[r, 0]) * q.x + float(inv[r, 1]) * q.y
                          + float(inv[r, 2]) * q.z for r in range(3)))
        ok = Bool(active) & (local.z >= self.near_clip) & (local.z <= self.far_clip)
        v = local - lens
        # Where the line meets the focal plane, seen from the pinhole: x / z there is
        # (1 - 2u) tan(fov_x/2), likewise v (the inverse of sample_ray's map). For the
        # pinhole (lens = 0) that is x / z of p itself.
        if lens_pdf is None:
            x_over_z, y_over_z = v.x / v.z, v.y / v.z
        else:
            fd = self.focus_distance
            x_over_z = dr.fma(v.x, fd / v.z, lens.x) / fd
            y_over_z = dr.fma(v.y, fd / v.z, lens.y) / fd
        u = 0.5 - 0.5 * x_over_z / self.tan_half
        w = 0.5 - 0.5 * y_over_z * (self.aspect / self.tan_half)
        ok &= (u >= 0) & (u <= 1) & (w >= 0) & (w <= 1)
        ox, oy = self.film.crop_offset
        pos = Array2f(u * self.width - ox, w * self.height - oy)
        dist = dr.norm(v)
        inv_dist = dr.rcp(dist)
        cos_theta = v.z * inv_dist
        area = 4.0 * self.tan_half * self.tan_half / self.aspect   # image plane at z = 1
        We = dr.rcp(area * cos_theta * cos_theta * cos_theta)
        o = Array3f(*(float(m[r, 0]) * lens.x + float(m[r, 1]) * lens.y + float(m[r, 3])
                      for r in range(3)))
        # A lens point's importance is the pinhole's over the lens area (so that both
        # integrate to 1 over a pixel), which its density 1 / area cancels.
        weight = We * inv_dist * inv_dist
        pdf = Float(1.0) if lens_pdf is None else lens_pdf * dist * dist / cos_theta
        ds = DirectionSample(p=o, d=(o - p) * inv_dist, dist=dist,
                             pdf=dr.select(ok, pdf, 0.0), delta=Bool(lens_pdf is None))
        return ds, pos, dr.select(ok, weight, 0.0)
