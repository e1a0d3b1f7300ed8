"""``directionalarea``: a shape that emits the radiance ``radiance`` only along its
normal (Mitsuba's ``src/emitters/directionalarea.cpp``: flags ``Surface`` and
``DeltaDirection``).

Light leaving each point in exactly one direction is met by no ray traced from the
camera or from a surface, and no point of it can be sampled towards a given reference
point (the normal there would have to point at it), so for every gptrace integrator it
is dark: ``sample_direction`` fails (density 0, weight 0), ``pdf_direction`` and
``eval`` are 0, as in Mitsuba, whose camera-side integrators likewise never see it. Only
a light tracer (``ptracer``) sees it, by its light paths: ``sample_ray`` starts one at a
point of the shape by area, along the normal there, with weight ``Le / pdf_A`` (Mitsuba's
``area · Le``, its points being uniform by area); a camera never sees it directly (its
``sample_position`` is a delta light's, as Mitsuba's ``ptracer`` skips delta emitters).

It still counts as an emitter as Mitsuba counts it: it takes its share of the uniform
emitter selection (the other lights are sampled less often, and weighed up for it), its
shape's default BSDF is black, as an emitting shape's, and ``hide_emitters`` lets camera
rays through it. As ``area``, it takes its placement from its shape (no ``to_world``)
and must be attached to one.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import dr
from gptrace.core import variant
from gptrace.core.ray import spawn_ray
from gptrace.registry import register

from .emitter import DeltaEmitter, DirectionSample, ShapeEmitter


@register("emitter", "directionalarea")
class DirectionalAreaLight(ShapeEmitter, DeltaEmitter):
    """On a shape (ShapeEmitter) and delta in direction: its radiance on a hit and its
    density are zero (DeltaEmitter), and so is every sample of it."""

    #: The radiance of the light paths it starts (sample_ray).
    variants = ("rgb", "spectral", "mono")
    radiance = param.texture("radiance", 1.0, "emission")

    def sample_direction(self, ref, u, active=True):
        width = dr.width(ref.p)
        return dr.zeros(DirectionSample, width), dr.zeros(variant.spectrum_type(), width)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        p, n, weight, *lam = self.point_by_area(u_pos, active, wavelength_u)
        return spawn_ray(p, n, n, wavelengths=lam[0] if lam else None), weight
