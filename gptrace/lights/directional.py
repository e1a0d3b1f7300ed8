r"""``directional``: a distant light whose parallel rays all travel along one direction and
deliver the irradiance ``irradiance`` (W/m², on a surface facing the beam).

The direction of travel is ``direction``, or the local +z axis of ``to_world`` (not
both; the default is +z). A delta light in direction: it is reached only by emitter
sampling, with density 1 and weight ``E``. The point sampled for a shadow ray lies
beyond everything, at ``p − 2R d`` with R the radius of the scene's bounding sphere, or
the distance from its centre to ``p`` where that is larger (Mitsuba's
``src/emitters/directional.cpp``; the radius is padded by a relative ``RayEpsilon``, and
a scene without shapes has the sphere of radius ``RayEpsilon`` about the origin). Light
paths (``sample_ray``) start uniformly on the disk of radius R normal to the beam, one
radius behind the sphere's centre, with weight ``E π R²``; the disk's axes are those of
``to_world`` (for a ``direction``, Mitsuba's ``look_at`` frame of it).

As in Mitsuba, ``irradiance`` must be the same everywhere (the light has no surface to
map a texture on). A ``to_world`` that scales the direction is an error: Mitsuba would
use the scaled vector as a direction, which scales the light it delivers.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace import param
from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.ray import LARGEST, Ray
from gptrace.core.warp import square_to_uniform_disk_concentric
from gptrace.plugin import vector
from gptrace.registry import register

from .emitter import (DeltaEmitter, DirectionSample, is_uniform, lookup_at,
                      padded_bounding_sphere, path_emission)


@register("emitter", "directional")
class DirectionalLight(DeltaEmitter):
    variants = ("rgb", "spectral", "mono")
    irradiance = param.texture("irradiance", 1.0, "emission")
    direction = param.vector()
    #: The disk that light paths start from spans these (the frame's x and y axes).
    axis_x, axis_y = param.vector(), param.vector()

    def __init__(self, props):
        super().__init__(props)
        if props.has("direction") and props.has("to_world"):
            raise props.error("give either 'direction' or 'to_world', not both")
        if props.has("direction"):
            d = props.vector("direction")
            length = np.linalg.norm(d)
            if not length > 0:
                raise props.error(f"'direction' must not be zero (got {d.tolist()})")
            # Mitsuba's frame for a direction: look_at(0, d, up), up from Duff et al.
            z = d / length
            sign = math.copysign(1.0, z[2])
            a = -1.0 / (sign + z[2])
            up = np.array([1.0 + sign * z[0] * z[0] * a, sign * z[0] * z[1] * a,
                           -sign * z[0]])
            x = np.cross(up, z)
            x /= np.linalg.norm(x)
            self.axis_x, self.axis_y = x, np.cross(z, x)
        else:
            to_world = props.transform("to_world")
            d = to_world[:3, 2]  # the image of local +z
            self.axis_x, self.axis_y = to_world[:3, 0], to_world[:3, 1]
            length = np.linalg.norm(d)
            if not abs(length - 1.0) < 1e-5:
                raise props.error("'to_world' must not scale the light's direction (it "
                                  f"maps +z to a vector of length {length:.6g})")
        self.direction = d / length
        if not is_uniform(self.irradiance):
            raise props.error("'irradiance' cannot be spatially varying")
        # Until set_scene: the unit sphere, as in Mitsuba.
        self.bsphere_center, self.bsphere_radius = np.zeros(3), 1.0

    def set_scene(self, bbox):
        self.bsphere_center, self.bsphere_radius = padded_bounding_sphere(bbox)

    def sample_direction(self, ref, u, active=True):
        width = dr.width(ref.p)
        d = vector(self.direction)
        # Far enough for a reference point outside the scene's bounds (on the sensor).
        center = vector(self.bsphere_center)
        radius = dr.maximum(self.bsphere_radius, dr.norm(ref.p - center))
        dist = 2.0 * radius
        # Built directly rather than from the point, so that d and dist are exact.
        ds = DirectionSample(p=dr.fma(d, -dist, ref.p), d=dr.zeros(Array3f, width) - d,
                             dist=dist, pdf=dr.full(Float, 1.0, width),
                             delta=dr.full(Bool, True, width))
        E = self.irradiance.eval(lookup_at(ref.wavelengths, width), active)
        return ds, dr.select(Bool(active), E, 0.0)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's directional.cpp: from a point of the disk of the bounding sphere's
        # radius through its centre, normal to the beam, moved back by the radius; weight
        # E π R² (the disk's area); in the spectral variant E / p(λ) π R², the
        # wavelengths drawn from the irradiance.
        offset = square_to_uniform_disk_concentric(u_pos)
        d = dr.zeros(Array3f, dr.width(offset.x)) + vector(self.direction)
        perp = vector(self.axis_x) * offset.x + vector(self.axis_y) * offset.y
        o = dr.fma(perp - d, self.bsphere_radius, vector(self.bsphere_center))
        ray = Ray(o, d, Float(LARGEST))
        E = path_emission(self.irradiance, ray, active, wavelength_u)
        weight = E * float(np.float32(math.pi * np.float32(self.bsphere_radius) ** 2))
        return ray, dr.select(Bool(active), weight, 0.0)
