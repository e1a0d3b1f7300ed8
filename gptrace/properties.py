"""Typed, read-tracked access to one plugin's parameters (Mitsuba's ``Properties``).

Scene files become dicts in ``mitsuba.load_dict``'s format (``gptrace.readers.xml``);
each plugin reads its entries through a :class:`Properties`. Every read is recorded, and
:meth:`Properties.finish` turns an entry nobody read into an error, so nothing in a scene
is silently ignored. Every error names the file (and line, for XML), the plugin and the
value.
"""
from __future__ import annotations

import numpy as np

from . import registry
from .core import spectral_value as sv
from .core import variant
from .core.transform import Transform
from .errors import SceneError, VariantError
from .core.spectrum import (NOT_IN_RGB, constant_spectrum_to_rgb, d65_to_rgb, read_spd,
                            spectrum_to_rgb, srgb_to_rgb, uniform_to_rgb, unsupported_spectrum)

#: Dict types that are values, not plugins.
#: Value plugins: reduced to one colour on loading, as Mitsuba's RGB variants do
#: (``blackbody``, ``regular`` and ``irregular`` only to be refused: Mitsuba's RGB
#: variants load them and cannot evaluate them).
VALUE_TYPES = {"rgb", "spectrum", "ref", "d65", "uniform", "srgb"} | set(NOT_IN_RGB)


def where(d: dict, default: str) -> str:
    return d.get("__where__", default) if isinstance(d, dict) else default


class SceneContext:
    """What every plugin of one scene shares: its source, its objects by id, and the
    ids referenced so far."""

    def __init__(self, root: dict, source: str):
        self.root = root
        self.source = source
        self.by_id = {}
        self.referenced = set()
        self.built = {}  # id(dict) -> plugin, for the kinds that references share
        self.building = set()  # id(dict) of the plugins being built: a cycle's guard
        for k, v in root.items():
            if isinstance(v, dict) and "type" in v:
                self.by_id[v.get("id", k)] = v
                self.by_id.setdefault(k, v)

    def resolve(self, v: dict) -> dict:
        if v.get("type") == "ref":
            ref = v.get("id")
            if ref not in self.by_id:
                raise SceneError(f"{where(v, self.source)}: reference to unknown id {ref!r}")
            self.referenced.add(ref)
            return self.by_id[ref]
        return v

    def color(self, v, kind: str) -> np.ndarray:
        """Linear RGB (3,) of a float, a 3-list, an ``rgb``, a ``spectrum`` or a ``d65``
        value (``kind``: 'reflectance' or 'emission', as in :mod:`gptrace.core.spectrum`)."""
        if isinstance(v, dict):
            t = v.get("type")
            if t == "rgb":
                if "value" not in v:
                    raise ValueError("an rgb needs a 'value'")
                return np.broadcast_to(np.asarray(v["value"], np.float64).reshape(-1),
                                       (3,)).copy()
            if t == "spectrum":
                if "filename" in v:
                    return spectrum_to_rgb(*read_spd(v["filename"]), kind)
                value = v.get("value")
                if np.ndim(value) == 0:
                    return constant_spectrum_to_rgb(float(value), kind)
                pairs = np.asarray(value, np.float64).reshape(-1, 2)
                return spectrum_to_rgb(pairs[:, 0], pairs[:, 1], kind)
            if t in NOT_IN_RGB:
                raise unsupported_spectrum(t)
            params = {"d65": ("scale", "color"), "uniform": ("value",),
                      "srgb": ("color", "unbounded")}.get(t)
            if params is None:
                raise SceneError(f"{where(v, self.source)}: spectrum type {t!r} is not "
                                 "supported (gptrace supports rgb, spectrum, d65, uniform, "
                                 "srgb and floats)")
            unknown = sorted(k for k in v if k not in ("type", "id") + params
                             and not k.startswith("__"))
            if unknown:
                raise ValueError(f"{t}: unsupported parameter(s) {unknown}")
            if t == "uniform":
                if "value" not in v:
                    raise ValueError("a uniform spectrum needs a 'value'")
                return uniform_to_rgb(v["value"])
            color = v.get("color")
            if t == "srgb":
                if color is None:
                    raise ValueError("an srgb spectrum needs a 'color'")
                return srgb_to_rgb(self.color(color, "reflectance"),
                                   bool(v.get("unbounded", False)))
            return d65_to_rgb(float(v.get("scale", 1.0)),
                              None if color is None else self.color(color, "reflectance"))
        a = np.asarray(v, dtype=np.float64).reshape(-1)
        if a.size == 1:
            return np.repeat(a, 3)
        if a.size == 3:
            return a
        raise ValueError(f"expected a float, an rgb or a spectrum (got {v!r})")

    def spectral(self, v, kind: str):
        """What the value ``v`` is in the spectral variant (``kind`` as in :meth:`color`):
        a record (5,) of :mod:`gptrace.core.spectral_value`, or the (wavelengths, values)
        of a sampled spectrum, by Mitsuba's rules listed there."""
        emitter, unbounded = kind == "emission", kind != "reflectance"
        if isinstance(v, dict):
            t = v.get("type")
            if t == "rgb":
                rgb = self.color(v, kind)
                return sv.d65_record(1.0, rgb) if emitter else sv.srgb_record(rgb, unbounded)
            if t == "spectrum":
                pairs = sv.sampled(v)
                return sv.uniform_record(float(v["value"])) if pairs is None else pairs
            if t == "uniform":
                return sv.uniform_record(v["value"])
            if t == "srgb":
                return sv.srgb_record(self.color(v["color"], "reflectance"),
                                      bool(v.get("unbounded", False)))
            if t == "d65":
                color = v.get("color")
                return sv.d65_record(float(v.get("scale", 1.0)),
                                     None if color is None else self.color(color, "reflectance"))
            raise SceneError(f"{where(v, self.source)}: spectrum type {t!r} is not supported "
                             "in the spectral variant")
        a = np.asarray(v, dtype=np.float64).reshape(-1)
        if a.size == 1:
            return sv.d65_record(1.0, np.repeat(a, 3)) if emitter else sv.uniform_record(a[0])
        return sv.d65_record(1.0, a) if emitter else sv.srgb_record(a, unbounded)

    #: Kinds whose instances every reference shares, as Mitsuba shares objects by id.
    SHARED_KINDS = ("bsdf", "texture")

    def build(self, d: dict, kind: str, key: str):
        """The plugin of kind ``kind`` that dict ``d`` describes, built by its registered
        class from :class:`Properties`; unread parameters are an error. BSDFs and
        textures are built once per dict, and shared by everything that references it."""
        if kind in self.SHARED_KINDS and id(d) in self.built:
            return self.built[id(d)]
        props = Properties(d, kind, self, key)
        cls = registry.plugin_class(kind, props.type)
        if cls is None:
            hint = (" (a Mitsuba plugin gptrace does not implement yet)"
                    if registry.is_mitsuba_only(kind, props.type) else "")
            raise SceneError(f"{props.where}: unsupported {kind} plugin '{props.type}'{hint}; "
                             f"gptrace supports: {', '.join(registry.names(kind))}")
        if variant.variant() not in cls.variants:
            why = cls.mitsuba_refuses.get(variant.variant())
            if why:
                raise props.error(f"{kind} '{props.type}' does not render in the "
                                  f"{variant.variant()} variant, as in Mitsuba 3.9.1 "
                                  f"({why})", VariantError)
            raise props.error(f"{kind} '{props.type}' is not available in gptrace's "
                              f"{variant.variant()} variant yet (it renders in "
                              f"{', '.join(cls.variants)})", VariantError)
        if id(d) in self.building:
            raise props.error("circular reference: the plugin contains itself")
        self.building.add(id(d))
        try:
            obj = cls(props)
        except SceneError:
            raise
        except ValueError as e:
            raise props.error(str(e)) from None
        finally:
            self.building.discard(id(d))
        unset = obj.unset()
        if unset:  # a plugin's own mistake, not the scene's
            raise TypeError(f"{cls.__name__}: declared parameter(s) {', '.join(unset)} "
                            "not set by __init__")
        props.finish()
        obj.where = props.where
        if kind in self.SHARED_KINDS:
            self.built[id(d)] = obj
        return obj


class Properties:
    """The parameters of one plugin dict ``d`` of kind ``kind``."""

    def __init__(self, d: dict, kind: str, ctx: SceneContext, key: str):
        self.d = d
        self.kind = kind
        self.type = d.get("type")
        self.ctx = ctx
        self.key = key
        self.where = where(d, f"{ctx.source}: '{key}'")
        self.read = {"type", "id"}

    def error(self, msg: str, cls=SceneError) -> SceneError:
        return cls(f"{self.where}: {self.kind} '{self.type}': {msg}")

    def has(self, name: str) -> bool:
        return name in self.d

    def raw(self, name: str, default=None):
        self.read.add(name)
        return self.d.get(name, default)

    def float(self, name: str, default=None) -> float:
        v = self.raw(name, default)
        if v is None:
            raise self.error(f"missing required parameter '{name}'")
        try:
            f = float(v)
        except (TypeError, ValueError):
            raise self.error(f"parameter '{name}' must be a number (got {v!r})") from None
        if not np.isfinite(f):
            raise self.error(f"parameter '{name}' must be finite (got {v!r})")
        return f

    def int(self, name: str, default=None) -> int:
        v = self.raw(name, default)
        try:
            ok = not isinstance(v, bool) and v is not None and float(v) == int(float(v))
        except (TypeError, ValueError, OverflowError):
            ok = False
        if not ok:
            raise self.error(f"parameter '{name}' must be an integer (got {v!r})")
        return int(float(v))

    def bool(self, name: str, default=False) -> bool:
        v = self.raw(name, default)
        if isinstance(v, (bool, np.bool_)):
            return bool(v)
        if isinstance(v, str) and v.lower() in ("true", "false"):
            return v.lower() == "true"
        raise self.error(f"parameter '{name}' must be a boolean (got {v!r})")

    def string(self, name: str, default=None) -> str:
        v = self.raw(name, default)
        if not isinstance(v, str):
            raise self.error(f"parameter '{name}' must be a string (got {v!r})")
        return v

    def vector(self, name: str, default=None) -> np.ndarray:
        v = self.raw(name, default)
        try:
            a = np.asarray(v, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            a = np.zeros(0)
        if a.size == 1:
            a = np.repeat(a, 3)
        if a.size != 3 or not np.all(np.isfinite(a)):
            raise self.error(f"parameter '{name}' must be a 3-vector (got {v!r})")
        return a

    def transform(self, name: str) -> np.ndarray:
        v = self.raw(name)
        if v is None:
            return np.eye(4)
        try:
            return Transform.coerce(v).matrix
        except Exception as e:
            raise self.error(f"parameter '{name}' is not a transform ({e})") from None

    def color(self, name: str, default, kind: str) -> np.ndarray:
        """An RGB from a float, an rgb, a spectrum or a 3-list (``kind``: 'reflectance'
        or 'emission', as in gptrace.core.spectrum)."""
        v = self.raw(name, default)
        if isinstance(v, dict):
            v = self.ctx.resolve(v)
        rgb = self._converted(name, self.ctx.color, v, kind)
        if not np.all(np.isfinite(rgb)):
            raise self.error(f"parameter '{name}' is not finite (got {v!r})")
        # Mitsuba bounds an rgb reflectance; a plain number or a constant spectrum becomes
        # a uniform value it never checks (sampled spectra are clipped when reduced).
        is_rgb = (isinstance(v, dict) and v.get("type") == "rgb") or np.size(v) == 3
        if kind == "reflectance" and is_rgb and (np.any(rgb < 0) or np.any(rgb > 1)):
            raise self.error(f"parameter '{name}' is a reflectance and must lie in [0, 1] "
                             f"(got {np.round(rgb, 6).tolist()})")
        if kind == "emission" and np.any(rgb < 0):
            raise self.error(f"parameter '{name}' must be non-negative "
                             f"(got {np.round(rgb, 6).tolist()})")
        return rgb

    def _converted(self, name: str, convert, v, kind: str):
        """``convert(v, kind)``, an error in the value named after the parameter."""
        try:
            return convert(v, kind)
        except SceneError:
            raise
        except (TypeError, ValueError, OSError) as e:
            raise self.error(f"parameter '{name}': {e}") from None

    def texture(self, name: str, default, kind: str = "reflectance"):
        """The texture plugin given for ``name``, or a constant texture of the value
        (a float, an rgb, a spectrum; ``kind`` as in :meth:`color`)."""
        from gptrace.textures.texture import ConstantTexture
        v = self.d.get(name, default)
        if isinstance(v, dict):
            v = self.ctx.resolve(v)
            if v.get("type") not in VALUE_TYPES:
                self.read.add(name)
                return self.ctx.build(v, "texture", name)
            if variant.is_spectral() and v.get("type") in NOT_IN_RGB:
                from gptrace.textures.spectrum_plugins import spectrum_plugin
                self.read.add(name)
                return self._converted(name, spectrum_plugin, v, kind)
        texture = ConstantTexture(self.color(name, default, kind))
        if variant.is_spectral():
            value = self._converted(name, self.ctx.spectral, v, kind)
            if isinstance(value, tuple):
                from gptrace.textures.sampled_spectrum import SampledSpectrum
                return SampledSpectrum(*value, rgb=texture.constant)
            texture.set_spectral(value)
        return texture

    def children(self):
        """(key, dict) of the nested plugin dicts, references resolved."""
        out = []
        for k, v in self.d.items():
            if k.startswith("__") or not isinstance(v, dict) or "type" not in v:
                continue
            self.read.add(k)
            out.append((k, self.ctx.resolve(v)))
        return out

    def finish(self) -> None:
        unread = [k for k in self.d if k not in self.read and not k.startswith("__")]
        if unread:
            raise self.error(f"unsupported parameter(s) {', '.join(repr(k) for k in unread)}"
                             " (gptrace would otherwise ignore them)")
