"""The emitter interface, and the per-lane dispatch over a scene's emitters.

Conventions: an emitter's ``sample_direction(ref, u)`` draws a point ``p`` to light the
reference point ``ref`` and returns its density per solid angle at ``ref`` (1 for delta
lights) with the weight ``Le / pdf``; ``pdf_direction(ref, si)`` is that density for the
emitter point ``si`` a ray from ``ref`` found; ``eval(si)`` is the radiance arriving along
the ray that produced ``si`` (for the environment: the ray that escaped).

The table selects emitters uniformly, ``pmf = 1 / N`` over all N emitters including the
environment, as Mitsuba does (not proportional to power). Every density the table
returns is the product of that pmf and the emitter's own density, so integrators can put
it straight into a MIS weight.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gptrace import param
from gptrace.backend import (Array2f, Array3f, Array4f, Bool, Float, Int32, UInt32,
                             device_array, dr)
from gptrace.core import variant
from gptrace.core.interaction import Interaction, SurfaceInteraction
from gptrace.core.ray import RAY_EPSILON, Ray
from gptrace.core.wavelengths import sample_shifted
from gptrace.plugin import Plugin, PluginTable


@dataclass
class DirectionSample:
    p: Array3f = field(default_factory=Array3f)   # sampled point on the emitter
    d: Array3f = field(default_factory=Array3f)   # unit direction from the reference point towards p
    dist: Float = field(default_factory=Float)    # distance to p
    pdf: Float = field(default_factory=Float)     # density per solid angle (1 for delta lights)
    delta: Bool = field(default_factory=Bool)     # sampled from a delta light (its MIS weight is 1)
    DRJIT_STRUCT = {"p": Array3f, "d": Array3f, "dist": Float, "pdf": Float, "delta": Bool}


def padded_bounding_sphere(bbox: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, float]:
    """(centre, radius) of the sphere about the scene's box, widened by RayEpsilon as
    Mitsuba's ``BoundingBox::bounding_sphere`` users do; an empty scene gives a sphere of
    radius RayEpsilon at the origin."""
    lo, hi = bbox
    if not np.all(hi >= lo):
        return np.zeros(3), RAY_EPSILON
    center = (lo + hi) / 2
    return center, max(RAY_EPSILON, float(np.linalg.norm(hi - center)) * (1.0 + RAY_EPSILON))


def is_uniform(texture) -> bool:
    """Whether ``texture`` is the same at every point: a constant, or a spectrum of the
    spectral variant (a texture saying ``spatially_varying = False``)."""
    return texture.constant is not None or not getattr(texture, "spatially_varying", True)


def lookup_at(wavelengths, width: int, p=None, uv=None) -> SurfaceInteraction:
    """An interaction at which an emitter evaluates its own texture (Mitsuba's
    ``dr::zeros<SurfaceInteraction3f>()`` with ``p``, ``uv`` and the reference's
    ``wavelengths`` set)."""
    si = dr.zeros(SurfaceInteraction, width)
    if p is not None:
        si.p = p
    if uv is not None:
        si.uv = uv
    if wavelengths is not None:
        si.wavelengths = wavelengths
    return si


def sample_emission(texture, si, wavelength_u, active=True):
    """``(wavelengths, Le / p(λ))``: a light path's wavelengths drawn from the emission
    ``texture`` at ``si`` with one uniform number per lane, shifted to four
    (``math::sample_shifted``) as Mitsuba's emitters pass it to
    ``Texture::sample_spectrum``; a group's texture
    (:meth:`gptrace.param.GatheredTexture.sample_spectrum`) samples each lane's own."""
    return texture.sample_spectrum(si, sample_shifted(wavelength_u), active)


def path_emission(texture, ray: Ray, active=True, wavelength_u=None):
    """What a light path's ``ray`` starts with from the emission ``texture``, the same
    everywhere: its value, or with ``wavelength_u`` (the spectral variant) ``Le / p(λ)``
    at wavelengths drawn from it (:func:`sample_emission`), which the ray then carries."""
    if wavelength_u is None:
        return texture.eval(None, active)
    si = lookup_at(None, dr.width(ray.o.x), ray.o)
    ray.wavelengths, value = sample_emission(texture, si, wavelength_u, active)
    return value


def direction_sample(ref_p: Array3f, p: Array3f, pdf: Float, delta: bool) -> DirectionSample:
    d = p - ref_p
    dist = dr.norm(d)
    return DirectionSample(p=p, d=d / dist, dist=dist, pdf=pdf, delta=Bool(delta))


class Emitter(Plugin):
    """An emitter plugin."""

    kind = "emitter"
    variants = ("rgb",)   # each plugin lists those it renders in
    #: A delta light (point, spot, directional): reached only by emitter sampling.
    delta = False
    #: An environment: lights rays that escape the scene.
    environment = False
    #: Lives on a shape, which :meth:`attach` gives it.
    on_shape = False
    #: Its light changes with the path's time (``timed_sunsky``): :meth:`sample_ray`
    #: takes the time too, as Mitsuba's does (the other methods read it off their
    #: interactions).
    timed = False

    def attach(self, shape_index: int, shapes) -> None:
        """Place the emitter on scene shape ``shape_index`` (area lights)."""
        raise ValueError(f"emitter '{self.name}' cannot be attached to a shape (use 'area')")

    def set_scene(self, bbox: tuple[np.ndarray, np.ndarray]) -> None:
        """Told the scene's bounds once the scene is assembled (Mitsuba's ``set_scene``)."""

    def eval(self, si: SurfaceInteraction, active=True) -> Array3f:
        raise NotImplementedError

    def sample_direction(self, ref: Interaction, u: Array2f, active=True):
        """(DirectionSample, Le / pdf); visibility is not tested here."""
        raise NotImplementedError

    def pdf_direction(self, ref: Interaction, si: SurfaceInteraction, active=True) -> Float:
        raise NotImplementedError

    def sample_position(self, u: Array2f, active=True, wavelength_u=None):
        """(p, n, Le / pdf_A): a point on the emitter by area, for a light tracer's
        emitters seen by the camera (Mitsuba's ``sample_position`` times its radiance).
        With ``wavelength_u`` (the spectral variant), (p, n, Le / (pdf_A p(λ)),
        wavelengths): the wavelengths drawn from the emission there
        (:meth:`sample_wavelengths`)."""
        raise NotImplementedError(f"emitter '{self.name}' cannot start light paths "
                                  "(sample_position) in gptrace")

    def sample_wavelengths(self, si: SurfaceInteraction, wavelength_u: Float, active=True):
        """``(wavelengths, Le / p(λ))`` of the light leaving the emitter point ``si``
        (for an environment, towards ``-si.wi``), drawn from its emission spectrum
        (Mitsuba's ``Emitter::sample_wavelengths``)."""
        raise NotImplementedError(f"emitter '{self.name}' cannot draw wavelengths in "
                                  "gptrace")

    def sample_ray(self, u_pos: Array2f, u_dir: Array2f, active=True, wavelength_u=None):
        """(Ray, Le cos θ / (pdf_A pdf_ω)): a ray leaving the emitter, for a light tracer
        (Mitsuba's ``sample_ray``, its position sample first). With ``wavelength_u``
        (the spectral variant) the ray carries wavelengths drawn from the emission, and
        the weight is divided by their density."""
        raise NotImplementedError(f"emitter '{self.name}' cannot start light paths "
                                  "(sample_ray) in gptrace")


class DeltaEmitter(Emitter):
    """A light concentrated on a point or a direction (point, spot, directional): no ray
    ever hits it, so only emitter sampling reaches it; its radiance on a hit and its
    density per solid angle are zero."""

    delta = True

    def eval(self, si: SurfaceInteraction, active=True):
        return variant.spectrum_type()(0.0)

    def pdf_direction(self, ref: Interaction, si: SurfaceInteraction, active=True) -> Float:
        return Float(0.0)

    def sample_position(self, u: Array2f, active=True, wavelength_u=None):
        # A light tracer's camera never sees a delta light (Mitsuba's ptracer skips them).
        width = dr.width(u.x)
        out = (dr.zeros(Array3f, width), dr.zeros(Array3f, width),
               dr.zeros(variant.spectrum_type(), width))
        return out if wavelength_u is None else out + (dr.zeros(Array4f, width),)


class ShapeEmitter(Emitter):
    """An emitter that a shape carries (area, directionalarea): it takes its placement from
    the shape, which :meth:`attach` gives it, so it may not have a ``to_world`` (as in
    Mitsuba)."""

    on_shape = True
    shape = param.index()   # the scene shape it sits on (attach)

    def __init__(self, props):
        if props.has("to_world"):
            raise props.error("an emitter on a shape takes its placement from the shape; "
                              "it may not have a to_world")
        super().__init__(props)
        self.shape = -1
        self.shapes = None

    def attach(self, shape_index: int, shapes) -> None:
        self.shape, self.shapes = shape_index, shapes

    def _radiance_at(self, p, uv, active, wavelengths=None):
        """The radiance (``self.radiance``) of the point ``p`` (``uv``), as a ray hitting
        it there sees it, at ``wavelengths`` (the spectral variant's, where given)."""
        si = dr.zeros(SurfaceInteraction, dr.width(p))
        si.p, si.uv, si.valid = p, uv, Bool(True)
        if wavelengths is not None:
            si.wavelengths = wavelengths
        return self.radiance.eval(si, active)

    def point_by_area(self, u, active=True, wavelength_u=None):
        """(p, n, Le / pdf_A): a point of the shape as it samples one by area; with
        ``wavelength_u``, (p, n, Le / (pdf_A p(λ)), wavelengths), the wavelengths drawn
        from the radiance there (:meth:`sample_wavelengths`)."""
        active = Bool(active)
        p, n, uv, pdf = self.shapes.sample_position(self.shape, u, active)
        ok = active & (pdf > 0)
        if wavelength_u is None:
            return p, n, dr.select(ok, self._radiance_at(p, uv, ok) / pdf, 0.0)
        lam, weight = self.sample_wavelengths(lookup_at(None, dr.width(p), p, uv),
                                              wavelength_u, ok)
        return p, n, dr.select(ok, weight / pdf, 0.0), lam

    def sample_wavelengths(self, si, wavelength_u, active=True):
        return sample_emission(self.radiance, si, wavelength_u, active)


class EmitterTable:
    """The emitters of a scene, the shape each area emitter sits on, and the environment."""

    def __init__(self, emitters: list[Emitter], shape_emitter: list[int]):
        self.emitters = emitters
        self.table = PluginTable(emitters)
        self.count = len(emitters)
        envs = [i for i, e in enumerate(emitters) if e.environment]
        if len(envs) > 1:
            raise ValueError("a scene can hold only one environment emitter")
        self.env = envs[0] if envs else -1
        self.on_shapes = any(e.on_shape for e in emitters)
        #: Whether a ray can find an emitter (an area light or the environment); where
        #: none can, BSDF-sampled rays carry no emitted light.
        self.found_by_rays = self.on_shapes or self.env >= 0
        self.shape_emitter = device_array(Int32, np.array(shape_emitter or [-1], np.int32))
        self.pmf = 1.0 / self.count if self.count else 0.0

    def _index(self, si: SurfaceInteraction, active) -> UInt32:
        """The emitter a ray found: the hit shape's, or the environment's for a miss;
        an index past the table where there is none."""
        none = UInt32(self.count)
        index = dr.full(UInt32, self.env if self.env >= 0 else self.count, dr.width(si.valid))
        if self.on_shapes:
            em = dr.gather(Int32, self.shape_emitter, si.shape, active & si.valid)
            index = dr.select(si.valid, dr.select(em >= 0, UInt32(em), none), index)
        else:
            index = dr.select(si.valid, none, index)
        return index

    def eval(self, si: SurfaceInteraction, active=True) -> Array3f:
        """Radiance arriving along the ray that produced ``si``."""
        active = Bool(active)
        # A full-width default: with only delta lights no group runs, and a folded
        # width-1 constant would not do as the state of an integrator's loop.
        return self.table.dispatch(self._index(si, active), active,
                                   lambda e, here: e.eval(si, here),
                                   dr.zeros(variant.spectrum_type(), dr.width(si.valid)))

    def is_emitter(self, si: SurfaceInteraction) -> Bool:
        """Whether the hit shape carries an area emitter."""
        if not self.on_shapes:
            return dr.zeros(Bool, dr.width(si.valid))
        return si.valid & (dr.gather(Int32, self.shape_emitter, si.shape, si.valid) >= 0)

    def found(self, si: SurfaceInteraction) -> Bool:
        """Whether the ray that produced ``si`` found an emitter: an area emitter's shape,
        or the environment where it missed."""
        return self._index(si, Bool(True)) < self.count

    def pdf_direction(self, ref: Interaction, si: SurfaceInteraction, active=True) -> Float:
        """Density (pmf × solid angle) with which emitter sampling at ``ref`` would have
        produced the emitter point ``si`` (or the escaped direction)."""
        active = Bool(active)
        pdf = self.table.dispatch(self._index(si, active), active,
                                  lambda e, here: e.pdf_direction(ref, si, here), Float(0.0))
        return pdf * self.pmf

    def sample_direction(self, ref: Interaction, u: Array2f, active=True):
        """Pick an emitter uniformly, then a direction towards it.

        Returns (DirectionSample with pmf × density, Le / (pmf × density)); the weight is
        0 where the sample is invalid. Visibility is not tested here."""
        width = dr.width(ref.p)
        if self.count == 0:  # no emitters: nothing to sample
            return dr.zeros(DirectionSample, width), dr.zeros(variant.spectrum_type(), width)
        active = Bool(active)
        n = self.count
        index = dr.minimum(UInt32(u.x * float(n)), n - 1)
        u = Array2f(u.x * float(n) - Float(index), u.y)  # reuse the sample (Mitsuba)
        ds, weight = self.table.dispatch(index, active,
                                         lambda e, here: e.sample_direction(ref, u, here),
                                         (dr.zeros(DirectionSample, width),
                                          dr.zeros(variant.spectrum_type(), width)))
        ds.pdf = ds.pdf * self.pmf
        ok = active & (ds.pdf > 0)
        return ds, dr.select(ok, weight / self.pmf, 0.0)

    def _pick(self, u: Float):
        """(emitter index, the sample reused) of a uniform pick (Mitsuba's
        ``sample_emitter``)."""
        index = dr.minimum(UInt32(u * float(self.count)), self.count - 1)
        return index, u * float(self.count) - Float(index)

    def sample_visible(self, u_pick: Float, u: Array2f, ref_p, active=True, time=0.0,
                       wavelength_u=None):
        """Pick an emitter uniformly, then a point of it for a light tracer's camera to
        see (Mitsuba's ``ptracer``): on a shape by area (:meth:`Emitter.sample_position`),
        of the environment towards a direction drawn from ``ref_p`` (the sensor's
        position) by ``sample_direction``, its weight ``Le / pdf_ω`` times the squared
        distance (per unit area of the far sphere, whose normal faces ``ref_p``); none of
        a delta light; all at the path's ``time``. (p, n, weight / pmf, whether p lies
        on a surface.) With ``wavelength_u`` (the spectral variant), the wavelengths
        drawn from the emission at that point as well, the weight divided by their
        density in place of the radiance, as Mitsuba's ptracer weighs its
        ``sample_wavelengths`` (p, n, weight / pmf, surface, wavelengths)."""
        width = dr.width(u.x)
        active = Bool(active)
        index, _ = self._pick(u_pick)
        ref = Interaction(p=dr.zeros(Array3f, width) + Array3f(*map(float, ref_p)),
                          n=dr.zeros(Array3f, width), time=dr.zeros(Float, width) + time)
        spectral = wavelength_u is not None
        if spectral:
            ref.wavelengths = dr.zeros(Array4f, width)   # no radiance is read there

        def one(e, here):
            if e.environment:
                ds, weight = e.sample_direction(ref, u, here)
                if not spectral:
                    return ds.p, -ds.d, weight * dr.square(ds.dist), dr.zeros(Bool, width)
                si = lookup_at(None, width, ds.p)
                si.wi = -ds.d
                lam, weight = e.sample_wavelengths(si, wavelength_u, here)
                weight = dr.select(ds.pdf > 0, weight * dr.square(ds.dist) / ds.pdf, 0.0)
                return ds.p, -ds.d, weight, dr.zeros(Bool, width), lam
            out = e.sample_position(u, here, wavelength_u) if spectral else \
                e.sample_position(u, here)
            return out[:3] + (dr.full(Bool, True, width),) + out[3:]

        default = (dr.zeros(Array3f, width), dr.zeros(Array3f, width),
                   dr.zeros(variant.spectrum_type(), width), dr.zeros(Bool, width))
        if spectral:
            default += (dr.zeros(Array4f, width),)
        out = self.table.dispatch(index, active, one, default)
        return (out[0], out[1], out[2] / self.pmf) + tuple(out[3:])

    def sample_ray(self, u_pick: Float, u_pos: Array2f, u_dir: Array2f, active=True,
                   time=0.0):
        """Pick an emitter uniformly, then a ray leaving it at the path's ``time``:
        (Ray, its weight / pmf)."""
        width = dr.width(u_pos.x)
        active = Bool(active)
        index, u_reused = self._pick(u_pick)
        # The spectral variant's wavelengths: the pick's number reused (Mitsuba's
        # sample_emitter_ray passes it to the emitter's sample_ray).
        extra = {"wavelength_u": u_reused} if variant.is_spectral() else {}

        def one(e, here):
            if e.timed:
                return e.sample_ray(u_pos, u_dir, here, time=time, **extra)
            return e.sample_ray(u_pos, u_dir, here, **extra)
        ray, weight = self.table.dispatch(index, active, one,
                                          (dr.zeros(Ray, width),
                                           dr.zeros(variant.spectrum_type(), width)))
        return ray, weight / self.pmf
