r"""``projector``: a point light at the origin of ``to_world`` that projects the image
``irradiance`` through a perspective frustum along its local +z axis, the reciprocal of
the ``perspective`` camera (Mitsuba's ``src/emitters/projector.cpp``).

The frustum is a camera's: ``fov`` along ``fov_axis`` or ``focal_length`` (default
50mm), for an image of the texture's aspect ratio W / H (1 for a constant, an ``rgb``
or a texture without a resolution, as Mitsuba's ``Texture::resolution``). A point at
local (x, y, z), z > 0, sees the image at

    u = ½ − ½ cot(fov_x / 2) x / z,    v = ½ − ½ (W / H) cot(fov_x / 2) y / z,

local +x towards the image's left and +y its top (v = 0 the top row), and is lit only
where (u, v) lies in [0, 1]².

Normalisation (what Mitsuba divides by, and why): towards a point at distance d, θ off
the axis (local z = d cos θ), the weight is

    π · scale · irradiance(u, v) / (z² cos θ),

an intensity π scale irradiance / cos³ θ over d². A point of the plane z = 1 facing the
light receives that times cos θ: the irradiance π · scale · irradiance(u, v), so that "a
projection of a constant texture onto a plane is truly constant" (Mitsuba's
documentation; a constant intensity would fall off as cos³ θ there), and the π makes a
white Lambertian screen there show the radiance scale · irradiance(u, v), the image
itself.

Light paths (``sample_ray``, Mitsuba's) leave through a point (u, v) of the image drawn
with the direction sample by the texture's ``sample_position``, with weight
``π · scale · irradiance(u, v) · A / pdf``, A = 1 / (u_factor v_factor) the image
plane's area at z = 1. For a ``bitmap`` (Mitsuba's ``BitmapTexture::sample_position``) a
texel is drawn in proportion to its value (its luminance, for three channels) by
inverting the marginal CDF of the rows and then the row's (Mitsuba's
``DiscreteDistribution2D``, its CDFs summed in double precision and stored in float32),
and the point within it uniformly (``nearest``) or by a tent about the texel's centre
(``bilinear``: the neighbours' tents overlap, and sum to 1; a tent past the image's edge
is wrapped, ``repeat``, or reflected back into it). ``pdf`` is the density of the point
drawn: the texel's probability times W H (``nearest``), or the tents' sum there, the
texels' probabilities interpolated bilinearly times W H (``bilinear``, Mitsuba's
``pdf_position``, which its ``sample_position`` returns). Any other irradiance is drawn
uniformly (pdf 1).

A delta light (position): only emitter sampling reaches it, with density 1 inside the
frustum (0 outside, where the sample fails, as in Mitsuba). ``scale`` and the
irradiance must not be negative (gptrace's rule for emitted light; Mitsuba 3.9.1
accepts both and emits negative light), and ``to_world`` must not scale: Mitsuba
refuses a scale in the perspective camera's, and in the projector's it would multiply
the light by the scale.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Bool, Float, Int32, UInt32, device_array, dr
from gptrace.core import spectral_value
from gptrace.core.fov import parse_fov
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.ray import LARGEST, Ray
from gptrace.plugin import f32, vector
from gptrace.registry import register

from .emitter import DeltaEmitter, direction_sample, lookup_at, sample_emission


@register("emitter", "projector")
class Projector(DeltaEmitter):
    variants = ("rgb", "spectral", "mono")
    irradiance = param.texture("irradiance", 1.0, "emission")
    position = param.vector()
    #: Rows of the world-to-local linear map: a world vector v is (x·v, y·v, z·v).
    local_x, local_y, local_z = param.vector(), param.vector(), param.vector()
    #: Columns of the local-to-world linear map (light paths leave along them).
    world_x, world_y, world_z = param.vector(), param.vector(), param.vector()
    #: ½ cot(fov_x / 2), and that times the aspect ratio W / H.
    u_factor, v_factor = param.float(), param.float()
    intensity = param.float()   # π scale
    image_area = param.float()  # of the image plane at z = 1

    def __init__(self, props):
        super().__init__(props)
        scale = props.float("scale", 1.0)
        if not (math.isfinite(scale) and scale >= 0):
            raise props.error(f"'scale' must be a non-negative number (got {scale})")
        to_world = props.transform("to_world")
        m = to_world[:3, :3]
        if not np.allclose(m.T @ m, np.eye(3), atol=1e-4):
            raise props.error("'to_world' must be a rotation and a translation (its "
                              "columns have lengths "
                              f"{np.round(np.linalg.norm(m, axis=0), 6).tolist()}): "
                              "Mitsuba would multiply the light by its scale")
        self.position = to_world[:3, 3]
        self.local_x, self.local_y, self.local_z = np.linalg.inv(to_world[:3, :3])
        self.world_x, self.world_y, self.world_z = m.T

        width, height = getattr(self.irradiance, "resolution", (1, 1))
        fov_x = parse_fov(props, width, height)
        half_cot = 0.5 / math.tan(math.radians(f32(fov_x)) / 2)
        self.u_factor = f32(half_cot)
        self.v_factor = f32(half_cot * width / height)
        self.intensity = f32(math.pi * f32(scale))
        self.image_area = f32(1.0 / (f32(half_cot) * f32(half_cot * width / height)))
        self.texels = TexelDistribution(self.irradiance) \
            if getattr(self.irradiance, "name", None) == "bitmap" else None

    def static_key(self) -> tuple:
        # A bitmap's own distribution compiles into its sampler: a kernel of its own.
        return () if self.texels is None else (id(self),)

    def to_local(self, v: Array3f) -> Array3f:
        return Array3f(dr.dot(vector(self.local_x), v), dr.dot(vector(self.local_y), v),
                       dr.dot(vector(self.local_z), v))

    def sample_direction(self, ref, u, active=True):
        width = dr.width(ref.p)
        p = dr.zeros(Array3f, width) + vector(self.position)
        local = self.to_local(ref.p - p)
        inv_z = dr.rcp(local.z)
        uv = Array2f(dr.fma(-self.u_factor * local.x, inv_z, 0.5),
                     dr.fma(-self.v_factor * local.y, inv_z, 0.5))
        lit = Bool(active) & (local.z > 0) & dr.all((uv >= 0) & (uv <= 1))
        # Outside the frustum the sample fails: density 0, as Mitsuba returns it.
        ds = direction_sample(ref.p, p, dr.select(lit, 1.0, 0.0), delta=True)
        E = self.irradiance.eval(lookup_at(ref.wavelengths, width, p, uv), lit)
        # cos θ = -axis · d: the axis (local +z) is the z row of the rotation's inverse.
        cos_theta = -dr.dot(vector(self.local_z), ds.d)
        return ds, dr.select(lit, E * (self.intensity / (dr.square(local.z) * cos_theta)),
                             0.0)

    def sample_ray(self, u_pos, u_dir, active=True, wavelength_u=None):
        # Mitsuba's projector.cpp: through the image point uv the texture samples; in the
        # spectral variant E / p(λ), the wavelengths drawn from the irradiance there.
        if self.texels is None:
            uv, pdf = Array2f(u_dir), Float(1.0)
        else:
            uv, pdf = self.texels.sample(u_dir)
        width = dr.width(uv.x)
        local = dr.normalize(Array3f((0.5 - uv.x) / self.u_factor,
                                     (0.5 - uv.y) / self.v_factor, 1.0))
        si = dr.zeros(SurfaceInteraction, width)
        si.p, si.uv = dr.zeros(Array3f, width) + vector(self.position), uv
        d = (vector(self.world_x) * local.x + vector(self.world_y) * local.y
             + vector(self.world_z) * local.z)
        ray = Ray(si.p, d, Float(LARGEST))
        if wavelength_u is None:
            E = self.irradiance.eval(si, active)
        else:
            ray.wavelengths, E = sample_emission(self.irradiance, si, wavelength_u, active)
        return ray, dr.select(
            Bool(active), E * (self.intensity * self.image_area) / pdf, 0.0)


class TexelDistribution:
    """A bitmap's texels drawn in proportion to their values, and a point of the image
    about the texel drawn (Mitsuba's ``BitmapTexture::sample_position`` on its
    ``DiscreteDistribution2D``; see the module's docstring)."""

    def __init__(self, bitmap):
        w, h = bitmap.resolution
        centres = np.stack(np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h),
                           axis=-1).reshape(-1, 2).astype(np.float32)
        # The texels as the texture holds them (a lookup at a texel's centre is the
        # texel), reduced to one value as Mitsuba's rebuild_internals does: in the
        # spectral variant a colour texel's by the mean of its model spectrum.
        texels = bitmap.texture.eval(Array2f(*centres.T))
        if getattr(bitmap, "spectral", False):
            coeff = np.stack([np.asarray(c, np.float32) for c in texels[:3]], axis=1)
            values = spectral_value.model_mean(coeff)
        else:
            values = bitmap._single(texels)
        values = np.asarray(values, np.float64).reshape(h, w)
        rows = np.cumsum(values, axis=1)
        self.cond = device_array(Float, rows.astype(np.float32).ravel())
        self.marg = device_array(Float, np.cumsum(rows[:, -1]).astype(np.float32))
        total = float(np.sum(rows[:, -1]))
        self.total, self.norm = f32(total), f32(1.0 / total)
        self.size = (w, h)
        self.nearest = bitmap.filter == "nearest"
        self.repeat = bitmap.wrap == "repeat"

    @staticmethod
    def _search(cdf: Float, offset, n: int, x: Float) -> UInt32:
        """The first index i in [0, n − 1] with cdf[offset + i] ≥ x (Dr.Jit's
        ``binary_search`` over ``cdf < x``)."""
        start, end = dr.zeros(UInt32, dr.width(x)), dr.full(UInt32, n - 1, dr.width(x))
        for _ in range(int(n - 1).bit_length() if n > 1 else 0):
            middle = (start + end) >> 1
            below = dr.gather(Float, cdf, offset + middle) < x
            start = dr.select(below, dr.minimum(middle + 1, end), start)
            end = dr.select(below, end, middle)
        return start

    def sample(self, u: Array2f):
        """(uv, its density)."""
        w, h = self.size
        u = dr.clip(u, float(np.finfo(np.float32).tiny), float(1 - np.finfo(np.float32).epsneg))
        y = u.y * self.total
        row = self._search(self.marg, UInt32(0), h, y)
        offset = row * w
        x = u.x * dr.gather(Float, self.cond, offset + w - 1)
        col = self._search(self.cond, offset, w, x)
        col_0 = dr.gather(Float, self.cond, offset + col - 1, col > 0)
        col_1 = dr.gather(Float, self.cond, offset + col)
        row_0 = dr.gather(Float, self.marg, row - 1, row > 0)
        row_1 = dr.gather(Float, self.marg, row)
        x, y = x - col_0, y - row_0
        x = dr.select(col_1 != col_0, x / (col_1 - col_0), x)
        y = dr.select(row_1 != row_0, y / (row_1 - row_0), y)
        pos = Array2f(Float(col), Float(row))
        if self.nearest:
            pdf = (col_1 - col_0) * self.norm * float(w * h)
            return (pos + Array2f(x, y)) * Array2f(1.0 / w, 1.0 / h), pdf
        uv = (pos + 0.5 + Array2f(tent(x), tent(y))) * Array2f(1.0 / w, 1.0 / h)
        if self.repeat:
            uv = dr.select(uv < 0, uv + 1.0, uv)
            uv = dr.select(uv > 1, uv - 1.0, uv)
        else:   # clamp and mirror alike: the tent reflected at the edge
            uv = dr.select(uv < 0, -uv, uv)
            uv = dr.select(uv > 1, 2.0 - uv, uv)
        return uv, self.density(uv)

    def _texel_pdf(self, i: Int32, j: Int32) -> Float:
        """The probability of texel (i, j), its indices wrapped as the texture wraps
        them (one texel past an edge: to the other edge, or back to this one)."""
        w, h = self.size
        if self.repeat:
            i, j = dr.select(i < 0, i + w, i), dr.select(j < 0, j + h, j)
            i, j = dr.select(i >= w, i - w, i), dr.select(j >= h, j - h, j)
        else:
            i, j = dr.clip(i, 0, w - 1), dr.clip(j, 0, h - 1)
        index = UInt32(j * w + i)
        return (dr.gather(Float, self.cond, index)
                - dr.gather(Float, self.cond, index - 1, i > 0)) * self.norm

    def density(self, uv: Array2f) -> Float:
        """The density of the sampler's uv (Mitsuba's ``pdf_position``): the probability
        of the texel holding it (``nearest``) or the texels' probabilities interpolated
        bilinearly, times W H. Mitsuba 3.9.1's ``sample_position`` returns the latter for
        a bilinear bitmap."""
        w, h = self.size
        if self.nearest:
            return self._texel_pdf(Int32(dr.floor(uv.x * w)),
                                   Int32(dr.floor(uv.y * h))) * float(w * h)
        p = dr.fma(uv, Array2f(w, h), -0.5)
        i, j = Int32(dr.floor(p.x)), Int32(dr.floor(p.y))
        fx, fy = p.x - Float(i), p.y - Float(j)
        v0 = dr.fma(1.0 - fx, self._texel_pdf(i, j), fx * self._texel_pdf(i + 1, j))
        v1 = dr.fma(1.0 - fx, self._texel_pdf(i, j + 1), fx * self._texel_pdf(i + 1, j + 1))
        return dr.fma(1.0 - fy, v0, fy * v1) * float(w * h)


def tent(u: Float) -> Float:
    """The tent density on [−1, 1] from u ∈ [0, 1] (Mitsuba's ``interval_to_tent``)."""
    u = u - 0.5
    return dr.copysign(1.0 - dr.safe_sqrt(dr.fma(dr.abs(u), -2.0, 1.0)), u)
