"""``directionalarea``: a shape that emits the radiance ``radiance`` only along its
normal (Mitsuba's ``src/emitters/directionalarea.cpp``: flags ``Surface`` and
``DeltaDirection``).

Light leaving each point in exactly one direction is met by no ray traced from the
camera or from a surface, and no point of it can be sampled towards a given reference
point (the normal there would have to point at it), so for every gptrace integrator it
is dark: ``sample_direction`` fails (density 0, weight 0), ``pdf_direction`` and
``eval`` are 0, as in Mitsuba, whose camera-side integrators likewise never see it; only
a light tracer (Mitsuba's ``ptracer``, which starts paths on it) could.

It still counts as an emitter as Mitsuba counts it: it takes its share of the uniform
emitter selection (the other lights are sampled less often, and weighed up for it), its
shape's default BSDF is black, as an emitting shape's, and ``hide_emitters`` lets camera
rays through it. As ``area``, it takes its placement from its shape (no ``to_world``)
and must be attached to one.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Array3f, dr
from gptrace.registry import register

from .emitter import DeltaEmitter, DirectionSample, ShapeEmitter


@register("emitter", "directionalarea")
class DirectionalAreaLight(ShapeEmitter, DeltaEmitter):
    """On a shape (ShapeEmitter) and delta in direction: its radiance on a hit and its
    density are zero (DeltaEmitter), and so is every sample of it."""

    #: Read, as Mitsuba reads it, for the light paths it would start (none here yet).
    radiance = param.texture("radiance", 1.0, "emission")

    def sample_direction(self, ref, u, active=True):
        width = dr.width(ref.p)
        return dr.zeros(DirectionSample, width), dr.zeros(Array3f, width)
