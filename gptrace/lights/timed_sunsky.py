r"""``timed_sunsky``: the Hošek–Wilkie sky and sun of ``sunsky`` (:mod:`gptrace.lights.sunsky`)
as they move over days (Mitsuba 3.9.1's ``src/emitters/timed_sunsky.cpp``): each path
sees the sky at its own time, so that an image with an open shutter averages the light
of many days.

Parameters, as Mitsuba's: ``sunsky``'s ``turbidity``, ``albedo``, ``sun_scale``,
``sky_scale``, ``sun_aperture``, ``complex_sun``, ``to_world``, ``latitude``,
``longitude`` and ``timezone``; the period, from ``start_year`` (2025), ``start_month``
(1) and ``start_day`` (1) to ``end_year`` (``start_year`` + 1), ``end_month``
(``start_month``) and ``end_day`` (``start_day``); the hours of each day it spans,
``window_start_time`` (7) to ``window_end_time`` (19), each in [0, 24]; and the
shutter, ``shutter_open`` (0) to ``shutter_close`` (1), which should be the sensor's.

Time (Mitsuba's ``get_sun_angles``): a path's time ``t`` maps to ``s = (t − open) /
(close − open)``; with ``N`` the whole days from the start to the end (at 0:00, at least
1) and ``x = s (N − ε)`` (ε = 2⁻²⁴), the day is ``start_day + ⌊x⌋`` of the start's month
and year (running on past the month's end, as the Julian day does) and the hour
``window_start + (window_end − window_start)(x − ⌊x⌋)``. The sun's position then is
``sunsky``'s, at that place and time, in the model's frame; a lane whose sun is below
the horizon is black there (no warning: other times are lit).

Per lane, as Mitsuba interpolates them: the sky's coefficients on their Bézier curve at
the sun's elevation; the uniform sun's irradiance, the probability of sampling the sky
(``s_sky Y_sky / (s_sky Y_sky + s_sun Y_sun)`` at each of the 30 tabulated elevations,
the sun's luminance not weighed by the aperture's area ratio as ``sunsky``'s is; where
it is 0, 1) and the sky's sampling mixture as a Dr.Jit linear texture reads the
tables by elevation, clamped: the first two at ``u = ((ηs° − 2) / 3) / 30``, the mixture
at ``u = (ηs° − 2) / 86``, the table's rows at their texels' centres (half a row off
``sunsky``'s lookups, which Mitsuba's fixed sun does not take through a texture).
Sampling is ``sunsky``'s with these: the sky's mixture with that probability, else the
sun's cone.

Spectral variant: ``sunsky``'s spectral model with these lookups of the spectral tables,
and two departures of Mitsuba's plugin kept: a light path's wavelengths are uniform on
[360, 720] nm (1 / density 360 nm); and the uniform sun (not the complex one, nor the
sky) is not black past 720 nm on a lane with any of its four wavelengths in the table:
Mitsuba reads the irradiance there of all 11 channels and 0 for a 12th, so that between
720 and 760 nm the sun is the 720 nm channel's times (760 − λ) / 40.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import Array3f, Array4f, Float, Int32, dr
from gptrace.core.spectrum import CIE_MAX, CIE_MIN
from gptrace.plugin import f32
from gptrace.registry import register

from . import sunsky_model as model
from .sunsky import SunskyBase, SunState, location

F32 = np.float32
EPSILON = 2.0 ** -24      # Dr.Jit's Epsilon<float>


def elapsed_days(year: int, month: int, day: int, timezone: float) -> float:
    """Days from J2000.0 to 0:00 local time of the date, in float32 as Mitsuba's
    ``DateTimeRecord::to_elapsed_julian_date``."""
    return float(model.elapsed_julian_days(year, month, day, Float(0.0), 0.0, 0.0,
                                           timezone)[0])


@register("emitter", "timed_sunsky")
class TimedSunskyEmitter(SunskyBase):
    timed = True

    def __init__(self, props):
        super().__init__(props)
        self.shutter_open = props.float("shutter_open", 0.0)
        close = props.float("shutter_close", 1.0)
        span = F32(close) - F32(self.shutter_open)
        if span < 0:
            raise props.error("'shutter_close' must not be less than 'shutter_open' (got "
                              f"{self.shutter_open:g} to {close:g})")
        self.inv_shutter = f32(F32(1) / span) if span > 0 else math.inf
        self.window = [props.float(p, v) for p, v in (("window_start_time", 7.0),
                                                      ("window_end_time", 19.0))]
        for name, hour in zip(("window_start_time", "window_end_time"), self.window):
            if not 0.0 <= hour <= 24.0:
                raise props.error(f"'{name}' must lie in [0, 24] hours (got {hour:g})")
        if self.window[0] > self.window[1]:
            raise props.error("'window_start_time' must not be after 'window_end_time' "
                              f"(got {self.window[0]:g} and {self.window[1]:g})")
        self.location = location(props)
        start = [props.int(p, v) for p, v in (("start_year", 2025), ("start_month", 1),
                                              ("start_day", 1))]
        end = [props.int(p, v) for p, v in zip(("end_year", "end_month", "end_day"),
                                               (start[0] + 1, start[1], start[2]))]
        self.start = start
        jd = [elapsed_days(*date, self.location[2]) for date in (start, end)]
        if jd[0] > jd[1]:
            raise props.error(f"the start date {'-'.join(map(str, start))} is after the "
                              f"end date {'-'.join(map(str, end))}")
        self.days = max(math.floor(F32(jd[1]) - F32(jd[0])), 1)
        self.sky_points = model.sky_control_points(self.turbidity, self.albedo_channels,
                                                   self.spectral)
        if self.spectral:
            self.sky_rows = model.sky_table(*self.sky_points)
        t = model.tables()
        luminance = [model._take(t[k], self.turbidity - 1).astype(np.float64)
                     for k in ("sky_luminance", "sun_luminance")]
        sky, sun = F32(self.sky_scale) * luminance[0], F32(self.sun_scale) * luminance[1]
        with np.errstate(invalid="ignore", divide="ignore"):
            weight = (sky / (sky + sun)).astype(F32)
        self.sky_w_table = model.texel_columns(np.where(np.isfinite(weight), weight, 0))
        if self.spectral:
            self.irradiance_rows = model.load_table(
                model._take(model.spectral_tables()["sun_irradiance"], self.turbidity - 1))
        else:
            self.irradiance_table = model.texel_columns(
                model._take(t["sun_irradiance_rgb"], self.turbidity - 1))
        self.mixture_table = model.texel_columns(
            model._take(np.moveaxis(t["sampling_weights"], 1, 0), self.turbidity - 1))

    def wavelength_sample(self, u, active):
        # Mitsuba's timed_sunsky: uniform over the tables' range within the CIE's,
        # [360, 720] nm.
        lo, hi = max(CIE_MIN, model.WAVELENGTH_FIRST), min(CIE_MAX, model.WAVELENGTH_LAST)
        return lo + (hi - lo) * u, dr.zeros(Array4f, dr.width(u[0])) + (hi - lo)

    def sun_angles(self, time) -> tuple[Float, Float]:
        """(θs, φs) per lane at the paths' times."""
        s = (Float(time) - f32(F32(self.shutter_open))) * self.inv_shutter
        x = s * f32(F32(self.days) - F32(EPSILON))
        day = Int32(dr.floor(x))
        start, end = self.window
        hour = start + (end - start) * (x - Float(day))
        return model.solar_angles(self.start[0], self.start[1], day + self.start[2], hour,
                                  0.0, 0.0, *self.location)

    def sun_state(self, time) -> SunState:
        theta, phi = self.sun_angles(time)
        eta = 0.5 * dr.pi - theta
        degrees = eta * (180 / math.pi)
        u = ((degrees - 2.0) / 3.0) / 30.0
        sky_w = model.texel_lookup(self.sky_w_table, u)[0]
        mixture = model.texel_lookup(self.mixture_table, (degrees - 2.0) / 86.0)
        up = theta <= 0.5 * dr.pi
        if self.spectral:
            solid_angle = float(self.sun_solid_angle)

            def sun_at(ch, _, lane_lit):
                # Mitsuba's timed_sunsky reads the irradiance of every channel where any
                # of the lane's wavelengths is in the table, and it is 0 in no other
                # channel than the 12th: past 720 nm (to 760 nm) the uniform sun is the
                # last channel's fading linearly to 0 (its complex sun and sky are 0).
                lit = lane_lit & model.in_table(ch)
                return model.texel_lookup_at(self.irradiance_rows, model.WAVELENGTH_COUNT,
                                             u, ch, lit) / solid_angle
            return SunState(model.sph_dir(theta, phi), phi, up, None, None,
                            dr.select(sky_w == 0, 1.0, sky_w), tuple(mixture),
                            lambda ch, on: model.bezier_row(self.sky_rows, ch, eta, on),
                            sun_at)
        irradiance = model.texel_lookup(self.irradiance_table, u)
        return SunState(model.sph_dir(theta, phi), phi, up,
                        model.sky_coefficients_at(*self.sky_points, eta),
                        Array3f(*irradiance) / float(self.sun_solid_angle),
                        dr.select(sky_w == 0, 1.0, sky_w), tuple(mixture))
