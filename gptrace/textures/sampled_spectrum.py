"""A sampled spectrum as a texture of the spectral variant: what a ``spectrum`` of
wavelength:value pairs becomes there, Mitsuba's ``regular`` spectrum
(``src/spectra/regular.cpp``) where the samples are evenly spaced (their spacings differ
by less than 1e-3 of the smallest, as Mitsuba's XML parser decides) and its ``irregular``
one (``src/spectra/irregular.cpp``) otherwise.

The value at λ interpolates linearly between the two samples around it, and is 0 outside
the first and last wavelength (``ContinuousDistribution::eval_pdf``: the interval by
``(λ - λ_min) / Δλ``; ``IrregularContinuousDistribution::eval_pdf``: by binary search).
The wavelengths must increase strictly (Mitsuba refuses them otherwise). In the RGB
variant the same value is the colour it integrates to, which the loader computes: this
texture exists in the spectral variant only.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array4f, Bool, Float, Int32, UInt32, device_array, dr

from .texture import Texture


class SpectrumTexture(Texture):
    """A spectrum of the spectral variant as a texture: the same at every point, though
    not a packed constant; its single value the mean of its four wavelengths' values."""

    variants = ("spectral",)
    spatially_varying = False

    def eval_1(self, si, active=True) -> Float:
        v = self.eval(si, active)
        return (v[0] + v[1] + v[2] + v[3]) * 0.25


def _interpolate(wavelengths: Float, values: Float, lam: Float, first, count, lo, hi,
                 inv_step, regular, steps: int, active) -> Float:
    """The sampled spectra's values at ``lam``, per lane: samples ``first`` ..
    ``first + count - 1`` of ``wavelengths`` and ``values`` (scalars or per lane), within
    [``lo``, ``hi``] and 0 outside; a ``regular`` lane (Mitsuba's regular spectrum) finds
    its interval as ``(λ - lo) inv_step``, the others by a search of ``steps`` steps."""
    inside = Bool(active) & (lam >= lo) & (lam <= hi)
    x = (lam - lo) * inv_step
    i_regular = UInt32(dr.clip(Int32(x), 0, Int32(count) - 2))
    i = i_regular
    if steps:
        # The first sample above λ among first + 1 .. first + count - 2 (else the last),
        # as dr.binary_search(1, n - 1) finds it: a partition point, unrolled.
        searched = ~Bool(regular) & inside
        lower, size = UInt32(first) + 1, dr.select(searched, UInt32(count) - 2, 0)
        for _ in range(steps):
            half = size >> 1
            middle = lower + half
            below = (size > 0) & (dr.gather(Float, wavelengths, middle,
                                            searched & (size > 0)) <= lam)
            lower = dr.select(below, middle + 1, lower)
            size = dr.select(below, size - half - 1, half)
        i = dr.select(Bool(regular), i_regular + UInt32(first), lower - 1)
    else:
        i = i_regular + UInt32(first)
    v0 = dr.gather(Float, values, i, inside)
    v1 = dr.gather(Float, values, i + 1, inside)
    if steps:
        w0 = dr.gather(Float, wavelengths, i, inside)
        w1 = dr.gather(Float, wavelengths, i + 1, inside)
        t = dr.select(Bool(regular), x - Float(i_regular), (lam - w0) / (w1 - w0))
    else:
        t = x - Float(i_regular)
    return dr.select(inside, dr.fma(t, v1 - v0, v0), 0.0)


def _search_steps(count: int) -> int:
    """Steps of the search over ``count`` samples' ``count - 2`` inner candidates."""
    return int(np.ceil(np.log2(max(count - 1, 1)))) + 1


def _sampling_tables(spectra) -> dict:
    """The host tables of Mitsuba's sampling of the sampled spectra ``spectra`` (a list
    of (wavelengths, values, regular)), end to end: each spectrum's CDF at the ends of
    its intervals, trapezoid sums accumulated in double and stored in float32, the
    range of its intervals with mass and the integral (the CDF at the last of them);
    for a regular one its interval and inverse as Mitsuba's ``ContinuousDistribution``
    holds them (``compute_cdf_scalar``), for an irregular one its nodes
    (``IrregularContinuousDistribution``)."""
    out = {k: [] for k in ("cdf_first", "valid_lo", "valid_hi", "integral", "interval",
                           "inv_interval", "lo")}
    cdf_all, start = [], 0
    for w, v, regular in spectra:
        x = np.asarray(w, np.float32).astype(np.float64)
        y = np.asarray(v, np.float32).astype(np.float64)
        if regular:
            h = (x[-1] - x[0]) / (x.size - 1)
            mass = 0.5 * h * (y[:-1] + y[1:])
        else:
            h = 0.0
            mass = 0.5 * (x[1:] - x[:-1]) * (y[:-1] + y[1:])
        nonzero = np.flatnonzero(mass > 0)
        if nonzero.size == 0:
            raise ValueError("a sampled spectrum that emits light has no mass to sample "
                             "wavelengths from (all its values are 0)")
        cdf = np.cumsum(mass).astype(np.float32)
        interval = np.float32(h)
        out["cdf_first"].append(start)
        out["valid_lo"].append(int(nonzero[0]))
        out["valid_hi"].append(int(nonzero[-1]))
        out["integral"].append(cdf[nonzero[-1]])
        out["interval"].append(interval)
        out["inv_interval"].append(np.float32(1) / interval if regular else np.float32(0))
        out["lo"].append(np.float32(x[0]))
        cdf_all.append(cdf)
        start += cdf.size
    out["cdf"] = np.concatenate(cdf_all)
    span = max(hi - lo for lo, hi in zip(out["valid_lo"], out["valid_hi"]))
    out["steps"] = int(np.log2(span)) + 1 if span > 0 else 0
    return out


def _sample(wavelengths: Float, values: Float, cdf: Float, first, cdf_first, valid_lo,
            valid_hi, integral, interval, inv_interval, lo, regular, steps: int, u: Float,
            active) -> Float:
    """The wavelength at which the normalised CDF of the lanes' sampled spectra is
    ``u`` (scalars or per lane, as :func:`_sampling_tables` lays them out): Mitsuba's
    ``sample`` of its (irregular) continuous distribution, the interval by its binary
    search (``steps`` steps from the first to the last interval with mass), the CDF's
    quadratic inverted within it."""
    active = Bool(active)
    s = u * integral
    lo_i, hi_i = UInt32(valid_lo) + 0, UInt32(valid_hi) + 0
    for _ in range(steps):
        middle = (lo_i + hi_i) >> 1
        c = dr.gather(Float, cdf, UInt32(cdf_first) + middle, active)
        below = ((c < s) | (c == 0)) & (c != integral)
        lo_i = dr.select(below, dr.minimum(middle + 1, hi_i), lo_i)
        hi_i = dr.select(below, hi_i, middle)
    i = lo_i
    y0 = dr.gather(Float, values, UInt32(first) + i, active)
    y1 = dr.gather(Float, values, UInt32(first) + i + 1, active)
    c0 = dr.gather(Float, cdf, UInt32(cdf_first) + i - 1, active & (i > 0))
    x0 = dr.gather(Float, wavelengths, UInt32(first) + i, active)
    x1 = dr.gather(Float, wavelengths, UInt32(first) + i + 1, active)
    w = x1 - x0
    # Regular: ContinuousDistribution::sample; irregular: its Irregular twin.
    s_reg = (s - c0) * inv_interval
    t_reg = dr.select(y0 == y1, s_reg * dr.rcp(y0),
                      (y0 - dr.safe_sqrt(dr.fma(y0, y0, 2.0 * s_reg * (y1 - y0))))
                      * dr.rcp(y0 - y1))
    s_irr = (s - c0) / w
    t_irr = dr.select(y0 == y1, s_irr / y0,
                      (y0 - dr.safe_sqrt(dr.square(y0) + 2.0 * s_irr * (y1 - y0)))
                      / (y0 - y1))
    return dr.select(Bool(regular), dr.fma(Float(i) + t_reg, interval, lo),
                     dr.fma(t_irr, w, x0))


class SampledSpectrum(SpectrumTexture):
    name = "irregular"

    def __init__(self, wavelengths, values, rgb=None):
        w = np.asarray(wavelengths, np.float64).ravel()
        v = np.asarray(values, np.float64).ravel()
        if w.size < 2 or w.size != v.size:
            raise ValueError(f"a sampled spectrum needs at least two wavelength:value pairs "
                             f"of equal count (got {w.size} wavelengths, {v.size} values)")
        if np.any(np.diff(w) <= 0):
            k = int(np.argmax(np.diff(w) <= 0))
            raise ValueError(f"a sampled spectrum's wavelengths must increase (got {w[k]:g} "
                             f"then {w[k + 1]:g} nm)")
        if not (np.all(np.isfinite(v)) and np.all(np.isfinite(w))):
            raise ValueError("a sampled spectrum's values must be finite")
        self.rgb = None if rgb is None else np.asarray(rgb, np.float64)
        self.samples = (w, v)   # host copies, for a group's SpectrumTable
        self.n = w.size
        self.lo, self.hi = float(np.float32(w[0])), float(np.float32(w[-1]))
        spacing = np.diff(w.astype(np.float32))
        self.regular = bool(spacing.max() - spacing.min() < 1e-3 * spacing.min())
        if self.regular:
            self.name = "regular"
            # ContinuousDistribution's interval size and its inverse, in float32.
            step = np.float32(np.float32(self.hi - self.lo) / np.float32(self.n - 1))
            self.inv_step = float(np.float32(1) / step)
        else:
            self.inv_step = 0.0
        self.wavelengths = device_array(Float, w)
        self.values = device_array(Float, v)

    def _at(self, lam: Float, active) -> Float:
        return _interpolate(self.wavelengths, self.values, lam, 0, self.n, self.lo, self.hi,
                            self.inv_step, self.regular,
                            0 if self.regular else _search_steps(self.n), active)

    def eval(self, si, active=True) -> Array4f:
        lam = si.wavelengths
        return Array4f(*(self._at(lam[k], active) for k in range(4)))

    def mean(self) -> np.ndarray:
        return self.rgb

    def sample_spectrum(self, si, u, active=True):
        """Wavelengths drawn in proportion to the spectrum, weight its integral
        (Mitsuba's ``regular`` and ``irregular`` ``sample_spectrum``). Its CDF is
        built on first use (a pass traced before any is recorded)."""
        t = self.__dict__.get("_sampling")
        if t is None:
            t = _sampling_tables([(*self.samples, self.regular)])
            t["cdf"] = device_array(Float, t["cdf"])
            self._sampling = t
        integral = float(t["integral"][0])
        lam = Array4f(*(_sample(self.wavelengths, self.values, t["cdf"], 0, 0,
                                t["valid_lo"][0], t["valid_hi"][0], integral,
                                float(t["interval"][0]), float(t["inv_interval"][0]),
                                float(t["lo"][0]), self.regular, t["steps"], u[k], active)
                        for k in range(4)))
        return lam, dr.zeros(Array4f, dr.width(lam)) + integral

    @classmethod
    def table(cls, by_slot: dict, slots: int) -> "SpectrumTable":
        """The spectra of a group's instances (``{slot: spectrum}``), evaluated together."""
        return SpectrumTable(by_slot, slots)


class SpectrumTable:
    """The sampled spectra of one texture parameter of a group, end to end, evaluated
    per lane in the lane's own spectrum. Evaluating each instance's spectrum on its own
    lanes, as other varying textures are, would run every spectrum's lookup on every lane
    (masked lanes still execute), five times the work for the five spectra of a Cornell
    box's walls."""

    def __init__(self, by_slot: dict, slots: int):
        offset = np.zeros(slots, np.uint32)
        count = np.full(slots, 2, np.uint32)
        lo, hi = np.full(slots, np.inf), np.full(slots, -np.inf)   # no slot: never inside
        inv_step, regular = np.zeros(slots), np.zeros(slots, bool)
        w_all, v_all = [], []
        start = 0
        for k, spectrum in sorted(by_slot.items()):
            w, v = spectrum.samples
            offset[k], count[k], lo[k], hi[k] = start, w.size, spectrum.lo, spectrum.hi
            inv_step[k], regular[k] = spectrum.inv_step, spectrum.regular
            w_all.append(w)
            v_all.append(v)
            start += w.size
        irregular = [s.n for s in by_slot.values() if not s.regular]
        # Static: a table of regular spectra only finds every interval directly.
        self.steps = _search_steps(max(irregular)) if irregular else 0
        self.offset, self.count = device_array(UInt32, offset), device_array(UInt32, count)
        self.lo, self.hi = device_array(Float, lo), device_array(Float, hi)
        self.inv_step = device_array(Float, inv_step)
        self.regular = device_array(UInt32, regular) if irregular else None
        self.holder = device_array(UInt32, np.isin(np.arange(slots), list(by_slot)))
        self.wavelengths = device_array(Float, np.concatenate(w_all))
        self.values = device_array(Float, np.concatenate(v_all))

    def holds(self, slot: UInt32, active) -> Bool:
        """Whether the lanes' slots are spectra of this table."""
        return Bool(active) & (dr.gather(UInt32, self.holder, slot, active) != 0)

    def eval(self, slot: UInt32, wavelengths, active) -> Array4f:
        """The lanes' spectra at their four wavelengths (as :meth:`SampledSpectrum._at`)."""
        active = Bool(active)
        first = dr.gather(UInt32, self.offset, slot, active)
        count = dr.gather(UInt32, self.count, slot, active)
        lo = dr.gather(Float, self.lo, slot, active)
        hi = dr.gather(Float, self.hi, slot, active)
        inv_step = dr.gather(Float, self.inv_step, slot, active)
        regular = True if self.regular is None else \
            dr.gather(UInt32, self.regular, slot, active) != 0
        return Array4f(*(_interpolate(self.wavelengths, self.values, wavelengths[k], first,
                                      count, lo, hi, inv_step, regular, self.steps, active)
                         for k in range(4)))

    def sample_spectrum(self, slot: UInt32, u: Array4f, active):
        """The lanes' wavelengths drawn from their spectra with ``u``, and the weights
        (:meth:`SampledSpectrum.sample_spectrum`, each lane in its own spectrum). The
        CDFs are built on first use from the table's own arrays."""
        t = self.__dict__.get("_sampling")
        if t is None:
            w, v = np.asarray(self.wavelengths), np.asarray(self.values)
            first, count = np.asarray(self.offset), np.asarray(self.count)
            regular = np.ones(first.size, bool) if self.regular is None else \
                np.asarray(self.regular) != 0
            held = np.flatnonzero(np.asarray(self.holder))
            host = _sampling_tables([(w[first[k]:first[k] + count[k]],
                                      v[first[k]:first[k] + count[k]], regular[k])
                                     for k in held])
            t = {"steps": host["steps"], "cdf": device_array(Float, host["cdf"])}
            for name in ("cdf_first", "valid_lo", "valid_hi", "integral", "interval",
                         "inv_interval", "lo"):
                column = np.zeros(first.size, np.float64)
                column[held] = host[name]
                t[name] = device_array(UInt32 if name in ("cdf_first", "valid_lo",
                                                          "valid_hi") else Float, column)
            self._sampling = t
        active = Bool(active)

        def per_lane(name, kind=Float):
            return dr.gather(kind, t[name], slot, active)

        first = dr.gather(UInt32, self.offset, slot, active)
        regular = True if self.regular is None else \
            dr.gather(UInt32, self.regular, slot, active) != 0
        integral = per_lane("integral")
        args = (first, per_lane("cdf_first", UInt32), per_lane("valid_lo", UInt32),
                per_lane("valid_hi", UInt32), integral, per_lane("interval"),
                per_lane("inv_interval"), per_lane("lo"), regular, t["steps"])
        values, cdf = self.values, t["cdf"]
        lam = Array4f(*(_sample(self.wavelengths, values, cdf, *args, u[k], active)
                        for k in range(4)))
        return lam, Array4f(integral, integral, integral, integral)
