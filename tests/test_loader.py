"""Scene loading: Mitsuba's defaults and parameters, and clear errors for bad input."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace import registry
from gptrace.loader import load, load_dict, load_file, load_plugin


def xml_scene(body: str, tmp_path, name="scene.xml"):
    p = tmp_path / name
    p.write_text(f'<scene version="3.0.0">\n{body}\n</scene>\n')
    return p


BOX = """
<sensor type="perspective"><float name="fov" value="40"/>
  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
  <rfilter type="box"/></film></sensor>
"""


def test01_unsupported_plugin_names_file_line_and_plugin(tmp_path):
    p = xml_scene(BOX + '<shape type="sphere">\n<bsdf type="pplastic"/>\n</shape>', tmp_path)
    with pytest.raises(SceneError) as e:
        load_file(p)
    msg = str(e.value)
    assert f'{p}:7 <bsdf type="pplastic">' in msg and "bsdf 'pplastic'" in msg


def test02_unknown_parameter_is_an_error_not_ignored(tmp_path):
    p = xml_scene(BOX + '<shape type="sphere"><float name="radus" value="2"/></shape>', tmp_path)
    with pytest.raises(SceneError, match=r"unsupported parameter\(s\) 'radus'"):
        load_file(p)


def test03_missing_mesh_file(tmp_path):
    p = xml_scene(BOX + '<shape type="obj"><string name="filename" value="nope.obj"/></shape>',
                  tmp_path)
    with pytest.raises(SceneError, match="nope.obj"):
        load_file(p)


@pytest.mark.parametrize("body,pattern", [
    ('<shape type="sphere"><float name="radius" value="-1"/></shape>', "radius must be positive"),
    ('<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1.5"/></bsdf>'
     '</shape>', r"reflectance and must lie in \[0, 1\]"),
    ('<integrator type="path"><integer name="max_depth" value="-3"/></integrator>', "max_depth"),
    ('<integrator type="path"><integer name="rr_depth" value="0"/></integrator>', "rr_depth"),
    ('<emitter type="point"><rgb name="intensity" value="-1"/></emitter>', "non-negative"),
    ('<emitter type="constant"/><emitter type="constant"/>', "only one environment"),
])
def test04_impossible_parameters(tmp_path, body, pattern):
    with pytest.raises(SceneError, match=pattern):
        load_file(xml_scene(BOX + body, tmp_path))


def test05_broken_xml_names_the_file(tmp_path):
    p = tmp_path / "broken.xml"
    p.write_text('<scene version="3.0.0"><shape type="sphere">\n</scene>')
    with pytest.raises(SceneError, match="broken.xml"):
        load_file(p)
    with pytest.raises(SceneError, match="not found"):
        load_file(tmp_path / "absent.xml")


def test06_mitsuba_defaults():
    s = load_dict({"type": "scene", "ball": {"type": "sphere"}})
    assert s.film.size == (768, 576) and s.film.rfilter.name == "gaussian"
    assert s.sampler.sample_count == 4
    assert s.integrator.max_depth == 2 ** 32 - 1 and s.integrator.rr_depth == 5
    assert np.allclose(s.bsdfs.bsdfs[0].reflectance.constant, 0.5)   # default BSDF
    assert abs(s.camera.fov_x - 38.1848) < 1e-3                  # 50 mm on 36 x 24 mm


def test06b_emitter_shapes_default_to_a_black_bsdf(mi):
    """Mitsuba gives a shape without a BSDF diffuse 0.5, but 0 when it carries an emitter."""
    s = load_dict({"type": "scene", "lamp": {"type": "sphere", "emitter": {"type": "area"}},
                   "ball": {"type": "sphere", "center": [3, 0, 0]}})
    front = np.array(s.bsdfs.front)
    rho = [s.bsdfs.bsdfs[i].reflectance.constant[0] for i in front]
    ref = [mi.traverse(mi.load_dict(d))["bsdf.reflectance.value"][0] for d in
           ({"type": "sphere", "emitter": {"type": "area"}}, {"type": "sphere"})]
    assert rho == ref == [0.0, 0.5]


def test07_parameter_overrides(tmp_path):
    p = xml_scene('<default name="res" value="4"/>' + BOX.replace(
        'name="width" value="8"', 'name="width" value="$res"'), tmp_path)
    assert load_file(p).film.width == 4
    assert load_file(p, res=6).film.width == 6
    assert load(None, res=10, spp=3).film.size == (10, 10)


SHARED = {"mi-cbox/scenes/cbox/cbox.xml": {},
          "bitterli-cornell-box/scenes/cornell-box/scene.xml": {"integrator": "path"},
          "mi-tut-teapot/scenes/simple.xml": {},
          "mi-matpreview/scenes/matpreview/matpreview.xml": {},
          "mi-docs-veach-mis/docs/scenes/integrator_direct_both.xml": {},
          "mi-docs-normalmap/docs/scenes/bsdf_normalmap_with.xml": {},
          "lajolla-blender-test/scenes/test/untitled.xml": {}}


def test08_shared_scenes_load_or_name_what_is_missing(shared_scenes):
    """Every shared real scene either loads, or fails naming exactly the plugins of its
    file that the registry does not know (and nothing else)."""
    from gptrace.loader import unsupported_plugins
    from gptrace.readers.xml import load_xml
    for rel, params in SHARED.items():
        path = shared_scenes / rel
        missing = unsupported_plugins(load_xml(str(path), **params), str(path))
        if not missing:
            assert load_file(path, **params).shapes.n_triangles > 0, rel
            continue
        with pytest.raises(SceneError) as e:
            load_file(path, **params)
        listed = str(e.value).split("gptrace supports:")[0]
        for m in missing:
            assert m in listed, rel
        assert listed.count("\n  ") == len(missing), rel


def test09_shared_scene_parameters_match_mitsuba(mi, shared_scenes):
    for rel, params in {"mi-cbox/scenes/cbox/cbox.xml": {},
                        "bitterli-cornell-box/scenes/cornell-box/scene.xml":
                            {"integrator": "path", "resx": 64, "resy": 48}}.items():
        ours = load_file(shared_scenes / rel, **params)
        ref = mi.load_file(str(shared_scenes / rel), **params)
        sensor = ref.sensors()[0]
        assert tuple(sensor.film().size()) == ours.film.size
        assert np.isclose(mi.traverse(sensor)["x_fov"][0], ours.camera.fov_x, rtol=1e-5)
        assert sensor.sampler().sample_count() == ours.sampler.sample_count
        m = np.array(sensor.world_transform().matrix).reshape(4, 4)
        assert np.allclose(m, ours.camera.to_world, atol=1e-5)
        area = sum(float(s.surface_area()[0]) for s in ref.shapes())
        assert np.isclose(area, ours.shapes.area.sum(), rtol=1e-4)
        assert len(ref.emitters()) == ours.emitters.count


def test10_registry_names_every_plugin_once():
    """Every registered plugin sits under the kind it declares, with the name it was
    registered as; kinds are Mitsuba's."""
    supported = registry.supported()
    assert set(supported) == set(registry.KINDS)
    for kind, names in supported.items():
        for name in names:
            cls = registry.plugin_class(kind, name)
            assert (cls.kind, cls.name) == (kind, name)
    assert {"path", "perspective", "hdrfilm", "independent", "sphere", "obj", "diffuse",
            "twosided", "area", "point", "constant", "gaussian"} <= \
        {n for names in supported.values() for n in names}


def test11_unknown_plugin_is_named_not_replaced():
    """An unregistered type is an error naming it, never another plugin's code."""
    with pytest.raises(SceneError, match=r"'t': plugin 'torus'"):
        load_dict({"type": "scene", "t": {"type": "torus"}})
    with pytest.raises(SceneError, match=r"unsupported bsdf plugin 'velvet'"):
        load_plugin({"type": "velvet"}, "bsdf")


def test12_d65_with_color_is_that_color(mi):
    """``<spectrum type="d65">`` with a nested ``color`` is that colour (times ``scale``),
    as Mitsuba's RGB variants evaluate it."""
    d = {"type": "d65", "color": {"type": "rgb", "value": [0.2, 0.5, 0.9]}, "scale": 2.0}
    ours = load_plugin({"type": "point", "intensity": d})
    ref = mi.traverse(mi.load_dict({"type": "point", "intensity": d}))
    ref_value = [v for k, v in ref.items() if k.startswith("intensity")][0]
    assert np.allclose(ours.intensity.constant, [0.4, 1.0, 1.8])
    assert np.allclose(ours.intensity.constant, np.array(ref_value).ravel(), rtol=1e-6)


def test13_scene_of_only_an_environment_renders_it():
    """No shapes, only a constant environment: every pixel is the environment."""
    from gptrace.render import render
    s = load_dict({"type": "scene", "env": {"type": "constant", "radiance": 0.7},
                   "sensor": {"type": "perspective",
                              "film": {"type": "hdrfilm", "width": 4, "height": 3}}})
    image = render(s, spp=2).image
    assert np.allclose(image, 0.7, rtol=1e-6)


AREA_BY_REF = """<shape type="rectangle"><ref id="lamp"/></shape>
<emitter type="area" id="lamp"><rgb name="radiance" value="2, 3, 4"/></emitter>
<shape type="sphere"><ref id="lamp"/><point name="center" x="3" y="0" z="0"/></shape>"""


def test14_area_emitter_declared_at_top_level_and_referenced(tmp_path):
    """Mitsuba's documentation declares an area emitter with an id and references it
    from shapes, even before the declaration; each shape then emits it."""
    s = load_file(xml_scene(AREA_BY_REF, tmp_path))
    assert s.emitters.count == 2
    assert [e.shape for e in s.emitters.emitters] == [0, 1]
    for e in s.emitters.emitters:
        assert np.allclose(e.radiance.constant, [2, 3, 4])
    unused = AREA_BY_REF.replace('<shape type="rectangle"><ref id="lamp"/></shape>', "") \
        .replace('<ref id="lamp"/><point', '<point')
    with pytest.raises(SceneError, match=r"area emitter 'lamp' is not attached to any shape"):
        load_file(xml_scene(unused, tmp_path))

