"""``heterogeneous``: a medium whose coefficients vary in space (Mitsuba's
``src/media/heterogeneous.cpp``).

Parameters: ``sigma_t`` and ``albedo`` (volumes — a ``gridvolume`` — or constants;
defaults 1 and 0.75; ``sigma_t ≥ 0``, ``albedo`` in [0, 1]), ``scale`` (multiplies
``sigma_t``), ``sample_emitters`` and a nested phase function, as ``homogeneous``. The
medium fills the bounding box of its ``sigma_t`` volume (vacuum outside it). Its
majorant is one constant, ``σ̄ = scale · max(sigma_t)`` over all cells and channels,
so ``σn = σ̄ - σt ≥ 0`` everywhere: free flights are sampled by delta tracking and
shadow rays weighted by ratio tracking (Novák et al., "Residual ratio tracking", 2014).
With a microflake phase function ``σt`` is also scaled by its projected area, as in
Mitsuba, and the majorant is not: a projected area above 1 is refused.
"""
from __future__ import annotations

from gptrace.backend import Bool, dr
from gptrace.core import variant
from gptrace.plugin import f32
from gptrace.registry import register
from gptrace.volumes.volume import read_volume

from .medium import Medium


@register("medium", "heterogeneous")
class Heterogeneous(Medium):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        super().__init__(props)
        self.albedo = read_volume(props, "albedo", 0.75)
        self.sigma_t = read_volume(props, "sigma_t", 1.0)
        self.check(props, "sigma_t", self.sigma_t, None)
        self.check(props, "albedo", self.albedo, 1.0)
        self.max_density = f32(f32(self.scale) * self.sigma_t.max())
        if self.phase.microflake and self.phase.max_projected_area() > 1.0 + 1e-6:
            raise props.error(
                f"its microflake phase function's projected area reaches "
                f"{self.phase.max_projected_area():.6g}, above 1: σt would exceed the "
                "majorant scale * max(sigma_t) (normalise S to eigenvalues of at most 1)")
        self.box = self.sigma_t.bbox()

    def intersect_aabb(self, ray):
        """Mitsuba's ``BoundingBox3f::ray_intersect``: the slab test, with the overlap's
        entry and exit distances (the entry negative for an origin inside)."""
        lo, hi = self.box
        t_near, t_far = [], []
        for k, (a, b) in enumerate(zip(lo, hi)):
            o, d = ray.o[k], ray.d[k]
            rcp = dr.rcp(d)
            t1, t2 = (f32(a) - o) * rcp, (f32(b) - o) * rcp
            t_near.append(dr.minimum(t1, t2))
            t_far.append(dr.maximum(t1, t2))
        mint, maxt = t_near[0], t_far[0]
        for a, b in zip(t_near[1:], t_far[1:]):
            mint, maxt = dr.maximum(mint, a), dr.minimum(maxt, b)
        return Bool(maxt >= mint), mint, maxt

    def majorant(self, mei, active):
        Spectrum = variant.spectrum_type()
        return dr.select(active, Spectrum(self.max_density), Spectrum(0.0))

    def coefficients(self, mei, active):
        sigma_t = self.microflake_extinction(
            self.sigma_t.eval(mei.p, active, mei.wavelengths) * f32(self.scale), mei,
            active)
        sigma_s = sigma_t * self.albedo.eval(mei.p, active, mei.wavelengths)
        return sigma_s, variant.spectrum_type()(self.max_density) - sigma_t, sigma_t
