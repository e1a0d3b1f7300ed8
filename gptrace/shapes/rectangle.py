"""``rectangle``: the square [-1, 1]² at z = 0 of its ``to_world``, normal +z.

Mitsuba 3's rectangle is analytic; here it is a two-triangle mesh with the same surface,
normal and uv, ``((x + 1) / 2, (y + 1) / 2)``.
"""
from __future__ import annotations

import numpy as np

from gptrace.readers.mesh import MeshData
from gptrace.registry import register

from .mesh import Mesh


@register("shape", "rectangle")
class Rectangle(Mesh):
    def read(self, props) -> MeshData:
        return rectangle_mesh()


def rectangle_mesh() -> MeshData:
    """Mitsuba's ``rectangle`` in object space as 2 triangles: [-1, 1]^2 at z = 0, normal +z.

    uv = ((x + 1) / 2, (y + 1) / 2). Mitsuba 3's rectangle is analytic, not a mesh; vertex and
    face order follow Mitsuba 0.6's rectangle mesh (counter-clockwise from (-1, -1)). Its
    normal is ``normalize(M^-T e_z)``: under a mirroring ``to_world`` (det < 0) that differs
    from the transformed winding normal, so use the vertex normals to match it.
    """
    positions = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]])
    normals = np.tile([0.0, 0.0, 1.0], (4, 1))
    uvs = (positions[:, :2] + 1.0) * 0.5
    faces = np.array([[0, 1, 2], [2, 3, 0]], dtype=np.int64)
    return MeshData(positions, faces, normals, uvs)
