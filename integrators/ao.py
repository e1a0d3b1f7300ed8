r"""``ao``: ambient occlusion, cosine-weighted.

The fraction of the hemisphere above the first surface point x a camera ray finds that
is open to the sky, each direction weighted by its cosine to the shading normal:

    AO(x) = (1/π) ∫_{H²} V(x, ω) cos θ dω  ≈  (1/N) Σ_i V(x, ω_i),   ω_i ~ cos θ / π

(pbrt-v4's ``AOIntegrator``, ``src/pbrt/cpu/integrators.cpp``, with its ``cossample``
density). V is 1 where a ray from x along ω meets no surface within ``max_distance``.
The hemisphere is the one on the camera's side of the shading normal, so both sides of
a surface are shaded. AO(x) is the radiance that a white, two-sided Lambertian surface
(reflectance 1) reflects under a uniform environment of radiance 1, without
interreflection: that is what ``direct`` computes in such a scene, against which ``ao``
is validated. Materials and emitters play no part.

Parameters:
- ``shading_samples`` (default 1): N, the occlusion rays per camera ray, >= 1.
- ``max_distance`` (default unbounded): surfaces farther than this along ω do not
  occlude; > 0.

Each channel of the result is AO(x) (in the spectral variant AO(x) times D65, whose
linear sRGB is the grey AO(x), as the environment's radiance 1 is there); a camera ray
that hits nothing returns 0 and is not valid.
"""
from __future__ import annotations

from gptrace.backend import Array4f, Bool, Float, UInt32, dr
from gptrace.core import spectral_value as sv
from gptrace.core import variant
from gptrace.core.ray import LARGEST, Ray
from gptrace.registry import register

from .common import Integrator, cosine_hemisphere_facing


@register("integrator", "ao")
class AOIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        self.shading_samples = props.int("shading_samples", 1)
        if self.shading_samples < 1:
            raise props.error(f"shading_samples must be >= 1 (got {self.shading_samples})")
        self.max_distance = props.float("max_distance") if props.has("max_distance") \
            else LARGEST
        if self.max_distance <= 0:
            raise props.error(f"max_distance must be > 0 (got {self.max_distance})")
        # The spectral variant's illuminant of AO (sample): D65.
        self.d65 = sv.d65_distribution() if variant.is_spectral() else None

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        """AO at the point ``ray`` hits, in every channel; returns (L, valid)."""
        n = dr.width(ray.o)
        active = dr.full(Bool, True, n) & Bool(active)
        si = scene.ray_intersect(ray, active)
        active &= si.valid

        # ---------------------- Occlusion rays ----------------------
        unoccluded = dr.zeros(Float, n)           # Σ V(x, ω_i)
        i = dr.zeros(UInt32, n)
        while dr.hint(i < self.shading_samples, label="ao_samples"):
            wo, _ = cosine_hemisphere_facing(si, sampler.next_2d())
            probe = si.spawn_ray(si.to_world(wo))
            probe = Ray(probe.o, probe.d, Float(self.max_distance), probe.time,
                        probe.wavelengths)
            blocked = scene.ray_test(probe, active)
            unoccluded = dr.select(active & ~blocked, unoccluded + 1.0, unoccluded)
            i += 1

        ao = unoccluded / self.shading_samples
        if dr.hint(self.d65 is not None, mode="scalar"):
            # The radiance of the white surface under an environment of radiance 1,
            # which Mitsuba's spectral variant makes D65 (the grey (1, 1, 1) in sRGB).
            w = ray.wavelengths
            return Array4f(*(ao * self.d65.eval_pdf(w[k], active) for k in range(4))), \
                active
        return variant.spectrum_type()(ao), active
