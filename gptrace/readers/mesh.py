"""Triangle mesh data and the load-time processing Mitsuba 3 applies to every mesh shape.

Readers (``obj``, ``ply``, ``serialized``) return a :class:`MeshData` in object space, with
normals and texture coordinates exactly as stored in the file. :func:`finalize` then applies
the shape's properties the way Mitsuba's loaders do (``src/shapes/obj.cpp``, ``ply.cpp``,
``serialized.cpp``, ``src/render/mesh.cpp``).

``flip_normals`` is *not* applied to the data: Mitsuba keeps the stored normals and negates
``si.n`` and the shading normal at intersection time (``Mesh::compute_surface_interaction``)
and ``ps.n`` in ``Mesh::sample_position``. :func:`finalize` only records the flag in
:attr:`MeshData.flip_normals`; the intersection and sampling code must honour it.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field, replace

import numpy as np

from ..core.transform import Transform
from ..limits import check_file_size


@dataclass
class MeshData:
    """An indexed triangle mesh.

    ``positions`` (V, 3) float64; ``faces`` (F, 3) integer vertex indices, counter-clockwise
    winding gives the geometric normal ``cross(p1 - p0, p2 - p0)``; ``normals`` (V, 3) or
    None; ``uvs`` (V, 2) or None; ``flip_normals``: the shape's flag, to be applied at
    intersection time (see the module docstring).
    """

    positions: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    uvs: np.ndarray | None = None
    flip_normals: bool = False
    #: Mesh attributes (Mitsuba's ``add_attribute``): ``vertex_<name>`` (V, dim) and
    #: ``face_<name>`` (F, dim) float32 arrays, dim 1 to 3 (``mesh_attribute`` textures).
    attributes: dict = field(default_factory=dict)

    @property
    def vertex_count(self) -> int:
        return int(self.positions.shape[0])

    @property
    def face_count(self) -> int:
        return int(self.faces.shape[0])


def read_bytes(path, fmt: str) -> bytes:
    """The whole of a mesh file; an unreadable one raises ``OSError`` naming the format
    and the file; one larger than the ``file_bytes`` limit raises ``ValueError``."""
    check_file_size(path, f"{fmt} file")
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError as e:
        raise OSError(f"{fmt} file {os.fspath(path)!r}: {e.strerror or e}") from e


def _norm(v: np.ndarray) -> np.ndarray:
    """Row lengths of (N, 3) vectors: ``np.linalg.norm(v, axis=1)`` to the bit (its sum
    over a row of three is sequential too), without its slow reduction over short rows."""
    return np.sqrt((v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1]) + v[:, 2] * v[:, 2])


def _unit_angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle between unit vectors, row-wise, in the numerically robust form of Mitsuba's
    ``unit_angle`` (``include/mitsuba/core/vector.h``)."""
    same = np.einsum("ij,ij->i", a, b) >= 0
    # Only the branch taken: the distance it needs, one arcsin.
    half = np.minimum(_norm(np.where(same[:, None], a - b, a + b)) * 0.5, 1.0)
    twice = 2.0 * np.arcsin(half)
    return np.where(same, twice, np.pi - twice)


#: Faces a block of :func:`recompute_vertex_normals` works on (bounds its temporaries).
NORMALS_BLOCK = 1 << 16


def _corner_weights(p: np.ndarray, f: np.ndarray) -> np.ndarray:
    """(3 components, 3 corners, F): each face's unit normal times its interior angle at
    corner 0, 1 and 2; zero for faces with a zero cross product."""
    v0, v1, v2 = p[f[:, 0]], p[f[:, 1]], p[f[:, 2]]
    n = np.cross(v1 - v0, v2 - v0)
    len2 = np.einsum("ij,ij->i", n, n)
    with np.errstate(invalid="ignore", divide="ignore"):
        n = n / np.sqrt(len2)[:, None]
        # The unit edges, each normalised once: at corner i the two edges are the one
        # leaving it and the negated one arriving (negation is exact).
        edges = [e / _norm(e)[:, None] for e in (v1 - v0, v2 - v1, v0 - v2)]
    n[~(len2 > 0)] = 0.0
    out = np.empty((3, 3, len(f)))
    for i in range(3):
        out[:, i] = (n * np.nan_to_num(_unit_angle(edges[i], -edges[i - 1]))[:, None]).T
    return out


def recompute_vertex_normals(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Angle-weighted vertex normals (V, 3) float64, as ``Mesh::recompute_vertex_normals``.

    Each face adds its unit normal ``normalize(cross(p1 - p0, p2 - p0))`` times its interior
    angle at the vertex (Thürmer and Wüthrich, "Computing Vertex Normals from Polygonal
    Facets", JGT 1998). Faces with a zero cross product are skipped; a vertex whose sum is
    zero (degenerate or unreferenced) gets ``(1, 0, 0)``, as Mitsuba does. The sums run
    over the corners in a fixed order (corner 0 of every face, then 1, then 2).
    """
    p = np.asarray(positions, np.float64)
    f = np.asarray(faces, np.int64)
    out = np.zeros_like(p)
    if f.size:
        weights = np.empty((3, 3, len(f)))
        for start in range(0, len(f), NORMALS_BLOCK):
            block = slice(start, start + NORMALS_BLOCK)
            weights[:, :, block] = _corner_weights(p, f[block])
        index = f.T.ravel()
        for k in range(3):  # bincount adds sequentially, in the order of ``index``
            out[:, k] = np.bincount(index, weights[k].ravel(), minlength=len(p))
    length = _norm(out)
    bad = length == 0
    out[~bad] /= length[~bad, None]
    out[bad] = (1.0, 0.0, 0.0)
    return out


def transform_points(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Affine transform of points (N, 3) by a 4x4 matrix (no projective divide, as Mitsuba's
    ``transform_affine``)."""
    m = np.asarray(m, np.float64)
    if np.array_equal(m, np.eye(4)):
        return np.array(p, np.float64)  # what the product gives, less -0.0 turned into 0.0
    return p @ m[:3, :3].T + m[:3, 3]


def finalize(mesh: MeshData, to_world: np.ndarray | None = None, face_normals: bool = False,
             flip_normals: bool = False, flip_tex_coords: bool = False) -> MeshData:
    """World-space mesh with Mitsuba's load-time semantics; returns a new :class:`MeshData`.

    In Mitsuba's order: positions go through ``to_world``; stored normals through its inverse
    transpose, then are normalized; ``flip_tex_coords`` maps ``v -> 1 - v``;
    ``face_normals=True`` drops vertex normals (faceted shading from the winding normal);
    otherwise a mesh without stored normals gets :func:`recompute_vertex_normals` computed on
    the *transformed* positions (so a non-uniform scale changes the angle weights).
    ``flip_normals`` is only recorded, not applied (see the module docstring). The format
    defaults differ: ``flip_tex_coords`` is true for OBJ and false for PLY; ``serialized``
    has no such property.
    """
    m = np.eye(4) if to_world is None else np.asarray(to_world, np.float64).reshape(4, 4)
    positions = transform_points(m, np.asarray(mesh.positions, np.float64))
    faces = np.asarray(mesh.faces)
    if face_normals:
        normals = None
    elif mesh.normals is not None:
        normals = Transform(m).transform_normals(np.asarray(mesh.normals, np.float64))
        with np.errstate(invalid="ignore", divide="ignore"):
            normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    else:
        normals = recompute_vertex_normals(positions, faces)
    uvs = None
    if mesh.uvs is not None:
        uvs = np.array(mesh.uvs, np.float64, copy=True)
        if flip_tex_coords:
            uvs[:, 1] = 1.0 - uvs[:, 1]
    return replace(mesh, positions=positions, faces=faces, normals=normals, uvs=uvs,
                   flip_normals=bool(flip_normals))
