"""The plugin base class and the per-lane dispatch over a scene's plugin instances.

A wavefront lane holds one path, so lanes of one kernel meet different materials and
emitters. :class:`PluginTable` runs each plugin's own kernel on the lanes that use it:

- instances are grouped by class and :meth:`Plugin.static_key` (what changes the code);
- a group of one instance runs with that instance itself, its parameters compiled into
  the kernel as literals;
- a larger group runs a *view*: a copy of the first instance in which every parameter
  the class declares (:mod:`gptrace.param`) is replaced by its per-lane value, packed
  from the parameter of every instance of the group; a nested plugin becomes a
  :class:`LanePlugin` that dispatches each call over the instances' own nested plugins.
  Every attribute the class does not declare is the first instance's, so the group
  checks that it is the same in all of them, and fails naming it otherwise.

Kernel methods take the lane mask as their last parameter, named ``active``.

An instance index outside the table selects no group, so it yields the default value
(zero), never another plugin's result.
"""
from __future__ import annotations

import copy
import inspect

import numpy as np

from . import param
from .backend import Array3f, Bool, UInt32, device_array, dr


class Plugin:
    """A scene object built from Mitsuba properties (see :mod:`gptrace.registry`)."""

    kind: str = ""
    name: str = ""
    #: The variants it renders in (:mod:`gptrace.core.variant`): all for the kinds that
    #: carry no colour (shapes, samplers, filters, films, sensors, phase functions);
    #: the colour kinds' base classes narrow it to ``("rgb",)`` and each plugin lists
    #: the variants it has been made and validated for. The loader refuses the others.
    variants: tuple = ("rgb", "spectral", "mono")
    #: The variants Mitsuba 3.9.1 itself refuses the plugin in, with its words; the
    #: loader says so instead of "not available yet".
    mitsuba_refuses: dict = {}
    #: Where the scene declares it (file:line), for messages; set by the loader.
    where = param.host()
    #: The declared parameters (:mod:`gptrace.param`) by attribute name, the base
    #: classes' first: derived from the class attributes.
    PARAMS: dict[str, param.Param] = {}

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if any(isinstance(v, str) for v in cls.__dict__.get("PARAMS", {}).values()):
            raise TypeError(f"{cls.__name__}: declare parameters as gptrace.param class "
                            "attributes, not in PARAMS")
        declared = {}
        for klass in reversed(cls.__mro__):
            for name, value in vars(klass).items():
                if isinstance(value, param.Param):
                    value.name = name   # also where a class declares it by setattr
                    declared[name] = value
                elif name in declared:   # a subclass's plain attribute replaces it
                    del declared[name]
        cls.PARAMS = declared

    def __init__(self, props=None):
        """Read every declared parameter that names a property (a subclass sets the
        derived ones after)."""
        if props is None:
            return
        for name, p in self.PARAMS.items():
            if p.prop is not None:
                setattr(self, name, p.read(props))

    def unset(self) -> list[str]:
        """The declared parameters kernels read that this instance has not set."""
        return [name for name, p in self.PARAMS.items() if p.packed and name not in vars(self)]

    def state(self) -> dict:
        """Everything the instance holds: its declared parameters and its static
        attributes (what a frozen pass walks)."""
        return vars(self)

    def static_key(self) -> tuple:
        """What, beyond the class, selects this instance's code; instances with equal
        keys share one kernel (their declared parameters are packed per lane)."""
        return ()

    def __repr__(self) -> str:
        return f"{type(self).__name__}('{self.name}')"


Plugin.PARAMS = {"where": Plugin.__dict__["where"]}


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


def zeros_like(x):
    """Zeros of the type and width of a kernel result (an array, a struct or a tuple)."""
    if isinstance(x, tuple):
        return tuple(zeros_like(v) for v in x)
    if isinstance(x, (bool, int, float)):
        return type(x)(0)
    return dr.zeros(type(x), dr.width(x))


_MISSING = object()


def agree(a, b, seen: set | None = None) -> bool:
    """Whether a kernel that compiles in the static value ``a`` computes what it would
    with ``b``: equal plain values, arrays (host or device) equal by value, containers
    and other objects (plugins among them) equal in all they hold."""
    if a is b:
        return True
    if type(a) is not type(b):
        return False
    if isinstance(a, (bool, int, float, complex, str, bytes)):
        return a == b or (a != a and b != b)   # NaN agrees with NaN
    if isinstance(a, np.ndarray) or dr.is_array_v(a):
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape:
            return False
        return bool(np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"))
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(agree(x, y, seen) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(agree(a[k], b[k], seen) for k in a)
    seen = set() if seen is None else seen
    if (id(a), id(b)) in seen:   # a cycle: compared where it began
        return True
    seen.add((id(a), id(b)))
    if hasattr(a, "__dict__"):
        return agree(vars(a), vars(b), seen)
    return bool(a == b)


def _describe(p) -> str:
    where = vars(p).get("where")
    return f"{p!r} at {where}" if where else repr(p)


def _show(v) -> str:
    if v is _MISSING:
        return "not set"
    text = repr(v)
    return text if len(text) <= 60 else text[:57] + "..."


def check_static(instances: list) -> None:
    """Fail unless the instances of one group agree in every attribute their class does
    not declare: their kernel compiles in the first instance's."""
    first = instances[0]
    cls, mine = type(first), vars(first)
    for other in instances[1:]:
        theirs = vars(other)
        for name in [*mine, *(n for n in theirs if n not in mine)]:
            a, b = mine.get(name, _MISSING), theirs.get(name, _MISSING)
            if name not in cls.PARAMS and not agree(a, b):
                raise TypeError(
                    f"{cls.__name__}.{name} differs between {_describe(first)} and "
                    f"{_describe(other)} ({_show(a)} and {_show(b)}), which share one kernel "
                    f"that compiles in the first one's value: declare '{name}' "
                    "(gptrace.param) to pack it per lane, or make it part of static_key()")


_signatures: dict[tuple[type, str], inspect.Signature] = {}


def _signature(cls: type, name: str) -> inspect.Signature:
    key = (cls, name)
    if key not in _signatures:
        sig = inspect.signature(getattr(cls, name))
        if "active" not in sig.parameters:
            raise TypeError(f"{cls.__name__}.{name} has no 'active' parameter: a call "
                            "dispatched per lane passes the lane mask as 'active'")
        _signatures[key] = sig
    return _signatures[key]


class LanePlugin:
    """A nested plugin parameter of a group, per lane: each method call runs on every
    lane with the nested plugin of that lane's instance, its ``active`` parameter (by
    position or by name; default all lanes) narrowed to the lanes of each. Plain
    attributes (trace-time flags) must agree across the instances."""

    def __init__(self, table: "PluginTable", index: UInt32):
        self._table, self._index = table, index

    def __getattr__(self, name):
        values = [getattr(p, name) for p in self._table.instances]
        if not callable(values[0]):
            if not all(agree(v, values[0]) for v in values[1:]):
                raise TypeError(f"nested plugins differ in '{name}' ({values}); make it "
                                "part of the outer plugin's static_key()")
            return values[0]

        def method(*args, **kwargs):
            first = self._table.instances[0]
            active = _signature(type(first), name).bind(first, *args, **kwargs)\
                .arguments.get("active", True)

            def call(p, here):
                bound = _signature(type(p), name).bind(p, *args, **kwargs)
                bound.arguments["active"] = here
                return getattr(type(p), name)(*bound.args, **bound.kwargs)

            return self._table.dispatch(self._index, active, call)

        return method


class _Group:
    """The instances of one class and static key: one kernel."""

    def __init__(self, instances: list):
        self.instances = instances
        self.proto = instances[0]
        self.packed, self.host = {}, []
        if len(instances) == 1:
            return
        check_static(instances)
        for name, p in type(self.proto).PARAMS.items():
            if p.packed:
                self.packed[name] = (p, p.pack([getattr(i, name) for i in instances]))
            else:
                self.host.append(name)

    def view(self, slot: UInt32, active: Bool):
        """The instance itself (a group of one), or a copy of the first one whose
        declared parameters are each lane's (``slot``: the lane's instance)."""
        if len(self.instances) == 1:
            return self.proto
        view = copy.copy(self.proto)
        for name in self.host:
            vars(view).pop(name, None)
        for name, (p, packed) in self.packed.items():
            setattr(view, name, p.lane(packed, slot, active))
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
