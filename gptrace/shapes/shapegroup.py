"""``shapegroup``: shapes kept for instancing (``instance``), not rendered themselves.

Conventions (Mitsuba's ``src/render/shapegroup.cpp``): the group's shapes stay in the
group's own space, with their own ``to_world``; each ``instance`` that references the
group places all of them by its ``to_world``. A shape keeps its BSDF (and media) in
every instance: an interaction on an instance names the group's shape, not the
instance. A group may not hold an ``instance`` or another ``shapegroup`` ("nested
instancing is not permitted"), nor a shape that carries an emitter or a sensor.

A group holds meshes and analytic shapes (spheres, disks, cylinders); a ``merge`` in it
hands on its shapes, as Mitsuba's expands into them. It is built once per scene dict,
however many instances reference it (:func:`shared_group`), and the scene keeps one
copy of its triangles and one BVH over them, and one set of its analytic shapes
(:mod:`gptrace.shapes.instance`).
"""
from __future__ import annotations

import numpy as np

from gptrace import registry
from gptrace.registry import register

from .shape import Shape


@register("shape", "shapegroup")
class ShapeGroupPlugin(Shape):
    """The shapes of a group (``shapes``), each marked ``instanced``."""

    is_group = True

    def __init__(self, props):
        # The nested plugins are the group's shapes; a group has no BSDF, emitter,
        # medium or flip_normals of its own.
        self.init_container(props)
        self.shapes = []
        for key, child in props.children():
            t = child.get("type")
            key = child.get("id", key)  # XML children are keyed by position, not name
            if t == "instance" or t == "shapegroup":
                raise props.error(f"nested instancing is not permitted (shape '{key}' is "
                                  f"of type '{t}')")
            if registry.kind_of(t) != "shape":
                raise props.error(f"a shapegroup holds shapes only (got '{t}' '{key}')")
            shape = props.ctx.build(child, "shape", key)
            # A merge hands on its (merged) shapes, as Mitsuba's expands into them.
            for member in shape.shapes if getattr(shape, "is_merge", False) else [shape]:
                self._add(props, key, member)
        if not self.shapes:
            raise props.error("a shapegroup needs at least one shape")
        # Computed once: every instance of the group asks for it.
        lo, hi = zip(*(s.bbox() for s in self.shapes))
        self._box = np.min(lo, axis=0), np.max(hi, axis=0)

    def _add(self, props, key: str, shape) -> None:
        """Shape ``shape`` (declared as ``key``) into the group, if Mitsuba allows it."""
        if getattr(shape, "is_instance", False):
            raise props.error(f"nested instancing is not permitted (shape '{key}' holds an "
                              "instance)")
        if shape.emitter is not None:
            raise props.error(f"instancing of emitters is not supported (shape '{key}' "
                              "carries one)")
        if shape.sensor is not None:
            raise props.error(f"instancing of sensors is not supported (shape '{key}' "
                              "carries one)")
        shape.instanced = True
        self.shapes.append(shape)

    def bbox(self):
        """The box of the group's shapes, in the group's space."""
        return self._box

    def surface_area(self) -> float:
        return float(sum(s.surface_area() for s in self.shapes))


def shared_group(ctx, key: str, d: dict) -> ShapeGroupPlugin:
    """The group that the scene dict ``d`` describes, built the first time and the same
    object for every later reference (instances share it, as in Mitsuba)."""
    group = ctx.built.get(id(d))
    if group is None:
        group = ctx.build(d, "shape", key)
        ctx.built[id(d)] = group
    return group
