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

In the spectral variant, as Mitsuba 3.9.1's (``Mesh::interpolate_attribute``), a
three-channel attribute holds the sRGB model's coefficients: those of its colour for
the colours a PLY file gives (``*_color``, each clamped to [0, 1] and fitted when the
texture is bound, as Mitsuba's PLY loader fits them), its values as they are otherwise
(Mitsuba assumes they are coefficients). A face's value is its model spectrum; a vertex
attribute is the corners' model spectra interpolated, not their coefficients. A
one-channel attribute is a uniform spectrum. In the mono variant a three-channel
attribute is the luminance of its interpolated value. ``eval_1`` is the same in every
variant.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array1f, Array3f, Array3u, Array4f, Bool, Float, UInt32, \
    device_array, dr
from gptrace.core import spectral_value, variant
from gptrace.core.color import luminance
from gptrace.core.srgb_model import srgb_model_eval
from gptrace.registry import register

from .texture import Texture


@register("texture", "mesh_attribute")
class MeshAttribute(Texture):
    variants = ("rgb", "spectral", "mono")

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
        self.sets = [(m, self._stored(*m.attributes[self.attribute]),
                      m.attributes[self.attribute][1], in_group)
                     for m, in_group in groups if self.attribute in m.attributes]
        self.instances = instances

    def _stored(self, values: Float, dims: UInt32) -> Float:
        """The merged ``values`` (3 floats a row) a lookup reads: in the spectral variant,
        a PLY colour's rows as the sRGB model's coefficients, where every mesh that has
        it has three channels (``dims``)."""
        sizes = set(np.asarray(dims).tolist()) - {0}
        if not (variant.is_spectral() and self.attribute.endswith("_color") and sizes == {3}):
            return values
        rows = np.asarray(values, np.float32).reshape(-1, 3)
        return device_array(Float, spectral_value.texel_coefficients(rows).ravel())

    def _raw(self, si, active, spectral: bool = False) -> tuple:
        """(the attribute's channels, padded with 0, and its size) at ``si``; with
        ``spectral``, its value at ``si.wavelengths`` for the lanes of size 3 (the
        stored channels as the sRGB model's coefficients) and the first channel."""
        if self.sets is None:
            raise ValueError(f"{self.where}: mesh_attribute '{self.attribute}' is "
                             "evaluated outside a scene (it reads the scene's meshes)")
        value = (Array4f(0.0), Float(0.0)) if spectral else Array3f(0.0)
        size = UInt32(0)
        for m, values, dims, in_group in self.sets:
            # A shape belongs to one mesh set: its size is 0 in the others.
            dim = dr.gather(UInt32, dims, si.shape, active)
            here = Bool(active) & (dim > 0)
            p = si.p if not in_group else self.instances.to_group(si.instance, si.p, here)
            corners, weights = self._at(m, values, si.prim, p, here)
            if spectral:
                spectrum = sum(srgb_model_eval(c, si.wavelengths) * w
                               for c, w in zip(corners, weights))
                first = sum(c.x * w for c, w in zip(corners, weights))
                value = (dr.select(here, spectrum, value[0]), dr.select(here, first, value[1]))
            else:
                mixed = sum(c * w for c, w in zip(corners, weights))
                value = dr.select(here, mixed, value)
            size = dr.select(here, dim, size)
        return value, size

    def _at(self, m, values: Float, prim: UInt32, p: Array3f, active) -> tuple:
        """(the attribute ``values`` of mesh set ``m`` at the corners of its triangle
        ``prim``, their weights at point ``p`` (in the set's space)): the face's value and
        1 for a face attribute."""
        if not self.vertex:
            return (dr.gather(Array3f, values, prim, active),), (1.0,)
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
        return [dr.gather(Array3f, values, i, active) for i in corners], (w, u, v)

    def eval(self, si, active=True):
        if variant.is_spectral():
            if self.sets == []:
                return Array4f(0.0)
            (spectrum, first), dim = self._raw(si, active, spectral=True)
            value = dr.select(dim == 1, Array4f(first), dr.select(dim == 3, spectrum, 0.0))
            return value * self.scale
        if self.sets == []:   # no mesh has it
            return Array1f(0.0) if variant.is_mono() else Array3f(0.0)
        value, dim = self._raw(si, active)
        if variant.is_mono():
            return Array1f(dr.select(dim == 1, value.x, dr.select(dim == 3, luminance(value),
                                                                  0.0)) * self.scale)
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
