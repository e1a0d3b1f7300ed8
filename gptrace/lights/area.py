"""``area``: a shape that emits the radiance ``radiance`` (a texture) from its front side.

The front side is where the (flipped) shading normal points. Points are drawn as the
shape samples them (``Shape.sample_direction``: spheres by the cone they subtend, every
other shape uniformly by area), as in Mitsuba's ``src/emitters/area.cpp``. An area
emitter may be declared at the top level with an id and referenced from its shape.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.registry import register

from .emitter import ShapeEmitter, direction_sample


@register("emitter", "area")
class AreaLight(ShapeEmitter):
    radiance = param.texture("radiance", 1.0, "emission")

    def eval(self, si, active=True):
        front = Bool(active) & si.valid & (si.wi.z > 0)
        return dr.select(front, self.radiance.eval(si, front), 0.0)

    def sample_direction(self, ref, u, active=True):
        active = Bool(active)
        p, n, uv, pdf = self.shapes.sample_direction(self.shape, ref.p, u, active)
        ds = direction_sample(ref.p, p, pdf, delta=False)
        front = dr.dot(ds.d, n) < 0  # one-sided: the light must face ref
        # The radiance of the sampled point, as a ray hitting it there would see it.
        si = dr.zeros(SurfaceInteraction, dr.width(p))
        si.p, si.uv, si.valid = p, uv, Bool(True)
        Le = self.radiance.eval(si, active)
        ok = active & front & (pdf > 0)
        return ds, dr.select(ok, Le / pdf, 0.0)

    def pdf_direction(self, ref, si, active=True):
        # As sample_direction, one-sided: 0 where ref sees the back of the light.
        front = Bool(active) & (dr.dot(si.p - ref.p, si.sh_frame.n) < 0)
        return dr.select(front, self.shapes.pdf_direction(self.shape, ref.p, si, front), 0.0)
