"""``mesh_attribute``: a mesh attribute of the shape hit, as a texture (Mitsuba's
``src/textures/mesh_attribute.cpp`` and ``Mesh::eval_attribute``).

``name`` (which must contain ``vertex_`` or ``face_``) names the attribute, ``scale``
(default 1) multiplies it. A face attribute is the value of the triangle hit; a vertex
attribute is interpolated with the barycentric coordinates of the hit point, which
Mitsuba recomputes from the point and the triangle's corners (``barycentric_coordinates``:
the normal equations of ``p - p0 = b1 (p1 - p0) + b2 (p2 - p0)``), as here. Attributes
come from PLY files (:mod:`gptrace.readers.ply`) or from the dict interface
(``MeshData.attributes``).

As in Mitsuba's JIT variants: a one-channel attribute is that value in R, G and B and its
``eval_1``; a three-channel one is an RGB whose ``eval_1`` is 0; any other size, a shape
without the attribute (a sphere, a mesh without it) or a name no mesh has gives 0. Mitsuba
has no ``mean`` of it (its ``plastic`` refuses it), nor has gptrace.

The texture reads the merged buffers of the scene's meshes
(:class:`gptrace.shapes.mesh.MeshSet`), which the loader hands it once the shapes are
built (:meth:`MeshAttribute.bind_meshes`).
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Array3u, Bool, Float, UInt32, dr
from gptrace.registry import register

from .texture import Texture


@register("texture", "mesh_attribute")
class MeshAttribute(Texture):
    def __init__(self, props):
        super().__init__(props)
        self.attribute = props.string("name")
        if "vertex_" not in self.attribute and "face_" not in self.attribute:
            raise props.error(f"invalid mesh attribute name '{self.attribute}': it must "
                              "start with 'vertex_' or 'face_'")
        self.scale = props.float("scale", 1.0)
        self.vertex = self.attribute.startswith("vertex_")
        self.meshes = self.values = self.dims = None   # the scene's MeshSet, once bound

    def bind_meshes(self, meshes) -> None:
        """Read the attribute from ``meshes`` (a :class:`~gptrace.shapes.mesh.MeshSet`)."""
        self.meshes = meshes
        found = meshes.attributes.get(self.attribute)
        self.values, self.dims = found if found is not None else (None, None)

    def _raw(self, si, active) -> tuple[Array3f, UInt32]:
        """(the attribute's channels, padded with 0, and its size) at ``si``."""
        if self.meshes is None:
            raise ValueError(f"{self.where}: mesh_attribute '{self.attribute}' is "
                             "evaluated outside a scene (it reads the scene's meshes)")
        m = self.meshes
        dim = dr.gather(UInt32, self.dims, si.shape, active)
        active = Bool(active) & (dim > 0)
        if not self.vertex:
            return dr.gather(Array3f, self.values, si.prim, active), dim
        idx = dr.gather(Array3u, m.faces, si.prim, active)
        corners = (idx.x, idx.y, idx.z)
        p0, p1, p2 = [dr.gather(Array3f, m.positions, i, active) for i in corners]
        rel, du, dv = si.p - p0, p1 - p0, p2 - p0
        b1, b2 = dr.dot(du, rel), dr.dot(dv, rel)
        a11, a12, a22 = dr.dot(du, du), dr.dot(du, dv), dr.dot(dv, dv)
        inv_det = dr.rcp(a11 * a22 - a12 * a12)
        u = dr.fma(a22, b1, -a12 * b2) * inv_det
        v = dr.fma(-a12, b1, a11 * b2) * inv_det
        w = 1.0 - u - v
        v0, v1, v2 = [dr.gather(Array3f, self.values, i, active) for i in corners]
        return v0 * w + v1 * u + v2 * v, dim

    def eval(self, si, active=True) -> Array3f:
        if self.meshes is not None and self.values is None:   # no mesh has it
            return Array3f(0.0)
        value, dim = self._raw(si, active)
        value = dr.select(dim == 1, Array3f(value.x), dr.select(dim == 3, value, 0.0))
        return value * self.scale

    def eval_1(self, si, active=True) -> Float:
        if self.meshes is not None and self.values is None:
            return Float(0.0)
        value, dim = self._raw(si, active)
        return dr.select(dim == 1, value.x, 0.0) * self.scale

    def mean(self) -> np.ndarray:
        raise ValueError(f"{self.where}: mesh_attribute '{self.attribute}' has no mean "
                         "(nor has Mitsuba's): a plugin that needs one (plastic, "
                         "roughplastic) cannot take it")
