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
(:class:`gptrace.shapes.mesh.MeshSet`) and those of each shapegroup's meshes, which the
loader hands it once the shapes are built (:meth:`MeshAttribute.bind_meshes`). At an
instance hit the interaction names the group's mesh and its triangle, as in Mitsuba
(``src/shapes/instance.cpp``), and the barycentrics are those of the hit point carried
into the group's space by the instance's inverse ``to_world``. Mitsuba 3.9.1 recomputes
them from the world point against the group-space corners (``Mesh::barycentric_coordinates``
with the ``si.p`` that ``Instance::compute_surface_interaction`` has moved to world
space), so its vertex attributes agree with these only on an instance whose ``to_world``
is the identity; its face attributes agree on every instance.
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
        # (MeshSet, values, dims, in a group) of each mesh set that has it, once bound
        self.sets, self.instances = None, None

    def bind_meshes(self, meshes, instances=None) -> None:
        """Read the attribute from ``meshes`` (the scene's
        :class:`~gptrace.shapes.mesh.MeshSet`) and from the mesh sets of the groups of
        ``instances`` (an :class:`~gptrace.shapes.instance.InstanceSet`, or None)."""
        groups = [(meshes, False)] + [(g.meshes, True) for g in
                                      (instances.groups if instances is not None else ())
                                      if g.meshes is not None]
        self.sets = [(m, *m.attributes[self.attribute], in_group) for m, in_group in groups
                     if self.attribute in m.attributes]
        self.instances = instances

    def _raw(self, si, active) -> tuple[Array3f, UInt32]:
        """(the attribute's channels, padded with 0, and its size) at ``si``."""
        if self.sets is None:
            raise ValueError(f"{self.where}: mesh_attribute '{self.attribute}' is "
                             "evaluated outside a scene (it reads the scene's meshes)")
        value, size = Array3f(0.0), UInt32(0)
        for m, values, dims, in_group in self.sets:
            # A shape belongs to one mesh set: its size is 0 in the others.
            dim = dr.gather(UInt32, dims, si.shape, active)
            here = Bool(active) & (dim > 0)
            p = si.p if not in_group else self.instances.to_group(si.instance, si.p, here)
            value = dr.select(here, self._at(m, values, si.prim, p, here), value)
            size = dr.select(here, dim, size)
        return value, size

    def _at(self, m, values: Float, prim: UInt32, p: Array3f, active) -> Array3f:
        """The attribute ``values`` of mesh set ``m`` at point ``p`` of its triangle
        ``prim`` (in the set's space)."""
        if not self.vertex:
            return dr.gather(Array3f, values, prim, active)
        idx = dr.gather(Array3u, m.faces, prim, active)
        corners = (idx.x, idx.y, idx.z)
        p0, p1, p2 = [dr.gather(Array3f, m.positions, i, active) for i in corners]
        rel, du, dv = p - p0, p1 - p0, p2 - p0
        b1, b2 = dr.dot(du, rel), dr.dot(dv, rel)
        a11, a12, a22 = dr.dot(du, du), dr.dot(du, dv), dr.dot(dv, dv)
        inv_det = dr.rcp(a11 * a22 - a12 * a12)
        u = dr.fma(a22, b1, -a12 * b2) * inv_det
        v = dr.fma(-a12, b1, a11 * b2) * inv_det
        w = 1.0 - u - v
        v0, v1, v2 = [dr.gather(Array3f, values, i, active) for i in corners]
        return v0 * w + v1 * u + v2 * v

    def eval(self, si, active=True) -> Array3f:
        if self.sets == []:   # no mesh has it
            return Array3f(0.0)
        value, dim = self._raw(si, active)
        value = dr.select(dim == 1, Array3f(value.x), dr.select(dim == 3, value, 0.0))
        return value * self.scale

    def eval_1(self, si, active=True) -> Float:
        if self.sets == []:
            return Float(0.0)
        value, dim = self._raw(si, active)
        return dr.select(dim == 1, value.x, 0.0) * self.scale

    def mean(self) -> np.ndarray:
        raise ValueError(f"{self.where}: mesh_attribute '{self.attribute}' has no mean "
                         "(nor has Mitsuba's): a plugin that needs one (plastic, "
                         "roughplastic) cannot take it")
