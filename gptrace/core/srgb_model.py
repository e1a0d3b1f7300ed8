r"""RGB colours as smooth spectra: the sigmoid-polynomial model of Jakob and Hanika, "A
Low-Dimensional Function Space for Efficient Spectral Upsampling" (2019), with which
Mitsuba 3's spectral variants upsample every RGB input (``include/mitsuba/render/srgb.h``,
the ``srgb`` spectrum plugin ``src/spectra/srgb.cpp``).

An sRGB reflectance ``rgb`` in [0, 1]³ becomes three coefficients ``c`` and the spectrum

    R(λ) = S(c₀ λ² + c₁ λ + c₂),   S(x) = 1/2 + x / (2 √(1 + x²)),   λ in nm,

a smooth spectrum in [0, 1] whose colour under D65 is ``rgb``. ``srgb_model_eval``
evaluates it in a kernel as Mitsuba does (an infinite ``c₂`` means the constant 0 or 1).

**Coefficients.** Mitsuba reads them from its 64³ table ``data/srgb.coeff``, made by
Jakob's ``rgb2spec_opt`` and looked up by ``rgb2spec_fetch`` (trilinear interpolation
between fitted colours). gptrace builds the same table itself (:class:`CoefficientTable`):

- a colour's residual is its CIE 1976 L*a*b* under D65 less the spectrum's, the spectrum
  integrated by Simpson's 3/8 rule on 283 wavelengths (the CIE 1931 and D65 5 nm tables
  interpolated linearly, D65 normalised so that white has Y = 1), the polynomial taken in
  λ scaled to [0, 1];
- Gauss–Newton minimises it (at most 15 steps, stopping below a squared residual of 1e-6,
  the coefficients scaled down where their largest exceeds 200), with the analytic
  Jacobian where ``rgb2spec_opt`` takes central differences;
- the table holds, for each largest component ``l`` and each point ``(x, y)`` of a 64²
  grid of the other two relative to it, a *chain* over 64 brightnesses
  ``b_k = smoothstep(smoothstep(k / 63))``: the colour ``b (x, y)`` around component
  ``l``, fitted from ``k = 12`` up and from ``k = 12`` down, each fit starting from the
  previous one (the first from 0). The coefficients are stored per nm.

Chains are fitted when a colour first needs them, many at once (numpy over the chains),
and kept in gptrace's cache folder (:mod:`gptrace.core.cache`, ``srgb/``), so a scene's
constant colours cost a few of them and a texture's texels at most the whole table
(3 · 64² chains, minutes of CPU, once). The entries equal Mitsuba's to float32 rounding
where its optimiser converged (median relative difference 1.3e-6 over the table;
tests/test_srgb_model.py). colour-science implements the same paper
(``colour.recovery.find_coefficients_Jakob2019``) but with SciPy's L-BFGS-B, a dependency
the core does not have, at about 0.3 s per colour; the tests check both fits alike.

**Emission** uses Mitsuba's illuminant-scaled form (its ``d65`` plugin with a
``color``, ``src/spectra/d65.cpp``): the colour is divided by ``2 max(rgb)`` so that its largest
component is 1/2, upsampled as a reflectance, and multiplied by D65 scaled by that factor
(:class:`EmissionSpectrum`).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from gptrace.backend import Array3f, Array4f, dr
from gptrace.core.color import SRGB_TO_XYZ
from gptrace.core.distribution import ContinuousDistribution
from gptrace.core.spectrum import (CIE_MAX, CIE_MIN, CIE_SAMPLES, XYZ_TO_SRGB, cie1931_table,
                                   cie_d65, d65_table)
from gptrace.core.wavelengths import as_wavelengths, is_host

def check_srgb(rgb, unbounded: bool = False) -> np.ndarray:
    """``rgb`` as three float64 values, after checking that they are finite and, unless
    ``unbounded``, in [0, 1] (Mitsuba's ``srgb`` plugin's rule); a ``ValueError`` says which
    is not."""
    c = np.asarray(rgb, np.float64).ravel()
    if c.size != 3:
        raise ValueError(f"an sRGB colour needs 3 values (got {np.round(c, 6).tolist()})")
    if not np.all(np.isfinite(c)):
        raise ValueError(f"an sRGB colour's values must be finite (got {c.tolist()})")
    if not unbounded and (np.any(c < 0) or np.any(c > 1)):
        raise ValueError(f"an sRGB reflectance must lie in [0, 1] (got "
                         f"{np.round(c, 6).tolist()})")
    return c


#: The c₂ of black and white (``∓GREY_LIMIT``, c₀ = c₁ = 0), as Mitsuba's fetch gives them.
GREY_LIMIT = 8192.0
#: The table's resolution (Mitsuba's ``srgb.coeff``: 64).
RESOLUTION = 64
#: Simpson's 3/8 rule on the 5 nm tables: three points a segment.
_FINE = (CIE_SAMPLES - 1) * 3 + 1
#: D65's normalisation in ``rgb2spec_opt`` (white integrates to Y = 1).
_D65_SCALE = 1.0 / 10566.864005283874576
_DELTA = 6.0 / 29.0


def _lerp(table: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """Linear interpolation in a 95-entry 5 nm table, the index clamped."""
    x = (lam - CIE_MIN) * ((CIE_SAMPLES - 1) / (CIE_MAX - CIE_MIN))
    i = np.clip(x.astype(np.int64), 0, CIE_SAMPLES - 2)
    w = x - i
    return (1.0 - w) * table[..., i] + w * table[..., i + 1]


@lru_cache(maxsize=None)
def _quadrature():
    """(λ scaled to [0, 1], the (3, 283) table from a spectrum to linear sRGB, the D65
    white point in XYZ)."""
    h = (CIE_MAX - CIE_MIN) / (_FINE - 1)
    i = np.arange(_FINE)
    lam = CIE_MIN + i * h
    weight = np.full(_FINE, 3.0 / 8.0 * h)
    inner = (i > 0) & (i < _FINE - 1)
    weight[inner] *= np.where((i[inner] - 1) % 3 == 2, 2.0, 3.0)
    d65 = _lerp(d65_table().astype(np.float64), lam) * _D65_SCALE
    xyz = _lerp(cie1931_table().astype(np.float64), lam) * d65 * weight
    return ((lam - CIE_MIN) / (CIE_MAX - CIE_MIN), XYZ_TO_SRGB @ xyz, xyz.sum(axis=1))


_LAB = np.array([[0.0, 116.0, 0.0], [500.0, -500.0, 0.0], [0.0, 200.0, -200.0]])


def _lab(rgb: np.ndarray, jacobian: bool = False):
    """CIE L*a*b* (D65 white) of linear sRGB (N, 3), and with ``jacobian`` its
    derivative (N, 3, 3) with respect to the RGB."""
    _, _, white = _quadrature()
    m = np.asarray(SRGB_TO_XYZ, np.float64) / white[:, None]
    t = rgb @ m.T
    linear = t <= _DELTA ** 3
    f = np.where(linear, t / (3 * _DELTA ** 2) + 4.0 / 29.0, np.cbrt(np.maximum(t, 0.0)))
    lab = f @ _LAB.T + np.array([-16.0, 0.0, 0.0])
    if not jacobian:
        return lab
    df = np.where(linear, 1.0 / (3 * _DELTA ** 2),
                  1.0 / (3.0 * np.maximum(np.cbrt(np.maximum(t, 0.0)), 1e-300) ** 2))
    return lab, _LAB[None] @ (df[:, :, None] * m[None])


def _residual(coeff: np.ndarray, target_lab: np.ndarray):
    """(residual (N, 3), its Jacobian (N, 3, 3)) of coefficients in scaled λ."""
    x, to_rgb, _ = _quadrature()
    v = (coeff[:, :1] * x + coeff[:, 1:2]) * x + coeff[:, 2:3]
    q = 1.0 + v * v
    root = np.sqrt(q)
    s = 0.5 * v / root + 0.5
    ds = 0.5 / (q * root)                        # S'(v)
    lab, dlab = _lab(s @ to_rgb.T, jacobian=True)
    drgb = np.stack([(ds * x * x) @ to_rgb.T, (ds * x) @ to_rgb.T, ds @ to_rgb.T], axis=-1)
    return target_lab - lab, -(dlab @ drgb)


def gauss_newton(rgb: np.ndarray, coeff: np.ndarray, steps: int = 15) -> np.ndarray:
    """The coefficients (in scaled λ) of the colours ``rgb`` (N, 3), each fitted from its
    row of ``coeff`` by ``rgb2spec_opt``'s Gauss–Newton iteration."""
    coeff = np.array(coeff, np.float64)
    target = _lab(np.asarray(rgb, np.float64))
    todo = np.arange(len(coeff))
    for _ in range(steps):
        if todo.size == 0:
            break
        r, jac = _residual(coeff[todo], target[todo])
        solvable = np.abs(np.linalg.det(jac)) > 1e-15
        step = np.zeros_like(r)
        step[solvable] = np.linalg.solve(jac[solvable], r[solvable][..., None])[..., 0]
        c = coeff[todo] - step
        top = c.max(axis=1)
        c[top > 200] *= (200.0 / top[top > 200])[:, None]
        coeff[todo] = c
        todo = todo[solvable & ((r * r).sum(axis=1) >= 1e-6)]
    return coeff


def _smoothstep(x):
    return x * x * (3.0 - 2.0 * x)


def _per_nm(c: np.ndarray) -> np.ndarray:
    """Coefficients of the polynomial in λ scaled to [0, 1] as coefficients per nm."""
    a, b, c2 = c[..., 0], c[..., 1], c[..., 2]
    lo, k = CIE_MIN, 1.0 / (CIE_MAX - CIE_MIN)
    return np.stack([a * k * k, b * k - 2 * a * lo * k * k, c2 - b * lo * k + a * (lo * k) ** 2],
                    axis=-1).astype(np.float32)


class CoefficientTable:
    """Mitsuba's ``srgb.coeff``, computed chain by chain as colours need it (see the
    module's docstring): ``data[l, k, j, i]`` holds the per-nm coefficients of the colour
    whose largest component ``l`` is ``scale[k]`` and whose next two are ``x_i``, ``y_j``
    times it, where ``x_i = i / (res - 1)``."""

    def __init__(self, res: int = RESOLUTION, persist: bool = True):
        self.res = res
        self.scale = _smoothstep(_smoothstep(np.arange(res) / (res - 1))).astype(np.float32)
        self.data = np.zeros((3, res, res, res, 3), np.float32)
        self.done = np.zeros((3, res, res), bool)   # chains (l, j, i) fitted
        self.persist = persist
        if persist:
            self._load()

    def _path(self):
        import hashlib  # noqa: PLC0415
        from pathlib import Path  # noqa: PLC0415

        from .cache import folder  # noqa: PLC0415

        code = hashlib.blake2b(Path(__file__).read_bytes(), digest_size=8).hexdigest()
        return folder("srgb") / f"coefficients-{self.res}-{code}.npz"

    def _load(self) -> None:
        path = self._path()
        try:
            with np.load(path, allow_pickle=False) as z:
                data, done = z["data"], z["done"]
            if data.shape == self.data.shape and done.shape == self.done.shape:
                self.data, self.done = data.copy(), done.copy()
        except (OSError, ValueError, KeyError, EOFError):
            pass

    def _store(self) -> None:
        import os  # noqa: PLC0415
        import tempfile  # noqa: PLC0415

        path = self._path()
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".npz")
            try:
                with os.fdopen(fd, "wb") as f:
                    np.savez(f, data=self.data, done=self.done)
                os.replace(tmp, path)
            finally:
                if os.path.exists(tmp):
                    os.unlink(tmp)
        except OSError:
            pass   # a cache that cannot be written only costs time

    def fit_chains(self, chains: np.ndarray) -> None:
        """Fit the chains ``(l, j, i)`` (M, 3) not yet fitted, all at once."""
        chains = np.unique(np.asarray(chains, np.int64).reshape(-1, 3), axis=0)
        chains = chains[~self.done[chains[:, 0], chains[:, 1], chains[:, 2]]]
        if chains.size == 0:
            return
        l, j, i = chains.T
        xy = np.stack([i, j], axis=1) / (self.res - 1)
        start = self.res // 5
        for ks in (range(start, self.res), range(start, -1, -1)):
            coeff = np.zeros((len(chains), 3))
            for k in ks:
                b = float(self.scale[k])
                rgb = np.empty((len(chains), 3))
                rows = np.arange(len(chains))
                rgb[rows, l] = b
                rgb[rows, (l + 1) % 3] = xy[:, 0] * b
                rgb[rows, (l + 2) % 3] = xy[:, 1] * b
                coeff = gauss_newton(rgb, coeff)
                self.data[l, k, j, i] = _per_nm(coeff)
        self.done[l, j, i] = True
        if self.persist:
            self._store()

    def fit_all(self) -> None:
        """Fit every chain (the whole table)."""
        l, j, i = np.meshgrid(*(np.arange(n) for n in self.done.shape), indexing="ij")
        self.fit_chains(np.stack([l.ravel(), j.ravel(), i.ravel()], axis=1))

    def _cell(self, rgb: np.ndarray):
        """``rgb2spec_fetch``'s cell of each colour (N, 3) clamped to [0, 1]: (largest
        component, z, its interval, x, y and their grid indices), in float32."""
        rgb = np.clip(np.asarray(rgb, np.float32).reshape(-1, 3), 0.0, 1.0)
        # The largest component, the last of equal ones (rgb2spec's ``>=``).
        l = 2 - np.argmax(rgb[:, ::-1], axis=1)
        rows = np.arange(len(rgb))
        z = rgb[rows, l]
        safe = np.where(z > 0, z, np.float32(1.0))
        s = np.float32(self.res - 1) / safe
        x = rgb[rows, (l + 1) % 3] * s
        y = rgb[rows, (l + 2) % 3] * s
        xi = np.minimum(x.astype(np.int64), self.res - 2)
        yi = np.minimum(y.astype(np.int64), self.res - 2)
        zi = np.clip(np.searchsorted(self.scale, z, side="right") - 1, 0, self.res - 2)
        return l, z, zi, x, y, xi, yi

    def fetch(self, rgb) -> np.ndarray:
        """The (N, 3) float32 per-nm coefficients of the colours ``rgb`` (N, 3),
        clamped to [0, 1]: ``rgb2spec_fetch``'s trilinear interpolation in the table,
        greys in closed form."""
        l, z, zi, x, y, xi, yi = self._cell(rgb)
        corners = [np.stack([l, yi + dy, xi + dx], axis=1) for dy in (0, 1) for dx in (0, 1)]
        self.fit_chains(np.concatenate([c[z > 0] for c in corners]))
        x1 = x - xi.astype(np.float32)
        y1 = y - yi.astype(np.float32)
        z1 = (z - self.scale[zi]) / (self.scale[zi + 1] - self.scale[zi])
        x0, y0, z0 = 1 - x1, 1 - y1, 1 - z1
        d = self.data
        out = np.zeros((len(l), 3), np.float32)
        for dz, wz in ((0, z0), (1, z1)):
            for dy, wy in ((0, y0), (1, y1)):
                for dx, wx in ((0, x0), (1, x1)):
                    out += (wz * wy * wx)[:, None] * d[l, zi + dz, yi + dy, xi + dx]
        # Greys (black among them) in closed form, as Mitsuba 3.9.1's fetch: c₀ = c₁ = 0, c₂ = S⁻¹(g).
        rgb = np.clip(np.asarray(rgb, np.float32).reshape(-1, 3), 0.0, 1.0)
        grey = (rgb[:, 0] == rgb[:, 1]) & (rgb[:, 1] == rgb[:, 2])
        g = rgb[grey, 0].astype(np.float64)
        with np.errstate(divide="ignore", invalid="ignore"):
            c2 = np.where(g <= 0, -GREY_LIMIT, np.where(
                g >= 1, GREY_LIMIT, (2 * g - 1) / (2 * np.sqrt(g * (1 - g)))))
        out[grey] = 0.0
        out[grey, 2] = np.clip(c2, -GREY_LIMIT, GREY_LIMIT)
        return out


@lru_cache(maxsize=None)
def table() -> CoefficientTable:
    """The process's coefficient table (chains read from and added to the cache)."""
    return CoefficientTable()


def srgb_model_fetch(rgb) -> np.ndarray:
    """The float32 coefficients ``c₀, c₁, c₂`` (per nm², per nm, 1) of the reflectance
    ``rgb`` in [0, 1]³, (3,), or of many, (N, 3): Mitsuba's ``srgb_model_fetch``."""
    rgb = np.asarray(rgb, np.float64)
    if rgb.ndim == 1:
        return table().fetch(check_srgb(rgb)[None])[0]
    for c in rgb.reshape(-1, 3)[~np.all((rgb.reshape(-1, 3) >= 0)
                                        & (rgb.reshape(-1, 3) <= 1), axis=1)][:1]:
        check_srgb(c)
    return table().fetch(rgb.reshape(-1, 3))


def srgb_model_eval(coeff, wavelengths):
    """``R(λ)`` of the coefficients ``coeff`` (an ``Array3f``, or three host floats) at
    ``wavelengths`` (a ``Float`` or an ``Array4f``; host wavelengths are checked to lie in
    Mitsuba's range): Mitsuba's ``srgb_model_eval``."""
    wavelengths = as_wavelengths(wavelengths)
    if is_host(coeff):
        coeff = Array3f(*(float(v) for v in np.asarray(coeff, np.float32).ravel()))
    c0, c1, c2 = coeff.x, coeff.y, coeff.z
    v = dr.fma(dr.fma(c0, wavelengths, c1), wavelengths, c2)
    smooth = dr.maximum(0.0, dr.fma(0.5 * v, dr.rsqrt(dr.fma(v, v, 1.0)), 0.5))
    return dr.select(dr.isinf(c2), dr.fma(dr.sign(c2), 0.5, 0.5), smooth)


class EmissionSpectrum:
    """An RGB emitter's spectrum in the spectral variant, Mitsuba's ``d65`` plugin with a
    ``color`` (what its loader makes of an emitter's ``rgb``): ``scale · D65(λ) · R(λ)``.

    The colour (unbounded, not negative) is divided by ``f = 2 max(rgb)``, so that its
    largest component is 1/2, where the model's spectra are smooth, and upsampled as a
    reflectance; D65 (Mitsuba's table times ``MI_CIE_D65_NORMALIZATION``, interpolated
    linearly, 0 outside [360, 830] nm) is scaled by ``scale · f``. Black has ``f = 0`` and
    emits nothing (Mitsuba 3.9.1's plugin fails to load it: its scaled D65 has no mass)."""

    def __init__(self, rgb, scale: float = 1.0):
        c = check_srgb(rgb, unbounded=True)
        if np.any(c < 0):
            raise ValueError(f"an emitter's sRGB colour must not be negative (got "
                             f"{np.round(c, 6).tolist()})")
        if not (np.isfinite(scale) and scale >= 0):
            raise ValueError(f"an emitter's scale must be finite and not negative (got {scale})")
        factor = np.float32(c.max()) * np.float32(2.0)
        if factor != 0:
            c = (c.astype(np.float32) / factor).astype(np.float64)
        self.coeff = srgb_model_fetch(c)
        self.scale = float(np.float32(scale) * factor)
        wl = np.linspace(CIE_MIN, CIE_MAX, CIE_SAMPLES)
        # Mitsuba's "regular" spectrum of the scaled D65 (interpolated as a continuous
        # distribution's density), the scale applied after it: black has none to hold.
        self.d65 = ContinuousDistribution(CIE_MIN, CIE_MAX, cie_d65(wl))

    def eval(self, wavelengths, active=True) -> Array4f:
        """The spectral radiance at ``wavelengths`` (an ``Array4f``; host values are
        checked to lie in Mitsuba's range)."""
        w = as_wavelengths(wavelengths)
        d65 = Array4f(*(self.d65.eval_pdf(w[i], active) for i in range(4)))
        return (d65 * self.scale) * srgb_model_eval(Array3f(*(float(v) for v in self.coeff)), w)
