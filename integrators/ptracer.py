r"""``ptracer``: light tracing (particle tracing) that splats to the film, as Mitsuba's.

The light-side mirror of ``path_nee``: paths start on the emitters and, at every vertex,
connect to the camera (next-event estimation towards the sensor), splatting what they
carry at the image position the connection lands on. Estimator of the measurement
``I_j = ∫ We_j L dA dω`` of pixel j, along one light path y₀ (on an emitter), y₁, y₂, …:

    I_j ≈ [Le(y₀) We_j(y₀) cos θ₀ / (p_A(y₀) d₀²)]  +  Σ_{k≥1} α_k f*(y_k) We_j(y_k) V(y_k, c) / d_k²

with ``α_1 = Le(y₀) cos θ₀ / (p_A(y₀) p_ω(y₀→y₁))`` (the emitter's ``sample_ray``
weight) and ``α_{k+1} = α_k f* |cos θ| / p_bsdf`` (divided by the Russian-roulette
survival probabilities), ``f*`` the adjoint BSDF evaluated from the direction the light
came from towards the camera point ``c``, ``We = 1 / (A cos³θ_c)`` the camera's
importance and d_k the distance to it (the camera's ``sample_direction``:
:meth:`gptrace.sensors.projective.ProjectiveCamera.connect`). The first term, the
emitters the camera sees, has a light sample of its own (``hide_emitters`` leaves it
out): a point of a shape emitter by area, or of the environment towards a direction
drawn from the camera's position, whose term is then ``Le We / p_ω``
(``EmitterTable.sample_visible``). Delta lights (point, spot, directional, projector,
directionalarea) have no such term: no camera sees them, as in Mitsuba. Each splat adds
to its pixel's filter footprint, normalised (:class:`gptrace.films.hdrfilm.SplatBlock`);
a pass of n samples per pixel traces n W H light paths and its image is Σ splats / n. No
MIS: a light path reaches the camera only by the connection, as in Mitsuba's
``ptracer``, so light that reaches the camera by a delta BSDF (a mirror or smooth glass
the camera sees) is missing here, as caustics from delta lights are in ``path``: the two
have the same expectation in scenes with neither.

Parameters, with Mitsuba's meaning: ``max_depth`` (default -1; 1 shows only visible
emitters, 2 adds direct light), ``rr_depth`` (default 5: Russian roulette once the path
has more vertices than that; survival ``min(max(α) η², 0.95)``), ``hide_emitters``
(default false), ``samples_per_pass`` (accepted; gptrace's passes are its own).

Variants, as Mitsuba's ``ptracer`` in each: in the spectral variant every light path
draws its four wavelengths from its emitter's emission (``sample_ray``: the emitter
table's pick number reused, shifted to four, through the emission's
``sample_spectrum``, :func:`gptrace.lights.emitter.sample_emission`; an envmap's from
its D65 illuminant) and carries ``Le / p(λ)`` for ``Le``; a visible emitter's point
draws them after the camera's sample, from the emission there
(``Emitter.sample_wavelengths``). The splats become linear sRGB at the path's
wavelengths (``SplatBlock.put``). The mono variant is the RGB one on luminance values.

Scope, as Mitsuba's: every emitter with a ``sample_ray`` (point, spot, directional,
area, constant, envmap, projector, directionalarea; one without is refused), every BSDF,
and every sensor with a ``sample_direction`` (perspective, thinlens, and a batch of
them; Mitsuba's orthographic, radiancemeter and distant have none either). Mitsuba's
irradiancemeter has one, but it returns the weight π whatever the point (neither the
density of the meter's point nor its cosine): Mitsuba 3.9.1's ptracer gives
``irradiancemeter.xml`` about 840 where its path gives 1.04 (max_depth 3), so gptrace's
meter has none. Others are refused by name, and so are media (which Mitsuba's ptracer
ignores), films with alpha, and emitters whose emission is a texture other than a bitmap
(checkerboard, volume, mesh_attribute: Mitsuba's ptracer fails on them, as their
``sample_spectrum`` is not implemented). BSDFs are evaluated for importance
(:func:`materials.bsdf.importance_transport`, Mitsuba's ``TransportMode::Importance``:
refraction without radiance's η² scaling), and the shading-normal correction of Veach
(1997, §5.3, p. 155), ``|wi·n_s wo·n_g / (wo·n_s wi·n_g)|``, multiplies both the
connections and the sampled bounces, as Mitsuba's; a light path that crosses the
geometric and shading hemispheres differently is dropped, as there. ``path`` keeps what
such paths carry, so where a normal map tilts the shading normal far (``normalmap.xml``)
the two differ in expectation: its normal-mapped panel shows stripes against Mitsuba's
``path`` (max |t| 15, 4 blocks rejected after 16 passes), none against Mitsuba's
``ptracer`` (1024 passes, max |t| 2.76).
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.core.ray import spawn_ray_to
from gptrace.lights.emitter import Emitter, is_uniform
from gptrace.materials.bsdf import importance_transport
from gptrace.registry import register
from gptrace.textures.bitmap import Bitmap

from .common import Integrator, path_options, russian_roulette


@register("integrator", "ptracer")
class ParticleTracerIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")
    #: Its passes splat to the film (gptrace/render/loop.py's ``_trace_splats``).
    splats = True

    def __init__(self, props):
        self.max_depth, self.rr_depth, self.hide_emitters = path_options(props)
        samples_per_pass = props.int("samples_per_pass", -1)
        if samples_per_pass == 0 or samples_per_pass < -1:
            raise props.error(f"samples_per_pass must be -1 or >= 1 (got {samples_per_pass})")

    @staticmethod
    def check(scene) -> None:
        """Refuse what this light tracer does not handle (the module docstring)."""
        camera = scene.camera
        for s in [camera, *getattr(camera, "sensors", [])]:   # a batch's too
            if not hasattr(s, "sample_direction"):
                raise ValueError(f"ptracer: sensor '{s.name}' ({type(s).__name__}) cannot "
                                 "be connected to (no sample_direction; Mitsuba's ptracer "
                                 "needs it too): use a perspective or thinlens camera")
        if scene.film.alpha:
            raise ValueError("ptracer: films with an alpha channel are not supported")
        if scene.media is not None and scene.media.count:
            raise ValueError("ptracer: scenes with media are not supported (Mitsuba's "
                             "ptracer ignores them)")
        for e in scene.emitters.emitters:
            if type(e).sample_ray is Emitter.sample_ray:
                raise ValueError(f"ptracer: emitter '{e.name}' cannot start light paths "
                                 "(no sample_ray)")
            for name, p in e.PARAMS.items():
                t = getattr(e, name, None) if p.declared_as() == "texture" else None
                if t is not None and not is_uniform(t) and not isinstance(t, Bitmap):
                    raise ValueError(
                        f"ptracer: emitter '{e.name}': its '{name}' is a {t.name} "
                        "texture, which Mitsuba's ptracer cannot sample light from "
                        "(Texture::sample_spectrum: not implemented); only a bitmap or a "
                        "uniform value can emit light paths")

    @staticmethod
    def camera_position(camera):
        """Where the environment seen by the camera is sampled from: the origin of the
        camera's to_world (of a batch's own, the world origin, as Mitsuba's
        ``world_transform`` of a batch)."""
        m = getattr(camera, "to_world", None)
        return (0.0, 0.0, 0.0) if m is None else m[:3, 3]

    @staticmethod
    def sensor_sample(scene, sampler):
        """The camera's aperture sample, drawn only for a camera that reads one."""
        return sampler.next_2d() if scene.camera.needs_aperture_sample else None

    def connect(self, scene, sampler, block, si, weight, active):
        """Splat ``weight`` f(y → c) We / d² at the camera point's image position, where
        the camera sees ``si``; ``si.wi`` is the direction the light came from."""
        u = self.sensor_sample(scene, sampler)
        ds, pos, sensor_weight = scene.camera.sample_direction(si.p, u, active)
        active = Bool(active) & (ds.pdf > 0)
        active &= ~scene.ray_test(si.spawn_ray_to(ds.p), active)   # visibility
        wo = si.to_local(ds.d)
        f, _ = scene.bsdfs.eval_pdf(si, wo, active)
        # Adjoint BSDF for shading normals (Veach 1997, p. 155), on the geometric normal.
        wi_dot_n, wo_dot_n = dr.dot(si.n, si.to_world(si.wi)), dr.dot(si.n, ds.d)
        active &= (wi_dot_n * si.wi.z > 0) & (wo_dot_n * wo.z > 0)
        correction = dr.abs(si.wi.z * wo_dot_n / (wo.z * wi_dot_n))
        block.put(pos, weight * f * correction * sensor_weight, active, si.wavelengths)

    def sample_splats(self, scene, sampler, block):
        """Trace one light path per lane, splatting every connection to ``block``; BSDFs
        evaluated for importance."""
        self.check(scene)
        if self.max_depth == 0 or scene.emitters.count == 0:
            return
        with importance_transport():
            self.trace(scene, sampler, block)

    @dr.syntax
    def trace(self, scene, sampler, block):
        # ---------------------- Visible emitters ----------------------
        # A point of an emitter seen by the camera: on a shape by area,
        # Le cos θ We / (p_A d²); of the environment by direction from the camera's
        # position, Le We / p_ω (its p_A = p_ω / d²). Delta lights: none.
        if dr.hint(not self.hide_emitters, mode="scalar"):
            time = scene.camera.draw_time(sampler)   # Mitsuba's first draw
            u_pick, u_point = sampler.next_1d(), sampler.next_2d()
            u = self.sensor_sample(scene, sampler)
            # The spectral variant's wavelengths: drawn from the emitter's emission at
            # the point, after the sensor's sample (Mitsuba's sample_wavelengths).
            wavelength_u = sampler.next_1d() if variant.is_spectral() else None
            p, n_e, Le, surface, *lam = scene.emitters.sample_visible(
                u_pick, u_point, self.camera_position(scene.camera), time=time,
                wavelength_u=wavelength_u)
            ds, pos, sensor_weight = scene.camera.sample_direction(p, u)
            cos_theta = dr.dot(n_e, ds.d)   # one-sided: the emitter must face the camera
            seen = (ds.pdf > 0) & (cos_theta > 0) & dr.any(Le != 0)
            seen &= ~scene.ray_test(spawn_ray_to(p, n_e, ds.p), seen)
            block.put(pos, Le * dr.select(surface, cos_theta, 1.0) * sensor_weight, seen,
                      lam[0] if lam else None)

        # --------------------- Configure loop state ----------------------
        time = scene.camera.draw_time(sampler)   # Mitsuba's first draw
        ray, throughput = scene.emitters.sample_ray(sampler.next_1d(), sampler.next_2d(),
                                                    sampler.next_2d(),  # α: Le cos / (p_A p_ω)
                                                    time=time)
        ray.time = time
        n = dr.width(ray.o)
        eta = dr.full(Float, 1.0, n)               # η: relative IOR along the path
        depth = dr.full(UInt32, 1, n)              # vertices of the path, y₀ included
        si = scene.ray_intersect(ray, dr.any(throughput != 0))
        active = si.valid & (depth < self.max_depth)

        while dr.hint(active, label="ptracer"):
            # ------------------- Connect to the camera -------------------
            self.connect(scene, sampler, block, si, throughput, active)

            # ----------------------- BSDF sampling -----------------------
            u1 = sampler.next_1d()
            u2 = sampler.next_2d()
            bs, bsdf_weight = scene.bsdfs.sample(si, u1, u2, active)
            wo_world = si.to_world(bs.wo)
            # No light leaks through shading normals (Mitsuba's ptracer, geometric normal).
            wi_dot_n, wo_dot_n = dr.dot(si.n, -ray.d), dr.dot(si.n, wo_world)
            active &= (wi_dot_n * si.wi.z > 0) & (wo_dot_n * bs.wo.z > 0)
            correction = dr.abs(si.wi.z * wo_dot_n / (bs.wo.z * wi_dot_n))

            # ---------------- Update loop variables ----------------
            throughput *= bsdf_weight * correction
            eta *= bs.eta
            active &= dr.any(throughput != 0)
            ray = si.spawn_ray(wo_world)
            si = scene.ray_intersect(ray, active)
            depth += 1
            active &= si.valid & (depth < self.max_depth)

            # -------------------- Stopping criterion --------------------
            # Russian roulette once the path has more than rr_depth vertices (Mitsuba's
            # ptracer: depth > rr_depth), q following α η².
            throughput, survived = russian_roulette(throughput, sampler.next_1d(),
                                                    depth > self.rr_depth, eta)
            active &= survived

    def sample(self, scene, sampler, ray, active=True):
        raise ValueError("ptracer traces light paths: its passes splat to the film "
                         "(sample_splats), it estimates no radiance along a camera ray")
