"""Plugin state and the per-lane dispatch (gptrace/param.py, gptrace/plugin.py): every
lane runs its own instance's kernel with its own declared parameters, nested plugins
and tables included, and an index in no group gets zero; an undeclared attribute that
differs within a group is an error; nested calls pass the lane mask as ``active``;
frozen passes see the tables that plugins hold, which no module does."""
import sys

import numpy as np
import pytest

from gptrace import param, registry
from gptrace.backend import Array3f, Bool, Float, UInt32, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.loader import load_dict, load_plugin
from gptrace.materials.bsdf import BSDF
from gptrace.plugin import Plugin, PluginTable


class Scaled(BSDF):
    """A nested BSDF's value times ``scale``: a composite, as blends and masks are."""

    nested = param.plugin()
    scale = param.float("scale", 1.0)

    def __init__(self, props):
        super().__init__(props)
        (key, child), = props.children()
        self.nested = props.ctx.build(child, "bsdf", key)

    def eval_pdf(self, si, wo, active=True):
        value, pdf = self.nested.eval_pdf(si, wo, active)
        return value * self.scale, pdf


class Gained(BSDF):
    """A diffuse BSDF times ``gain``, which it forgets to declare."""

    def __init__(self, props):
        self.gain = props.float("gain", 1.0)

    def eval_pdf(self, si, wo, active=True):
        return Array3f(self.gain), Float(1.0)


class Flagged(BSDF):
    """Kernel methods whose last positional argument is a mask that is not ``active``."""

    base = param.float("base", 0.0)

    def __init__(self, props):
        super().__init__(props)

    def pick(self, si, flag, active=True):
        return dr.select(Bool(active), self.base + dr.select(flag, 1.0, 2.0), 0.0)

    def unmasked(self, si):
        return Float(self.base)


class Tabled(BSDF):
    """Its value at ``si.uv.x`` (a row index) looked up in a table of its own."""

    values = param.table()

    def __init__(self, props):
        super().__init__(props)
        self.values = param.Table(v=(Float, props.raw("values")))

    def eval_pdf(self, si, wo, active=True):
        return Array3f(0.0), self.values.gather("v", UInt32(si.uv.x), active)


@pytest.fixture
def scaled(monkeypatch):
    """The test plugins, registered into a copy of the registry."""
    registry.supported()
    monkeypatch.setattr(registry, "_plugins", {k: dict(v) for k, v in registry._plugins.items()})
    for cls in (Scaled, Gained, Flagged, Tabled):
        registry.register("bsdf", f"{cls.__name__.lower()}_for_test")(cls)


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


def test04_undeclared_attribute_that_differs_is_an_error(scaled):
    """A group compiles in its first instance's undeclared attributes: two instances that
    differ in one fail, naming the class, the attribute and both instances; equal ones
    (arrays by value) share the kernel."""
    one, two = (load_plugin({"type": "gained_for_test", "gain": g}) for g in (1.0, 2.0))
    with pytest.raises(TypeError, match=r"Gained\.gain differs between Gained\('gained_for_test'\)"
                       r" at <dict>: 'gained_for_test' and Gained\('gained_for_test'\) at .*"
                       r"\(1\.0 and 2\.0\).*declare 'gain'"):
        PluginTable([one, two])
    again = load_plugin({"type": "gained_for_test", "gain": 1.0})
    one.lut, again.lut = np.arange(3.0), np.arange(3.0)
    assert len(PluginTable([one, again]).groups) == 1
    again.lut = np.arange(3.0) + 1
    with pytest.raises(TypeError, match=r"Gained\.lut differs"):
        PluginTable([one, again])


def test05_lane_mask_is_the_parameter_named_active(scaled):
    """A nested call narrows the argument named ``active`` (by position or by name) to each
    instance's lanes; a mask in another position is an argument like any other, and a
    method without ``active`` cannot be called per lane."""
    outer = [load_plugin({"type": "scaled_for_test", "inner": {"type": "flagged_for_test",
                                                               "base": b}})
             for b in (10.0, 20.0)]
    view = PluginTable(outer).groups[0].view(UInt32([0, 1, 0, 1]), Bool(True))
    si, _ = _lanes(4)
    flag = Bool([True, True, False, False])
    assert np.array(view.nested.pick(si, flag)).tolist() == [11, 21, 12, 22]
    mask = Bool([True, True, True, False])
    for value in (view.nested.pick(si, flag, active=mask), view.nested.pick(si, flag, mask)):
        assert np.array(value).tolist() == [11, 21, 12, 0]
    with pytest.raises(TypeError, match=r"Flagged\.unmasked has no 'active' parameter"):
        view.nested.unmasked(si)


def test06_declarations(scaled):
    """Parameters are declared once, as gptrace.param attributes: read from the
    properties they name, derived ones set by __init__ (one left unset is an error when
    the plugin is built), in the order declared, base classes first."""
    assert list(Scaled.PARAMS) == ["where", "nested", "scale"]
    assert load_plugin({"type": "scaled_for_test", "scale": 3.0,
                        "inner": diffuse([0.5] * 3)}).scale == 3.0

    class Forgetful(BSDF):
        gain = param.float()

        def __init__(self, props):
            super().__init__(props)

    registry.register("bsdf", "forgetful_for_test")(Forgetful)
    with pytest.raises(TypeError, match="Forgetful: declared parameter.s. gain not set"):
        load_plugin({"type": "forgetful_for_test"})
    with pytest.raises(TypeError, match="not in PARAMS"):
        type("Old", (BSDF,), {"PARAMS": {"gain": "float"}})


def test07_tables_per_lane(scaled):
    """A group packs its instances' tables end to end: each lane reads its own
    instance's rows, as a lone instance reads its own table."""
    tables = [[1.0, 2.0], [10.0, 20.0, 30.0]]
    bsdfs = [load_plugin({"type": "tabled_for_test", "values": v}) for v in tables]
    si, wo = _lanes(5)
    si.uv.x = Float([0, 1, 2, 1, 0])
    index = UInt32([0, 0, 1, 1, 1])
    expected = [1.0, 2.0, 30.0, 20.0, 10.0]
    table = PluginTable(bsdfs)
    assert len(table.groups) == 1
    pdf = table.dispatch(index, True, lambda b, m: b.eval_pdf(si, wo, m))[1]
    assert np.array(pdf).tolist() == expected
    view = table.groups[0].view(index, Bool(True))   # consecutive rows, as lerps read
    pairs = view.values.gather("v", UInt32([0, 0, 0, 1, 1]), True, count=2)
    assert [np.array(v).tolist() for v in pairs] == [[1, 1, 10, 20, 20], [2, 2, 20, 30, 30]]
    lone = PluginTable(bsdfs[1:]).dispatch(UInt32([0, 0]), True,
                                           lambda b, m: b.eval_pdf(*_lanes(2), m))[1]
    assert np.array(lone).tolist() == [10.0, 10.0]


def _table_scene(sampler: str) -> dict:
    return {"type": "scene", "integrator": {"type": "path", "max_depth": 3},
            "sensor": {"type": "perspective", "fov": 40,
                       "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 4],
                                             [0, 0, 0, 1.0]]),
                       "film": {"type": "hdrfilm", "width": 8, "height": 8,
                                "rfilter": {"type": "box"}},
                       "sampler": {"type": sampler, "sample_count": 4}},
            "env": {"type": "constant", "radiance": 1.0},
            "ball": {"type": "sphere", "bsdf": {"type": "roughplastic", "alpha": 0.3}}}


def _roughplastic_table(scene):
    (bsdf,) = [b for b in scene.bsdfs.bsdfs if b.name == "roughplastic"]
    return bsdf.transmittance, lambda t: t * 0.5


def _zsobol_table(scene):
    # Another digit permutation for each row: still permutations, other points.
    return scene.sampler.permutations, lambda p: np.roll(p.reshape(24, 4), 1, axis=0)


@pytest.mark.parametrize("sampler, table", [("independent", _roughplastic_table),
                                            ("zsobol", _zsobol_table)])
def test08_frozen_pass_sees_a_table_changed_after_recording(sampler, table):
    """A pass replayed after a plugin's table changed computes with the new values, as
    the same pass traced does: the table is an input of the recording (a BSDF's, a
    sampler's), not a constant of it."""
    from gptrace.render import loop as R

    scene = load_dict(_table_scene(sampler))
    spec = R.PassSpec(0, 1, 1, 0)
    for _ in range(3):   # traced, recorded, replayed
        before = R.trace_pass(scene, spec)
    frozen = R._frozen._scenes[id(scene)]
    assert frozen.fn.n_recordings == 1
    t, change = table(scene)
    (column,) = t.columns
    values = t.columns[column]
    t.columns[column] = type(values)(np.ravel(change(np.asarray(values))))
    after = [R.trace_pass(scene, spec) for _ in range(2)]   # recorded, replayed
    traced = R.trace_pass(scene, spec, freeze=False)
    assert all(np.array_equal(a.buffers, traced.buffers) for a in after)
    assert not np.array_equal(traced.buffers, before.buffers)
    # Replayed, not traced as the fallback for a scene Dr.Jit cannot record.
    assert frozen.failures == 0 and frozen.fn.n_recordings == 2


def _module_device_state() -> list[str]:
    """Where gptrace's modules hold Dr.Jit arrays: in their globals, their containers and
    objects, and their classes' attributes."""
    from gptrace.render.frozen_pass import FrozenPasses, walk

    found = []
    for name, module in list(sys.modules.items()):
        if name.split(".")[0] != "gptrace":
            continue
        for key, value in list(vars(module).items()):
            held = [(key, value)]
            if isinstance(value, type) and value.__module__ == name:
                held = [(f"{key}.{k}", v) for k, v in vars(value).items()]
            for where, v in held:
                ours = type(v).__module__.split(".")[0] == "gptrace"
                if isinstance(v, (type, FrozenPasses)) or not (
                        ours or isinstance(v, (list, tuple, dict)) or dr.is_array_v(v)):
                    continue
                if walk(v)[0]:
                    found.append(f"{name}.{where}")
    return found


def test09_no_module_holds_device_state():
    """After scenes that build every table (the samplers', roughplastic's) have rendered,
    no module of gptrace holds a Dr.Jit array: all of them are on instances, where a
    walk of the scene finds them."""
    from gptrace.render import render

    for sampler in ("halton", "zsobol", "sobol"):
        scene = _table_scene(sampler)
        if sampler == "sobol":
            scene["sensor"]["sampler"]["dimensions"] = 4
        render(load_dict(scene), spp=4, seed=1)
    assert _module_device_state() == []
