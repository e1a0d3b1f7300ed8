r"""``envmap``: an environment of radiance looked up in a latitude-longitude image
(Mitsuba's ``src/emitters/envmap.cpp``).

Orientation: in the emitter's frame (``to_world``⁻¹ applied to the direction ``d`` from
the scene towards the environment), ``u = atan2(d.x, −d.z) / 2π`` (mod 1) and
``v = acos(d.y) / π``: the image's top row is +y, its left and right edges −z, a quarter
from the left +x and its centre +z. The radiance is ``scale`` times the bilinear
interpolant of the texels, columns centred at ``u = (i + ½) / W`` (periodic) and rows at
``v = j / (H − 1)`` (the first and last rows lie on the poles), looked up as Mitsuba
3.9.1 does: in a Dr.Jit texture of the image with a column more on each side.

Sampling (Mitsuba's scheme): a (W + 1) x H grid of ``luminance · sin θ_j``, column W
repeating column 0 and ``θ_j = π j / (H − 1)``, is sampled by hierarchical sample warping
of its bilinear interpolant (:class:`Hierarchical2D`, Mitsuba's ``Hierarchical2D`` in
``core/distr_2d.h``); the point sampled in the unit square is shifted by half a texel in u
to the texels' centres and mapped to a direction, so the density per solid angle is
``pdf_uv / (2π² sin θ)``. With ``mis_compensation`` the mean luminance is subtracted
from the grid first (Karlík et al., "MIS compensation", 2019), unless that would leave
it nearly constant. The sampled point lies beyond everything, at twice the radius of the
scene's bounding sphere (grown to hold the reference point).

Light paths (``sample_ray``, Mitsuba's) take a direction as ``sample_direction`` draws it
and start on the disk of the bounding sphere's radius R normal to it, one radius out, with
weight ``π R² Le / pdf``. The disk is normal to the world direction: Mitsuba 3.9.1 builds
its frame about the direction before ``to_world``, so for a rotated map its disk is
tilted against its rays (they then miss part of the scene and carry too much: its
ptracer's image is 33% brighter than its path's on a rotated map, docs/validation.md);
the two agree for an unrotated map.

The image needs at least 2 columns and 3 rows; 8-bit files are sRGB decoded, grey ones
give grey radiance, alpha is dropped.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.backend import (NAME, Array1f, Array2f, Array3f, Array4f, Bool, Float, UInt32,
                             device_array, dr)
from gptrace.core import spectral_value, variant
from gptrace.core.frame import Frame
from gptrace.core.ray import LARGEST, Ray
from gptrace.core.wavelengths import sample_shifted
from gptrace.core.warp import square_to_uniform_disk_concentric
from gptrace.plugin import vector
from gptrace.core.color import LUMINANCE, luminance
from gptrace.readers.image import read_image
from gptrace.registry import register

from .emitter import DirectionSample, Emitter, padded_bounding_sphere

if NAME == "cuda":
    import drjit.cuda as _device
else:
    import drjit.llvm as _device

F32 = np.float32
#: 1 / 2π², the Jacobian of (u, v) -> direction without its 1 / sin θ (float32, as Mitsuba).
INV_2PI2 = float(F32(1) / (F32(2) * F32(math.pi) * F32(math.pi)))


def _interval_to_linear(v0, v1, u):
    """Invert the CDF of the linear density from ``v0`` (at 0) to ``v1`` (at 1)
    (Mitsuba's ``warp::interval_to_linear``)."""
    steep = dr.abs(v0 - v1) > 1e-4 * (v0 + v1)
    return dr.select(steep, (v0 - dr.safe_sqrt(dr.lerp(v0 * v0, v1 * v1, u))) / (v0 - v1), u)


class Hierarchical2D:
    """Samples the bilinear interpolant of a grid of non-negative values on [0, 1]²
    (Mitsuba's ``Hierarchical2D<Float, 0>``, in float32 as it computes).

    The grid (H, W) has (W − 1) x (H − 1) bilinear patches. Level 0 holds the grid
    normalised to integrate to 1; level 1 each patch's mean; each level above, zero-padded
    to even sizes, sums 2x2 blocks of the one below, up to a single 2x2 block. Sampling
    descends from the top, choosing a row and then a column of each 2x2 block in
    proportion to their sums and rescaling the sample, then warps it over the chosen
    patch (``warp::square_to_bilinear``). Every level above 0 is stored in 2x2 blocks of
    four consecutive values, so a block is one gather."""

    def __init__(self, grid: np.ndarray):
        grid = np.asarray(grid, F32)
        h, w = grid.shape
        self.n_patches = (w - 1, h - 1)
        self.patch_size = (float(F32(1) / F32(w - 1)), float(F32(1) / F32(h - 1)))
        # Each patch's mean, summed as Mitsuba sums it; the total normalises every level.
        avg = F32(0.25) * (((grid[:-1, :-1] + grid[:-1, 1:]) + grid[1:, :-1]) + grid[1:, 1:])
        total = avg.astype(np.float64).sum()
        # An all-zero grid stays zero: every sample then fails (its density is 0).
        scale = F32((w - 1) * (h - 1) / total) if total > 0 else F32(0)
        levels = [grid * scale]
        n_levels = math.ceil(math.log2(max(self.n_patches)))
        size = np.array(self.n_patches)
        sizes = []
        for _ in range(n_levels):
            size = size + (size & 1)
            sizes.append(size)
            size = size >> 1
        if n_levels:
            level = np.zeros((sizes[0][1], sizes[0][0]), F32)
            level[:h - 1, :w - 1] = avg * scale
            levels.append(level)
        for size in sizes[1:]:
            below = levels[-1]
            level = (((below[0::2, 0::2] + below[0::2, 1::2]) + below[1::2, 0::2])
                     + below[1::2, 1::2])
            padded = np.zeros((size[1], size[0]), F32)
            padded[:level.shape[0], :level.shape[1]] = level
            levels.append(padded)
        # One buffer: level 0 row-major, the others in 2x2 blocks, each level starting
        # at a multiple of 4 values.
        parts, self.offsets, self.widths, total = [], [], [], 0
        for k, level in enumerate(levels):
            lh, lw = level.shape
            flat = level.ravel() if k == 0 else \
                level.reshape(lh // 2, 2, lw // 2, 2).transpose(0, 2, 1, 3).ravel()
            start = (total + 3) // 4 * 4
            parts.append(np.zeros(start - total, F32))
            parts.append(flat)
            self.offsets.append(start)
            self.widths.append(lw)
            total = start + flat.size
        self.data = device_array(Float, np.concatenate(parts))

    def _corners(self, offset_x, offset_y, active):
        """The values at the corners of the level-0 patch ``offset``."""
        i = self.offsets[0] + offset_x + offset_y * self.widths[0]
        w = self.widths[0]
        return [dr.gather(Float, self.data, i + k, active) for k in (0, 1, w, w + 1)]

    def sample(self, u: Array2f, active=True):
        """(point in [0, 1]², its density) for the uniform point ``u``."""
        active = Bool(active)
        ux, uy = dr.clip(u.x, 0.0, 1.0), dr.clip(u.y, 0.0, 1.0)
        ox, oy = dr.zeros(UInt32, dr.width(ux)), dr.zeros(UInt32, dr.width(ux))
        for k in range(len(self.offsets) - 1, 0, -1):
            ox, oy = ox << 1, oy << 1
            # Block (ox, oy) of this level (both even) and its four values.
            index = (ox << 1) + oy * self.widths[k]
            v = dr.gather(Array4f, self.data, (self.offsets[k] + index) >> 2, active)
            v00, v10, v01, v11 = v.x, v.y, v.z, v.w
            ux, uy = dr.clip(ux, 0.0, 1.0), dr.clip(uy, 0.0, 1.0)
            # The row, then the column within it, by their sums.
            r0, r1 = v00 + v10, v01 + v11
            uy = uy * (r0 + r1)
            down = uy > r0
            oy = dr.select(down, oy + 1, oy)
            uy = dr.select(down, uy - r0, uy)
            dy = dr.select(down, r1, r0)
            c0, c1 = dr.select(down, v01, v00), dr.select(down, v11, v10)
            ux = ux * dy
            right = ux > c0
            ux = dr.select(right, ux - c0, ux)
            ox = dr.select(right, ox + 1, ox)
            dx = dr.select(right, c1, c0)
            inv = dr.rcp(dy * dx)  # both axes rescaled with one reciprocal
            uy = uy * (dx * inv)
            ux = ux * (dy * inv)
        v00, v10, v01, v11 = self._corners(ox, oy, active)
        uy = _interval_to_linear(v00 + v10, v01 + v11, uy)
        c0, c1 = dr.lerp(v00, v01, uy), dr.lerp(v10, v11, uy)
        ux = _interval_to_linear(c0, c1, ux)
        return (Array2f((Float(ox) + ux) * self.patch_size[0],
                        (Float(oy) + uy) * self.patch_size[1]), dr.lerp(c0, c1, ux))

    def eval(self, p: Array2f, active=True) -> Float:
        """The density at ``p`` in [0, 1]²."""
        x = dr.clip(p.x, 0.0, 1.0) * float(self.n_patches[0])
        y = dr.clip(p.y, 0.0, 1.0) * float(self.n_patches[1])
        ox = dr.minimum(UInt32(x), self.n_patches[0] - 1)
        oy = dr.minimum(UInt32(y), self.n_patches[1] - 1)
        x, y = x - Float(ox), y - Float(oy)
        v00, v10, v01, v11 = self._corners(ox, oy, Bool(active))
        return dr.lerp(dr.lerp(v00, v10, x), dr.lerp(v01, v11, x), y)


@register("emitter", "envmap")
class EnvironmentMap(Emitter):
    environment = True
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        if not props.has("filename"):
            raise props.error("missing required parameter 'filename'")
        fn = props.string("filename")
        image = read_image(fn)
        w, h = image.width, image.height
        if w < 2 or h < 3:
            raise props.error(f"'{fn}': the environment map must be at least 2x3 pixels "
                              f"(got {w}x{h})")
        rgb = image.linear()
        if rgb.shape[2] == 1:
            rgb = np.repeat(rgb, 3, axis=2)
        # One column more on each side, the other edge's, so that the bilinear lookup
        # is periodic in u with the texture clamped (Mitsuba 3.9.1's layout).
        padded = np.concatenate([rgb[:, -1:], rgb, rgb[:, :1]], axis=1)
        self.res = (w, h)
        if variant.is_spectral():
            padded = self._spectral_texels(padded)
            self.d65 = spectral_value.d65_distribution()
            coeff = padded[:, 1:].reshape(-1, 4)
            lum = (spectral_value.model_mean(coeff[:, :3]).astype(F32)
                   * coeff[:, 3]).reshape(h, w + 1)
        else:
            lum = self._luminance(padded[:, 1:])
        self.texture = _device.Texture2f(_device.TensorXf(np.ascontiguousarray(padded)),
                                         filter_mode=dr.FilterMode.Linear,
                                         wrap_mode=dr.WrapMode.Clamp)
        self.scale = props.float("scale", 1.0)
        # Directions map by the linear part of to_world; back by its inverse, computed
        # as Mitsuba computes it (Dr.Jit's float32 3x3 inverse), so lookups agree.
        self.to_world = props.transform("to_world")[:3, :3].astype(F32)
        if not np.allclose(self.to_world.T @ self.to_world, np.eye(3), atol=1e-5):
            raise props.error("'to_world' must be a rotation (or a reflection): Mitsuba "
                              "would scale the sampled directions with it")
        self.to_local = np.array(dr.rcp(dr.scalar.Matrix3f(self.to_world.tolist())))
        self.warp = Hierarchical2D(self._sampling_grid(lum, props.bool("mis_compensation")))
        self.half_texel = float(F32(0.5) / F32(w))
        self.bsphere_center, self.bsphere_radius = np.zeros(3), 1.0  # until set_scene

    @staticmethod
    def _spectral_texels(rgb: np.ndarray) -> np.ndarray:
        """(H, W', 4) of the texels (H, W', 3) in the spectral variant, as Mitsuba's
        envmap stores them: the model's coefficients of the colour scaled so that its
        largest component is ½ (``f = 2 max(rgb)``, the colour divided by max(1e-8, f)),
        and ``f``; the model's spectra of a reflectance are smooth there."""
        rgb = np.asarray(rgb, F32)
        f = rgb.max(axis=2, keepdims=True) * F32(2)
        coeff = spectral_value.texel_coefficients(rgb / np.maximum(F32(1e-8), f))
        return np.concatenate([coeff, f], axis=2).astype(F32)

    @staticmethod
    def _luminance(rgb: np.ndarray) -> np.ndarray:
        """The luminance of the (H, W') texels, computed as Mitsuba computes it (on the
        device: the same float32 rounding, hence the same samples)."""
        h, w = rgb.shape[:2]
        r, g, b = (Float(np.ascontiguousarray(rgb[..., k]).ravel()) for k in range(3))
        kr, kg, kb = LUMINANCE
        return np.array(dr.fma(b, kb, dr.fma(r, kr, g * kg))).reshape(h, w)

    @staticmethod
    def _sampling_grid(lum: np.ndarray, mis_compensation: bool) -> np.ndarray:
        """``lum · sin θ`` of the (H, W + 1) texels' values ``lum``: their luminance, in
        the spectral variant the mean of their spectra (``srgb_model_mean · f``, Mitsuba's
        ``rebuild_distribution``), less the MIS compensation's offset."""
        h = lum.shape[0]
        offset = F32(0)
        if mis_compensation:
            inner = lum[:, :-1]  # without the repeated column
            offset = F32(inner.astype(np.float64).mean())
            if offset - inner.min() <= F32(0.01) * offset:  # near-constant: no offset
                offset = F32(0)
        theta_scale = float(F32(1) / F32(h - 1) * F32(math.pi))
        sin_theta = np.array(dr.sin(Float(np.arange(h, dtype=F32)) * theta_scale))
        return np.maximum(lum - offset, F32(0)) * sin_theta[:, None]

    def set_scene(self, bbox):
        self.bsphere_center, self.bsphere_radius = padded_bounding_sphere(bbox)

    @staticmethod
    def _apply(m: np.ndarray, v: Array3f) -> Array3f:
        return Array3f(*(dr.dot(vector(row), v) for row in m))

    def _radiance(self, uv: Array2f, active, wavelengths=None, illuminant=True):
        """``scale`` times the bilinear interpolant at ``uv``: columns centred at
        ``(i + ½) / W``, rows at ``j / (H − 1)``. In the spectral variant, at
        ``wavelengths``: the texels' model spectra and their factors ``f`` interpolated
        alike, times D65 (Mitsuba's ``eval_spectrum``; without it, not ``illuminant``)."""
        w, h = self.res
        u = uv.x - dr.floor(uv.x)
        pos = Array2f((u * w + 1) / (w + 2), (uv.y * (h - 1) + 0.5) / h)
        if variant.is_spectral():
            s, (f,) = spectral_value.bilinear_spectrum(self.texture, pos, (w + 2, h),
                                                       wavelengths, active)
            if not illuminant:
                return s * (f * float(F32(self.scale)))
            d65 = Array4f(*(self.d65.eval_pdf(wavelengths[i], active) for i in range(4)))
            return s * (f * float(F32(self.scale))) * d65
        c = Array3f(*self.texture.eval(pos, active)[:3])
        if variant.is_mono():   # Mitsuba's mono envmap: the luminance of the colour
            return Array1f(luminance(c)) * float(F32(self.scale))
        return c * float(F32(self.scale))

    @staticmethod
    def _uv(d: Array3f) -> Array2f:
        return Array2f(dr.atan2(d.x, -d.z) * dr.inv_two_pi, dr.safe_acos(d.y) * dr.inv_pi)

    def eval(self, si, active=True):
        miss = Bool(active) & ~si.valid
        d = self._apply(self.to_local, -si.wi)  # si.wi = −ray direction, in world space
        return dr.select(miss, self._radiance(self._uv(d), miss, si.wavelengths), 0.0)

    def _sample_uv(self, u, active):
        """(uv, the world direction towards it, its density per solid angle, active)."""
        active = Bool(active)
        uv, pdf = self.warp.sample(u, active)
        uv = Array2f(uv.x + self.half_texel, uv.y)  # grid points are texel centres
        active &= pdf > 0
        sin_theta, cos_theta = dr.sincos(uv.y * dr.pi)
        sin_phi, cos_phi = dr.sincos(uv.x * dr.two_pi)
        inv_sin_theta = dr.rcp(dr.maximum(sin_theta, dr.epsilon(Float)))
        d = self._apply(self.to_world, Array3f(sin_phi * sin_theta, cos_theta,
                                               -cos_phi * sin_theta))
        return uv, d, pdf * inv_sin_theta * INV_2PI2, active

    def sample_direction(self, ref, u, active=True):
        uv, d, pdf, active = self._sample_uv(u, active)
        radius = dr.maximum(self.bsphere_radius, dr.norm(ref.p - vector(self.bsphere_center)))
        pdf = dr.select(active, pdf, 0.0)
        dist = 2.0 * radius
        ds = DirectionSample(p=dr.fma(d, dist, ref.p), d=d, dist=dist, pdf=pdf,
                             delta=dr.zeros(Bool, dr.width(pdf)))
        return ds, dr.select(active, self._radiance(uv, active, ref.wavelengths) / pdf, 0.0)

    def _sample_spectrum(self, uv, wavelength_u, active):
        """``(wavelengths, Le / p(λ))`` towards ``uv``: the wavelengths drawn from the
        D65 illuminant (weight its integral), the texels' spectra at them (Mitsuba's
        envmap ``sample_wavelengths``)."""
        u = sample_shifted(wavelength_u)
        lam = Array4f(*(self.d65.sample(u[i], active) for i in range(4)))
        Le = self._radiance(uv, active, lam, illuminant=False)
        return lam, Le * float(self.d65.integral)

    def sample_wavelengths(self, si, wavelength_u, active=True):
        return self._sample_spectrum(self._uv(self._apply(self.to_local, -si.wi)),
                                     wavelength_u, active)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's envmap.cpp: a direction as sample_direction draws it, the ray along
        # its opposite from a point of the disk of the bounding sphere's radius normal to
        # it, one radius out; weight π R² Le / pdf_ω (Le / p(λ) in the spectral variant).
        uv, d, pdf, active = self._sample_uv(u_dir, active)
        offset = square_to_uniform_disk_concentric(u_pos)
        perp = Frame.from_normal(d).to_world(Array3f(offset.x, offset.y, 0.0))
        radius = self.bsphere_radius
        o = dr.fma(perp + d, radius, vector(self.bsphere_center))
        area = float(F32(math.pi) * F32(radius) * F32(radius))
        ray = Ray(o, -d, Float(LARGEST))
        if wavelength_u is None:
            Le = self._radiance(uv, active)
        else:
            ray.wavelengths, Le = self._sample_spectrum(uv, wavelength_u, active)
        return ray, dr.select(active, Le * (area / pdf), 0.0)

    def pdf_direction(self, ref, si, active=True):
        miss = Bool(active) & ~si.valid
        d = self._apply(self.to_local, -si.wi)
        uv = self._uv(d)
        x = uv.x - self.half_texel
        uv = Array2f(x - dr.floor(x), uv.y - dr.floor(uv.y))
        inv_sin_theta = dr.rsqrt(dr.maximum(d.x * d.x + d.z * d.z, dr.epsilon(Float) ** 2))
        pdf = self.warp.eval(uv, miss) * inv_sin_theta * INV_2PI2
        return dr.select(miss, pdf, 0.0)
