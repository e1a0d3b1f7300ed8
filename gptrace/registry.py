"""The plugin registry: every scene object gptrace can build, by kind and Mitsuba name.

A plugin declares itself where it is defined::

    @register("bsdf", "diffuse")
    class Diffuse(BSDF):
        def __init__(self, props): ...

and builds itself from the scene's :class:`~gptrace.properties.Properties`. The list of
supported plugins, the loader's builders and the per-lane dispatch tables all derive
from this registry, so adding a plugin is one new file in the package of its kind.
The modules of the packages in :data:`PACKAGES` are indexed by the ``@register`` lines
of their source, and a module is imported when one of its plugins is first looked up:
a scene imports the code of the plugins it uses, not of all of them.
"""
from __future__ import annotations

import importlib
import importlib.util
import pkgutil
import re

#: Plugin kinds, in the order Mitsuba's documentation lists them.
KINDS = ("integrator", "sensor", "film", "rfilter", "sampler", "shape", "bsdf", "texture",
         "emitter", "medium", "phase", "volume")

#: The packages whose modules define plugins.
PACKAGES = ("gptrace.integrators", "gptrace.sensors", "gptrace.films", "gptrace.filters",
            "gptrace.samplers", "gptrace.shapes", "gptrace.materials", "gptrace.lights",
            "gptrace.media", "gptrace.phase", "gptrace.volumes")

#: Mitsuba's plugins by kind, so that errors can name the kind of one gptrace does not
#: implement yet (registered plugins are found first).
MITSUBA_ONLY = {
    "integrator": "direct volpath volpathmis aov depth moment ptracer prb stokes",
    "bsdf": "conductor roughconductor dielectric roughdielectric thindielectric plastic "
            "roughplastic principled principledthin blendbsdf mask null bumpmap normalmap "
            "measured pplastic polarizer hair coating",
    "emitter": "envmap spot directional projector directionalarea",
    "shape": "cylinder sdfgrid bsplinecurve linearcurve ellipsoids instance shapegroup",
    "sensor": "thinlens orthographic radiancemeter irradiancemeter distant batch",
    "sampler": "stratified multijitter orthogonal ldsampler",
    "rfilter": "mitchell catmullrom lanczos",
    "texture": "bitmap checkerboard mesh_attribute volume",
    "medium": "homogeneous heterogeneous",
    "phase": "isotropic hg rayleigh sggx tabphase blendphase",
    "volume": "constvolume gridvolume",
}

_plugins: dict[str, dict[str, type]] = {kind: {} for kind in KINDS}
_loaded = False


def register(kind: str, name: str):
    """Class decorator: make ``cls`` the ``kind`` plugin called ``name`` (as in Mitsuba's
    scene files). Sets ``cls.kind`` and ``cls.name``."""
    if kind not in KINDS:
        raise ValueError(f"unknown plugin kind {kind!r} (one of {', '.join(KINDS)})")

    def decorate(cls):
        other = _plugins[kind].get(name)
        if other is not None and other.__qualname__ != cls.__qualname__:
            raise ValueError(f"{kind} plugin '{name}' is defined twice: "
                             f"{other.__module__}.{other.__qualname__} and "
                             f"{cls.__module__}.{cls.__qualname__}")
        cls.kind, cls.name = kind, name
        _plugins[kind][name] = cls
        return cls

    return decorate


_REGISTER = re.compile(r"""^@register\(\s*["'](\w+)["']\s*,\s*["'](\w+)["']\s*\)""", re.M)
_index: dict[tuple[str, str], str] = {}   # (kind, name) -> module, from the sources


def _scan() -> None:
    """Index every module of :data:`PACKAGES` by the plugins its source registers."""
    _index.clear()
    for package in PACKAGES:
        pkg = importlib.import_module(package)
        for info in pkgutil.iter_modules(pkg.__path__):
            module = f"{package}.{info.name}"
            spec = importlib.util.find_spec(module)
            try:
                with open(spec.origin, encoding="utf-8") as f:
                    source = f.read()
            except (OSError, TypeError):   # no source file: import it to find out
                importlib.import_module(module)
                continue
            for kind, name in _REGISTER.findall(source):
                _index.setdefault((kind, name), module)


def _load() -> None:
    global _loaded
    if not _loaded:
        _loaded = True
        _scan()


def plugin_class(kind: str, name: str) -> type | None:
    """The class registered as ``kind`` plugin ``name``, or None; its module is imported
    on the first lookup (the sources are scanned again for a plugin added since)."""
    _load()
    cls = _plugins[kind].get(name)
    if cls is None:
        if (kind, name) not in _index:
            _scan()
        if (kind, name) in _index:
            module = importlib.import_module(_index[kind, name])
            # Imported before the registry was replaced (tests swap it for a copy):
            # its classes are registered again from the module.
            for v in vars(module).values():
                if isinstance(v, type) and v.__dict__.get("kind") == kind \
                        and v.__dict__.get("name") == name:
                    _plugins[kind].setdefault(name, v)
        cls = _plugins[kind].get(name)
    return cls


def names(kind: str) -> list[str]:
    """The names of the registered ``kind`` plugins, sorted."""
    _load()
    return sorted(set(_plugins[kind]) | {n for k, n in _index if k == kind})


def supported() -> dict[str, list[str]]:
    """Every registered plugin name, by kind."""
    return {kind: names(kind) for kind in KINDS}


def kind_of(name: str) -> str | None:
    """The kind of plugin ``name``, for names that appear without context; Mitsuba
    plugins gptrace does not implement count too (so errors can name their kind)."""
    _load()
    for kind in KINDS:
        if name in _plugins[kind] or (kind, name) in _index:
            return kind
    for kind, others in MITSUBA_ONLY.items():
        if name in others.split():
            return kind
    return None


def is_mitsuba_only(kind: str, name: str) -> bool:
    return name in MITSUBA_ONLY.get(kind, "").split()
