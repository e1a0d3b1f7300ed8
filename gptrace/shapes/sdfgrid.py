"""``sdfgrid``: the zero level set of a signed distance function sampled on a grid.

Conventions (Mitsuba's ``src/shapes/sdfgrid.cpp``):
- the samples come from a one-channel ``.vol`` ``filename`` (its bounding box unread) or
  a ``grid`` array of shape (zres, yres, xres, 1), x varying fastest; sample (i, j, k)
  sits at ``(i / (xres - 1), j / (yres - 1), k / (zres - 1))`` of the object-space unit
  cube [0, 1]³, and between samples the function is trilinear;
- a voxel is the cube between eight neighbouring samples; only those whose samples
  include one >= 0 and one <= 0 can hold the surface. They are the primitives, numbered
  in the grid's order (x fastest; ``prim``), each bounded by the box of its samples on
  the surface and of the surface's crossings of its edges (Hansson-Söderlund and
  Akenine-Möller, "Tight Bounding Boxes for Voxels and Bricks in a Signed Distance Field
  Ray Tracer", 2023), padded by 1e-3 voxel;
- in a voxel, the trilinear function along the ray is a cubic in t (Hansson-Söderlund,
  Evans and Akenine-Möller, "Ray Tracing of Signed Distance Function Grids", JCGT 11(3),
  2022); a root in the voxel is found on a bracket split at the roots of the derivative
  into monotonic pieces (Marmitt et al., "Fast and Accurate Ray-Voxel Intersection
  Techniques for Iso-Surface Ray Tracing", 2004), by regula falsi until the bracket is
  narrower than :data:`NUM_SOLVE_EPSILON` (ray units) or after 51 steps, as Mitsuba
  3.9.1 finds it (:func:`solve_cubic`). A ray that starts inside the surface hits it
  too;
- the normal ``n`` is the trilinear function's gradient in the hit voxel; ``normals``
  says the shading normal: ``smooth`` (the default) blends the gradients of the eight
  voxels about the nearest sample (Hansson-Söderlund et al. 2022), ``analytic`` is
  ``n``. Both point to positive values: outwards for a distance that is negative
  inside. ``uv``, ``dp_du`` and ``dp_dv`` are zero, so the shading frame is Duff et
  al.'s about the shading normal;
- ``to_world`` places the unit cube; Mitsuba's voxel boxes are only right for a scale
  and a translation (it warns of a rotation), so gptrace refuses any other;
- grids need not be cubic. Mitsuba 3.9.1 takes the voxel size and the voxel numbering
  along x from the z resolution, and so misses almost every hit on a grid whose
  resolutions differ (docs/validation.md).

Refused as Mitsuba refuses them: neither ``filename`` nor ``grid``, a file of several
channels, a ``grid`` not of 4 dimensions or not of one channel, ``normals`` other than
``smooth`` or ``analytic``, a grid with no voxel that can hold the surface, and
``flip_normals`` (which Mitsuba leaves unread). Mitsuba's sdfgrid has no area (its
samples are zero, and its documentation says it cannot be an area emitter), so gptrace
refuses an emitter or a sensor on it; media bind as on any shape.
"""
from __future__ import annotations

import numpy as np

from gptrace.accel.box_bvh import BoxBVH
from gptrace.backend import Array2f, Array3f, Bool, Float, Int32, UInt32, device_array, dr
from gptrace.core.ray import Ray
from gptrace.readers.vol import read_vol
from gptrace.registry import register

from .primitive_cloud import PrimitiveCloud

#: Termination of the root finder: a bracket narrower than this (in units of the ray
#: parameter) ends it (Mitsuba's ``num_solve_epsilon``).
NUM_SOLVE_EPSILON = 1e-5
#: Steps of the root finder beyond which it stops (after the next).
NUM_SOLVE_MAX_ITER = 50
NORMALS = ("smooth", "analytic")
#: Offsets (x, y, z) of a voxel's corner i: x + 2 y + 4 z.
CORNERS = np.array([(i & 1, (i >> 1) & 1, i >> 2) for i in range(8)])


def read_grid(props) -> np.ndarray:
    """The samples (zres, yres, xres) float32 from ``filename`` or ``grid``, checked."""
    if props.has("filename"):
        if props.has("grid"):
            raise props.error("cannot specify both 'filename' and 'grid'")
        path = props.string("filename")
        try:
            data, _, _ = read_vol(path)
        except ValueError as e:
            raise props.error(str(e)) from None
        if data.shape[3] != 1:
            raise props.error(f"SDF grid data source '{path}' has {data.shape[3]} channels, "
                              f"expected 1")
        what = path
    elif props.has("grid"):
        v = props.raw("grid")
        try:
            data = np.array(v, dtype=np.float32)
        except (TypeError, ValueError):
            raise props.error(f"parameter 'grid' must be an array of numbers (got "
                              f"{type(v).__name__})") from None
        if data.ndim != 4:
            raise props.error(f"SDF grid tensor has dimension {data.ndim}, expected 4 "
                              f"(zres, yres, xres, 1)")
        if data.shape[3] != 1:
            raise props.error(f"SDF grid shape at index 3 is {data.shape[3]}, expected 1")
        what = "parameter 'grid'"
    else:
        raise props.error("the SDF values must be specified with either the 'filename' or "
                          "'grid' parameter")
    if min(data.shape[:3]) < 2:
        raise props.error(f"{what}: an SDF grid needs at least 2 samples along each axis "
                          f"(got {data.shape[2]} x {data.shape[1]} x {data.shape[0]})")
    if not np.all(np.isfinite(data)):
        raise props.error(f"{what}: the SDF grid holds non-finite values")
    return np.ascontiguousarray(data[..., 0])


def occupied_voxels(grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(voxels (M, 3) as (x, y, z) in the grid's order, corner values (M, 8)) of the
    voxels with a sample >= 0 and a sample <= 0, a few layers of voxels at a time (the
    corner values of all voxels would take 32 bytes each)."""
    nz, ny, nx = grid.shape
    voxels, values = [], []
    step = max(1, (1 << 22) // (nx * ny))
    for z0 in range(0, nz - 1, step):
        z1 = min(z0 + step, nz - 1)
        f = np.stack([grid[z0 + c[2]:z1 + c[2], c[1]:ny - 1 + c[1], c[0]:nx - 1 + c[0]]
                      for c in CORNERS], -1)
        occupied = np.any(f >= 0, -1) & np.any(f <= 0, -1)
        z, y, x = np.nonzero(occupied)   # C order: x varies fastest, as the grid
        voxels.append(np.stack([x, y, z + z0], 1))
        values.append(f[occupied])
    return np.concatenate(voxels), np.concatenate(values)


def voxel_boxes(voxels: np.ndarray, f: np.ndarray, voxel_size: np.ndarray,
                scale: np.ndarray, offset: np.ndarray):
    """(lo, hi) (M, 3) float32 world boxes of the surface in the voxels: the corners
    whose value is 0 and the points where the function crosses 0 on an edge, placed by
    ``x scale + offset`` and padded by 1e-3 voxel and 8 ulps (Mitsuba's
    ``compute_tight_bbox``, in float32)."""
    m = len(voxels)
    lo, hi = np.ones((m, 3), np.float32), np.zeros((m, 3), np.float32)
    for i in range(8):
        on = f[:, i] == 0
        lo[on] = np.minimum(lo[on], CORNERS[i])
        hi[on] = np.maximum(hi[on], CORNERS[i])
    with np.errstate(divide="ignore", invalid="ignore"):
        for i in range(8):
            for axis in range(3):
                if i & (1 << axis):
                    continue
                fi, fj = f[:, i], f[:, i | (1 << axis)]
                cross = (fi * fj <= 0) & (fi != fj)
                p = np.broadcast_to(CORNERS[i].astype(np.float32), (m, 3)).copy()
                p[:, axis] = fi / (fi - fj)
                lo[cross] = np.minimum(lo[cross], p[cross])
                hi[cross] = np.maximum(hi[cross], p[cross])
    vox = voxels.astype(np.float32)
    lo = ((lo + vox) * voxel_size) * scale + offset
    hi = ((hi + vox) * voxel_size) * scale + offset
    pad = (np.abs(scale * voxel_size) * np.float32(1e-3) +
           np.maximum(np.abs(lo), np.abs(hi)) * np.float32(8 * 2.0 ** -24))
    return (lo - pad).astype(np.float32), (hi + pad).astype(np.float32)


def _bilerp(f, u, v):
    """The bilinear interpolant of ``f`` (indexed u + 2 v) at (u, v) (Dr.Jit's lerp is
    exact at 0 and 1: on a face, the face's samples)."""
    return dr.lerp(dr.lerp(f[0], f[1], u), dr.lerp(f[2], f[3], u), v)


def _trilerp(f, p: Array3f):
    """The trilinear interpolant of the corner values ``f`` (x + 2 y + 4 z) at ``p``."""
    return dr.lerp(_bilerp(f[:4], p.x, p.y), _bilerp(f[4:], p.x, p.y), p.z)


def _trilerp_grad(f, p: Array3f) -> Array3f:
    """The gradient of :func:`_trilerp` in the unit voxel: each partial derivative is the
    bilinear interpolant of the differences along the four parallel edges."""
    dx = [f[1] - f[0], f[3] - f[2], f[5] - f[4], f[7] - f[6]]
    dy = [f[2] - f[0], f[3] - f[1], f[6] - f[4], f[7] - f[5]]
    dz = [f[4] - f[0], f[5] - f[1], f[6] - f[2], f[7] - f[3]]
    return Array3f(_bilerp(dx, p.y, p.z), _bilerp(dy, p.x, p.z), _bilerp(dz, p.x, p.y))


def solve_quadratic(a: Float, b: Float, c: Float):
    """(solvable, x0 <= x1) of a x² + b x + c = 0, linear where a = 0 (Mitsuba's
    ``math::solve_quadratic``: the larger root from -(b + sign(b) √Δ) / 2, the other
    from x0 x1 = c / a)."""
    linear = a == 0
    x_lin = -c / b
    discr = dr.fma(b, b, -4.0 * a * c)
    quadratic = ~linear & (discr >= 0)
    temp = -0.5 * (b + dr.copysign(dr.sqrt(dr.maximum(discr, 0.0)), b))
    x0p, x1p = temp / a, c / temp
    x0 = dr.select(linear, x_lin, dr.minimum(x0p, x1p))
    x1 = dr.select(linear, x_lin, dr.maximum(x0p, x1p))
    return (linear & (b != 0)) | quadratic, x0, x1


def _cubic(c, t):
    c3, c2, c1, c0 = c
    return dr.fma(dr.fma(dr.fma(c3, t, c2), t, c1), t, c0)


@dr.syntax
def solve_cubic(c, t_end: Float, active: Bool):
    """(found, t): a root in [0, t_end] of the cubic ``c`` = (c3, c2, c1, c0), as
    Mitsuba 3.9.1 finds it.

    The interval is split at the derivative's roots, each kept part the one that
    brackets a sign change (so that it is monotonic); then regula falsi, each step
    replacing the end whose sign the new estimate shares, until the bracket is
    narrower than :data:`NUM_SOLVE_EPSILON` or after 51 steps. (Mitsuba's later
    sources take Newton steps from the secant estimate instead, bisecting where one
    leaves the bracket.)"""
    has_roots, r0, r1 = solve_quadratic(3.0 * c[0], 2.0 * c[1], c[2])
    t_near, t_far = dr.zeros(Float, dr.width(t_end)), Float(t_end)
    # The first split compares the root with the start, the second with the near end
    # the first left.
    for root in (r0, r1):
        f_root = _cubic(c, root)
        split = has_roots & (t_near <= root) & (root <= t_far)
        left = _cubic(c, t_near) * f_root <= 0
        t_far = dr.select(split & left, root, t_far)
        t_near = dr.select(split & ~left, root, t_near)
    f_near, f_far = _cubic(c, t_near), _cubic(c, t_far)
    found = Bool(active) & (f_near * f_far <= 0)
    t = dr.zeros(Float, dr.width(t_end))
    i = dr.zeros(UInt32, dr.width(t_end))
    done = ~found
    while ~done:
        t = t_near + (t_far - t_near) * (-f_near / (f_far - f_near))
        f_t = _cubic(c, t)
        left = f_t * f_near <= 0
        t_far = dr.select(left, t, t_far)
        f_far = dr.select(left, f_t, f_far)
        t_near = dr.select(left, t_near, t)
        f_near = dr.select(left, f_near, f_t)
        i += 1
        done = (dr.abs(t_near - t_far) < NUM_SOLVE_EPSILON) | (i > NUM_SOLVE_MAX_ITER)
    return found, t


@register("shape", "sdfgrid")
class SDFGrid(PrimitiveCloud):
    """A grid of signed distances, its voxels the primitives."""

    def __init__(self, props):
        if props.has("flip_normals"):
            raise props.error("unsupported parameter(s) 'flip_normals' (Mitsuba's sdfgrid "
                              "does not read it)")
        super().__init__(props)
        if self.emitter is not None or self.sensor is not None:
            raise props.error("an emitter or sensor on sdfgrid is not supported (Mitsuba's "
                              "sdfgrid has no area and no sampling routines)")
        self.normals = props.string("normals", "smooth")
        if self.normals not in NORMALS:
            raise props.error(f"invalid normals mode '{self.normals}', must be one of: "
                              f"{', '.join(NORMALS)}")
        m = props.transform("to_world")
        lin = m[:3, :3]
        if np.any(lin != np.diag(np.diag(lin))) or np.any(np.diag(lin) <= 0) or \
                np.any(m[3] != (0, 0, 0, 1)):
            raise props.error(f"'to_world' must be a positive scale and a translation "
                              f"(got {np.round(m[:3], 6).tolist()}): Mitsuba's voxel boxes "
                              f"ignore a rotation or a mirroring (it warns); place a turned "
                              f"sdfgrid with a shapegroup and an instance")
        grid = read_grid(props)
        self.res = tuple(int(r) for r in grid.shape[::-1])   # (x, y, z)
        voxels, f = occupied_voxels(grid)
        if len(voxels) == 0:
            raise props.error("the SDF grid has no voxel that can hold the surface (none "
                              "has both a sample >= 0 and a sample <= 0)")
        self.count = len(voxels)
        self.scale = np.diag(lin).astype(np.float32)
        self.offset = m[:3, 3].astype(np.float32)
        self.inv_scale = (1.0 / np.diag(lin)).astype(np.float32)
        self.inv_offset = (-m[:3, 3] / np.diag(lin)).astype(np.float32)
        self.voxel_size = (np.float32(1) / (np.array(self.res, np.float32) - 1)).astype(
            np.float32)
        self.lo, self.hi = voxel_boxes(voxels, f, self.voxel_size, self.scale, self.offset)
        nx, ny, _ = self.res
        self.grid = device_array(Float, grid.ravel())
        self.voxel_index = device_array(
            UInt32, ((voxels[:, 2] * ny + voxels[:, 1]) * nx + voxels[:, 0]).astype(np.uint32))
        self.bvh = BoxBVH(self.lo, self.hi)
        self.inv_area = 0.0

    def bbox(self):
        return self.offset.astype(np.float64), (self.offset + self.scale).astype(np.float64)

    # --- kernels -----------------------------------------------------------------------
    def primitive_ray(self, ray) -> Ray:
        """The ray in object space; its parameter t is the world ray's."""
        s, o = (Array3f(*map(float, v)) for v in (self.inv_scale, self.inv_offset))
        return Ray(dr.fma(ray.o, s, o), ray.d * s, ray.maxt)

    def _voxel(self, prim: UInt32, active):
        """((x, y, z) of the lower corner as floats, corner values) of voxel ``prim``."""
        nx, ny, _ = self.res
        g = dr.gather(UInt32, self.voxel_index, prim, active)
        yz = g // nx
        pos = Array3f(Float(g % nx), Float(yz % ny), Float(yz // ny))
        f = [dr.gather(Float, self.grid, g + (((i >> 2) * ny + ((i >> 1) & 1)) * nx + (i & 1)),
                       active) for i in range(8)]
        return pos, f

    def _hit_t(self, ray: Ray, prim: UInt32, t_max: Float, active) -> Float:
        """The first sign change in voxel ``prim`` of the trilinear function along the
        object space ray, if it lies before ``t_max``, else inf."""
        pos, f = self._voxel(prim, active)
        size = Array3f(*map(float, self.voxel_size))
        lo, hi = pos * size, (pos + 1.0) * size
        # Slab test. A ray parallel to a slab has infinite distances outside it and NaN
        # ones on its boundary (inside).
        d_rcp = dr.rcp(ray.d)
        d_pos = d_rcp >= 0
        t0 = (dr.select(d_pos, lo, hi) - ray.o) * d_rcp
        t1 = (dr.select(d_pos, hi, lo) - ray.o) * d_rcp
        t0 = dr.select(dr.isnan(t0), -dr.inf, t0)
        t1 = dr.select(dr.isnan(t1), dr.inf, t1)
        t_beg = dr.maximum(dr.max(t0), 0.0)
        t_end = dr.min(t1)
        active = Bool(active) & (t_beg < t_end) & (t_beg <= t_max)
        # The ray in the voxel's unit cube (t unchanged: d is scaled, not normalised).
        res = Array3f(*[float(r - 1) for r in self.res])
        o, d = dr.fma(ray.o, res, -pos), ray.d * res
        found, t = solve_cubic(self._coefficients(f, dr.fma(d, t_beg, o), d), t_end - t_beg,
                               active)
        t = t + t_beg
        ok = active & found & (t >= 0) & (t <= t_max)
        return dr.select(ok, t, dr.inf)

    @staticmethod
    def _coefficients(f, o: Array3f, d: Array3f):
        """(c3, c2, c1, c0) of the trilinear function along o + t d in the unit voxel.

        With f = A(x, y) + z B(x, y), A = k0 + k1 x + k2 y + k3 xy and B = k4 + k5 x +
        k6 y + k7 xy (Hansson-Söderlund et al. 2022, eq. 5), and xy along the ray
        m0 + m2 t + m1 t²."""
        k0, k1, k2 = f[0], f[1] - f[0], f[2] - f[0]
        k3 = f[3] - f[2] - k1
        k4 = f[4] - k0
        a = f[5] - f[4]
        k5 = a - k1
        k6 = (f[6] - f[4]) - k2
        k7 = (f[7] - f[6] - a) - k3
        m0, m1 = o.x * o.y, d.x * d.y
        m2 = dr.fma(o.x, d.y, o.y * d.x)
        # A + o_z B, term by term in x, y, xy.
        m3, m4, m5 = dr.fma(k5, o.z, k1), dr.fma(k6, o.z, k2), dr.fma(k7, o.z, k3)
        c0 = dr.fma(k4, o.z, k0) + dr.fma(o.x, m3, dr.fma(o.y, m4, m0 * m5))
        c1 = (dr.fma(d.x, m3, d.y * m4) + m2 * m5 +
              d.z * (k4 + dr.fma(k5, o.x, dr.fma(k6, o.y, k7 * m0))))
        c2 = dr.fma(m1, m5, d.z * dr.fma(k5, d.x, dr.fma(k6, d.y, k7 * m2)))
        c3 = k7 * m1 * d.z
        return c3, c2, c1, c0

    def surface(self, ray, t: Float, active) -> dict:
        prim = self.hit_prim(ray, t, active)
        pos, f = self._voxel(prim, active)
        inv_s = Array3f(*map(float, self.inv_scale))
        local_p = dr.fma(ray(t), inv_s, Array3f(*map(float, self.inv_offset)))
        res = Array3f(*[float(r - 1) for r in self.res])
        w = dr.clip(dr.fma(local_p, res, -pos), 0.0, 1.0)
        # A normal transforms by the inverse transpose: 1 / scale.
        n = dr.normalize(_trilerp_grad(f, w) * res * inv_s)
        sh_n = n if self.normals == "analytic" else self._smooth(local_p, active)
        p = dr.fma(local_p, Array3f(*map(float, self.scale)), Array3f(*map(float, self.offset)))
        zero = Array3f(0.0)
        return dict(p=p, n=n, sh_n=sh_n, uv=Array2f(0.0), dp_du=zero, dp_dv=zero)

    def _smooth(self, p: Array3f, active) -> Array3f:
        """The smooth shading normal at object-space ``p`` (Hansson-Söderlund et al.
        2022, sec. 5): the trilinear blend, by ``p``'s position relative to their
        centres, of the normalised gradients of the eight voxels about the sample
        nearest to ``p``; a voxel's gradient along an axis is the difference of the
        function across it, on its two faces, at ``p``'s other two coordinates.

        Along axis a the eight voxels start at sample plane v or v + 1 (v + 1 the plane
        nearest to p), so only two differences occur: d0 = F(v + 1) - F(v) and
        d1 = F(v + 2) - F(v + 1), F(k) the function on plane k at p's other
        coordinates (bilinear in the cell about p). A plane beyond the grid is its last
        (the difference there is 0), and a voxel below the grid gets weight 0."""
        nx, ny, nz = self.res
        last = [nx - 1, ny - 1, nz - 1]
        res = [float(r - 1) for r in self.res]
        q = [p.x * res[0], p.y * res[1], p.z * res[2]]
        v = [Int32(dr.round(c)) - 1 for c in q]
        # The cell about p along each axis, and p's position in it.
        cell = [dr.clip(Int32(dr.floor(q[a])), 0, last[a] - 1) for a in range(3)]
        w = [q[a] - Float(cell[a]) for a in range(3)]

        def on_plane(a: int, k: Int32) -> Float:
            """F(k) along axis a: the bilinear interpolant on sample plane k."""
            b, c = (a + 1) % 3, (a + 2) % 3
            corners = []
            for i in range(4):
                idx = [None] * 3
                idx[a] = dr.clip(k, 0, last[a])
                idx[b], idx[c] = cell[b] + (i & 1), cell[c] + (i >> 1)
                corners.append(dr.gather(Float, self.grid,
                                         UInt32((idx[2] * ny + idx[1]) * nx + idx[0]),
                                         active))
            return _bilerp(corners, w[b], w[c])

        d0, d1 = [], []
        for a in range(3):
            f0, f1, f2 = (on_plane(a, v[a] + k) for k in range(3))
            d0.append((f1 - f0) * res[a])
            d1.append((f2 - f1) * res[a])
        inside = [v[a] >= 0 for a in range(3)]
        # Weight of the upper voxels along each axis (1 where the lower is outside).
        uvw = [dr.select(inside[a], q[a] - Float(v[a]) - 0.5, 1.0) for a in range(3)]
        blend = Array3f(0.0)
        for i in range(8):
            upper = [(i >> a) & 1 == 1 for a in range(3)]
            g = dr.normalize(Array3f(*[d1[a] if upper[a] else d0[a] for a in range(3)]))
            weight = Float(1.0)
            for a in range(3):
                weight *= uvw[a] if upper[a] else dr.select(inside[a], 1.0 - uvw[a], 0.0)
            # (A voxel below the grid may have no gradient: 0 * NaN.)
            blend += dr.select(weight > 0, g * weight, Array3f(0.0))
        return dr.normalize(blend * Array3f(*map(float, self.inv_scale)))
