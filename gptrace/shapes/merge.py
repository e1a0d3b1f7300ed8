"""``merge``: its child meshes that share a BSDF, as one mesh each.

Conventions (Mitsuba's ``src/shapes/merge.cpp`` and ``Mesh::merge``):
- child meshes merge when they have the same BSDF, interior and exterior media,
  emitter and sensor (the same declared objects: shared by reference), and agree in
  having vertex normals, vertex uvs and ``face_normals``; a mesh without a BSDF has a
  default one of its own, so it is never merged;
- a merged mesh is the concatenation of its members' world-space vertices and faces in
  their order (its triangle ``prim`` is the member's offset plus the member's index),
  sampled by area over all of them;
- meshes with mesh attributes and shapes that are not meshes (``sphere``, ``disk``,
  ``cylinder``, ``instance``) are kept as they are, and come first;
- the merge itself has no ``to_world``, ``flip_normals``, BSDF or emitter (Mitsuba
  reports them unreferenced); two meshes of one group that differ in ``flip_normals``
  are refused, as Mitsuba refuses them ("the two meshes are incompatible").

Unlike Mitsuba, which passes them on unused, a nested plugin that is not a shape, and a
nested ``shapegroup`` (place it with an ``instance``), are refused.
"""
from __future__ import annotations

import numpy as np

from gptrace import registry
from gptrace.readers.mesh import MeshData
from gptrace.registry import register

from .mesh import Mesh
from .shape import Shape


def _same(entry) -> int | None:
    """The identity of a (key, dict) entry's declared object (references resolve to the
    one dict), None for no entry."""
    return None if entry is None else id(entry[1])


class MergedMesh(Mesh):
    """The meshes of one merge group, concatenated (already finalized, in world
    space); BSDF, media, emitter, sensor and flip_normals those the members share."""

    def __init__(self, members: list[Mesh]):
        first = members[0]
        Shape.init_container(self, None)
        for name in ("bsdf", "emitter", "sensor", "media", "flip_normals", "face_normals",
                     "where"):
            setattr(self, name, getattr(first, name))
        datas = [m.data for m in members]
        offsets = np.cumsum([0] + [d.vertex_count for d in datas[:-1]])
        has_n, has_uv = datas[0].normals is not None, datas[0].uvs is not None
        self.data = MeshData(
            np.concatenate([d.positions for d in datas]),
            np.concatenate([np.asarray(d.faces, np.int64) + o for d, o in zip(datas, offsets)]),
            np.concatenate([d.normals for d in datas]) if has_n else None,
            np.concatenate([d.uvs for d in datas]) if has_uv else None,
            flip_normals=first.flip_normals)


@register("shape", "merge")
class Merge(Shape):
    """``shapes``: what the merge hands the scene (kept shapes first, then one
    :class:`MergedMesh` per group, or the lone member of a group of one)."""

    is_merge = True

    def __init__(self, props):
        self.init_container(props)
        kept, groups = [], {}
        for key, child in props.children():
            t = child.get("type")
            key = child.get("id", key)  # XML children are keyed by position, not name
            if registry.kind_of(t) != "shape":
                raise props.error(f"a merge holds shapes only (got '{t}' '{key}')")
            if t == "shapegroup":
                raise props.error(f"a merge cannot hold a shapegroup ('{key}'): place it "
                                  "with an instance")
            shape = props.ctx.build(child, "shape", key)
            if not shape.is_mesh or shape.data.attributes:
                kept.append(shape)
                continue
            group = (_same(shape.bsdf) if shape.bsdf is not None else ("own", id(shape)),
                     _same(shape.media.get("interior")), _same(shape.media.get("exterior")),
                     _same(shape.emitter), _same(shape.sensor), shape.data.normals is not None,
                     shape.data.uvs is not None, shape.face_normals)
            members = groups.setdefault(group, [])
            if members and members[0].flip_normals != shape.flip_normals:
                raise props.error(f"meshes '{members[0].key}' and '{key}' share a BSDF but "
                                  f"differ in flip_normals ({members[0].flip_normals} and "
                                  f"{shape.flip_normals}): they cannot be merged")
            shape.key = key
            members.append(shape)
        merged = [m[0] if len(m) == 1 else MergedMesh(m) for m in groups.values()]
        self.shapes = kept + merged

    def bbox(self):
        if not self.shapes:   # an empty merge holds nothing, and bounds nothing
            return np.full(3, np.inf), np.full(3, -np.inf)
        lo, hi = zip(*(s.bbox() for s in self.shapes))
        return np.min(lo, axis=0), np.max(hi, axis=0)

    def surface_area(self) -> float:
        return float(sum(s.surface_area() for s in self.shapes))
