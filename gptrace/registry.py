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
            "gptrace.samplers", "gptrace.shapes", "gptrace.materials", "gptrace.textures",
            "gptrace.lights", "gptrace.media", "gptrace.phase", "gptrace.volumes")

#: Mitsuba 3.9.1's compiled plugins by kind, gptrace's among them (its spectra aside,
#: which scenes give as values), so that errors can name the kind of one gptrace does
#: not implement yet (:func:`mitsuba_only`).
MITSUBA = {
    "integrator": "aov depth direct moment path ptracer stokes volpath volpathmis",
    "sensor": "batch distant irradiancemeter orthographic perspective radiancemeter thinlens",
    "film": "hdrfilm specfilm",
    "rfilter": "box catmullrom gaussian lanczos mitchell tent",
    "sampler": "independent ldsampler multijitter orthogonal stratified",
    "shape": "blender bsplinecurve cube cylinder disk ellipsoids ellipsoidsmesh instance "
             "linearcurve merge obj ply rectangle sdfgrid serialized shapegroup sphere",
    "bsdf": "blendbsdf bumpmap circular conductor dielectric diffuse hair mask measured "
            "measured_polarized normalmap null plastic polarizer pplastic principled "
            "principledthin retarder roughconductor roughdielectric roughplastic "
            "thindielectric twosided",
    "texture": "bitmap checkerboard mesh_attribute volume",
    "emitter": "area constant directional directionalarea envmap point projector spot "
               "sunsky timed_sunsky",
    "medium": "heterogeneous homogeneous",
    "phase": "blendphase hg isotropic rayleigh sggx tabphase",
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
        if other is not None and other.__module__ != cls.__module__:
            # One file imported under two names makes two classes, and instances of
            # each, which agree in nothing (isinstance, class attributes).
            raise ValueError(f"{kind} plugin '{name}' ({cls.__qualname__}) is registered "
                             f"twice, by modules {other.__module__} and {cls.__module__}: "
                             "one file imported under two names; import it as "
                             f"{_canonical(other.__module__, cls.__module__)}")
        cls.kind, cls.name = kind, name
        _plugins[kind][name] = cls
        return cls

    return decorate


def _canonical(*modules: str) -> str:
    """The name under :data:`PACKAGES` among ``modules`` (the first if none is)."""
    for m in modules:
        if any(m.startswith(p + ".") for p in PACKAGES):
            return m
    return modules[0]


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
    for kind, plugins in MITSUBA.items():
        if name in plugins.split():
            return kind
    return None


def mitsuba_only(kind: str) -> list[str]:
    """Mitsuba's ``kind`` plugins that gptrace does not implement, sorted."""
    return sorted(set(MITSUBA.get(kind, "").split()) - set(names(kind)))


def is_mitsuba_only(kind: str, name: str) -> bool:
    return name in mitsuba_only(kind)
