"""``area``: a shape that emits the radiance ``radiance`` (a texture) from its front side.

The front side is where the (flipped) shading normal points. Points are drawn as the
shape samples them (``Shape.sample_direction``: spheres by the cone they subtend, every
other shape uniformly by area), as in Mitsuba's ``src/emitters/area.cpp``. An area
emitter may be declared at the top level with an id and referenced from its shape.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, dr
from gptrace.core.frame import Frame
from gptrace.core.ray import spawn_ray
from gptrace.core.warp import square_to_cosine_hemisphere
from gptrace.registry import register

from .emitter import ShapeEmitter, direction_sample


@register("emitter", "area")
class AreaLight(ShapeEmitter):
    variants = ("rgb", "spectral", "mono")
    radiance = param.texture("radiance", 1.0, "emission")

    def eval(self, si, active=True):
        front = Bool(active) & si.valid & (si.wi.z > 0)
        return dr.select(front, self.radiance.eval(si, front), 0.0)

    def sample_direction(self, ref, u, active=True):
        active = Bool(active)
        p, n, uv, pdf = self.shapes.sample_direction(self.shape, ref.p, u, active)
        ds = direction_sample(ref.p, p, pdf, delta=False)
        front = dr.dot(ds.d, n) < 0  # one-sided: the light must face ref
        Le = self._radiance_at(p, uv, active, ref.wavelengths)
        ok = active & front & (pdf > 0)
        return ds, dr.select(ok, Le / pdf, 0.0)

    def sample_position(self, u, active=True, wavelength_u=None):
        # Mitsuba's area.cpp: the shape's point by area, weight 1 / pdf_A (times Le).
        return self.point_by_area(u, active, wavelength_u)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's area.cpp: a point by area, then a cosine-weighted direction about its
        # normal (pdf_ω = cos θ / π), so the weight Le cos θ / (pdf_A pdf_ω) = π Le / pdf_A;
        # in the spectral variant Le / p(λ) at wavelengths drawn from the radiance there.
        p, n, weight, *lam = self.sample_position(u_pos, active, wavelength_u)
        d = Frame.from_normal(n).to_world(square_to_cosine_hemisphere(u_dir))
        return spawn_ray(p, n, d, wavelengths=lam[0] if lam else None), weight * dr.pi

    def pdf_direction(self, ref, si, active=True):
        # As sample_direction, one-sided: 0 where ref sees the back of the light.
        front = Bool(active) & (dr.dot(si.p - ref.p, si.sh_frame.n) < 0)
        return dr.select(front, self.shapes.pdf_direction(self.shape, ref.p, si, front), 0.0)
