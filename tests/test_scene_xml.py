"""Tests of gptrace.readers.xml: features and errors on small XML strings, then the
real scenes in ../shared/scenes compared with Mitsuba 3's own parsing."""
import math
import os
import pathlib
import warnings

import numpy as np
import pytest

from gptrace.core.transform import Transform
from gptrace.readers.xml import SceneError, load_xml, load_xml_string

SCENES = pathlib.Path(__file__).resolve().parents[1].parent / "shared" / "scenes"


def scene(body: str, version="3.0.0") -> str:
    return f'<scene version="{version}">\n{body}\n</scene>'


def load(body: str, **params):
    return load_xml_string(scene(body), **params)


def raises(text: str, *fragments, **params):
    """The SceneError of loading ``text``; its message must contain every fragment."""
    with pytest.raises(SceneError) as ei:
        load_xml_string(text, **params)
    msg = str(ei.value)
    for frag in fragments:
        assert frag in msg, f"{frag!r} not in {msg!r}"
    return ei.value


# ---------------------------------------------------------------------------
#   Features
# ---------------------------------------------------------------------------

def test01_values():
    d = load('''
<bsdf type="diffuse" id="b">
  <float name="f" value=" 1e-3 "/>
  <integer name="i" value="-7"/>
  <boolean name="t" value="True"/>
  <boolean name="u" value="false"/>
  <string name="s" value="hello"/>
  <point name="p" x="1" y="2" z="3"/>
  <vector name="v" value="4, 5, 6"/>
  <point name="q" value="0.5"/>
  <rgb name="c1" value="0.1, 0.2, 0.3"/>
  <rgb name="c2" value="0.1 0.2 0.3"/>
  <rgb name="c3" value="0.25"/>
  <spectrum name="s1" value="0.5"/>
  <spectrum name="s2" value="400:0.1, 500:0.2 600:0.3"/>
</bsdf>''')
    b = d["b"]
    assert b["type"] == "diffuse" and b["id"] == "b" and b["__tag__"] == "bsdf"
    assert b["f"] == 1e-3 and type(b["f"]) is float
    assert b["i"] == -7 and type(b["i"]) is int
    assert b["t"] is True and b["u"] is False
    assert b["s"] == "hello"
    assert b["p"] == [1.0, 2.0, 3.0] and b["v"] == [4.0, 5.0, 6.0] and b["q"] == [0.5] * 3
    for k in ("c1", "c2"):
        assert b[k] == {"type": "rgb", "value": [0.1, 0.2, 0.3]}
    assert b["c3"] == {"type": "rgb", "value": [0.25] * 3}
    assert b["s1"] == {"type": "spectrum", "value": 0.5}
    assert b["s2"] == {"type": "spectrum", "value": [(400.0, 0.1), (500.0, 0.2), (600.0, 0.3)]}


def test02_where_and_keys():
    d = load('''<shape type="sphere">
  <bsdf type="diffuse"/>
  <ref id="e"/>
  <bsdf type="conductor" name="inner"/>
</shape>
<emitter type="area" id="e"/>
<sensor type="perspective"/>
<integrator type="path"/>
<shape type="cube"/>''')
    assert list(d) == ["type", "__where__", "__tag__", "shape_0", "e", "sensor", "integrator",
                       "shape_1"]
    assert d["type"] == "scene" and d["__where__"] == "<string>:1 <scene>"
    s = d["shape_0"]
    assert s["__where__"] == '<string>:2 <shape type="sphere">'
    assert s["_arg_0"]["type"] == "diffuse" and s["_arg_0"]["__where__"].startswith("<string>:3 ")
    assert s["_arg_1"] == {"type": "ref", "id": "e"}
    assert s["inner"]["type"] == "conductor"
    assert d["e"]["__where__"] == '<string>:7 <emitter type="area" id="e">'


def test03_generated_keys_avoid_ids():
    d = load('<shape type="cube"/><bsdf type="diffuse" id="shape_0"/><sensor type="perspective"/>'
             '<sensor type="perspective"/>')
    assert list(d)[3:] == ["shape_1", "shape_0", "sensor", "sensor_0"]
    assert d["shape_0"]["type"] == "diffuse"


def test04_transform_order_and_ops():
    d = load('''<shape type="sphere"><transform name="to_world">
  <scale value="2"/>
  <rotate z="1" angle="90"/>
  <translate x="1" y="2" z="3"/>
</transform></shape>''')
    t = d["shape_0"]["to_world"]
    assert isinstance(t, Transform)
    # scale first, then rotate, then translate: x -> 2x -> 2y -> 2y + (1,2,3)
    assert np.allclose(t.transform_point([1, 0, 0]), [1, 4, 3])
    d = load('''<shape type="sphere"><transform name="a">
  <scale x="-1"/><translate value="1 2 3"/><rotate value="0 1 0" angle="180"/>
  <matrix value="1 0 0 0 0 1 0 0 0 0 1 5 0 0 0 1"/>
</transform>
<transform name="b"><matrix value="2 0 0 0 2 0 0 0 2"/></transform>
<transform name="c"><translate y="1"/></transform></shape>''')
    s = d["shape_0"]
    assert np.allclose(s["a"].transform_point([1, 0, 0]), [0, 2, -3 + 5])
    assert np.allclose(s["b"].matrix, np.diag([2, 2, 2, 1]))
    assert np.allclose(s["c"].translation, [0, 1, 0])


def test05_lookat_default_up():
    d = load('<sensor type="perspective"><transform name="to_world">'
             '<lookat origin="0 0 0" target="0 0 1"/></transform></sensor>')
    # Mitsuba takes coordinate_system(dir)[0] as the up vector when none is given.
    assert np.allclose(d["sensor"]["to_world"].matrix,
                       [[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def test06_defaults_and_params():
    body = '''<default name="spp" value="16"/><default name="res" value="64"/>
<sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
<film type="hdrfilm"><integer name="width" value="$resx"/><integer name="height" value="$res"/>
  <string name="label" value="$res-\\$res"/></film>'''
    d = load('<default name="resx" value="$res"/>'.join([body[:body.index("<sampler")], body[body.index("<sampler"):]]))
    assert d["sampler_0"]["sample_count"] == 16
    assert d["film_0"]["width"] == 64 and d["film_0"]["height"] == 64
    assert d["film_0"]["label"] == "64-$res"
    d = load('<default name="resx" value="$res"/>'.join([body[:body.index("<sampler")], body[body.index("<sampler"):]]),
             spp=4, res="32", resx=128)
    assert d["sampler_0"]["sample_count"] == 4
    assert (d["film_0"]["width"], d["film_0"]["height"]) == (128, 32)
    # "$res" must not eat the start of "$resx": the longest name is substituted first.
    d = load('<default name="res" value="1"/><default name="resx" value="2"/>'
             '<film type="hdrfilm"><string name="s" value="$resx $res"/></film>')
    assert d["film_0"]["s"] == "2 1"
    d = load('<integrator type="$integrator"/>', integrator="path")
    assert d["integrator"]["type"] == "path"


def test07_include_path_ref_alias(tmp_path):
    (tmp_path / "frag").mkdir()
    (tmp_path / "meshes").mkdir()
    (tmp_path / "assets").mkdir()
    (tmp_path / "meshes" / "a.obj").write_text("")
    (tmp_path / "assets" / "tex.exr").write_text("")
    (tmp_path / "frag" / "bsdfs.xml").write_text(scene(
        '<default name="inc_default" value="0.25"/>'
        '<bsdf type="diffuse" id="white"><rgb name="reflectance" value="$inc_default"/></bsdf>'
        '<shape type="obj"><string name="filename" value="meshes/a.obj"/><ref id="white"/></shape>'))
    (tmp_path / "frag" / "one.xml").write_text(
        '<bsdf version="3.0.0" type="conductor"><string name="filename" value="tex.exr"/></bsdf>')
    main = tmp_path / "main.xml"
    main.write_text(scene('''<path value="assets"/>
<include filename="frag/bsdfs.xml"/>
<shape type="sphere"><include filename="frag/one.xml" name="bsdf"/></shape>
<shape type="sphere"><ref name="bsdf" id="metal"/></shape>
<alias id="white" as="metal"/>
<float name="x" value="$inc_default"/>
<texture type="bitmap"><string name="filename" value="missing.png"/></texture>'''))
    d = load_xml(main)
    assert d["white"]["reflectance"]["value"] == [0.25] * 3
    assert d["x"] == 0.25  # defaults declared in included files stay in force
    # Filenames resolve against the main file's folder, as in Mitsuba.
    assert d["shape_0"]["filename"] == str(tmp_path / "meshes" / "a.obj")
    assert d["shape_0"]["_arg_0"] == {"type": "ref", "id": "white"}
    assert d["shape_0"]["__where__"].startswith(str(tmp_path / "frag" / "bsdfs.xml") + ":2 ")
    # An included non-scene root becomes a child; <path> folders are searched.
    assert d["shape_1"]["bsdf"]["type"] == "conductor"
    assert d["shape_1"]["bsdf"]["filename"] == str(tmp_path / "assets" / "tex.exr")
    assert d["shape_2"]["bsdf"] == {"type": "ref", "id": "white"}  # alias resolved
    assert d["texture_0"]["filename"] == "missing.png"             # left for the consumer


def test08_forward_ref_and_nested_id():
    d = load('<shape type="sphere"><ref id="later"/><bsdf type="diffuse" id="nested"/></shape>'
             '<shape type="sphere"><ref id="nested"/></shape><bsdf type="diffuse" id="later"/>')
    assert d["shape_0"]["_arg_1"]["id"] == "nested"
    assert d["shape_1"]["_arg_0"] == {"type": "ref", "id": "nested"}


def test09_spectrum_object_and_filename(tmp_path):
    (tmp_path / "s.spd").write_text("400 1\n700 1\n")
    d = load_xml_string(scene('<emitter type="area"><spectrum type="d65" name="radiance"/>'
                              '<spectrum name="x" filename="s.spd"/></emitter>'), tmp_path)
    e = d["emitter_0"]
    assert e["radiance"]["type"] == "d65" and e["radiance"]["__tag__"] == "texture"
    assert e["x"] == {"type": "spectrum", "filename": str(tmp_path / "s.spd")}


def test10_version1_upgrade():
    d = load_xml_string(scene(
        '<integrator type="path"><integer name="maxDepth" value="3"/></integrator>'
        '<bsdf type="diffuse"><rgb name="diffuseReflectance" value="0.5"/></bsdf>'
        '<bsdf type="plastic"><float name="intIOR" value="1.5"/></bsdf>'
        '<texture type="checkerboard"><float name="uscale" value="4"/></texture>',
        version="0.6.0"))
    assert d["integrator"]["max_depth"] == 3
    assert "reflectance" in d["bsdf_0"] and d["bsdf_1"]["int_ior"] == 1.5
    assert np.allclose(d["texture_0"]["to_uv"].matrix, np.diag([4, 1, 1, 1]))


def test11_doctype_and_entities_rejected():
    raises('<?xml version="1.0"?>\n<!DOCTYPE scene [<!ENTITY a "aaaa">]>\n' + scene(""),
           "DOCTYPE declarations are not allowed", "<string>:2")
    raises('<!DOCTYPE scene SYSTEM "http://example.com/x.dtd">' + scene(""), "DOCTYPE")
    raises(scene('<string name="s" value="&xxe;"/>'), "malformed XML", "undefined entity")


# ---------------------------------------------------------------------------
#   Errors: each message names the file, the line and the element
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("body, fragments", [
    ('<shape type="sphere">\n<float name="radius" value="abc"/></shape>',
     ['<string>:3', '<float name="radius">', 'could not parse floating point value "abc"']),
    ('<integrator type="path"><integer name="max_depth" value="5.0"/></integrator>',
     ['<string>:2', '<integer name="max_depth">', 'could not parse integer']),
    ('<film type="hdrfilm"><boolean name="b" value="yes"/></film>', ['<boolean name="b">', '"yes"']),
    ('<shape type="sphere"><rgb name="c" value="1 2"/></shape>', ['<rgb name="c">', '1 or 3 values']),
    ('<shape type="sphere"><point name="p" x="1"/></shape>', ['<point name="p">', 'missing required attribute "y"']),
    ('<shape type="sphere"><float value="1"/></shape>', ['<float>', 'missing required attribute "name"']),
    ('<shape id="s"/>', ['<shape id="s">', 'missing required attribute "type"']),
    ('<shape type="sphere" colour="red"/>', ['unexpected attribute "colour"']),
    ('<shape type="sphere"/>\n<foo/>', ['<string>:3', '<foo>', 'unknown element <foo>']),
    ('<translate x="1"/>', ['can only appear inside a <transform>']),
    ('<shape type="sphere"><transform name="t"><shear x="1"/></transform></shape>', ['<shear>']),
    ('<shape type="sphere"><transform name="t"><rotate angle="3"/></transform></shape>',
     ['<rotate>', 'rotation axis cannot be zero']),
    ('<shape type="sphere"><transform name="t"><rotate x="1"/></transform></shape>',
     ['missing required attribute "angle"']),
    ('<shape type="sphere"><transform name="t"><matrix value="1 2 3"/></transform></shape>',
     ['<matrix>', '16 or 9 values']),
    ('<sensor type="perspective"><transform name="t"><lookat origin="0 0 0" target="0 0 1" up="0 0 1"/>'
     '</transform></sensor>', ['<lookat>', 'invalid transform']),
    ('<bsdf type="diffuse" id="a"/>\n<bsdf type="diffuse" id="a"/>',
     ['<string>:3', 'duplicate id "a"', 'previous: <string>:2']),
    ('<shape type="sphere"><ref id="nope"/></shape>', ['<ref id="nope">', 'unresolved reference to id "nope"']),
    ('<shape type="sphere"><float name="r" value="$radius"/></shape>', ['<float name="r">', 'undefined parameter $radius']),
    ('<include filename="does-not-exist.xml"/>', ['<include>', 'not found']),
    ('<shape type="sphere"><float name="r" value="1"/><float name="r" value="2"/></shape>',
     ['duplicate property "r"']),
    ('<shape type="sphere"><float name="r" value="1"><float name="x" value="2"/></float></shape>',
     ['cannot occur inside <float>']),
    ('<shape type="sphere"><spectrum name="s" value="500:1"/></shape>', ['at least two']),
    ('<shape type="sphere"><spectrum name="s" value="600:1, 500:1"/></shape>', ['increase']),
    ('<shape type="sphere"><spectrum name="s"/></shape>', ['either "value" or "filename"']),
    ('<shape type="sphere"><path value="."/></shape>', ['<path> can only be a child of the root']),
    ('<bsdf type="twosided" id="a"><ref id="a"/></bsdf>', ['circular reference']),
    ('<scene version="3.0.0"/>', ['<scene> can only be the root']),
    ('<alias id="nothing" as="x"/>', ['alias source id "nothing" not found']),
])
def test12_errors(body, fragments):
    raises(scene(body), *fragments)


def test13_errors_in_files(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text(scene('<sensor type="perspective">\n  <float name="fov" value="4O"/>\n</sensor>'))
    with pytest.raises(SceneError) as ei:
        load_xml(bad)
    e = ei.value
    assert (e.file, e.line, e.element) == (str(bad), 3, '<float name="fov">')
    assert str(e).startswith(f'{bad}:3: <float name="fov">: could not parse')
    # An error inside an included file names that file, and the include.
    (tmp_path / "inc.xml").write_text(scene('\n<shape type="sphere"><ref id="x"/></shape>'))
    main = tmp_path / "main.xml"
    main.write_text(scene('<include filename="inc.xml"/>'))
    with pytest.raises(SceneError, match=r"inc\.xml:3: <ref id=\"x\">: unresolved"):
        load_xml(main)
    (tmp_path / "broken.xml").write_text('<scene version="3.0.0">\n<shape type="sphere">\n</scene>')
    with pytest.raises(SceneError, match=r"broken\.xml:3: malformed XML: mismatched tag"):
        load_xml(tmp_path / "broken.xml")
    (tmp_path / "noversion.xml").write_text('<scene/>')
    with pytest.raises(SceneError, match='missing required attribute "version"'):
        load_xml(tmp_path / "noversion.xml")
    (tmp_path / "loop.xml").write_text(scene('<include filename="loop.xml"/>'))
    with pytest.raises(SceneError, match="nested deeper"):
        load_xml(tmp_path / "loop.xml")


def test13b_bad_spectrum_names_file_and_line(tmp_path):
    bad = tmp_path / "spectrum.xml"
    bad.write_text(scene('<bsdf type="diffuse">\n'
                         '  <spectrum name="reflectance" value="400:0.5, 500"/>\n</bsdf>'))
    with pytest.raises(SceneError) as ei:
        load_xml(bad)
    e = ei.value
    assert (e.file, e.line, e.element) == (str(bad), 3, '<spectrum name="reflectance">')
    assert str(e) == (f'{bad}:3: <spectrum name="reflectance">: '
                      'invalid spectrum entry "500" (expected wavelength:value)')


def test14_unused_and_bad_params():
    raises(scene(""), "not used by the scene: spp=4", spp=4)
    with pytest.raises(TypeError):
        load("", spp=[1])


def test14b_missing_path_folder_warns():
    # Mitsuba rejects the file; gptrace warns, since the folder cannot match anything.
    with pytest.warns(UserWarning, match=r'<string>:2: <path> folder "nowhere" not found'):
        d = load('<path value="nowhere"/><shape type="cube"/>')
    assert d["shape_0"]["type"] == "cube"


# ---------------------------------------------------------------------------
#   The real scenes, against Mitsuba's own parser
# ---------------------------------------------------------------------------

REAL = [
    ("mi-cbox/scenes/cbox/cbox.xml", {}),
    ("mi-cbox/scenes/cbox/cbox-rgb.xml", {"spp": 8, "res": 48}),
    ("bitterli-cornell-box/scenes/cornell-box/scene.xml", {"integrator": "path", "resx": 40, "resy": 30}),
    ("mi-docs-veach-mis/docs/scenes/integrator_direct_both.xml", {"spp": 3}),
    ("mi-tut-teapot/scenes/simple.xml", {}),
    ("mi-matpreview/scenes/matpreview/matpreview.xml", {"width": 64, "height": 48}),
]


@pytest.fixture(scope="module")
def mi():
    import gptrace  # noqa: F401  (picks the libLLVM before Mitsuba loads)
    mi = pytest.importorskip("mitsuba")
    mi.set_variant("llvm_ad_rgb")
    return mi


def to_mitsuba(mi, v):
    """Our dict as mitsuba.load_dict wants it: metadata stripped, Transforms converted."""
    if isinstance(v, dict):
        return {k: to_mitsuba(mi, x) for k, x in v.items() if not k.startswith("__")}
    if isinstance(v, Transform):
        return mi.ScalarTransform4f(v.matrix.tolist())
    return v


def arr(v):
    # Only transforms qualify: Dr.Jit arrays have an unrelated ".matrix" attribute.
    is_transform = hasattr(v, "inverse_transpose")
    return np.array(v.matrix if is_transform else v, dtype=np.float64).squeeze()


def same_params(mi, a, b, what):
    pa, pb = mi.traverse(a), mi.traverse(b)
    assert sorted(pa.keys()) == sorted(pb.keys()), what
    for k in pa.keys():
        x, y = arr(pa[k]), arr(pb[k])
        assert x.shape == y.shape and np.allclose(x, y, rtol=1e-6, atol=1e-6), f"{what}: {k}"


def objects(d, tag):
    return [v for v in d.values() if isinstance(v, dict) and v.get("__tag__") == tag]


def child(d, tag):
    return next(v for v in d.values() if isinstance(v, dict) and v.get("__tag__") == tag)


def x_fov(sensor, size):
    """Mitsuba's parse_fov for the fov_axis values the scenes use."""
    fov, axis = sensor["fov"], sensor.get("fov_axis", "x")
    aspect = size[0] / size[1]
    if axis == "smaller":
        axis = "y" if aspect > 1 else "x"
    if axis == "larger":
        axis = "x" if aspect > 1 else "y"
    if axis == "y":
        return math.degrees(2 * math.atan(math.tan(math.radians(fov) / 2) * aspect))
    return fov


@pytest.mark.skipif(not SCENES.is_dir(), reason="shared scenes not present")
@pytest.mark.parametrize("rel, params", REAL, ids=[r[0].split("/")[-1] for r in REAL])
def test15_real_scene_matches_mitsuba(mi, rel, params):
    # Every <path> folder exists (the veach scene's common/ is kept, empty), so both
    # parsers read the files from any working directory, without a warning.
    path = str(SCENES / rel)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ours = load_xml(path, **params)
    ref = mi.load_file(path, optimize=False, **params)

    # Raw values of our dict against Mitsuba's objects.
    sensor = child(ours, "sensor")
    film, sampler = child(sensor, "film"), child(sensor, "sampler")
    ref_sensor = ref.sensors()[0]
    assert np.allclose(sensor["to_world"].matrix, arr(ref_sensor.world_transform()), atol=1e-5)
    size = [film.get("width", 768), film.get("height", 576)]
    assert size == list(ref_sensor.film().size())
    assert sampler["sample_count"] == ref_sensor.sampler().sample_count()
    if "fov" in sensor:
        assert np.isclose(x_fov(sensor, size), arr(mi.traverse(ref_sensor)["x_fov"]), rtol=1e-5)
    shapes = objects(ours, "shape")
    assert len(shapes) == len(ref.shapes())
    for s, rs in zip(shapes, ref.shapes()):
        rp = mi.traverse(rs)
        if "to_world" in rp and "to_world" in s:  # spheres may use center/radius
            assert np.allclose(s["to_world"].matrix, arr(rp["to_world"]), atol=1e-5)
    ref_all = mi.traverse(ref)
    for b in objects(ours, "bsdf"):
        key = f'{b.get("id")}.reflectance.value'
        if b.get("reflectance", {}).get("type") == "rgb" and key in ref_all:
            assert np.allclose(b["reflectance"]["value"], arr(ref_all[key]), atol=1e-6)
    integrator = child(ours, "integrator")
    if "max_depth" in integrator:
        assert f"max_depth = {integrator['max_depth'] % 2**32}" in str(ref.integrator())

    # Round trip: Mitsuba builds the same scene from our dict as from the file.
    mine = mi.load_dict(to_mitsuba(mi, ours), optimize=False)
    assert str(mine.integrator()) == str(ref.integrator())
    same_params(mi, mine.sensors()[0], ref_sensor, "sensor")
    assert len(mine.emitters()) == len(ref.emitters())
    for i, (a, b) in enumerate(zip(mine.shapes(), ref.shapes())):
        same_params(mi, a, b, f"shape {i}")
    for i, (a, b) in enumerate(zip(mine.emitters(), ref.emitters())):
        same_params(mi, a, b, f"emitter {i}")


@pytest.mark.skipif(not SCENES.is_dir(), reason="shared scenes not present")
def test16_real_scene_overrides():
    cbox = SCENES / "mi-cbox/scenes/cbox/cbox.xml"
    d = load_xml(cbox)
    film = child(d["sensor"], "film")
    assert (film["width"], child(d["sensor"], "sampler")["sample_count"]) == (256, 128)
    d = load_xml(cbox, spp=5, res=32, max_depth="3")
    assert child(d["sensor"], "sampler")["sample_count"] == 5
    assert child(d["sensor"], "film")["width"] == 32 and d["integrator"]["max_depth"] == 3
    d = load_xml(SCENES / "bitterli-cornell-box/scenes/cornell-box/scene.xml",
                 integrator="path", resx=20, resy=10)
    film = child(d["sensor"], "film")
    assert (film["width"], film["height"]) == (20, 10) and d["integrator"]["type"] == "path"
    # <include>: cbox-rgb's parts come from fragments/, its meshes from the main folder.
    d = load_xml(SCENES / "mi-cbox/scenes/cbox/cbox-rgb.xml")
    assert d["shape_0"]["filename"] == str(SCENES / "mi-cbox/scenes/cbox/meshes/cbox_luminaire.obj")
    assert d["shape_0"]["_arg_1"] == {"type": "ref", "id": "area-emitter"}
    assert os.path.isfile(d["shape_7"]["filename"])
