r"""``sunsky``: the Hošek–Wilkie sky and sun as an environment (Mitsuba 3.9.1's
``src/emitters/sunsky.cpp`` on its ``include/mitsuba/render/sunsky.h``; the model, its
tables and its sampling densities are :mod:`gptrace.lights.sunsky_model`).

Parameters, as Mitsuba's: ``turbidity`` (3; in [1, 10]), ``albedo`` (0.3; the ground's,
uniform, each channel in [0, 1]), ``sun_scale`` and ``sky_scale`` (1; ≥ 0), ``sun_aperture``
(0.5358°, the sun's full aperture; in ]0°, 180°[), ``complex_sun`` (false: a uniform
disk; true: Hošek and Wilkie 2013's limb-darkened one), ``to_world`` (a rotation: the
model's frame is z-up, x towards the north), and the sun's position: ``sun_direction``
(normalised, in world space), or else the place and time ``latitude`` (35.6894),
``longitude`` (139.6917), ``timezone`` (9), ``year`` (2010), ``month`` (7), ``day``
(10), ``hour`` (15), ``minute`` and ``second`` (0), through Mitsuba's solar-vector
algorithm (Blanco-Muriel et al. 2001), not both. The sun's direction maps to the
model's frame by ``to_world``⁻¹ (a time and place are in that frame already).

A sun below the horizon is not an error in Mitsuba: it warns and the whole emitter is
black (radiance, samples and densities 0). gptrace warns, naming the scene, the element
and the sun's elevation, and does the same.

Radiance in world direction ``d`` (the ray's): ``ω = normalize(to_world⁻¹ d)``; zero
below the horizon (``ω.z < 0``); the sky and, within the sun's disk (``ω·ωs ≥ cos α``),
the sun. Sampling draws the sky's mixture or the sun's cone as the model module says;
the sampled point lies beyond everything, at twice the radius of the scene's bounding
sphere (grown to hold the reference point). Light paths (``sample_ray``, Mitsuba's)
take such a direction and start on the disk of the bounding sphere's radius R normal to
it, one radius out, with weight ``Le / (pdf_ω / (π R²))``.

Variants: RGB and spectral, as Mitsuba's (its mono variant refuses the plugin, and so
does gptrace). In the spectral variant the radiance is the spectral model's at the
path's wavelengths, sampling is the RGB variant's, and a light path's wavelengths are
drawn by the sun's and the sky's irradiance (:mod:`gptrace.lights.sunsky_model`).
"""
from __future__ import annotations

import math
import warnings
from typing import NamedTuple

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Array4f, Bool, Float, dr
from gptrace.core import variant
from gptrace.core.distribution import ContinuousDistribution
from gptrace.core.frame import Frame
from gptrace.core.ray import LARGEST, Ray
from gptrace.core.spectrum import CIE_Y_NORMALIZATION
from gptrace.core.warp import square_to_uniform_cone, square_to_uniform_disk_concentric
from gptrace.core.wavelengths import sample_shifted
from gptrace.plugin import f32, vector
from gptrace.registry import register

from . import sunsky_model as model
from .emitter import (DirectionSample, Emitter, is_uniform, lookup_at,
                      padded_bounding_sphere)

F32 = np.float32
TIME_PARAMS = ("latitude", "longitude", "timezone", "year", "month", "day", "hour",
               "minute", "second")


class SunState(NamedTuple):
    """Where the sun is, and what follows from it, for the lanes at hand: plain numbers
    for ``sunsky``'s fixed sun, Dr.Jit arrays where ``timed_sunsky`` follows it in time.
    Directions are in the model's frame."""

    dir: Array3f        # the sun's direction
    phi: object         # its azimuth φs
    up: object          # whether it is above the horizon (else the emitter is black)
    sky: tuple          # the sky's (coefficients (3 × 9), mean radiances (3)), per channel
    sun: Array3f        # the uniform sun's radiance, before scaling
    sky_w: object       # the probability of sampling the sky rather than the sun
    mixture: tuple      # the sky's sampling mixture (m₀..m₄)
    # The spectral variant's, per tabulated channel (an index per lane, and the lanes
    # to read, 0 elsewhere): the sky's (nine coefficients, mean radiance) and the
    # uniform sun's radiance before scaling, where ``sky`` and ``sun`` are None; the
    # sun's is given too the lanes that hit it with any wavelength in the table.
    sky_at: object = None
    sun_at: object = None


def _erf(x):
    return math.erf(x) if isinstance(x, float) else dr.erf(x)


class SunskyBase(Emitter):
    """The sky and sun of :mod:`gptrace.lights.sunsky_model` as an environment, whatever
    sets the sun (Mitsuba's ``BaseSunskyEmitter``): the parameters the two emitters share,
    the radiance, the sampling and the densities, given :meth:`sun_state`."""

    environment = True
    variants = ("rgb", "spectral")
    #: Mitsuba 3.9.1's ``BaseSunskyEmitter`` refuses its mono variant.
    mitsuba_refuses = {"mono": "its sunsky can only render in spectral or RGB modes"}
    albedo = param.texture("albedo", 0.3, "reflectance")

    def __init__(self, props):
        super().__init__(props)
        self.sun_scale = self._non_negative(props, "sun_scale")
        self.sky_scale = self._non_negative(props, "sky_scale")
        self.turbidity = props.float("turbidity", 3.0)
        if not 1.0 <= self.turbidity <= 10.0:
            raise props.error(f"'turbidity' must lie in [1, 10] (got {self.turbidity:g})")
        aperture = props.float("sun_aperture", 0.5358)
        self.half_aperture = f32(F32(0.5 * aperture) * F32(math.pi / 180))
        if not 0.0 < self.half_aperture < 0.5 * math.pi:
            raise props.error(f"'sun_aperture' must lie in ]0, 180[ degrees (got {aperture:g})")
        self.complex_sun = props.bool("complex_sun", False)
        if not is_uniform(self.albedo):
            raise props.error("'albedo' cannot be spatially varying")
        # The albedo per channel of the model's tables: its RGB, or in the spectral
        # variant its spectrum at their 11 wavelengths (Mitsuba's extract_albedo).
        self.spectral = variant.is_spectral()
        if self.spectral:
            lam = Float(model.WAVELENGTH_FIRST + model.WAVELENGTH_STEP
                        * np.arange(model.WAVELENGTH_COUNT, dtype=F32))
            at = lookup_at(Array4f(lam, lam, lam, lam), model.WAVELENGTH_COUNT)
            self.albedo_channels = np.asarray(self.albedo.eval(at)[0], F32)
        else:
            self.albedo_channels = self.albedo.constant.astype(F32)
        if np.any(self.albedo_channels < 0) or np.any(self.albedo_channels > 1):
            raise props.error(f"'albedo' must lie in [0, 1] in every channel "
                              f"(got {self.albedo_channels.tolist()})")
        # Directions map by the linear part of to_world, back by its inverse (a
        # rotation: Mitsuba would scale the sampled directions with anything else).
        self.to_world = props.transform("to_world")[:3, :3].astype(F32)
        if not np.allclose(self.to_world.T @ self.to_world, np.eye(3), atol=1e-5):
            raise props.error("'to_world' must be a rotation (or a reflection): Mitsuba "
                              "would scale the sampled directions with it")
        self.to_local = np.array(dr.rcp(dr.scalar.Matrix3f(self.to_world.tolist())))
        if self.spectral:
            self.sun_coefficients = model.load_table(model.sun_table(self.turbidity, True))
            self.sun_ld = model.load_table(model.spectral_tables()["sun_ld"].ravel())
        else:
            self.sun_coefficients = model.load_table(model.sun_table(self.turbidity))
        # 1 − cos α₀ and 1 − cos α in float32, as Mitsuba computes them (the first is
        # 0.2% off: the radiance keeps that).
        real = F32(1) - F32(math.cos(F32(model.SUN_HALF_APERTURE)))
        self.sun_solid_angle = F32(2 * math.pi) * real
        one_minus_cos = F32(1) - F32(math.cos(self.half_aperture))
        self.cos_aperture = f32(F32(1) - one_minus_cos)
        self.area_ratio = f32(real / one_minus_cos)
        self.sun_factor = f32(F32(self.sun_scale) * F32(self.area_ratio)
                              * F32(model.SPEC_TO_RGB_SUN_CONV))
        self.sun_pdf = f32(F32(1) / (F32(2 * math.pi) * one_minus_cos))
        self.bsphere_center, self.bsphere_radius = np.zeros(3), 1.0  # until set_scene

    @staticmethod
    def _non_negative(props, name: str) -> float:
        v = props.float(name, 1.0)
        if v < 0:
            raise props.error(f"'{name}' must be non-negative (got {v:g})")
        return v

    def sun_state(self, time) -> SunState:
        """The sun and what follows from it at the lanes' times."""
        raise NotImplementedError

    def set_scene(self, bbox):
        self.bsphere_center, self.bsphere_radius = padded_bounding_sphere(bbox)

    @staticmethod
    def _apply(m: np.ndarray, v: Array3f) -> Array3f:
        return Array3f(*(dr.dot(vector(row), v) for row in m))

    # --- radiance -----------------------------------------------------------------------

    def _radiance(self, w: Array3f, hit_sun, st: SunState, active, wavelengths=None):
        """The radiance towards the local direction w (unit), the sun included where
        ``hit_sun``; black where the sun is below the horizon, its direction's
        cos θ < 0 too (a polar angle of float32's π/2 has cos θ = −4·10⁻⁸, which Mitsuba's
        eval takes for night though its sampling does not). In the spectral variant, at
        the path's ``wavelengths``."""
        active = Bool(active) & (w.z >= 0) & st.up & (st.dir.z >= 0)
        if self.spectral:
            if st.up is False:
                return dr.zeros(Array4f, dr.width(w.x))
            return self._radiance_spectral(w, hit_sun, st, active, wavelengths)
        if st.up is False:
            return dr.zeros(Array3f, dr.width(w.x))
        gamma = dr.unit_angle(st.dir, w)
        res = dr.zeros(Array3f, dr.width(w.x))
        if self.sky_scale > 0:
            res = self.sky_scale * model.eval_sky(w.z, gamma, *st.sky)
        if self.sun_scale > 0:
            hit = Bool(hit_sun) & active
            if self.complex_sun:
                sun = model.eval_sun_complex(self.sun_coefficients, w.z, gamma,
                                             math.sin(self.half_aperture), hit)
            else:
                sun = dr.select(hit, st.sun, 0.0)
            res += sun * self.sun_factor
        return dr.select(active, res * CIE_Y_NORMALIZATION, 0.0)

    def _radiance_spectral(self, w: Array3f, hit_sun, st: SunState, active,
                           wavelengths: Array4f) -> Array4f:
        """:meth:`_radiance` at four wavelengths (the model module's spectral variant):
        each wavelength's two tabulated channels, interpolated."""
        gamma = dr.unit_angle(st.dir, w)
        cos_gamma = dr.cos(gamma)
        hit = Bool(hit_sun) & active
        sin_alpha = math.sin(self.half_aperture)
        channels = [model.spectral_channels(wavelengths[i]) for i in range(4)]
        # Whether any of the lane's wavelengths lies in the table (timed_sunsky's
        # uniform sun reads its irradiance for all four then).
        any_valid = channels[0][3] | channels[1][3] | channels[2][3] | channels[3][3]
        out = []
        for lo, hi, f, valid in channels:
            on = [active & valid & model.in_table(ch) for ch in (lo, hi)]
            res = Float(0.0)
            if self.sky_scale > 0:
                sky = [model.eval_sky_channel(w.z, gamma, cos_gamma, *st.sky_at(ch, m))
                       for ch, m in zip((lo, hi), on)]
                res = self.sky_scale * dr.lerp(sky[0], sky[1], f)
            if self.sun_scale > 0:
                if self.complex_sun:
                    sun = [model.eval_sun_spectral(self.sun_coefficients, ch, w.z, hit & m)
                           for ch, m in zip((lo, hi), on)]
                else:
                    sun = [st.sun_at(ch, hit & m, hit & any_valid)
                           for ch, m in zip((lo, hi), on)]
                sun = self.sun_scale * dr.lerp(sun[0], sun[1], f)
                if self.complex_sun:
                    sun = sun * model.limb_darkening(self.sun_ld, lo, hi, f, gamma,
                                                     sin_alpha, hit & valid)
                res = res + sun * self.area_ratio
            out.append(res)
        return dr.select(active, Array4f(*out), 0.0)

    def _hit_sun(self, w: Array3f, st: SunState) -> Bool:
        return dr.dot(st.dir, w) >= self.cos_aperture

    def _local(self, si) -> Array3f:
        return dr.normalize(self._apply(self.to_local, -si.wi))

    def eval(self, si, active=True):
        miss = Bool(active) & ~si.valid
        st = self.sun_state(si.time)
        w = self._local(si)
        return dr.select(miss, self._radiance(w, self._hit_sun(w, st), st, miss,
                                              si.wavelengths), 0.0)

    # --- sampling -----------------------------------------------------------------------

    def _sky_pdf(self, w: Array3f, st: SunState, active) -> Float:
        """The sky mixture's density per solid angle at the local direction w."""
        m0, m1, m2, m3, m4 = st.mixture
        cos_theta = dr.cos(model.unit_angle_z(w))
        active = Bool(active) & (cos_theta >= 0) & (cos_theta <= 1)
        phi = dr.atan2(w.y, w.x) - st.phi
        phi = dr.select(phi < -dr.pi, phi + dr.two_pi, phi)
        phi = dr.select(phi > dr.pi, phi - dr.two_pi, phi)
        warp = dr.fma(dr.square(cos_theta), 1.0 / (m1 * m1) - 1.0, 1.0)
        pdf_warp = dr.inv_two_pi * dr.rcp(m1 * dr.power(warp, 1.5))
        (lo_x, hi_x), (lo_y, hi_y) = self._gaussian_cdf_bounds(st)
        norm = (hi_x - lo_x) * (hi_y - lo_y) * m3 * m4
        x, y = (cos_theta - m2) / m3, phi / m4
        pdf_gauss = dr.inv_two_pi * dr.exp(-0.5 * (x * x + y * y)) / norm
        return dr.select(active, dr.lerp(pdf_warp, pdf_gauss, m0), 0.0)

    @staticmethod
    def _gaussian_cdf_bounds(st: SunState):
        """The truncated Gaussian's CDF at its bounds, ((cos θ = 0, 1), (φ = −π, π))."""
        m2, m3, m4 = st.mixture[2:]

        def cdf(x, mu, sigma):
            return 0.5 * (1.0 + _erf((x - mu) / (sigma * math.sqrt(2.0))))
        return ((cdf(0.0, m2, m3), cdf(1.0, m2, m3)), (cdf(-math.pi, 0.0, m4),
                                                        cdf(math.pi, 0.0, m4)))

    def _sample_sky(self, u: Array2f, st: SunState) -> Array3f:
        m0, m1, m2, m3, m4 = st.mixture
        gauss = u.x < m0
        ux = dr.select(gauss, u.x / m0, (u.x - m0) / (1.0 - m0))
        # The warp: cos θ = m₁ u / √(u² (m₁² − 1) + 1), φ uniform about the sun.
        denom = dr.fma(dr.square(ux), m1 * m1 - 1.0, 1.0)
        cos_warp = m1 * ux * dr.rsqrt(denom)
        phi_warp = (u.y - 0.5) * dr.two_pi
        # The truncated Gaussian, by its inverse CDFs.
        (lo_x, hi_x), (lo_y, hi_y) = self._gaussian_cdf_bounds(st)
        eps = float(np.finfo(F32).eps) / 2
        sx = dr.clip(dr.lerp(lo_x, hi_x, ux), eps, 1.0 - eps)
        sy = dr.clip(dr.lerp(lo_y, hi_y, u.y), eps, 1.0 - eps)
        cos_gauss = math.sqrt(2.0) * dr.erfinv(2.0 * sx - 1.0) * m3 + m2
        phi_gauss = math.sqrt(2.0) * dr.erfinv(2.0 * sy - 1.0) * m4
        cos_theta = dr.select(gauss, cos_gauss, cos_warp)
        cos_theta = dr.select(cos_theta < 0, 0.0, cos_theta)
        phi = dr.select(gauss, phi_gauss, phi_warp) + st.phi
        sp, cp = dr.sincos(phi)
        sin_theta = dr.safe_sqrt(1.0 - dr.square(cos_theta))
        return Array3f(sin_theta * cp, sin_theta * sp, cos_theta)

    def _sample_local(self, u: Array2f, st: SunState, active):
        """(local direction, sun hit, its density, active): the sky with probability w,
        else the sun's cone."""
        active = Bool(active) & st.up
        w = st.sky_w
        pick_sky = u.x < w
        sky = self._sample_sky(Array2f(u.x / w, u.y), st)
        cone = square_to_uniform_cone(Array2f((u.x - w) / (1.0 - w), u.y), self.cos_aperture)
        d = dr.select(pick_sky, sky, Frame.from_normal(st.dir).to_world(cone))
        active &= d.z >= 0
        hit = ~pick_sky | self._hit_sun(d, st)
        return d, hit, self._pdf_local(d, hit, st, active), active

    def _pdf_local(self, d: Array3f, hit_sun, st: SunState, active) -> Float:
        active = Bool(active) & (d.z >= 0) & st.up
        sky = self._sky_pdf(d, st, active)
        sun = dr.select(Bool(hit_sun) & active, self.sun_pdf, 0.0)
        return dr.select(active, dr.lerp(sun, sky, st.sky_w), 0.0)

    def sample_direction(self, ref, u, active=True):
        st = self.sun_state(ref.time)
        w, hit, pdf, active = self._sample_local(u, st, active)
        radius = dr.maximum(self.bsphere_radius, dr.norm(ref.p - vector(self.bsphere_center)))
        d = self._apply(self.to_world, w)
        dist = 2.0 * radius
        ds = DirectionSample(p=dr.fma(d, dist, ref.p), d=d, dist=dist,
                             pdf=dr.select(active, pdf, 0.0),
                             delta=dr.zeros(Bool, dr.width(pdf)))
        weight = self._radiance(w, hit, st, active, ref.wavelengths) / pdf
        ok = active & dr.all(dr.isfinite(weight))
        return ds, dr.select(ok, weight, 0.0)

    def pdf_direction(self, ref, si, active=True):
        miss = Bool(active) & ~si.valid
        st = self.sun_state(si.time)
        w = self._local(si)
        return dr.select(miss, self._pdf_local(w, self._hit_sun(w, st), st, miss), 0.0)

    def wavelength_sample(self, u: Array4f, active) -> tuple[Array4f, Array4f]:
        """(wavelengths, 1 / their density) of four shifted uniform numbers, as
        Mitsuba's ``sample_wlgth`` (the spectral variant only)."""
        raise NotImplementedError

    def sample_wavelengths(self, si, wavelength_u, active=True):
        # Mitsuba's sunsky.h: the wavelengths of sample_wlgth, weighed by the radiance
        # towards -si.wi at the lane's time; in RGB no wavelengths and the radiance.
        st = self.sun_state(si.time)
        w = self._local(si)
        if not self.spectral:
            return variant.no_wavelengths(), self._radiance(w, self._hit_sun(w, st), st,
                                                            active)
        lam, inv_pdf = self.wavelength_sample(sample_shifted(wavelength_u), active)
        Le = self._radiance(w, self._hit_sun(w, st), st, active, lam)
        return lam, inv_pdf * Le

    def sample_ray(self, u_pos, u_dir, active=True, time=0.0, wavelength_u=None):
        # Mitsuba's sunsky.h: a direction as sample_direction draws it, the ray along
        # its opposite from a point of the disk of the bounding sphere's radius normal to
        # it, one radius out; its density the direction's times 1 / (π R²). In the
        # spectral variant the ray's wavelengths are sample_wlgth's, the weight times
        # their 1 / density.
        st = self.sun_state(time)
        w, hit, pdf, active = self._sample_local(u_dir, st, active)
        radius = self.bsphere_radius
        pdf = pdf * f32(F32(1 / math.pi) / (F32(radius) * F32(radius)))
        active &= pdf > 0
        d_world = self._apply(self.to_world, -w)
        offset = square_to_uniform_disk_concentric(u_pos)
        perp = Frame.from_normal(d_world).to_world(Array3f(offset.x, offset.y, 0.0))
        o = dr.fma(perp - d_world, radius, vector(self.bsphere_center))
        ray = Ray(o, d_world, Float(LARGEST))
        if self.spectral:
            ray.wavelengths, inv_pdf = self.wavelength_sample(sample_shifted(wavelength_u),
                                                              active)
            weight = inv_pdf * self._radiance(w, hit, st, active, ray.wavelengths) / pdf
        else:
            weight = self._radiance(w, hit, st, active) / pdf
        ok = active & dr.all(dr.isfinite(weight))
        return ray, dr.select(ok, weight, 0.0)


@register("emitter", "sunsky")
class SunskyEmitter(SunskyBase):
    def __init__(self, props):
        super().__init__(props)
        self.sun_theta, self.sun_phi = self._sun_angles(props)
        eta = 0.5 * math.pi - self.sun_theta
        self.below_horizon = self.sun_theta > 0.5 * math.pi
        if self.below_horizon:
            warnings.warn(f"{props.where}: emitter 'sunsky': the sun is below the horizon "
                          f"(elevation {math.degrees(eta):.4g}°); the sky is black, as in "
                          "Mitsuba", stacklevel=2)
        self.sun_dir = model.sun_direction_of(self.sun_theta, self.sun_phi)
        self.sky_params, self.sky_rad = model.sky_coefficients(
            self.turbidity, self.albedo_channels, eta, self.spectral)
        self.sun_uniform = (model.sun_irradiance(self.turbidity, eta, self.spectral)
                            / self.sun_solid_angle)
        if self.spectral:
            self.sky_rows = model.sky_table(self.sky_params, self.sky_rad)
            self.sun_rows = model.load_table(self.sun_uniform)
            self.wavelength_pdf = ContinuousDistribution(
                model.WAVELENGTH_FIRST, model.WAVELENGTH_LAST,
                model.wavelength_density(self.turbidity, eta))
        # Mitsuba weighs the sun's luminance by the area ratio too (a wider sun is
        # sampled less often, though its power is the same).
        self.sky_w = model.sky_probability(self.turbidity, eta, self.sky_scale,
                                           f32(F32(self.sun_scale) * F32(self.area_ratio)))
        self.mixture = model.mixture_weights(self.turbidity, eta).astype(np.float64)

    def wavelength_sample(self, u, active):
        pdf = self.wavelength_pdf
        lam = [pdf.sample(u[i], active) for i in range(4)]
        return Array4f(*lam), Array4f(*(dr.rcp(pdf.eval_pdf_normalized(x, active))
                                        for x in lam))

    def _sun_angles(self, props) -> tuple[float, float]:
        """(θs, φs) of the sun in the model's frame."""
        if props.has("sun_direction"):
            given = [p for p in TIME_PARAMS if props.has(p)]
            if given:
                raise props.error("give either 'sun_direction' or the time and place "
                                  f"({', '.join(given)}), not both")
            d = props.vector("sun_direction")
            if not np.linalg.norm(d) > 0:
                raise props.error(f"'sun_direction' must not be zero (got {d.tolist()})")
            return self._local_angles(dr.normalize(vector(d)))
        when = [props.int(p, v) for p, v in (("year", 2010), ("month", 7), ("day", 10))]
        when += [props.float(p, v) for p, v in (("hour", 15.0), ("minute", 0.0),
                                                ("second", 0.0))]
        # A time and place give the sun in the model's frame; Mitsuba takes it to world
        # space and back, which moves it by a float32 ulp or so.
        local = model.sun_direction_of(*model.sun_coordinates(*when, *location(props)))
        return self._local_angles(self._apply(self.to_world, vector(local)))

    def _local_angles(self, d: Array3f) -> tuple[float, float]:
        """(θs, φs) of the world direction d in the model's frame, in float32 as Mitsuba:
        to_world⁻¹, then ``dir_to_sph``."""
        d = self._apply(self.to_local, d)
        return float(model.unit_angle_z(d)[0]), float(dr.atan2(d.y, d.x)[0])

    def sun_state(self, time) -> SunState:
        common = (vector(self.sun_dir), self.sun_phi, not self.below_horizon)
        if self.spectral:
            return SunState(*common, None, None, self.sky_w, tuple(self.mixture.tolist()),
                            lambda ch, on: model.sky_row(self.sky_rows, ch, on),
                            lambda ch, on, _: dr.gather(Float, self.sun_rows, ch, on))
        return SunState(*common, (self.sky_params.tolist(), self.sky_rad.tolist()),
                        Array3f(*self.sun_uniform.tolist()), self.sky_w,
                        tuple(self.mixture.tolist()))


def location(props) -> list[float]:
    """(latitude, longitude, timezone), Mitsuba's defaults: Tokyo."""
    return [props.float(p, v) for p, v in (("latitude", 35.6894), ("longitude", 139.6917),
                                           ("timezone", 9.0))]
