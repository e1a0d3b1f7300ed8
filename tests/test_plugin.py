"""The per-lane dispatch (gptrace/plugin.py): every lane runs its own instance's kernel
with its own parameters, nested plugins included, and an index in no group gets zero."""
import numpy as np
import pytest

from gptrace import registry
from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDF
from gptrace.plugin import PluginTable


class Scaled(BSDF):
    """A nested BSDF's value times ``scale``: a composite, as blends and masks are."""

    PARAMS = {"nested": "plugin", "scale": "float"}

    def __init__(self, props):
        self.scale = props.float("scale", 1.0)
        (key, child), = props.children()
        self.nested = props.ctx.build(child, "bsdf", key)

    def eval_pdf(self, si, wo, active=True):
        value, pdf = self.nested.eval_pdf(si, wo, active)
        return value * self.scale, pdf


@pytest.fixture
def scaled(monkeypatch):
    registry.supported()
    monkeypatch.setattr(registry, "_plugins", {k: dict(v) for k, v in registry._plugins.items()})
    registry.register("bsdf", "scaled_for_test")(Scaled)


def _lanes(n):
    si = dr.zeros(SurfaceInteraction, n)
    si.valid, si.wi = dr.full(Bool, True, n), Array3f(0.0, 0.6, 0.8)
    return si, Array3f(0.0, 0.0, 1.0)


def diffuse(rho):
    return {"type": "diffuse", "reflectance": {"type": "rgb", "value": rho}}


def test01_each_lane_gets_its_instance(scaled):
    rhos = [[0.1, 0.2, 0.3], [0.5, 0.5, 0.5], [0.9, 0.0, 0.4]]
    bsdfs = [load_plugin(diffuse(r)) for r in rhos]
    bsdfs.append(load_plugin({"type": "scaled_for_test", "scale": 0.5, "inner": diffuse(rhos[2])}))
    bsdfs.append(load_plugin({"type": "scaled_for_test", "scale": 2.0, "inner": diffuse(rhos[0])}))
    table = PluginTable(bsdfs)
    assert len(table.groups) == 2  # diffuse, scaled: one kernel each
    index = UInt32([0, 1, 2, 3, 4, 7, 2])      # 7: in no group
    si, wo = _lanes(7)
    value, pdf = table.dispatch(index, True, lambda b, m: b.eval_pdf(si, wo, m))
    expected = np.array(rhos + [np.multiply(rhos[2], 0.5), np.multiply(rhos[0], 2.0),
                                [0, 0, 0], rhos[2]]) / np.pi
    assert np.allclose(np.array(value).T, expected, rtol=1e-6)
    assert np.allclose(np.array(pdf), [1 / np.pi] * 5 + [0, 1 / np.pi], rtol=1e-6)


def test02_single_instance_runs_with_literals():
    """A table of one instance calls it directly: its parameters are kernel constants."""
    b = load_plugin(diffuse([0.2, 0.4, 0.6]))
    table = PluginTable([b])
    seen = []
    table.dispatch(UInt32([0, 0]), True, lambda p, m: seen.append(p) or Float(1.0))
    assert seen == [b]


def test03_nested_flags_must_agree(scaled):
    """A trace-time attribute of nested plugins that differs between instances is an
    error, not a silent pick of one of them."""
    a = load_plugin({"type": "scaled_for_test", "inner": diffuse([0.5] * 3)})
    b = load_plugin({"type": "scaled_for_test", "inner": {"type": "twosided",
                                                          "x": diffuse([0.5] * 3)}})
    view = PluginTable([a, b]).groups[0].view(UInt32(0), Bool(True))
    b.nested.smooth = False
    with pytest.raises(TypeError, match="differ in 'smooth'"):
        view.nested.smooth
