"""A bilinear density on the unit square, optionally conditioned on parameters, sampled
by inverting its marginal and conditional CDFs: Mitsuba's ``Marginal2D<Float, Dim,
Continuous = true>`` (``include/mitsuba/core/distr_2d.h``), the warp of Dupuy and Jakob
2018's measured materials.

``data`` has shape ``(N0, ..., Nk, ny, nx)``, x contiguous; ``params[d]`` the Nd values
of parameter d at which it is tabulated, between which every table (values and CDFs) is
linearly interpolated. The density is the bilinear interpolant of each ``ny x nx`` slice
over the square's ``(nx - 1) x (ny - 1)`` patches. Normalised, each slice's conditional
CDFs (along x, per row) and marginal CDF (along y) integrate the interpolant by the
trapezoid rule, exact for it, in float64 then stored as float32, as Mitsuba does;
sampling inverts the marginal's piecewise quadratic in y, then the conditional's in x at
that y (the roots of ``∫ (1 - t) r0 + t r1 dt = u``). Unnormalised (``normalize=False``)
it only evaluates the interpolant.

Its arrays live in one Float column ``"v"`` of its owner's
:class:`~gptrace.param.Table` (:func:`pack`), which every query takes: the plugin's
table, so that a group packs its instances' and frozen passes find them.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import Array2f, Bool, Float, Int32, UInt32, dr

EPSILON = float(np.float32(2.0 ** -24))          # Mitsuba's math::Epsilon<float>
ONE_MINUS_EPSILON = float(np.nextafter(np.float32(1), np.float32(0)))


def pack(marginals: list["Marginal2D"]) -> np.ndarray:
    """The host arrays of ``marginals`` end to end, each told where its own begin and
    left without them (warps of one layout then agree): the column ``"v"`` of their
    table."""
    parts, base = [], 0
    for m in marginals:
        m.base = {}
        for name, a in m.host.items():
            m.base[name] = base
            parts.append(a.ravel())
            base += a.size
        del m.host
    return np.concatenate(parts).astype(np.float32)


def find_interval(n: int, pred) -> UInt32:
    """The largest ``i`` in ``[0, n - 2]`` with ``pred(i)`` (a monotone predicate true
    below a point, false above), or 0: Mitsuba's ``math::find_interval``, a binary search
    unrolled over the ``ceil(log2(n - 1)) + 1`` steps it takes at most."""
    first, size = Int32(1), Int32(n - 2)
    for _ in range(max(n - 2, 1).bit_length() + 1):
        half = size >> 1
        middle = first + half
        go = (size > 0) & pred(UInt32(middle))
        first = dr.select(go, middle + 1, first)
        size = dr.select(go, size - (half + 1), dr.select(size > 0, half, size))
    return UInt32(dr.clip(first - 1, 0, n - 2))


class Marginal2D:
    def __init__(self, data: np.ndarray, params: list[np.ndarray] = (), normalize=True):
        data = np.asarray(data, np.float32)
        params = [np.asarray(p, np.float32) for p in params]
        if data.ndim != 2 + len(params) or data.shape[:len(params)] != tuple(map(len, params)):
            raise ValueError(f"Marginal2D: data of shape {data.shape} does not match "
                             f"parameters of sizes {[len(p) for p in params]}")
        self.ny, self.nx = data.shape[-2:]
        if self.nx < 2 or self.ny < 2:
            raise ValueError(f"Marginal2D: resolution {self.nx} x {self.ny}; each must be ≥ 2")
        self.inv_patch = ((self.nx - 1), (self.ny - 1))
        self.slice_size = self.nx * self.ny
        self.host = {f"param{d}": p for d, p in enumerate(params)}
        self.param_sizes = [len(p) for p in params]
        strides, slices = [0] * len(params), 1
        for d in reversed(range(len(params))):
            strides[d] = slices if len(params[d]) > 1 else 0
            slices *= len(params[d])
        self.strides = strides
        slabs = data.reshape(slices, self.ny, self.nx)
        if not normalize:
            norm = np.float32(1.0) / np.float32(self.inv_patch[0] * self.inv_patch[1])
            self.host["data"] = slabs * norm
            return
        d64 = slabs.astype(np.float64)
        cond = np.zeros(slabs.shape, np.float32)
        cond[:, :, 1:] = np.cumsum(0.5 * (d64[:, :, :-1] + d64[:, :, 1:]), axis=2)
        ends = cond[:, :, -1].astype(np.float64)
        marginal = np.zeros((slices, self.ny), np.float32)
        marginal[:, 1:] = np.cumsum(0.5 * (ends[:, :-1] + ends[:, 1:]), axis=1)
        with np.errstate(divide="ignore"):
            norm = (np.float32(1.0) / marginal[:, -1])
        if not np.all(np.isfinite(norm)):
            raise ValueError("Marginal2D: a slice of the density integrates to zero")
        self.host["data"] = slabs * norm[:, None, None]
        self.host["cdf"] = cond * norm[:, None, None]
        self.host["marginal"] = marginal * norm[:, None]

    # -- parameters --------------------------------------------------------------------

    def _get(self, table, part: str, index, active) -> Float:
        return table.gather("v", index + self.base[part], active)

    def _weights(self, table, param, active):
        """(slice offset, [(w0, w1) per parameter]) of Mitsuba's interpolate_weights; a
        parameter given as a Python int is the index of its slice, weight 1 (what
        Mitsuba's interpolation gives at a tabulated value)."""
        offset, weights = UInt32(0), []
        for d, n in enumerate(self.param_sizes):
            if isinstance(param[d], int):
                offset += self.strides[d] * param[d]
                weights.append(None)
                continue
            if n == 1:
                weights.append(None)
                continue
            p, part = Float(param[d]), f"param{d}"
            i = find_interval(n, lambda idx: self._get(table, part, idx, active) < p)
            p0 = self._get(table, part, i, active)
            p1 = self._get(table, part, i + 1, active)
            w1 = dr.clip((p - p0) / (p1 - p0), 0.0, 1.0)
            weights.append((1.0 - w1, w1))
            offset += self.strides[d] * i
        return offset, weights

    def _lookup(self, table, part, index, size, weights, active, dim=None):
        """Array ``part`` at ``index`` of the first slice, interpolated across the
        parameters' slices ``size`` entries apart (Mitsuba's nested lookup<Dim>)."""
        dim = len(weights) if dim is None else dim
        if dim == 0:
            return self._get(table, part, index, active)
        v0 = self._lookup(table, part, index, size, weights, active, dim - 1)
        if weights[dim - 1] is None:
            return v0
        w0, w1 = weights[dim - 1]
        v1 = self._lookup(table, part, index + self.strides[dim - 1] * size, size, weights,
                          active, dim - 1)
        return dr.fma(v0, w0, v1 * w1)

    def _corners(self, table, index, weights, active):
        nx, size = self.nx, self.slice_size
        return tuple(self._lookup(table, "data", index + k, size, weights, active)
                     for k in (0, 1, nx, nx + 1))

    # -- queries -----------------------------------------------------------------------

    def eval(self, table, pos: Array2f, param=(), active=True) -> Float:
        """The density (or the unnormalised interpolant) at ``pos``."""
        active = Bool(active)
        offset, weights = self._weights(table, param, active)
        x = dr.clip(pos.x, 0.0, 1.0) * self.inv_patch[0]
        y = dr.clip(pos.y, 0.0, 1.0) * self.inv_patch[1]
        ix = dr.minimum(UInt32(Int32(x)), self.nx - 2)
        iy = dr.minimum(UInt32(Int32(y)), self.ny - 2)
        w1x, w1y = x - Float(ix), y - Float(iy)
        w0x, w0y = 1.0 - w1x, 1.0 - w1y
        v00, v10, v01, v11 = self._corners(table, ix + iy * self.nx + offset * self.slice_size,
                                           weights, active)
        return dr.fma(w0y, dr.fma(w0x, v00, w1x * v10),
                      w1y * dr.fma(w0x, v01, w1x * v11)) * float(math.prod(self.inv_patch))

    def sample(self, table, u: Array2f, param=(), active=True) -> tuple[Array2f, Float]:
        """(the point the uniform ``u`` maps to, its density): the marginal's inverse in y
        at ``u.y``, then the conditional's in x at ``u.x``."""
        active = Bool(active)
        nx, ny, size = self.nx, self.ny, self.slice_size
        offset, weights = self._weights(table, param, active)
        ux = dr.clip(u.x, EPSILON, ONE_MINUS_EPSILON)
        uy = dr.clip(u.y, EPSILON, ONE_MINUS_EPSILON)
        row_offset = offset * ny

        def marginal(idx):
            return self._lookup(table, "marginal", row_offset + idx, ny, weights, active)

        row = find_interval(ny, lambda idx: marginal(idx) < uy)
        uy = uy - marginal(row)
        col_offset = row * nx + offset * size
        r0 = self._lookup(table, "cdf", col_offset + nx - 1, size, weights, active)
        r1 = self._lookup(table, "cdf", col_offset + 2 * nx - 1, size, weights, active)
        const = dr.abs(r0 - r1) < 1e-4 * (r0 + r1)
        t = dr.select(const, 2.0 * uy, r0 - dr.safe_sqrt(r0 * r0 - 2.0 * uy * (r0 - r1)))
        t = t / dr.select(const, r0 + r1, r0 - r1)
        ux = ux * ((1.0 - t) * r0 + t * r1)

        def conditional(idx):
            v0 = self._lookup(table, "cdf", col_offset + idx, size, weights, active)
            v1 = self._lookup(table, "cdf", col_offset + idx + nx, size, weights, active)
            return (1.0 - t) * v0 + t * v1

        col = find_interval(nx, lambda idx: conditional(idx) < ux)
        ux = ux - conditional(col)
        v00, v10, v01, v11 = self._corners(table, col_offset + col, weights, active)
        c0 = dr.fma(1.0 - t, v00, t * v01)
        c1 = dr.fma(1.0 - t, v10, t * v11)
        const = dr.abs(c0 - c1) < 1e-4 * (c0 + c1)
        s = dr.select(const, 2.0 * ux, c0 - dr.safe_sqrt(c0 * c0 - 2.0 * ux * (c0 - c1)))
        div = dr.select(const, c0 + c1, c0 - c1)
        s = dr.select(div != 0.0, s / div, s)
        point = Array2f((Float(col) + s) / self.inv_patch[0], (Float(row) + t) / self.inv_patch[1])
        return point, dr.fma(1.0 - s, c0, s * c1) * float(math.prod(self.inv_patch))

    def invert(self, table, p: Array2f, param=(), active=True) -> tuple[Array2f, Float]:
        """(the uniform that :meth:`sample` maps to ``p``, the density at ``p``)."""
        active = Bool(active)
        nx, ny, size = self.nx, self.ny, self.slice_size
        offset, weights = self._weights(table, param, active)
        x = dr.clip(p.x, 0.0, 1.0) * self.inv_patch[0]
        y = dr.clip(p.y, 0.0, 1.0) * self.inv_patch[1]
        ix = dr.minimum(UInt32(Int32(x)), nx - 2)
        iy = dr.minimum(UInt32(Int32(y)), ny - 2)
        x, y = x - Float(ix), y - Float(iy)
        index = ix + iy * nx + offset * size
        v00, v10, v01, v11 = self._corners(table, index, weights, active)
        c0 = dr.fma(1.0 - y, v00, y * v01)
        c1 = dr.fma(1.0 - y, v10, y * v11)
        pdf = dr.fma(1.0 - x, c0, x * c1)
        x = x * (c0 + 0.5 * x * (c1 - c0))
        v0 = self._lookup(table, "cdf", index, size, weights, active)
        v1 = self._lookup(table, "cdf", index + nx, size, weights, active)
        x = x + (1.0 - y) * v0 + y * v1
        row = iy * nx + offset * size
        r0 = self._lookup(table, "cdf", row + nx - 1, size, weights, active)
        r1 = self._lookup(table, "cdf", row + 2 * nx - 1, size, weights, active)
        x = x / ((1.0 - y) * r0 + y * r1)
        y = y * (r0 + 0.5 * y * (r1 - r0))
        y = y + self._lookup(table, "marginal", iy + offset * ny, ny, weights, active)
        return Array2f(x, y), pdf * float(math.prod(self.inv_patch))
