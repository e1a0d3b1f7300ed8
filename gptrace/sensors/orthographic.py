"""The ``orthographic`` camera: parallel rays along local +z from the rectangle
[-1, 1] x [-1/aspect, 1/aspect] of the local z = 0 plane (Mitsuba's ``orthographic``).

Camera frame as in :mod:`gptrace.sensors.projective`, but ``to_world`` may scale: its
scale sets the rectangle's size in the scene (a scale of 10 in x and y gives a 20 x 20
view on a square film). Film position ``(u, v)`` (``u`` rightwards, ``v`` downwards)
maps to the local point ``(1 - 2u, (1 - 2v) / aspect, near_clip)``; the ray starts at
its image under ``to_world``, runs along ``to_world``'s image of +z, normalized, and is
``far_clip - near_clip`` long (in scene units, whatever the transform's z scale).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core.ray import Ray
from gptrace.plugin import apply_rows, literal_rows
from gptrace.registry import register

from .projective import ProjectiveCamera


@register("sensor", "orthographic")
class OrthographicCamera(ProjectiveCamera):
    """The orthographic camera, its film and its sampler."""

    rigid = False

    def __init__(self, props):
        super().__init__(props)
        axis = self.to_world[:3, 2]   # not zero: a transform is invertible
        self.direction = axis / np.linalg.norm(axis)

    def sample_ray(self, film_uv: Array2f, aperture_uv: Array2f | None = None) -> Ray:
        """The ray of film sample ``film_uv`` (see the module docstring)."""
        local = Array3f(1.0 - 2.0 * film_uv.x, (1.0 - 2.0 * film_uv.y) * (1.0 / self.aspect),
                        self.near_clip)
        o = apply_rows(literal_rows(self.to_world), local, 1.0)
        d = Array3f(*[float(np.float32(c)) for c in self.direction])
        n = dr.width(o)
        return Ray(o, dr.zeros(Array3f, n) + d, dr.full(Float, self.far_clip - self.near_clip, n))
