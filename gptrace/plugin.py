"""The plugin base class and the per-lane dispatch over a scene's plugin instances.

A wavefront lane holds one path, so lanes of one kernel meet different materials and
emitters. :class:`PluginTable` runs each plugin's own kernel on the lanes that use it:

- instances are grouped by class and :meth:`Plugin.static_key` (what changes the code);
- a group of one instance runs with that instance itself, its parameters compiled into
  the kernel as literals;
- a larger group runs a *view*: a copy of the first instance in which every parameter
  the class declares in :attr:`Plugin.PARAMS` is replaced by its per-lane value,
  gathered from a buffer that packs the parameter of every instance of the group; a
  nested plugin (a ``"plugin"`` parameter, such as the BSDFs a blend mixes) becomes a
  :class:`LanePlugin` that dispatches each call over the instances' own nested plugins.

Kernel methods take the lane mask as their last argument, ``active``.

An instance index outside the table selects no group, so it yields the default value
(zero), never another plugin's result.
"""
from __future__ import annotations

import copy

import numpy as np

from .backend import Array2f, Array3f, Bool, Float, UInt32, device_array, dr


class Plugin:
    """A scene object built from Mitsuba properties (see :mod:`gptrace.registry`)."""

    kind: str = ""
    name: str = ""
    #: Per-instance parameters gathered per lane: attribute name -> ``"texture"``,
    #: ``"float"``, ``"vector"`` (3 floats), ``"index"`` (an unsigned integer) or
    #: ``"plugin"`` (a nested plugin, dispatched per lane).
    PARAMS: dict[str, str] = {}

    def static_key(self) -> tuple:
        """What, beyond the class, selects this instance's code; instances with equal
        keys share one kernel (their :attr:`PARAMS` are gathered per lane)."""
        return ()

    def __repr__(self) -> str:
        return f"{type(self).__name__}('{self.name}')"


def f32(x) -> float:
    """``x`` rounded to float32, as Mitsuba stores its scalar parameters and as kernel
    literals are."""
    return float(np.float32(x))


def vector(v) -> Array3f:
    """A 3-vector parameter as a kernel value: a gathered ``Array3f`` as it is, a host
    value as a literal."""
    if isinstance(v, Array3f):
        return v
    return Array3f(*[float(np.float32(x)) for x in np.asarray(v, np.float64).reshape(3)])


def literal_rows(m: np.ndarray) -> list[list[float]]:
    """The first three rows of a 4x4 matrix as float32-rounded Python floats: a transform
    as kernel literals (:func:`apply_rows`)."""
    return [[float(np.float32(x)) for x in np.asarray(m, np.float64)[i]] for i in range(3)]


def apply_rows(rows, v: Array3f, w: float) -> Array3f:
    """``M (v, w)``: a point (``w = 1``) or vector (``w = 0``) through literal rows."""
    return Array3f(*[r[0] * v.x + r[1] * v.y + r[2] * v.z + r[3] * w for r in rows])


class GatheredTexture:
    """A texture parameter of a group, per lane: constants gathered from one buffer,
    varying textures evaluated on the lanes of their own instance."""

    def __init__(self, values: Float, slot: UInt32, varying: list):
        self.values, self.slot, self.varying = values, slot, varying

    def eval(self, si, active=True) -> Array3f:
        active = Bool(active)
        value = dr.gather(Array3f, self.values, self.slot, active)
        for k, texture in self.varying:
            here = active & (self.slot == k)
            value = dr.select(here, texture.eval(si, here), value)
        return value

    def eval_1(self, si, active=True) -> Float:
        active = Bool(active)
        value = dr.gather(Array3f, self.values, self.slot, active)
        value = (value.x + value.y + value.z) * (1.0 / 3.0)
        for k, texture in self.varying:
            here = active & (self.slot == k)
            value = dr.select(here, texture.eval_1(si, here), value)
        return value

    def eval_1_grad(self, si, active=True) -> tuple[Float, Array2f]:
        """(``eval_1``, its uv gradient): 0 where the lane's texture is a constant."""
        active = Bool(active)
        value = dr.gather(Array3f, self.values, self.slot, active)
        value = (value.x + value.y + value.z) * (1.0 / 3.0)
        grad = dr.zeros(Array2f, dr.width(value))
        for k, texture in self.varying:
            here = active & (self.slot == k)
            v, g = texture.eval_1_grad(si, here)
            value, grad = dr.select(here, v, value), dr.select(here, g, grad)
        return value, grad


def zeros_like(x):
    """Zeros of the type and width of a kernel result (an array, a struct or a tuple)."""
    if isinstance(x, tuple):
        return tuple(zeros_like(v) for v in x)
    if isinstance(x, (bool, int, float)):
        return type(x)(0)
    return dr.zeros(type(x), dr.width(x))


class LanePlugin:
    """A nested plugin parameter of a group, per lane: each method call runs on every
    lane with the nested plugin of that lane's instance. Plain attributes (trace-time
    flags) must agree across the instances."""

    def __init__(self, table: "PluginTable", index: UInt32):
        self._table, self._index = table, index

    def __getattr__(self, name):
        values = [getattr(p, name) for p in self._table.instances]
        if not callable(values[0]):
            if any(v != values[0] for v in values[1:]):
                raise TypeError(f"nested plugins differ in '{name}' ({values}); make it "
                                "part of the outer plugin's static_key()")
            return values[0]

        def method(*args, **kwargs):
            if "active" in kwargs:
                active = kwargs.pop("active")
            elif args and isinstance(args[-1], (Bool, bool)):
                args, active = args[:-1], args[-1]
            else:
                active = True
            return self._table.dispatch(
                self._index, active, lambda p, here: getattr(p, name)(*args, here, **kwargs))

        return method


class _Group:
    def __init__(self, instances: list):
        self.instances = instances
        self.proto = instances[0]
        self.buffers = {}
        if len(instances) == 1:
            return
        for attr, what in type(self.proto).PARAMS.items():
            values = [getattr(p, attr) for p in instances]
            if what == "texture":
                rgb = [np.zeros(3) if t.constant is None else t.constant for t in values]
                varying = [(k, t) for k, t in enumerate(values) if t.constant is None]
                self.buffers[attr] = (what, device_array(Float, np.ravel(rgb)), varying)
            elif what == "float":
                self.buffers[attr] = (what, device_array(Float, values), None)
            elif what == "vector":
                self.buffers[attr] = (what, device_array(Float, np.ravel(values)), None)
            elif what == "index":
                self.buffers[attr] = (what, device_array(UInt32, values), None)
            elif what == "plugin":
                self.buffers[attr] = (what, None, PluginTable(values))
            else:
                raise ValueError(f"{type(self.proto).__name__}.PARAMS['{attr}']: "
                                 f"unknown parameter type {what!r}")

    def view(self, slot: UInt32, active: Bool):
        if len(self.instances) == 1:
            return self.proto
        view = copy.copy(self.proto)
        for attr, (what, buf, extra) in self.buffers.items():
            if what == "texture":
                value = GatheredTexture(buf, slot, extra)
            elif what == "plugin":
                value = LanePlugin(extra, slot)  # nested instance k of slot k
            elif what == "float":
                value = dr.gather(Float, buf, slot, active)
            elif what == "vector":
                value = dr.gather(Array3f, buf, slot, active)
            else:
                value = dr.gather(UInt32, buf, slot, active)
            setattr(view, attr, value)
        return view


def select(mask: Bool, a, b):
    """``dr.select`` over tuples of results as well as Dr.Jit arrays and structs."""
    if isinstance(a, tuple):
        return tuple(select(mask, x, y) for x, y in zip(a, b))
    return dr.select(mask, a, b)


class PluginTable:
    """The instances of one plugin kind in a scene, addressed per lane by index."""

    def __init__(self, instances: list):
        self.instances = list(instances)
        keys, members = [], []
        group_of = np.zeros(max(len(self.instances), 1), np.uint32)
        slot_of = np.zeros(max(len(self.instances), 1), np.uint32)
        for i, p in enumerate(self.instances):
            key = (type(p), p.static_key())
            if key not in keys:
                keys.append(key)
                members.append([])
            g = keys.index(key)
            group_of[i], slot_of[i] = g, len(members[g])
            members[g].append(p)
        self.groups = [_Group(m) for m in members]
        self._group_of = device_array(UInt32, group_of)
        self._slot_of = device_array(UInt32, slot_of)

    def __len__(self) -> int:
        return len(self.instances)

    def dispatch(self, index: UInt32, active, call, default=None):
        """``call(plugin, active)`` on the lanes of each group, the plugin being the
        group's instance or its per-lane view; lanes in no group get ``default``
        (zeros of the result's type when None)."""
        active = Bool(active)
        if len(self.groups) == 0:
            return default
        inside = active & (index < len(self.instances))
        if len(self.groups) == 1 and len(self.instances) == 1:
            result = call(self.groups[0].proto, inside)
            return select(inside, result, zeros_like(result) if default is None else default)
        group = dr.gather(UInt32, self._group_of, index, inside)
        slot = dr.gather(UInt32, self._slot_of, index, inside)
        result = default
        for g, grp in enumerate(self.groups):
            here = inside & (group == g) if len(self.groups) > 1 else inside
            value = call(grp.view(slot, here), here)
            if result is None:
                result = zeros_like(value)
            result = select(here, value, result)
        return result

    def any(self, predicate) -> bool:
        """Whether ``predicate(instance)`` holds for some instance (a trace-time test)."""
        return any(predicate(p) for p in self.instances)
