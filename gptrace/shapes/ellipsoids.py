"""``ellipsoids``: a cloud of anisotropic ellipsoids, intersected in closed form.

Conventions (Mitsuba's ``src/shapes/ellipsoids.cpp`` and ``ellipsoids.h``):
- each ellipsoid is 10 floats: its centre (3), its scales (3, the semi-axes) and the
  quaternion (x, y, z, w) of its rotation to world, used as given (not normalised);
  they come from ``data`` (N x 10, or N * 10 flat), or from ``centers`` (N x 3),
  ``scales`` (N x 3) and ``quaternions`` (N x 4) together;
- the surface hit is the shell of the ellipsoid scaled by ``extent`` (default 3): the
  points ``c + R diag(extent s) x`` with |x| = 1; with ``extent_adaptive_clamping`` and
  an ``opacities`` attribute (N x 1), ellipsoid i's extent is
  ``extent / 3 · sqrt(2 ln(opacity_i / 0.01))`` (without one it is off, as Mitsuba
  warns);
- shells are culled from inside: a ray that starts inside an ellipsoid does not hit it;
- the normal is the outward gradient ``normalize(R (x_local / (extent s)²))``, shading and
  geometric alike; ``uv``, ``dp_du`` and ``dp_dv`` are zero, so the shading frame is
  Duff et al.'s around the normal; ``prim`` is the ellipsoid's index;
- any other parameter that is an array of N rows is a per-ellipsoid attribute (kept,
  checked; no gptrace plugin reads it yet).

Refused as Mitsuba refuses them: no data, ``filename`` with ``data`` or ``centers``,
``data`` with ``centers``, wrongly shaped arrays, centre, scale and quaternion counts
that differ, an attribute that is not 2-D or not of N rows, and ``to_world`` or
``scale_factor`` with arrays; ``flip_normals`` (which Mitsuba leaves unread). Mitsuba's
ellipsoids have no sampling routines (their samples are zero), so gptrace refuses an
emitter or a sensor on them.

From a PLY ``filename`` (Mitsuba's layout: vertex properties ``x y z nx ny nz``, the
extras, ``scale_0..2``, ``rot_0..3``): scales are stored as logarithms (exp, at least
1e-6, times ``scale_factor`` and the mean scale of ``to_world``), quaternions as
(w, x, y, z), normalised and turned by ``to_world``'s rotation, centres placed by
``to_world``; the extras are attributes, one per run of ``<prefix>_<i>`` names, or, in
a 3D Gaussian splat file (extras ``f_dc_0`` ... ``opacity``), ``sh_coeffs`` and
``opacities`` (the sigmoid of ``opacity``) as Mitsuba orders them.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.accel.box_bvh import BoxBVH
from gptrace.backend import Array2f, Array3f, Float, UInt32, device_array, dr
from gptrace.registry import register

from .primitive_cloud import PrimitiveCloud

#: Floats per ellipsoid in ``data``: centre, scales, quaternion (x, y, z, w).
STRUCT_SIZE = 10
#: Parameters the ellipsoids read themselves; every other array is an attribute.
OWN = {"type", "id", "filename", "data", "centers", "scales", "quaternions", "scale_factor",
       "extent", "extent_adaptive_clamping", "to_world", "flip_normals", "face_normals",
       "shell"}


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations of the quaternions (N, 4) = (x, y, z, w), by the formula for
    unit quaternions (Dr.Jit's ``quat_to_matrix``, applied to q as given)."""
    x, y, z, w = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], 1)


def _array(props, name: str) -> np.ndarray:
    """The array parameter ``name`` (a numpy array, a nested list or a Mitsuba tensor)
    as float32, which must be finite."""
    v = props.raw(name)
    try:
        a = np.array(v, dtype=np.float32)
    except (TypeError, ValueError):
        raise props.error(f"parameter '{name}' must be an array of numbers (got "
                          f"{type(v).__name__})") from None
    if a.ndim == 0 or not np.all(np.isfinite(a)):
        raise props.error(f"parameter '{name}' must be an array of finite numbers")
    return a


def _rows(props, name: str, width: int) -> np.ndarray:
    a = _array(props, name)
    if a.ndim != 2 or a.shape[1] != width:
        raise props.error(f"parameter '{name}' must have shape (N, {width}) (got "
                          f"{tuple(a.shape)})")
    return a


def read_ellipsoids(props):
    """(data (N, 10) float32, rotations (N, 3, 3), attributes name -> (N, D) float32,
    extent, adaptive clamping) of an ellipsoids plugin, checked as Mitsuba checks
    them."""
    has = props.has
    if has("filename"):
        for other in ("data", "centers"):
            if has(other):
                raise props.error(f"cannot specify both '{other}' and 'filename'")
        rot, data, attributes = _read_ply(props)
        return _finish(props, data, rot, attributes)
    if has("data") and has("centers"):
        raise props.error("cannot specify both 'centers' and 'data'")
    if not (has("data") or has("centers")):
        raise props.error("must specify either 'data' or 'filename' or 'centers'")
    for name in ("to_world", "scale_factor"):
        if has(name):
            raise props.error(f"'{name}' is only supported when loading a PLY file")
    if has("data"):
        a = _array(props, "data")
        if a.ndim > 1 and (a.ndim != 2 or a.shape[1] != STRUCT_SIZE):
            raise props.error(f"parameter 'data' must have shape (N, {STRUCT_SIZE}) or "
                              f"(N * {STRUCT_SIZE}) (got {tuple(a.shape)})")
        if a.ndim == 1 and a.size % STRUCT_SIZE:
            raise props.error(f"flat 'data' must hold a multiple of {STRUCT_SIZE} floats "
                              f"(got {a.size})")
        data = a.reshape(-1, STRUCT_SIZE)
    else:
        c, s, q = (_rows(props, n, w) for n, w in (("centers", 3), ("scales", 3),
                                                   ("quaternions", 4)))
        if not len(c) == len(s) == len(q):
            raise props.error(f"centers, scales and quaternions must have the same number "
                              f"of rows (got {len(c)}, {len(s)} and {len(q)})")
        data = np.concatenate([c, s, q], axis=1)
    return _finish(props, data, quat_to_matrix(data[:, 6:10].astype(np.float64)), {})


def _read_ply(props):
    """(rotations, data (N, 10), attributes) of Mitsuba's ellipsoid PLY layout: vertex
    properties ``x y z nx ny nz``, the extras, then ``scale_0..2`` (logarithms) and
    ``rot_0..3`` (the quaternion w, x, y, z); ``scale_factor`` and ``to_world`` applied
    as Mitsuba applies them."""
    import os
    from gptrace.readers.mesh import read_bytes
    from gptrace.readers.ply import _parse_header, _read_ascii, _read_binary
    path = props.string("filename")
    if not os.path.isfile(path):
        raise props.error(f"PLY file '{path}' not found")
    try:
        raw = read_bytes(path, "PLY")
        fmt, elements, body = _parse_header(path, raw)
        cols = (_read_ascii(path, raw, body, elements) if fmt == "ascii" else
                _read_binary(path, raw, body, elements,
                             "<" if fmt.endswith("little_endian") else ">"))
    except (OSError, ValueError) as e:
        raise props.error(str(e)) from None
    el = elements[0]
    names = [p.name for p in el.props]
    head, tail = ["x", "y", "z", "nx", "ny", "nz"], ["scale_0", "scale_1", "scale_2",
                                                      "rot_0", "rot_1", "rot_2", "rot_3"]
    if len(names) < 13 or names[:6] != head or names[-7:] != tail:
        raise props.error(f"invalid structure in PLY file '{path}': its first element's "
                          f"properties must begin with {' '.join(head)} and end with "
                          f"{' '.join(tail)} (got {' '.join(names)})")
    v = cols[el.name]
    col = {n: np.asarray(v[n], np.float32) for n in names}
    centers = np.stack([col[n] for n in "xyz"], 1).astype(np.float64)
    m = props.transform("to_world")
    lin = m[:3, :3]
    # Polar decomposition lin = Q S (Mitsuba's transform_decompose): the ellipsoids
    # turn by Q and scale by the mean of S's diagonal.
    u, sigma, vt = np.linalg.svd(lin)
    q_rot = u @ vt
    to_world_scale = float(np.mean(np.diag(vt.T @ np.diag(sigma) @ vt)))
    centers = centers @ lin.T + m[:3, 3]
    scales = np.maximum(np.exp(np.stack([col[f"scale_{i}"] for i in range(3)], 1)),
                        np.float32(1e-6))
    scales = scales * np.float32(props.float("scale_factor", 1.0)) * np.float32(to_world_scale)
    wxyz = np.stack([col[f"rot_{i}"] for i in range(4)], 1).astype(np.float64)
    xyzw = wxyz[:, [1, 2, 3, 0]]
    xyzw /= np.linalg.norm(xyzw, axis=1, keepdims=True)
    rot = q_rot @ quat_to_matrix(xyzw)
    extras = names[6:-7]
    attributes = {}
    if extras and extras[0] == "f_dc_0" and extras[-1] == "opacity":
        # 3D Gaussian splats: SH coefficients interleaved per colour, and the opacity
        # through a sigmoid, as Mitsuba reads them.
        sh = np.stack([col[n] for n in extras[:-1]], 1)
        k = sh.shape[1] // 3
        order = [0, 1, 2]
        for j in range(1, k):
            order += [3 + (j - 1), 3 + (j - 1) + k - 1, 3 + (j - 1) + 2 * (k - 1)]
        attributes["sh_coeffs"] = sh[:, order]
        opacity = 1 / (1 + np.exp(-col["opacity"]))
        attributes["opacities"] = np.clip(opacity, 1e-8, 1 - 1e-8)[:, None].astype(np.float32)
    else:
        # Runs of properties named <prefix>_<suffix> are one attribute each.
        runs = []
        for n in extras:
            prefix = n[:n.rfind("_")] if "_" in n else n
            if runs and runs[-1][0] == prefix:
                runs[-1][1].append(n)
            else:
                runs.append((prefix, [n]))
        for prefix, members in runs:
            attributes[prefix] = np.stack([col[n] for n in members], 1)
    data = np.concatenate([centers, scales, xyzw], axis=1).astype(np.float32)
    return rot, data, attributes


def _finish(props, data, rot, attributes):
    if len(data) == 0:
        raise props.error("no ellipsoids given (0 rows)")
    extent = props.float("extent", 3.0)
    adaptive = props.bool("extent_adaptive_clamping", False)
    for name in props.d:
        if name in OWN or name.startswith("__") or isinstance(props.d[name], dict):
            continue
        a = _array(props, name)
        if a.ndim != 2:
            raise props.error(f"ellipsoids attribute '{name}' must be a 2-dimensional "
                              f"array (got shape {tuple(a.shape)})")
        if len(a) != len(data):
            raise props.error(f"ellipsoids attribute '{name}' must have as many rows as "
                              f"there are ellipsoids ({len(a)} vs {len(data)})")
        attributes[name] = a
    return data, rot, attributes, extent, adaptive


def shell_scales(data: np.ndarray, attributes: dict, extent: float,
                 adaptive: bool) -> np.ndarray:
    """(N, 3) float32 semi-axes of the shells: the scales times each one's extent."""
    n = len(data)
    ext = np.full(n, np.float32(extent), np.float32)
    if adaptive and "opacities" in attributes:
        opacity = attributes["opacities"][:, 0].astype(np.float32)
        # The shell where a Gaussian of this opacity falls to the response 0.01.
        ext = (np.sqrt(np.float32(2) * np.log(opacity / np.float32(0.01))) *
               np.float32(extent) / np.float32(3)).astype(np.float32)
    return (data[:, 3:6] * ext[:, None]).astype(np.float32)


def boxes(centers: np.ndarray, rot: np.ndarray, semi: np.ndarray):
    """(lo, hi) (N, 3) of the tight boxes of ellipsoids ``c + R diag(semi) x``."""
    half = np.sqrt(np.einsum("nij,nj->ni", rot ** 2, semi.astype(np.float64) ** 2))
    return centers - half, centers + half


@register("shape", "ellipsoids")
class Ellipsoids(PrimitiveCloud):
    """``count`` ellipsoids, the primitives."""

    attributes = param.host()     # name -> (N, D) float32 per-ellipsoid attributes
    #: Whether Mitsuba's plugin reads ``flip_normals`` (its analytic ellipsoids do not).
    READS_FLIP_NORMALS = False

    def __init__(self, props):
        if props.has("flip_normals") and not self.READS_FLIP_NORMALS:
            raise props.error(f"unsupported parameter(s) 'flip_normals' (Mitsuba's "
                              f"{props.type} do not read it)")
        super().__init__(props)
        if self.emitter is not None or self.sensor is not None:
            raise props.error(f"an emitter or sensor on {props.type} is not supported "
                              f"(Mitsuba's {props.type} have no sampling routines)")
        data, rot, self.attributes, extent, adaptive = read_ellipsoids(props)
        props.read.update(self.attributes)   # checked by read_ellipsoids
        self.count = len(data)
        self.build(props, data[:, :3].astype(np.float64), rot,
                   shell_scales(data, self.attributes, extent, adaptive))
        self.inv_area = 0.0

    def build(self, props, centers: np.ndarray, rot: np.ndarray, semi: np.ndarray) -> None:
        """The device state of shells ``c + R diag(semi) x``, |x| = 1, and their BVH."""
        self.lo, self.hi = boxes(centers, rot, semi)
        # Per ellipsoid: centre (3), the rotation's rows (9), 1 / semi-axes (3).
        table = np.concatenate([centers, rot.reshape(-1, 9), 1.0 / semi.astype(np.float64)],
                               axis=1)
        self.table = device_array(Float, table.astype(np.float32))
        self.bvh = BoxBVH(self.lo, self.hi)

    def bbox(self):
        return self.lo.min(0), self.hi.max(0)

    # --- kernels -----------------------------------------------------------------------
    def _ellipsoid(self, prim: UInt32, active):
        """(centre, rotation rows, 1 / semi-axes) of ellipsoid ``prim``."""
        base = prim * 15
        g = [dr.gather(Float, self.table, base + k, active) for k in range(15)]
        return (Array3f(*g[0:3]), [Array3f(*g[3 + 3 * i:6 + 3 * i]) for i in range(3)],
                Array3f(*g[12:15]))

    def _local(self, rows, v: Array3f) -> Array3f:
        """Rᵀ v for R with the given rows: (columns of Rᵀ are R's rows)."""
        return rows[0] * v.x + rows[1] * v.y + rows[2] * v.z

    def _hit_t(self, ray, prim: UInt32, t_max: Float, active) -> Float:
        """The near root of ray and shell ``prim`` if it lies in [0, t_max) (the far root
        is never taken: from inside, the shell is culled), else inf."""
        c, rows, inv_s = self._ellipsoid(prim, active)
        o = self._local(rows, ray.o - c) * inv_s
        d = self._local(rows, ray.d) * inv_s
        # Ray Tracing Gems II, ch. 7: roots of a t² - 2 b t + c = 0 with the discriminant
        # from the distance of the closest approach (no cancellation in b² - a c).
        a = dr.squared_norm(d)
        b = -dr.dot(o, d)
        cc = dr.squared_norm(o) - 1.0
        discr = 1.0 - dr.squared_norm(o + b * dr.rcp(a) * d)
        q = b + dr.copysign(dr.sqrt(dr.maximum(a * discr, 0.0)), b)
        t0, t1 = cc / q, q / a
        near = dr.minimum(t0, t1)
        ok = active & (discr >= 0) & (near >= 0) & (near < t_max)
        return dr.select(ok, near, dr.inf)

    def surface(self, ray, t: Float, active) -> dict:
        prim = self.hit_prim(ray, t, active)
        c, rows, inv_s = self._ellipsoid(prim, active)
        p = ray(t)
        local = self._local(rows, p - c)
        g = local * inv_s * inv_s
        # R g: R's rows dotted with g.
        n = dr.normalize(Array3f(dr.dot(rows[0], g), dr.dot(rows[1], g), dr.dot(rows[2], g)))
        zero = Array3f(0.0)
        return dict(p=p, n=n, sh_n=n, uv=Array2f(0.0), dp_du=zero, dp_dv=zero)
