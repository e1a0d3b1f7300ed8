"""``instance``: a ``shapegroup`` placed by a ``to_world``; and the scene's instances on
the device (:class:`InstanceSet`).

Conventions (Mitsuba's ``src/shapes/instance.cpp``): an instance holds exactly one
shapegroup (nested or referenced by id) and nothing else, so it carries no BSDF,
emitter or sensor of its own. A ray is carried into the group's space by the inverse of
``to_world`` and meets the group's shapes there: the triangles with the direction as
it comes out (so the hit distance is the world one), the analytic shapes with it
renormalised and their distances scaled back. The interaction is carried back: the
point and ∂p/∂u, ∂p/∂v by ``to_world``, both normals by its inverse transpose,
renormalised, and the shading frame built again from them. It names the group's shape
that was hit (its BSDF, its media).

Memory: each group's triangles and their BVH, and its analytic shapes, are stored once,
however many instances there are; each instance adds two 3x4 matrices, and the
instances of a group are indexed by a BVH over their world boxes whose leaves traverse
the group's shapes in the instance's space. An instance has no surface area of its own
(:meth:`Shape.surface_area`): it carries no emitter, so no density needs one.
"""
from __future__ import annotations

import numpy as np

from gptrace.accel.box_bvh import BoxBVH
from gptrace.accel.bvh_traversal import traverse
from gptrace.backend import Array3f, Bool, Float, UInt32, device_array, dr
from gptrace.core.ray import Ray
from gptrace.registry import register

from .analytic_set import AnalyticSet
from .mesh import MeshSet
from .shape import Shape
from .shapegroup import shared_group


@register("shape", "instance")
class Instance(Shape):
    """``group``: the shapegroup it places; ``to_world``: the 4x4 placement."""

    is_instance = True

    def __init__(self, props):
        self.init_container(props)   # its one nested plugin is its group
        self.to_world = props.transform("to_world")
        groups = []
        for key, child in props.children():
            if child.get("type") != "shapegroup":
                raise props.error(f"only a shapegroup can be specified in an instance (got "
                                  f"'{child.get('type')}' '{key}')")
            groups.append((key, child))
        if len(groups) != 1:
            raise props.error("a reference to a 'shapegroup' must be specified" if not groups
                              else f"only a single shapegroup can be specified per instance "
                                   f"(got {len(groups)})")
        self.group = shared_group(props.ctx, *groups[0])

    def bbox(self):
        lo, hi = self.group.bbox()
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        world = corners @ self.to_world[:3, :3].T + self.to_world[:3, 3]
        return world.min(0), world.max(0)


def _columns(m: np.ndarray) -> np.ndarray:
    """The four columns of the 3x4 affine part of ``m`` (4x4), as 12 floats."""
    return np.asarray(m[:3, :4].T, np.float64).reshape(12)


def _affine(buf: Float, i: UInt32, v: Array3f, point: bool, active) -> Array3f:
    """``M v`` (+ its translation for a point) with M instance ``i``'s matrix in ``buf``
    (four 3-float columns per instance)."""
    k = i * 4
    out = (dr.gather(Array3f, buf, k, active) * v.x + dr.gather(Array3f, buf, k + 1, active) * v.y
           + dr.gather(Array3f, buf, k + 2, active) * v.z)
    return out + dr.gather(Array3f, buf, k + 3, active) if point else out


def _transposed(buf: Float, i: UInt32, v: Array3f, active) -> Array3f:
    """``Mᵀ v`` for the linear part M of instance ``i``'s matrix in ``buf``."""
    k = i * 4
    return Array3f(*[dr.dot(dr.gather(Array3f, buf, k + c, active), v) for c in range(3)])


class _Group:
    """One shapegroup on the device: its meshes and analytic shapes (group space, one
    copy each) and the instances that place it, in a BVH over their world boxes."""

    def __init__(self, group, member_index: dict, instances: list[Instance], offset: int,
                 shape_count: int):
        meshes = [s for s in group.shapes if s.is_mesh]
        analytic = [s for s in group.shapes if not s.is_mesh]
        self.meshes = self.analytic = None
        if meshes:
            self.meshes = MeshSet(meshes, [member_index[id(s)] for s in meshes], shape_count)
        if analytic:
            self.analytic = AnalyticSet(analytic, [member_index[id(s)] for s in analytic],
                                        shape_count)
        self.offset = offset   # of its first instance in the set's matrices
        self.count = len(instances)
        lo, hi = zip(*(inst.bbox() for inst in instances))
        self.bvh = BoxBVH(np.array(lo), np.array(hi))

    def traverse(self, set_, ray, t_max: Float, active: Bool, any_hit: bool):
        """(found, t, instance (set index), prim, b1, b2, shape, analytic) of the nearest
        hit of one of this group's instances closer than ``t_max`` (the first one, for
        ``any_hit``): ``shape`` the scene index of the group's shape hit, ``analytic``
        (0 or 1) whether it is an analytic one."""
        perm, offset, to_object = self.bvh.perm, self.offset, set_.to_object

        def leaf_test(j, t_best, here):
            inst = dr.gather(UInt32, perm, j, here) + offset
            o = _affine(to_object, inst, ray.o, True, here)
            d = _affine(to_object, inst, ray.d, False, here)
            hit, t = dr.zeros(Bool, dr.width(here)), Float(t_best)
            prim, shape, flag = UInt32(0), UInt32(0), UInt32(0)
            b1, b2 = Float(0.0), Float(0.0)
            if self.meshes is not None:
                # The triangle test takes any direction: t stays the world distance.
                if any_hit:
                    hit = self.meshes.accel.occluded(o, d, t, here)
                else:
                    hit, t_m, prim, b1, b2 = self.meshes.accel.intersect(o, d, t, here)
                    t = dr.select(hit, t_m, t)
                    shape = dr.gather(UInt32, self.meshes.tri_shape, prim, hit)
            if self.analytic is not None:
                # Analytic shapes take unit directions: distances scale by |d|.
                length = dr.norm(d)
                local = Ray(o, d / length, t * length)
                if any_hit:
                    hit |= self.analytic.occluded(local, here & ~hit)
                else:
                    t_a, shape_a, closer = self.analytic.intersect(
                        local, dr.full(Float, dr.inf, dr.width(here)), shape, here)
                    t = dr.select(closer, t_a / length, t)
                    shape = dr.select(closer, shape_a, shape)
                    flag = dr.select(closer, 1, 0)
                    hit |= closer
            return hit, t, (inst, prim, b1, b2, shape, flag)

        zero = (UInt32(0), UInt32(0), Float(0.0), Float(0.0), UInt32(0), UInt32(0))
        found, t, values = traverse(self.bvh.nodes, ray.o, ray.d, t_max, Bool(active),
                                    any_hit, leaf_test, zero)
        return (found, t) + values


class InstanceSet:
    """The instances of a scene, by group; ``member_index`` maps ``id()`` of a group's
    shape to its scene index."""

    def __init__(self, instances: list[Instance], member_index: dict, shape_count: int):
        by_group = {}
        for inst in instances:
            by_group.setdefault(id(inst.group), (inst.group, []))[1].append(inst)
        self.groups, order = [], []
        for group, members in by_group.values():
            self.groups.append(_Group(group, member_index, members, len(order), shape_count))
            order += members
        self.to_world = device_array(Float, np.concatenate([_columns(i.to_world) for i in order]))
        self.to_object = device_array(Float, np.concatenate(
            [_columns(np.linalg.inv(i.to_world)) for i in order]))
        self.n_instances = len(order)

    def __len__(self) -> int:
        return self.n_instances

    def intersect(self, ray, t: Float, active: Bool):
        """(hit, t, instance, prim, b1, b2, shape, analytic): where an instance is hit
        nearer than ``t`` (and ``ray.maxt``), that hit: ``shape`` the scene index of the
        group's shape hit, ``prim`` the triangle in its group's merged mesh, ``analytic``
        whether the shape is analytic."""
        width = dr.width(t)
        hit = dr.zeros(Bool, width)
        out = [dr.zeros(UInt32, width), dr.zeros(UInt32, width), dr.zeros(Float, width),
               dr.zeros(Float, width), dr.zeros(UInt32, width), dr.zeros(UInt32, width)]
        for g in self.groups:
            found, tg, *values = g.traverse(self, ray, dr.minimum(t, ray.maxt), active, False)
            t = dr.select(found, tg, t)
            out = [dr.select(found, v, o) for v, o in zip(values, out)]
            hit |= found
        inst, prim, b1, b2, shape, flag = out
        return hit, t, inst, prim, b1, b2, shape, hit & (flag != 0)

    def occluded(self, ray, active: Bool) -> Bool:
        """Whether some instance is hit within (0, ray.maxt)."""
        blocked = dr.zeros(Bool, dr.width(ray.o))
        for g in self.groups:
            blocked |= g.traverse(self, ray, ray.maxt, Bool(active) & ~blocked, True)[0]
        return blocked

    def to_group(self, inst: UInt32, p: Array3f, active) -> Array3f:
        """World point ``p`` carried into the space of instance ``inst``'s group."""
        return _affine(self.to_object, inst, p, True, active)

    def surface(self, inst: UInt32, shape: UInt32, prim: UInt32, b1: Float, b2: Float,
                ray, t: Float, analytic: Bool, active) -> dict:
        """The interaction of instance ``inst``'s hit, carried into world space: at
        barycentrics (b1, b2) of triangle ``prim``, or at distance ``t`` along ``ray`` on
        analytic shape ``shape`` where ``analytic``."""
        active = Bool(active)
        m, inv = self.to_world, self.to_object
        fields = None

        def keep(here, f):
            return f if fields is None else {k: dr.select(here, f[k], fields[k]) for k in f}

        for g in self.groups:
            here = active & (inst >= g.offset) & (inst < g.offset + g.count)
            if g.meshes is not None:
                at = here & ~analytic
                fields = keep(at, g.meshes.surface(shape, prim, b1, b2, at))
            if g.analytic is not None:
                at = here & analytic
                d = _affine(inv, inst, ray.d, False, at)
                length = dr.norm(d)
                local = Ray(_affine(inv, inst, ray.o, True, at), d / length, ray.maxt)
                fields = keep(at, g.analytic.surface(shape, local, t * length, at))
        # Normals go by the inverse transpose: (M⁻¹)ᵀ n.
        return dict(p=_affine(m, inst, fields["p"], True, active),
                    n=dr.normalize(_transposed(inv, inst, fields["n"], active)),
                    sh_n=dr.normalize(_transposed(inv, inst, fields["sh_n"], active)),
                    uv=fields["uv"],
                    dp_du=_affine(m, inst, fields["dp_du"], False, active),
                    dp_dv=_affine(m, inst, fields["dp_dv"], False, active))
