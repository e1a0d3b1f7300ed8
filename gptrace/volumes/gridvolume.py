"""``gridvolume``: values on a regular grid, read from a ``.vol`` file (Mitsuba's
``src/volumes/grid.cpp``).

The grid fills the unit cube [0, 1]³ of its local space, which ``to_world`` places in
the scene; with ``use_grid_bbox`` the file's bounding box is the grid's extent in that
local space instead. Cells are *centred* (as Dr.Jit's textures): the value of cell
``i`` sits at ``(i + 0.5) / res``, so ``filter_type="trilinear"`` (the default)
interpolates between the eight cell centres around ``x = p res - 0.5`` and ``nearest``
takes the cell ``floor(p res)``. ``wrap_mode`` (``clamp``, the default; ``repeat``;
``mirror``) says which cell an index outside the grid reads. One channel gives a grey
value (in the spectral variant the same at every wavelength), three an RGB (``raw`` is
accepted and, in RGB rendering, changes nothing), six the six values of :meth:`eval_6`
(which only ``sggx`` reads). One value (:meth:`eval_1`) is a one-channel grid's value or
the luminance of a three-channel one (:func:`gptrace.core.color.luminance`), as
Mitsuba's ``eval_1``.

In the spectral variant, as Mitsuba 3.9.1's, a three-channel grid's texels become at
load the sRGB model's coefficients of the colour divided by ``f = 2 max(rgb)`` (its
largest component 1/2) and that factor (black: ``f = 0``); a lookup is the model spectra
of the eight cells interpolated trilinearly, times ``f`` interpolated alike (not the
product interpolated), or the nearest cell's ``f R(λ)``; the largest value (the media's
majorant) is the largest ``f``. Such a grid has no single value there (Mitsuba's
``eval_1`` refuses it); ``raw`` keeps the colours, which then have a single value but no
spectrum. In mono a three-channel grid is the colour's luminance.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array1f, Array3f, Array4f, Bool, Float, Int32, UInt32, \
    device_array, dr
from gptrace.core import spectral_value, variant
from gptrace.core.color import luminance
from gptrace.core.srgb_model import srgb_model_eval
from gptrace.core.transform import Transform, scale, translate
from gptrace.readers.vol import read_vol
from gptrace.plugin import apply_rows, literal_rows
from gptrace.registry import register

from .volume import Volume

FILTERS = ("trilinear", "nearest")
WRAPS = ("clamp", "repeat", "mirror")


@register("volume", "gridvolume")
class GridVolume(Volume):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        filename = props.string("filename")
        self.filter = props.string("filter_type", "trilinear")
        self.wrap = props.string("wrap_mode", "clamp")
        raw = props.bool("raw", False)
        props.bool("accel", True)  # Mitsuba's choice of texture lookup; same values
        if self.filter not in FILTERS:
            raise props.error(f"filter_type '{self.filter}' is not one of {', '.join(FILTERS)}")
        if self.wrap not in WRAPS:
            raise props.error(f"wrap_mode '{self.wrap}' is not one of {', '.join(WRAPS)}")
        try:
            data, lo, hi = read_vol(filename)
        except ValueError as e:
            raise props.error(str(e)) from None
        if data.shape[3] not in (1, 3, 6):
            raise props.error(f"{filename}: {data.shape[3]} channels; a volume has 1, 3 "
                              "or 6")
        if not np.all(np.isfinite(data)):
            raise props.error(f"{filename}: the grid holds non-finite values")
        to_world = Transform(props.transform("to_world"))
        if props.bool("use_grid_bbox", False):
            to_world = to_world @ translate(lo) @ scale(hi - lo)
        self.to_world = to_world
        self.res = tuple(int(r) for r in data.shape[2::-1])   # (x, y, z)
        self.channels = data.shape[3]
        self.data = data
        self.raw = raw
        #: In the spectral variant, a colour grid's coefficients and factor per cell.
        self.spectral = variant.is_spectral() and self.channels == 3 and not raw
        if self.spectral:
            rgb = data.reshape(-1, 3).astype(np.float32)
            f = (rgb.max(axis=1) * np.float32(2)).astype(np.float32)
            coeff = spectral_value.texel_coefficients(rgb / np.maximum(np.float32(1e-8),
                                                                       f)[:, None])
            self.values = device_array(Float, np.column_stack([coeff, f]).ravel())
            self._max = float(max(0.0, f.max()))
        else:
            self.values = device_array(Float, data.ravel())
            self._max = float(data.max())
        self.to_local_rows = literal_rows(to_world.inverse_matrix)

    def static_key(self):
        return (id(self),)

    def max(self):
        return self._max

    def min(self):
        return float(self.data.min())

    def value_range(self):
        return float(self.data.min()), float(self.data.max())

    def _wrap(self, i: Int32, res: int) -> Int32:
        if self.wrap == "clamp":
            return dr.clip(i, 0, res - 1)
        period = res if self.wrap == "repeat" else 2 * res
        m = i % period
        m = dr.select(m < 0, m + period, m)
        return m if self.wrap == "repeat" else dr.select(m < res, m, 2 * res - 1 - m)

    def _cell(self, ix, iy, iz, active) -> list[Float]:
        """The channels of cell (ix, iy, iz), wrapped."""
        rx, ry, rz = self.res
        index = UInt32((self._wrap(iz, rz) * ry + self._wrap(iy, ry)) * rx + self._wrap(ix, rx))
        if self.spectral:
            return list(dr.gather(Array4f, self.values, index, active))
        if self.channels == 3:
            return list(dr.gather(Array3f, self.values, index, active))
        c = self.channels
        return [dr.gather(Float, self.values, index * c + k, active) for k in range(c)]

    def _lookup(self, p, active, of=None) -> list:
        """Every channel at ``p``, filtered; ``of`` maps each cell's channels to the
        values interpolated instead (the spectral variant's spectra)."""
        active = Bool(active)
        q = apply_rows(self.to_local_rows, p, 1.0)
        rx, ry, rz = self.res
        of = of or (lambda cell: cell)
        if self.filter == "nearest":
            return of(self._cell(Int32(dr.floor(q.x * rx)), Int32(dr.floor(q.y * ry)),
                                 Int32(dr.floor(q.z * rz)), active))
        x, y, z = q.x * rx - 0.5, q.y * ry - 0.5, q.z * rz - 0.5
        x0, y0, z0 = dr.floor(x), dr.floor(y), dr.floor(z)
        fx, fy, fz = x - x0, y - y0, z - z0
        ix, iy, iz = Int32(x0), Int32(y0), Int32(z0)
        value = None
        for dz, wz in ((0, 1.0 - fz), (1, fz)):
            for dy, wy in ((0, 1.0 - fy), (1, fy)):
                for dx, wx in ((0, 1.0 - fx), (1, fx)):
                    w = wx * wy * wz
                    cell = of(self._cell(ix + dx, iy + dy, iz + dz, active))
                    value = ([c * w for c in cell] if value is None
                             else [v + c * w for v, c in zip(value, cell)])
        return value

    def eval(self, p, active=True, wavelengths=None):
        if self.spectral:
            # Each cell's model spectrum and its factor f, interpolated apart.
            spectrum, f = self._lookup(p, active, lambda c: (
                srgb_model_eval(Array3f(c[0], c[1], c[2]), wavelengths), c[3]))
            return spectrum * f
        if variant.is_spectral() and self.channels == 3:
            raise ValueError(f"{self.where}: a raw three-channel gridvolume has no spectrum "
                             "in the spectral variant (Mitsuba refuses it: leave raw out)")
        value = self._lookup(p, active)
        if self.channels == 3:
            if variant.is_mono():   # Mitsuba's grid in mono: the colour's luminance
                return Array1f(luminance(Array3f(*value)))
            return Array3f(*value)
        return variant.spectrum_type()(value[0])   # a grey value: at every wavelength

    def eval_1(self, p, active=True):
        if self.spectral:
            raise ValueError(f"{self.where}: a three-channel gridvolume has no single value "
                             "in the spectral variant (Mitsuba's eval_1 refuses it: give "
                             "raw=true)")
        value = self._lookup(p, active)
        return luminance(Array3f(*value)) if self.channels == 3 else value[0]

    def eval_6(self, p, active=True):
        return self._lookup(p, active)
