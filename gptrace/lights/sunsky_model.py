r"""The Hošek–Wilkie sky and sun in RGB, and the sampling densities Mitsuba 3.9.1 fits to
them (its ``include/mitsuba/render/sunsky.h``), for ``sunsky``.

Frame: the model's local frame is z-up; a direction ``ω`` has ``cos θ = ω.z`` and the sun
lies at the polar angle ``θs`` and azimuth ``φs`` (``ωs = (cos φs sin θs, sin φs sin θs,
cos θs)``); its elevation is ``η = π/2 − θs``. ``γ`` is the angle between ``ω`` and ``ωs``.

Sky (Hošek and Wilkie 2012, "An analytic model for full spectral sky-dome radiance",
eq. 9), per channel, with the nine coefficients ``A..I`` and the mean radiance ``L_M``::

    L = (1 + A exp(B / (cos θ + 0.01))) · (C + D exp(E γ) + F cos²γ + G χ(H, γ)
        + I √cos θ) · L_M,      χ(H, γ) = (1 + cos²γ) / (1 + H² − 2 H cos γ)^{3/2}

(the dataset's coefficient order is A, B, C, D, E, F, G, I, H). The coefficients and
``L_M`` are interpolated linearly in turbidity T ∈ [1, 10] (levels 1..10), then in ground
albedo a ∈ [0, 1] (levels 0, 1; per channel), then along the quintic Bézier curve of
their six control points at ``x = (η / (π/2))^{1/3}`` (the paper's §5).

Sun (Hošek and Wilkie 2013, "Adding a solar-radiance function to the Hošek–Wilkie
skylight model"): inside the disk of half-aperture ``α`` about ``ωs``, with
``complex_sun`` the radiance is the RGB polynomial of Mitsuba's table, its limb
darkening folded in, ``Σ_{k<4, j<6} c_{s,k,j} x^k cos^j ψ`` with ``e = π/2 − θ`` the
elevation of ``ω``, segment ``s = ⌊(2e/π)^{1/3} · 45⌋`` (at most 44),
``x = e − (π/2)(s / 45)³`` and ``cos ψ = √(1 − sin²γ / sin²α)``; without it the disk is
uniform, the sun's irradiance over the disk's solid angle, ``E(T, ηs) / (2π (1 − cos
α₀))`` (α₀ = 0.2679°, the real sun's half-aperture; Mitsuba computes ``1 − cos α₀`` in
float32, which the radiance keeps). ``E`` is interpolated linearly in T and in ηs over
ηs = 2°, 5°, ..., 89° (clamped). Either is scaled by ``(1 − cos α₀) / (1 − cos α)``,
which keeps the sun's power for any ``sun_aperture``, and by Mitsuba's constant
``SPEC_TO_RGB_SUN_CONV``. The sum ``sky_scale · L_sky + sun_scale · L_sun`` is
multiplied by ``MI_CIE_Y_NORMALIZATION``, as Mitsuba's RGB mode does.

Spectral variant (Mitsuba's ``BaseSunskyEmitter::eval`` there): the same sky from the
spectral datasets, whose 11 channels are the wavelengths λᵢ = 320, 360, ..., 720 nm,
the albedo being the albedo's spectrum at λᵢ (a sampled one is 0 outside its range). A path's wavelength λ reads channels
``i = ⌊(λ − 320) / 40⌋`` and ``i + 1``: the sky is evaluated with each channel's
coefficients and the two radiances are interpolated linearly in λ; outside
[320, 720] nm the emitter is black. The sun is the two channels' radiance interpolated
likewise (the uniform disk: the spectral irradiance ``E`` over the disk's solid angle;
the complex sun: ``Σ_{k<4} c_{s,i,k} x^k`` of the spectral table, whose limb darkening
is apart), times, for the complex sun, the limb darkening ``Σ_{j<6} d_j cos^j ψ`` with
``d`` the two channels' coefficients interpolated in λ; then ``sun_scale`` and the area
ratio, without ``SPEC_TO_RGB_SUN_CONV`` or the CIE normalisation. Sampling, its
probability of the sky and its densities are the RGB mode's (Mitsuba samples alike in
both variants). A light path's wavelengths (Mitsuba's ``sample_wlgth``): ``sunsky``'s
from the piecewise-linear density on [320, 720] nm of the sun's and the sky's
irradiance at λᵢ summed (tabulated as ``E``, interpolated likewise), ``timed_sunsky``'s
uniform on [360, 720] nm; four of them from one number shifted by quarters.

Sampling (Mitsuba 3.9.1's ``sample_direction``): the sky with probability
``w = s_sky Y_sky / (s_sky Y_sky + s_sun Y_sun)`` (the tabulated luminances of the sky's
and the sun's irradiance, interpolated as ``E``), else the sun's cone uniformly
(density ``1 / (2π (1 − cos α))``). The sky's density is a mixture over
``(cos θ, φ − φs)``: with probability ``1 − m₀`` a warp of parameter ``m₁``,
``cos θ = m₁ u / √(u² (m₁² − 1) + 1)``, φ uniform (density
``1 / (2π m₁ (cos²θ (1/m₁² − 1) + 1)^{3/2})``), and with probability ``m₀`` a Gaussian
of mean (m₂, 0) and deviations (m₃, m₄) truncated to [0, 1] x [−π, π] (sampled by
inverting its CDFs with erfinv). ``m`` is interpolated linearly in ηs over 30 elevations
from 2° to 88° (clamped) and in T. The densities combine as ``w p_sky + (1 − w) p_sun``.
"""
from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np

from gptrace.backend import Array3f, Bool, Float, Int32, UInt32, device_array, dr

F32 = np.float32
DATA = Path(__file__).resolve().parent / "data" / "sunsky_rgb.npz"
SPECTRAL_DATA = DATA.with_name("sunsky_spectral.npz")

#: The real sun's half-aperture (radians; Mitsuba's ``SUN_HALF_APERTURE``).
SUN_HALF_APERTURE = math.pi * (0.5 * 0.5358) / 180
#: Mitsuba's constant from the spectral to the RGB sun (``SPEC_TO_RGB_SUN_CONV``).
SPEC_TO_RGB_SUN_CONV = 467.069280386
#: The sun table's elevation segments, polynomial degrees and limb-darkening degrees.
SUN_SEGMENTS, SUN_CTRL_PTS, SUN_LD_PARAMS = 45, 4, 6
#: The spectral tables' wavelengths (nm): 11 from 320 nm in steps of 40 nm.
WAVELENGTH_FIRST, WAVELENGTH_STEP, WAVELENGTH_COUNT = 320.0, 40.0, 11
WAVELENGTH_LAST = WAVELENGTH_FIRST + (WAVELENGTH_COUNT - 1) * WAVELENGTH_STEP
EARTH_MEAN_RADIUS = 6371.01       # km
ASTRONOMICAL_UNIT = 149597890.0   # km


@lru_cache(maxsize=None)
def tables() -> dict[str, np.ndarray]:
    """The float32 tables of ``data/sunsky_rgb.npz`` (``scenes/validation/
    make_sunsky_data.py`` writes them from Mitsuba's)."""
    with np.load(DATA) as z:
        return {k: z[k] for k in z.files}


@lru_cache(maxsize=None)
def spectral_tables() -> dict[str, np.ndarray]:
    """The float32 spectral tables of ``data/sunsky_spectral.npz`` (written with the RGB
    ones by ``scenes/validation/make_sunsky_data.py``)."""
    with np.load(SPECTRAL_DATA) as z:
        return {k: z[k] for k in z.files}


def _lerp_index(x: float, n: int) -> tuple[int, float]:
    """(i, f) of a linear lookup at the fractional index x over n levels, clamped."""
    x = min(max(x, 0.0), n - 1.0)
    i = min(int(math.floor(x)), n - 2)
    return i, x - i


def _take(table: np.ndarray, x: float, axis: int = 0) -> np.ndarray:
    """Linear interpolation along ``axis`` at the fractional index ``x`` (Dr.Jit's
    ``take_interp``), in float32."""
    i, f = _lerp_index(x, table.shape[axis])
    a, b = np.take(table, i, axis), np.take(table, i + 1, axis)
    return (a * F32(1 - f) + b * F32(f)).astype(F32)


def sky_control_points(turbidity: float, albedo: np.ndarray, spectral: bool = False):
    """(coefficients (6, C, 9), mean radiances (6, C)): the sky's six Bézier control
    points at turbidity T and the ground albedo per channel, of the RGB tables (C = 3)
    or the spectral ones (C = 11)."""
    t = spectral_tables() if spectral else tables()
    out = []
    for name in ("sky_params", "sky_rad"):
        by_albedo = _take(t[name], turbidity - 1)              # (2, 6, C, ...)
        a = np.asarray(albedo, F32).reshape((1, 1, -1) + (1,) * (by_albedo.ndim - 3))
        out.append((by_albedo[0] * (1 - a[0]) + by_albedo[1] * a[0]).astype(F32))
    return out[0], out[1]


def sky_coefficients(turbidity: float, albedo: np.ndarray, eta: float,
                     spectral: bool = False):
    """(coefficients (C, 9), mean radiance (C,)) of the sky at turbidity T, the ground
    albedo per channel and the sun's elevation η (radians, ≥ 0)."""
    x = F32((max(eta, 0.0) / (math.pi / 2)) ** (1 / 3))
    bezier = np.array([(1 - x) ** 5, 5 * (1 - x) ** 4 * x, 10 * (1 - x) ** 3 * x ** 2,
                       10 * (1 - x) ** 2 * x ** 3, 5 * (1 - x) * x ** 4, x ** 5], F32)
    return tuple(np.tensordot(bezier, c, axes=(0, 0)).astype(F32)
                 for c in sky_control_points(turbidity, albedo, spectral))


def sky_coefficients_at(params: np.ndarray, rad: np.ndarray, eta: Float):
    """The sky's (coefficients, mean radiances) per channel, as lists of Floats, at the
    sun elevation η of each lane, from the control points of :func:`sky_control_points`
    (as Mitsuba's ``timed_sunsky`` sums the Bézier curve: ``x`` below 1 by an ulp, the
    powers of 1 − x stepped down by 1 / (1 − x))."""
    x = dr.minimum(dr.cbrt(2.0 * dr.inv_pi * eta), float(1 - np.finfo(F32).epsneg))
    x_pow, x_pow_inv, scale = Float(1.0), dr.power(1.0 - x, 5), dr.rcp(1.0 - x)
    p_out = [[Float(0.0)] * params.shape[2] for _ in range(3)]
    r_out = [Float(0.0)] * 3
    for k, coef in enumerate((1, 5, 10, 10, 5, 1)):
        w = coef * x_pow * x_pow_inv
        for c in range(3):
            r_out[c] = r_out[c] + float(rad[k, c]) * w
            p_out[c] = [acc + float(v) * w for acc, v in zip(p_out[c], params[k, c])]
        x_pow, x_pow_inv = x_pow * x, x_pow_inv * scale
    return p_out, r_out


def texel_columns(table: np.ndarray) -> list[Float]:
    """The columns of ``table`` (n, k) as device arrays, for :func:`texel_lookup`."""
    return [device_array(Float, np.ascontiguousarray(col))
            for col in np.asarray(table, F32).reshape(len(table), -1).T]


def texel_lookup(columns: list[Float], u: Float) -> list[Float]:
    """A table's columns (:func:`texel_columns`) at u ∈ [0, 1] as a Dr.Jit linear
    texture reads them, clamped: row i at its texel's centre (i + ½) / n
    (``timed_sunsky`` looks its tables up so, by elevation)."""
    n = dr.width(columns[0])
    pos = dr.fma(u, float(n), -0.5)
    i = dr.floor(pos)
    w = pos - i
    i0 = UInt32(dr.clip(i, 0, n - 1))
    i1 = UInt32(dr.clip(i + 1.0, 0, n - 1))
    return [dr.fma(w, dr.gather(Float, c, i1), (1.0 - w) * dr.gather(Float, c, i0))
            for c in columns]


def sun_table(turbidity: float, spectral: bool = False) -> np.ndarray:
    """The complex sun's coefficients at turbidity T, float32: (45 · 3 · 4 · 6,) in RGB,
    (45 · 11 · 4,) spectral (without the limb darkening)."""
    return _take((spectral_tables() if spectral else tables())["sun_rad"],
                 turbidity - 1).ravel()


def _elevation_lookup(name: str, turbidity: float, eta: float, lo: float, hi: float,
                      spectral: bool = False):
    """A table (turbidity 10, elevation 30, ...) at T and η, its 30 elevations spread
    evenly over [lo, hi] degrees, clamped."""
    by_eta = _take((spectral_tables() if spectral else tables())[name], turbidity - 1)
    return _take(by_eta, (math.degrees(eta) - lo) / (hi - lo) * 29)


def sun_irradiance(turbidity: float, eta: float, spectral: bool = False) -> np.ndarray:
    """The sun's irradiance at T and the sun's elevation η (elevations 2°..89°): RGB, or
    at the 11 tabulated wavelengths."""
    if spectral:
        return _elevation_lookup("sun_irradiance", turbidity, eta, 2.0, 89.0, True)
    return _elevation_lookup("sun_irradiance_rgb", turbidity, eta, 2.0, 89.0)


def wavelength_density(turbidity: float, eta: float) -> np.ndarray:
    """The unnormalised density of ``sunsky``'s light-path wavelengths at λᵢ: the sun's
    and the sky's irradiance at T and η summed (1 everywhere where both are 0)."""
    t = spectral_tables()
    by_eta = [_take(_take(t[k], turbidity - 1), (math.degrees(eta) - 2.0) / 3.0)
              for k in ("sun_irradiance", "sky_irradiance")]
    total = (by_eta[0] + by_eta[1]).astype(F32)
    return total if np.any(total != 0) else total + F32(1)


def sky_probability(turbidity: float, eta: float, sky_scale: float, sun_scale: float):
    """The probability w of sampling the sky rather than the sun."""
    sky = sky_scale * float(_elevation_lookup("sky_luminance", turbidity, eta, 2.0, 89.0))
    sun = sun_scale * float(_elevation_lookup("sun_luminance", turbidity, eta, 2.0, 89.0))
    return float(F32(sky / (sky + sun))) if sky + sun > 0 else 1.0


def mixture_weights(turbidity: float, eta: float) -> np.ndarray:
    """The sky's sampling mixture (m₀..m₄) at T and η (elevations 2°..88°)."""
    by_eta = _take(np.moveaxis(tables()["sampling_weights"], 1, 0), turbidity - 1)
    return _take(by_eta, (math.degrees(eta) - 2.0) / 86.0 * 29)


def sun_coordinates(year: int, month: int, day: int, hour: float, minute: float,
                    second: float, latitude: float, longitude: float, timezone: float):
    """(θs, φs) of the sun seen from (latitude, longitude) at the local date and time, as
    floats (:func:`solar_angles` of one date)."""
    theta, phi = solar_angles(year, month, day, _opaque(hour), minute,
                              second, latitude, longitude, timezone)
    return float(theta[0]), float(phi[0])


def solar_angles(year: int, month: int, day, hour: Float, minute: float, second: float,
                 latitude: float, longitude: float, timezone: float):
    """(θs, φs): the sun's polar angle and azimuth seen from (latitude, longitude) at the
    local date and time, per lane (``day`` an int or an Int32, ``hour`` a Float), by
    Blanco-Muriel et al., "Computing the solar vector" (Solar Energy 70(5), 2001), in
    float32 as Mitsuba's ``sun_coordinates`` computes them (the days from J2000.0 by
    :func:`elapsed_julian_days`), with its parallax correction; φs is the
    paper's azimuth minus π, as Mitsuba returns it. A day past the month's last runs on
    into the next month, as the Julian day's formula has it."""
    days = elapsed_julian_days(year, month, day, hour, minute, second, timezone)
    dec_hours = hour - _opaque(timezone) + (_opaque(minute) + _opaque(second) / 60.0) / 60.0

    omega = 2.1429 - 0.0010394594 * days
    mean_longitude = 4.8950630 + 0.017202791698 * days
    anomaly = 6.2400600 + 0.0172019699 * days
    ecl_longitude = (mean_longitude + 0.03341607 * dr.sin(anomaly)
                     + 0.00034894 * dr.sin(2 * anomaly) - 0.0001134
                     - 0.0000203 * dr.sin(omega))
    ecl_obliquity = 0.4090928 - 6.2140e-9 * days + 0.0000396 * dr.cos(omega)

    sin_ecl = dr.sin(ecl_longitude)
    right_ascension = dr.atan2(dr.cos(ecl_obliquity) * sin_ecl, dr.cos(ecl_longitude))
    right_ascension += dr.select(right_ascension < 0, dr.two_pi, 0.0)
    declination = dr.asin(dr.sin(ecl_obliquity) * sin_ecl)

    gmst = 6.6974243242 + 0.0657098283 * days + dec_hours
    lmst = (gmst * 15 + _opaque(longitude)) * (math.pi / 180)
    lat = _opaque(latitude) * (math.pi / 180)
    cos_lat, sin_lat = dr.cos(lat), dr.sin(lat)
    hour_angle = lmst - right_ascension
    cos_ha = dr.cos(hour_angle)
    zenith = dr.acos(cos_lat * cos_ha * dr.cos(declination) + dr.sin(declination) * sin_lat)
    azimuth = dr.atan2(-dr.sin(hour_angle), dr.tan(declination) * cos_lat - sin_lat * cos_ha)
    azimuth += dr.select(azimuth < 0, dr.two_pi, 0.0)
    zenith += float(F32(EARTH_MEAN_RADIUS / ASTRONOMICAL_UNIT)) * dr.sin(zenith)
    return zenith, azimuth - dr.pi


def _opaque(v) -> Float:
    return dr.opaque(Float, float(F32(v)))


def elapsed_julian_days(year: int, month: int, day, hour: Float, minute: float,
                        second: float, timezone: float) -> Float:
    """Days from J2000.0 (noon, 1 January 2000, UT) to the local date and time, per lane
    (``day`` an int or an Int32), in float32 as Mitsuba's ``to_elapsed_julian_date``:
    the Julian day near 2.45·10⁶ keeps a quarter day's float32 rounding."""
    def trunc_div(a: int, b: int) -> int:   # C's integer division (Mitsuba's Int32)
        q = abs(a) // abs(b)
        return q if (a >= 0) == (b >= 0) else -q

    dec_hours = hour - _opaque(timezone) + (_opaque(minute) + _opaque(second) / 60.0) / 60.0
    aux1 = trunc_div(month - 14, 12)
    aux2 = (trunc_div(1461 * (year + 4800 + aux1), 4)
            + trunc_div(367 * (month - 2 - 12 * aux1), 12)
            - trunc_div(3 * trunc_div(year + 4900 + aux1, 100), 4) - 32075)
    jd = _opaque(day + aux2) if isinstance(day, int) else Float(Int32(day) + aux2)
    return jd - 0.5 + dec_hours / 24.0 - 2451545.0


def sun_direction_of(theta: float, phi: float) -> np.ndarray:
    """The unit vector at polar angle θ and azimuth φ (:func:`sph_dir`) as numbers."""
    d = sph_dir(Float(theta), Float(phi))
    return np.array([d.x[0], d.y[0], d.z[0]], np.float64)


def sph_dir(theta: Float, phi: Float) -> Array3f:
    """The unit vector at polar angle θ and azimuth φ, in float32 as Mitsuba's
    ``sph_to_dir`` (Dr.Jit's ``sphdir``) computes it."""
    st, ct = dr.sincos(theta)
    sp, cp = dr.sincos(phi)
    return Array3f(cp * st, sp * st, ct)


def unit_angle_z(v: Array3f) -> Float:
    """The angle between the unit vector v and +z (Dr.Jit's ``unit_angle_z``)."""
    temp = dr.asin(0.5 * dr.sqrt(dr.square(v.x) + dr.square(v.y)
                                 + dr.square(v.z - dr.copysign(1.0, v.z)))) * 2.0
    return dr.select(v.z >= 0, temp, dr.pi - temp)


def eval_sky(cos_theta: Float, gamma: Float, params, rad) -> Array3f:
    """The sky's radiance per channel (Hošek and Wilkie 2012, eq. 9), from the nine
    coefficients and the mean radiance of each channel (numbers, or Floats per lane)."""
    cos_gamma = dr.cos(gamma)
    return Array3f(*(eval_sky_channel(cos_theta, gamma, cos_gamma, p, r)
                     for p, r in zip(params, rad)))


def eval_sky_channel(cos_theta: Float, gamma: Float, cos_gamma: Float, p, r) -> Float:
    """One channel of :func:`eval_sky`: its nine coefficients ``p`` and mean radiance
    ``r``, given cos γ too."""
    cos_gamma2 = dr.square(cos_gamma)
    c1 = 1.0 + p[0] * dr.exp(p[1] / (cos_theta + 0.01))
    chi = (1.0 + cos_gamma2) / dr.power(1.0 + p[8] * p[8] - 2.0 * p[8] * cos_gamma, 1.5)
    c2 = (p[2] + p[3] * dr.exp(p[4] * gamma) + p[5] * cos_gamma2 + p[6] * chi
          + p[7] * dr.safe_sqrt(cos_theta))
    return c1 * c2 * r


def _sun_segment(cos_theta: Float):
    """(segment s, x): the complex sun's elevation segment of the view direction and
    the elevation's offset into it, as Mitsuba's ``eval_sun`` finds them."""
    elevation = 0.5 * dr.pi - dr.acos(cos_theta)
    pos = dr.minimum(UInt32(dr.floor(dr.cbrt(2.0 * elevation * dr.inv_pi) * SUN_SEGMENTS)),
                     SUN_SEGMENTS - 1)
    segment = Float(pos) / SUN_SEGMENTS
    return pos, elevation - 0.5 * dr.pi * segment * segment * segment


def _cos_psi(gamma: Float, sin_half_aperture: float) -> Float:
    """cos ψ = √(1 − sin²γ / sin²α), Mitsuba's ``sun_cos_psi``."""
    ar2 = float(1.0 / (sin_half_aperture * sin_half_aperture))
    sin_gamma = dr.sin(gamma)
    return dr.safe_sqrt(1.0 - ar2 * sin_gamma * sin_gamma)


def eval_sun_complex(table: Float, cos_theta: Float, gamma: Float, sin_half_aperture: float,
                     active) -> Array3f:
    """The complex sun's RGB radiance (before scaling), the polynomial in the view
    elevation and in cos ψ of Hošek and Wilkie 2013, as Mitsuba sums it."""
    pos, x = _sun_segment(cos_theta)
    cos_psi = _cos_psi(gamma, sin_half_aperture)
    base = pos * (3 * SUN_CTRL_PTS * SUN_LD_PARAMS)
    x_pow = [Float(1.0), x, x * x, x * x * x]
    psi_pow = [Float(1.0), cos_psi]
    for _ in range(SUN_LD_PARAMS - 2):
        psi_pow.append(psi_pow[-1] * cos_psi)
    out = []
    for ch in range(3):
        acc = Float(0.0)
        for k in range(SUN_CTRL_PTS):
            for j in range(SUN_LD_PARAMS):
                idx = (ch * SUN_CTRL_PTS + k) * SUN_LD_PARAMS + j
                acc += x_pow[k] * psi_pow[j] * dr.gather(Float, table, base + idx, active)
        out.append(acc)
    return dr.select(active, Array3f(*out), 0.0)


# --- the spectral variant ---------------------------------------------------------------

def spectral_channels(lam: Float):
    """(i, i + 1, f, valid) of a wavelength λ (nm): the two tabulated channels about it
    (i + 1 = 11 past the table at 720 nm and beyond) and the interpolation factor, as
    Mitsuba's spectral ``eval`` finds them; ``valid``: λ within [320, 720] nm."""
    x = (lam - WAVELENGTH_FIRST) / WAVELENGTH_STEP
    valid = (x >= 0.0) & (x <= WAVELENGTH_COUNT - 1.0)
    lo = UInt32(dr.maximum(dr.floor(x), 0.0))
    return lo, lo + 1, x - Float(lo), valid


def in_table(channel: UInt32):
    """Whether ``channel`` is one of the 11 tabulated (a read of another is 0)."""
    return channel < WAVELENGTH_COUNT


def eval_sun_spectral(table: Float, channel: UInt32, cos_theta: Float, active) -> Float:
    """The complex sun's spectral radiance in ``channel`` without its limb darkening,
    ``Σ_{k<4} c_{s,channel,k} x^k`` (the table ``sun_rad`` at the turbidity, flat)."""
    pos, x = _sun_segment(cos_theta)
    base = (pos * WAVELENGTH_COUNT + channel) * SUN_CTRL_PTS
    acc, x_pow = Float(0.0), Float(1.0)
    for k in range(SUN_CTRL_PTS):
        acc += x_pow * dr.gather(Float, table, base + k, active)
        x_pow = x_pow * x
    return dr.select(active, acc, 0.0)


def limb_darkening(table: Float, lo: UInt32, hi: UInt32, f: Float, gamma: Float,
                   sin_half_aperture: float, active) -> Float:
    """The sun's spectral limb darkening ``Σ_{j<6} d_j cos^j ψ``, ``d`` the two channels'
    coefficients (``sun_ld``, flat) interpolated by ``f`` (Mitsuba's ``compute_sun_ld``)."""
    cos_psi = _cos_psi(gamma, sin_half_aperture)
    acc, psi_pow = Float(0.0), Float(1.0)
    on = [Bool(active) & in_table(ch) for ch in (lo, hi)]
    for j in range(SUN_LD_PARAMS):
        d = dr.lerp(dr.gather(Float, table, lo * SUN_LD_PARAMS + j, on[0]),
                    dr.gather(Float, table, hi * SUN_LD_PARAMS + j, on[1]), f)
        acc += psi_pow * d
        psi_pow = psi_pow * cos_psi
    return dr.select(active, acc, 0.0)


def sky_table(params: np.ndarray, rad: np.ndarray) -> Float:
    """The sky's coefficients (..., C, 9) and mean radiances (..., C) as one flat table
    of rows of 10 (nine coefficients, then the radiance), for :func:`sky_row`."""
    rows = np.concatenate([params, rad[..., None]], axis=-1).astype(F32)
    return device_array(Float, rows.ravel())


def sky_row(table: Float, row: UInt32, active) -> tuple[list[Float], Float]:
    """(nine coefficients, mean radiance) of row ``row`` of a :func:`sky_table`."""
    v = [dr.gather(Float, table, row * 10 + j, active) for j in range(10)]
    return v[:9], v[9]


def bezier_row(table: Float, channel: UInt32, eta: Float, active):
    """(nine coefficients, mean radiance) of ``channel`` at the sun elevation η of each
    lane, from the control points' :func:`sky_table` (6 · C rows), summed as
    :func:`sky_coefficients_at` sums them."""
    x = dr.minimum(dr.cbrt(2.0 * dr.inv_pi * eta), float(1 - np.finfo(F32).epsneg))
    x_pow, x_pow_inv, scale = Float(1.0), dr.power(1.0 - x, 5), dr.rcp(1.0 - x)
    out = [Float(0.0)] * 10
    for k, coef in enumerate((1, 5, 10, 10, 5, 1)):
        w = coef * x_pow * x_pow_inv
        row = sky_row(table, channel + k * WAVELENGTH_COUNT, active)
        out = [acc + v * w for acc, v in zip(out, row[0] + [row[1]])]
        x_pow, x_pow_inv = x_pow * x, x_pow_inv * scale
    return out[:9], out[9]


def texel_lookup_at(table: Float, width: int, u: Float, column: UInt32, active) -> Float:
    """Column ``column`` (per lane) of a flat table of rows of ``width`` at u ∈ [0, 1],
    read as :func:`texel_lookup` reads its columns."""
    n = dr.width(table) // width
    pos = dr.fma(u, float(n), -0.5)
    i = dr.floor(pos)
    w = pos - i
    i0 = UInt32(dr.clip(i, 0, n - 1))
    i1 = UInt32(dr.clip(i + 1.0, 0, n - 1))
    return dr.fma(w, dr.gather(Float, table, i1 * width + column, active),
                  (1.0 - w) * dr.gather(Float, table, i0 * width + column, active))


def load_table(values: np.ndarray) -> Float:
    return device_array(Float, np.asarray(values, F32))
