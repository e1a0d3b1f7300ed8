"""Declared plugin state: what each instance holds, where it is read from, and how the
instances that share one kernel pack it per lane.

A plugin class declares each value its kernels read that may differ between instances,
once, as a class attribute::

    class Diffuse(BSDF):
        reflectance = param.texture("reflectance", 0.5, "reflectance")

With a property name the value is read from the plugin's
:class:`~gptrace.properties.Properties` by :class:`~gptrace.plugin.Plugin`'s
``__init__``; without one it is derived, and the subclass's ``__init__`` sets it (the
sphere's rotation columns, a conductor's index). Either way it is an instance attribute,
and the declaration says how a group of instances that share one kernel
(:mod:`gptrace.plugin`) packs it per lane:

- :func:`texture`: constant textures in one buffer, the others run on their own lanes;
- :func:`float`, :func:`vector` (3 floats), :func:`index` (an unsigned integer): one
  buffer, gathered per lane;
- :func:`plugin`: a nested plugin, each call dispatched over the lanes' own instances;
- :func:`table`: a :class:`Table` of device arrays, the instances' tables end to end,
  each lane reading its own rows;
- :func:`host`: state that only load-time code reads; instances may differ in it and a
  group's kernel does not see it.

Every other instance attribute is *static*: compiled into the kernel as the first
instance's value, so it must agree across the group (or be part of ``static_key()``),
which the group checks. Device arrays live on the instances (tables, or static state),
never in a module, so that walking a scene finds all that a kernel reads
(:mod:`gptrace.render.frozen_pass`).
"""
from __future__ import annotations

import numpy as np

from .backend import (Array1f, Array2f, Array3f, Array4f, Bool, Float, Int32, UInt32,
                      device_array, dr)
from .core import spectral_value, variant
from .core.wavelengths import sample_record


class Param:
    """A declared instance attribute: the property it is read from (``prop``; None for
    a derived value) and how a group packs it (:meth:`pack`, :meth:`lane`)."""

    #: Whether a group packs it per lane (False: host state, left out of kernels).
    packed = True

    def __init__(self, prop: str | None = None, default=None):
        self.prop, self.default = prop, default
        self.name = ""

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, obj, owner=None):
        if obj is None:
            return self
        # Only reached while the instance has no value: once set, it shadows this.
        raise AttributeError(f"{type(obj).__name__}.{self.name} is declared but not set "
                             "(a derived parameter is set by __init__; a group's kernel "
                             "does not see host state)")

    def __repr__(self) -> str:
        kind = self.declared_as()
        return f"param.{kind}({self.prop!r})" if self.prop else f"param.{kind}()"

    def declared_as(self) -> str:
        """The function of this module that declares it."""
        return type(self).__name__.lstrip("_").lower()

    def read(self, props):
        """The value of an instance built from ``props``."""
        raise NotImplementedError

    def pack(self, values: list):
        """The instances' values (in slot order) as one device object."""
        raise NotImplementedError

    def lane(self, packed, slot: UInt32, active: Bool):
        """The value each lane sees: its instance's (``slot``) from ``packed``."""
        raise NotImplementedError


class GatheredTexture:
    """A texture parameter of a group, per lane: constants gathered from one buffer,
    varying textures evaluated on the lanes of their own instance."""

    def __init__(self, values: Float, slot: UInt32, varying: list, spectral=None,
                 mono=None, tables=()):
        self.values, self.slot, self.varying = values, slot, varying
        #: Varying textures of one class evaluated together (a texture class's
        #: ``table``: the spectral variant's sampled spectra).
        self.tables = tables
        #: The spectral variant's (records, illuminant flags, D65, single values), else
        #: None.
        self.spectral = spectral
        #: The mono variant's values (a Float per slot), else None.
        self.mono = mono

    def _constant_1(self, active) -> Float:
        """The lanes' constants as one value (:meth:`ConstantTexture.eval_1`): the mono
        variant's, the spectral variant's spectrum means, else the RGB average."""
        if self.mono is not None:
            return dr.gather(Float, self.mono, self.slot, active)
        if self.spectral is not None:
            return dr.gather(Float, self.spectral[3], self.slot, active)
        value = dr.gather(Array3f, self.values, self.slot, active)
        return (value.x + value.y + value.z) * (1.0 / 3.0)

    def eval(self, si, active=True):
        active = Bool(active)
        if self.mono is not None:
            value = Array1f(dr.gather(Float, self.mono, self.slot, active))
        elif self.spectral is not None:
            records, illuminant, d65, _ = self.spectral
            value = spectral_value.eval_record(
                dr.gather(Array4f, records, self.slot, active),
                dr.gather(Float, illuminant, self.slot, active), d65, si.wavelengths, active)
        else:
            value = dr.gather(Array3f, self.values, self.slot, active)
        for table in self.tables:
            here = table.holds(self.slot, active)
            value = dr.select(here, table.eval(self.slot, si.wavelengths, here), value)
        for k, texture in self.varying:
            here = active & (self.slot == k)
            value = dr.select(here, texture.eval(si, here), value)
        return value

    def sample_spectrum(self, si, u, active=True):
        """``(wavelengths, value / density)`` drawn with the four numbers ``u`` from each
        lane's own spectrum (:meth:`Texture.sample_spectrum`): its constant's record, its
        sampled spectrum or its texture (the spectral variant)."""
        active = Bool(active)
        records, illuminant, d65, _ = self.spectral
        lam, weight = sample_record(dr.gather(Array4f, records, self.slot, active),
                                    dr.gather(Float, illuminant, self.slot, active), d65, u,
                                    active)
        for table in self.tables:
            here = table.holds(self.slot, active)
            lam_k, weight_k = table.sample_spectrum(self.slot, u, here)
            lam, weight = dr.select(here, lam_k, lam), dr.select(here, weight_k, weight)
        for k, texture in self.varying:
            here = active & (self.slot == k)
            lam_k, weight_k = texture.sample_spectrum(si, u, here)
            lam, weight = dr.select(here, lam_k, lam), dr.select(here, weight_k, weight)
        return lam, weight

    def eval_1(self, si, active=True) -> Float:
        active = Bool(active)
        value = self._constant_1(active)
        for table in self.tables:
            here = table.holds(self.slot, active)
            v = table.eval(self.slot, si.wavelengths, here)
            value = dr.select(here, (v[0] + v[1] + v[2] + v[3]) * 0.25, value)
        for k, texture in self.varying:
            here = active & (self.slot == k)
            value = dr.select(here, texture.eval_1(si, here), value)
        return value

    def eval_1_grad(self, si, active=True):
        """(``eval_1``, its uv gradient): 0 where the lane's texture is a constant."""
        active = Bool(active)
        value = self.eval_1(si, active) if self.tables else self._constant_1(active)
        grad = dr.zeros(Array2f, dr.width(value))
        for k, texture in self.varying:
            here = active & (self.slot == k)
            v, g = texture.eval_1_grad(si, here)
            value, grad = dr.select(here, v, value), dr.select(here, g, grad)
        return value, grad


class _Texture(Param):
    def __init__(self, prop=None, default=None, kind: str = "reflectance"):
        super().__init__(prop, default)
        self.kind = kind

    def read(self, props):
        return props.texture(self.prop, self.default, self.kind)

    def pack(self, values):
        rgb = [np.zeros(3) if t.constant is None else t.constant for t in values]
        varying = [(k, t) for k, t in enumerate(values) if t.constant is None]
        spectral = None
        if variant.is_spectral():
            # A constant's 5-number record; a varying texture's lanes never read theirs.
            records = np.array([t.spectral if t.constant is not None
                                and getattr(t, "spectral", None) is not None
                                else np.zeros(5) for t in values])
            d65 = next((t.d65 for t in values if getattr(t, "d65", None) is not None), None)
            spectral = (device_array(Float, records[:, :4]), device_array(Float, records[:, 4]),
                        d65, device_array(Float, spectral_value.record_mean(records)))
        mono = None
        if variant.is_mono():
            mono = device_array(Float, [variant.mono_value(c) for c in rgb])
        # Varying textures whose class evaluates its instances together.
        by_class = {}
        for k, t in varying:
            if getattr(type(t), "table", None) is not None:
                by_class.setdefault(type(t), {})[k] = t
        tables = tuple(cls.table(by_slot, len(values)) for cls, by_slot in by_class.items())
        tabled = {k for by_slot in by_class.values() for k in by_slot}
        varying = [(k, t) for k, t in varying if k not in tabled]
        return device_array(Float, np.ravel(rgb)), varying, spectral, mono, tables

    def lane(self, packed, slot, active):
        return GatheredTexture(packed[0], slot, packed[1], packed[2], packed[3], packed[4])


class _Gathered(Param):
    """A value gathered per lane from one buffer (``layout``) as ``lane_type``; read with
    the :class:`~gptrace.properties.Properties` method ``reader``."""

    def __init__(self, prop, default, reader: str, layout, lane_type):
        super().__init__(prop, default)
        self.reader, self.layout, self.lane_type = reader, layout, lane_type

    def declared_as(self) -> str:
        return {"int": "index"}.get(self.reader, self.reader)

    def read(self, props):
        return getattr(props, self.reader)(self.prop, self.default)

    def pack(self, values):
        return device_array(self.layout, np.ravel(values))

    def lane(self, packed, slot, active):
        return dr.gather(self.lane_type, packed, slot, active)


class _Plugin(Param):
    def pack(self, values):
        from .plugin import PluginTable
        return PluginTable(values)

    def lane(self, packed, slot, active):
        from .plugin import LanePlugin
        return LanePlugin(packed, slot)  # nested instance k of slot k


class Table:
    """Device arrays of one plugin instance, read per row: named columns of one length,
    copied from host values when the instance is built. A group packs the tables of its
    instances end to end (:class:`PackedTable`); a lone instance reads its own."""

    def __init__(self, **columns):
        """``name=(Dr.Jit type, host values)`` for each column."""
        arrays = {name: _device(t, values) for name, (t, values) in columns.items()}
        lengths = {dr.width(a) for a in arrays.values()}
        if len(lengths) != 1:
            raise ValueError(f"the columns of a table must have one length (got {lengths})")
        self.columns, self.rows = arrays, lengths.pop()

    def gather(self, column: str, row, active=True, count: int | None = None):
        """Column ``column`` at ``row`` (per lane); with ``count``, the list of its
        values at the ``count`` rows from ``row`` on (an interpolation's)."""
        return _gather(self.columns[column], row, active, count)


class PackedTable:
    """The tables of a group's instances end to end: each lane reads its own
    instance's rows, from ``offset`` on."""

    def __init__(self, columns: dict, offset: UInt32):
        self.columns, self.offset = columns, offset

    def gather(self, column: str, row, active=True, count: int | None = None):
        return _gather(self.columns[column], row + self.offset, active, count)


def _gather(array, row, active, count):
    if count is None:
        return dr.gather(type(array), array, row, active)
    return [dr.gather(type(array), array, row + k if k else row, active) for k in range(count)]


def _device(dtype, values):
    """A device copy of ``values``: aligned (:func:`~gptrace.backend.device_array`)
    where the backend makes one of that type."""
    if dtype in (Float, UInt32, Int32):
        return device_array(dtype, values)
    return dtype(np.ascontiguousarray(np.ravel(values)))


class _Table(Param):
    def pack(self, values):
        names = list(values[0].columns)
        types = [type(values[0].columns[n]) for n in names]
        for t in values[1:]:
            if list(t.columns) != names or [type(t.columns[n]) for n in names] != types:
                raise TypeError(f"table '{self.name}': the instances' tables have other "
                                f"columns ({list(t.columns)} and {names})")
        offsets = np.cumsum([0] + [t.rows for t in values[:-1]])
        columns = {n: _device(k, np.concatenate([np.asarray(t.columns[n]) for t in values]))
                   for n, k in zip(names, types)}
        return columns, device_array(UInt32, offsets)

    def lane(self, packed, slot, active):
        columns, offsets = packed
        return PackedTable(columns, dr.gather(UInt32, offsets, slot, active))


class _Host(Param):
    packed = False


def texture(prop: str | None = None, default=None, kind: str = "reflectance") -> Param:
    """A texture (``props.texture(prop, default, kind)``)."""
    return _Texture(prop, default, kind)


def float(prop: str | None = None, default=None) -> Param:  # noqa: A001 (as props.float)
    """A float (``props.float(prop, default)``)."""
    return _Gathered(prop, default, "float", Float, Float)


def vector(prop: str | None = None, default=None) -> Param:
    """A 3-vector (``props.vector(prop, default)``)."""
    return _Gathered(prop, default, "vector", Float, Array3f)


def index(prop: str | None = None, default=None) -> Param:
    """An unsigned integer (``props.int(prop, default)``)."""
    return _Gathered(prop, default, "int", UInt32, UInt32)


def plugin() -> Param:
    """A nested plugin, built by its parent's ``__init__``."""
    return _Plugin()


def table() -> Param:
    """A :class:`Table`, built by ``__init__``."""
    return _Table()


def host() -> Param:
    """Load-time state (a shape's nested entries, a placement only ``bbox`` reads): no
    kernel reads it, so instances of one group may differ in it."""
    return _Host()


__all__ = ["Param", "Table", "PackedTable", "GatheredTexture", "texture", "float",
           "vector", "index", "plugin", "table", "host"]
