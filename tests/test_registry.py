"""The registry (gptrace/registry.py): a plugin module imported under a second name is an
error, and the list of Mitsuba's plugins is Mitsuba's, gptrace's found among them."""
import importlib
import sys
from pathlib import Path

import pytest

from gptrace import registry

ROOT = Path(__file__).resolve().parents[1]

#: Mitsuba's spectra, which scenes give gptrace as values (rgb, spectrum, d65) or not at
#: all: not plugins of any kind gptrace has.
SPECTRA = {"blackbody", "d65", "irregular", "rawconstant", "regular", "srgb", "uniform"}


def test01_a_module_imported_twice_is_refused(monkeypatch):
    """``materials.diffuse`` (the source folder on sys.path) is the file of
    ``gptrace.materials.diffuse``: registering its class again fails, naming both."""
    registry.supported()
    monkeypatch.setattr(registry, "_plugins", {k: dict(v) for k, v in registry._plugins.items()})
    assert registry.plugin_class("bsdf", "diffuse").__module__ == "gptrace.materials.diffuse"
    monkeypatch.syspath_prepend(str(ROOT))
    try:
        with pytest.raises(ValueError, match=r"bsdf plugin 'diffuse' \(Diffuse\) is registered "
                                             r"twice, by modules gptrace\.materials\.diffuse and "
                                             r"materials\.diffuse.*import it as "
                                             r"gptrace\.materials\.diffuse"):
            importlib.import_module("materials.diffuse")
    finally:
        for name in [n for n in sys.modules if n == "materials" or n.startswith("materials.")]:
            del sys.modules[name]
    assert registry.plugin_class("bsdf", "diffuse").__module__ == "gptrace.materials.diffuse"


def test02_the_same_module_may_register_again(monkeypatch):
    """Registering a class of the module that registered the name (a reload) replaces it."""
    registry.supported()
    monkeypatch.setattr(registry, "_plugins", {k: dict(v) for k, v in registry._plugins.items()})
    cls = registry.plugin_class("bsdf", "diffuse")
    again = type(cls.__name__, (cls,), {"__module__": cls.__module__,
                                        "__qualname__": cls.__qualname__})
    assert registry.register("bsdf", "diffuse")(again) is registry.plugin_class("bsdf", "diffuse")


def test03_mitsuba_plugins_are_mitsubas(mi):
    """Every name of ``registry.MITSUBA`` is a Mitsuba plugin of that kind, every compiled
    plugin of Mitsuba's (its spectra aside) is listed, and the plugins gptrace registers
    are never reported as Mitsuba's only."""
    manager = mi.PluginManager.instance()
    kinds = {"integrator": "Integrator", "sensor": "Sensor", "film": "Film",
             "rfilter": "ReconstructionFilter", "sampler": "Sampler", "shape": "Shape",
             "bsdf": "BSDF", "texture": "Texture", "emitter": "Emitter", "medium": "Medium",
             "phase": "PhaseFunction", "volume": "Volume"}
    listed = set()
    for kind, names in registry.MITSUBA.items():
        for name in names.split():
            assert manager.plugin_type(name) == getattr(mi.ObjectType, kinds[kind]), name
            listed.add(name)
    compiled = {p.stem for p in (Path(mi.__file__).parent / "plugins").glob("*.so")}
    assert compiled - SPECTRA == listed
    for kind in registry.KINDS:
        ours = set(registry.names(kind))
        assert not ours & set(registry.mitsuba_only(kind)), kind
        assert not any(registry.is_mitsuba_only(kind, name) for name in ours), kind
        # What gptrace implements of Mitsuba's, it implements as the same kind.
        assert all(manager.plugin_type(name) in (mi.ObjectType.Unknown,
                                                 getattr(mi.ObjectType, kinds[kind]))
                   for name in ours), kind
    assert registry.is_mitsuba_only("bsdf", "pplastic")
    assert registry.kind_of("cylinder") == "shape" and registry.kind_of("conductor") == "bsdf"
