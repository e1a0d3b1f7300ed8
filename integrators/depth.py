r"""``depth``: the distance along each camera ray to the first surface it hits.

Mitsuba's ``depth`` integrator (``src/integrators/depth.cpp``): every channel holds the
ray distance t of the first hit, 0 where the ray hits nothing (and is then not valid).
t is measured from the ray's origin, which the perspective camera places on its near
clip plane (``sensors/perspective.py``): it is the distance to the camera minus
``near_clip / cos α``, α the angle to the optical axis, not the z-depth. Pixels that
straddle a silhouette average the depths of both sides (and 0 for the background), as
in Mitsuba. No parameters.
"""
from __future__ import annotations

from gptrace.backend import dr
from gptrace.core import variant
from gptrace.registry import register

from .common import Integrator


@register("integrator", "depth")
class DepthIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        pass

    def sample(self, scene, sampler, ray, active=True):
        """t in every channel (or wavelength) at the first hit of ``ray`` (0 for a miss);
        returns (L, valid)."""
        si = scene.ray_intersect(ray, active)
        return variant.spectrum_type()(dr.select(si.valid, si.t, 0.0)), si.valid
