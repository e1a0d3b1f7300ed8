"""``cube``: the cube [-1, 1]³ of its ``to_world``, as Mitsuba's 12-triangle mesh."""
from __future__ import annotations

import numpy as np

from gptrace.readers.mesh import MeshData
from gptrace.registry import register

from .mesh import Mesh


@register("shape", "cube")
class Cube(Mesh):
    def read(self, props) -> MeshData:
        return cube_mesh()


# src/shapes/cube.cpp: 4 vertices per face, flat outward normals, each face mapped to [0, 1]^2
_CUBE_POSITIONS = [
    (1, -1, -1), (1, -1, 1), (-1, -1, 1), (-1, -1, -1),
    (1, 1, -1), (-1, 1, -1), (-1, 1, 1), (1, 1, 1),
    (1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1),
    (1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1),
    (-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1),
    (1, 1, -1), (1, -1, -1), (-1, -1, -1), (-1, 1, -1),
]
_CUBE_FACE_NORMALS = [(0, -1, 0), (0, 1, 0), (1, 0, 0), (0, 0, 1), (-1, 0, 0), (0, 0, -1)]
_CUBE_UVS = [(0, 1), (1, 1), (1, 0), (0, 0)] * 6
_CUBE_FACES = [(0, 1, 2), (3, 0, 2), (4, 5, 6), (7, 4, 6), (8, 9, 10), (11, 8, 10),
               (12, 13, 14), (15, 12, 14), (16, 17, 18), (19, 16, 18), (20, 21, 22), (23, 20, 22)]


def cube_mesh() -> MeshData:
    """Mitsuba's ``cube`` in object space: 24 vertices, 12 triangles over [-1, 1]^3.

    Vertex, normal, uv and face tables are those of ``src/shapes/cube.cpp``.
    """
    positions = np.array(_CUBE_POSITIONS, dtype=np.float64)
    normals = np.repeat(np.array(_CUBE_FACE_NORMALS, dtype=np.float64), 4, axis=0)
    uvs = np.array(_CUBE_UVS, dtype=np.float64)
    faces = np.array(_CUBE_FACES, dtype=np.int64)
    return MeshData(positions, faces, normals, uvs)
