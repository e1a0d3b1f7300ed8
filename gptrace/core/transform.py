"""Affine 4x4 transforms in float64 NumPy, with Mitsuba 3's conventions.

Conventions, used throughout gptrace:

- Column vectors: a point maps as ``p' = M p`` with ``p = (x, y, z, 1)``; a
  direction uses ``w = 0``, so translation does not affect it.
- Row-major layout: ``m[r][c]`` is row ``r``, column ``c``. The translation is the
  last column ``m[:3, 3]``, and a 16-value ``<matrix value="...">`` lists the rows
  one after another.
- Right-handed coordinates; ``rotate`` turns counter-clockwise about its axis
  when the axis points at the viewer (right-hand rule).
- Composition: ``a @ b`` applies ``b`` first, then ``a``. Inside an XML
  ``<transform>`` each child (``<translate>``, ``<rotate>``, ``<scale>``,
  ``<matrix>``, ``<lookat>``) left-multiplies what came before, so later
  elements apply after earlier ones: ``<scale/><translate/>`` is ``T @ S``.
- Normals map with the inverse transpose of the linear part, ``n' = (M^-1)^T n``,
  which keeps them perpendicular to transformed tangents.

The constructors ``translate``, ``scale``, ``rotate`` and ``look_at`` build the same
matrices as Mitsuba's ``Transform4f`` (``include/mitsuba/core/transform.h``,
``drjit/transform.h``).
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["Transform", "translate", "scale", "rotate", "look_at", "from_matrix"]


def _vec3(v, name: str) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"{name} must have 3 components, got {a.size}")
    return a


def _frozen(m: np.ndarray) -> np.ndarray:
    m = np.array(m, dtype=np.float64)
    m.flags.writeable = False
    return m


class Transform:
    """An affine 4x4 transform and its inverse (float64).

    ``Transform()`` is the identity. ``Transform(m)`` computes the inverse of ``m``
    and raises ``ValueError`` when ``m`` is singular; ``Transform(m, inv)`` trusts
    the given inverse. Both matrices are read-only.
    """

    __slots__ = ("_m", "_inv")

    def __init__(self, matrix=None, inverse=None):
        m = np.eye(4) if matrix is None else np.asarray(matrix, dtype=np.float64)
        if m.shape != (4, 4):
            raise ValueError(f"a transform needs a 4x4 matrix, got shape {m.shape}")
        if not np.all(np.isfinite(m)):
            raise ValueError("transform matrix has non-finite entries")
        if inverse is None:
            try:
                inverse = np.linalg.inv(m)
            except np.linalg.LinAlgError:
                raise ValueError("transform matrix is singular") from None
        self._m = _frozen(m)
        self._inv = _frozen(inverse)

    @property
    def matrix(self) -> np.ndarray:
        """The 4x4 matrix ``M`` (row-major, column vectors)."""
        return self._m

    @property
    def inverse_matrix(self) -> np.ndarray:
        """The 4x4 matrix ``M^-1``."""
        return self._inv

    @property
    def translation(self) -> np.ndarray:
        """Image of the origin, ``M[:3, 3]``."""
        return self._m[:3, 3].copy()

    def inverse(self) -> "Transform":
        """The inverse transform (no new matrix inversion)."""
        return Transform(self._inv, self._m)

    def __matmul__(self, other: "Transform") -> "Transform":
        if not isinstance(other, Transform):
            return NotImplemented
        # (A B)^-1 = B^-1 A^-1: composing never inverts a matrix.
        return Transform(self._m @ other._m, other._inv @ self._inv)

    def transform_point(self, p) -> np.ndarray:
        """``M (p, 1)``, divided by w; ``p`` has shape (3,) or (..., 3)."""
        p = np.asarray(p, dtype=np.float64)
        q = p @ self._m[:3, :3].T + self._m[:3, 3]
        w = p @ self._m[3, :3] + self._m[3, 3]
        # w is exactly 1 for affine matrices; the division only matters for projective ones.
        return q / np.expand_dims(w, -1)

    def transform_vector(self, v) -> np.ndarray:
        """``M (v, 0)``: the linear part only; ``v`` has shape (3,) or (..., 3)."""
        return np.asarray(v, dtype=np.float64) @ self._m[:3, :3].T

    def transform_normal(self, n) -> np.ndarray:
        """``(M^-1)^T n`` (not renormalized); ``n`` has shape (3,) or (..., 3)."""
        return np.asarray(n, dtype=np.float64) @ self._inv[:3, :3]

    # Plural spellings, for arrays of shape (N, 3).
    transform_points = transform_point
    transform_vectors = transform_vector
    transform_normals = transform_normal

    @classmethod
    def coerce(cls, obj) -> "Transform":
        """A ``Transform`` from a ``Transform``, a 4x4 array-like, or any object with a
        ``.matrix`` attribute that ``np.array`` converts (such as Mitsuba's
        ``ScalarTransform4f``, found in ``mitsuba.cornell_box()`` dicts)."""
        if isinstance(obj, Transform):
            return obj
        src = obj.matrix if hasattr(obj, "matrix") else obj
        try:
            m = np.array(src, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise TypeError(f"cannot convert {type(obj).__name__} to a Transform") from e
        # Vectorized Mitsuba variants hold a (4, 4, 1) matrix: one lane.
        if m.size == 16:
            m = m.reshape(4, 4)
        if m.shape != (4, 4):
            raise TypeError(f"cannot convert {type(obj).__name__} with shape {m.shape} to a Transform")
        return cls(m)

    def __repr__(self) -> str:
        rows = np.array2string(self._m, precision=6, suppress_small=True, separator=", ")
        return f"Transform({rows})"


def from_matrix(m) -> Transform:
    """A transform from a 4x4 array-like (row-major)."""
    return Transform(m)


def translate(v) -> Transform:
    """Translation by ``v``."""
    v = _vec3(v, "translation")
    m, inv = np.eye(4), np.eye(4)
    m[:3, 3], inv[:3, 3] = v, -v
    return Transform(m, inv)


def scale(v) -> Transform:
    """Scale by ``v`` per axis; a scalar scales uniformly."""
    v = np.broadcast_to(np.asarray(v, dtype=np.float64), (3,))
    if np.any(v == 0):
        raise ValueError("scale factors must be non-zero")
    return Transform(np.diag([*v, 1.0]), np.diag([*(1.0 / v), 1.0]))


def rotate(axis, angle_deg: float) -> Transform:
    """Rotation by ``angle_deg`` degrees about ``axis`` (right-hand rule).

    Rodrigues' formula with the axis used as given, like Mitsuba's
    ``Transform4f::rotate`` (``drjit/transform.h``): a non-unit axis also scales,
    so pass a unit axis for a pure rotation.
    """
    a = _vec3(axis, "rotation axis")
    th = math.radians(angle_deg)
    s, c = math.sin(th), math.cos(th)
    x, y, z = a
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    m = np.eye(4)
    # R = c I + s [a]x + (1 - c) a a^T
    m[:3, :3] = c * np.eye(3) + s * k + (1.0 - c) * np.outer(a, a)
    return Transform(m)


def look_at(origin, target, up) -> Transform:
    """Camera-to-world transform at ``origin`` looking at ``target``.

    Mitsuba's convention (``Transform4f::look_at``): local +z maps to
    ``dir = normalize(target - origin)``, local +x to ``left = normalize(cross(up,
    dir))`` and local +y to ``cross(dir, left)``. Raises ``ValueError`` when
    ``target == origin`` or ``up`` is parallel to the view direction.
    """
    o, t, u = _vec3(origin, "origin"), _vec3(target, "target"), _vec3(up, "up")
    d = t - o
    dn = np.linalg.norm(d)
    if dn == 0:
        raise ValueError("look_at: target equals origin")
    d = d / dn
    left = np.cross(u, d)
    ln = np.linalg.norm(left)
    if not ln > 1e-12 * max(np.linalg.norm(u), 1e-300):
        raise ValueError("look_at: up vector is zero or parallel to the view direction")
    left = left / ln
    new_up = np.cross(d, left)
    r = np.column_stack([left, new_up, d])
    m, inv = np.eye(4), np.eye(4)
    m[:3, :3], m[:3, 3] = r, o
    # The rotation part is orthonormal, so its inverse is its transpose.
    inv[:3, :3], inv[:3, 3] = r.T, -(r.T @ o)
    return Transform(m, inv)
