"""Fuzzing the scene loaders: mutated real scene files and scene dicts end in a correct
load or a ``SceneError``, never another exception, a hang or an absurd allocation.

Short, derandomized budgets (CI); ``benchmarks/fuzz.py`` runs the long campaign with the
same mutators (``fuzzing.py``), and ``docs/reliability.md`` holds its figures.
"""
import pytest
from hypothesis import given
from hypothesis import strategies as st

from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_file
from gptrace.readers.xml import load_xml

from . import fuzzing
from .fuzzing import fuzz


@fuzz(100)
@given(scene=st.sampled_from(fuzzing.XML_SCENES), rng=st.randoms(use_true_random=False))
def test01_mutated_scene_files(tmp_path, scene, rng):
    """Attributes dropped, values nan/inf/1e39/negative/huge/garbage, elements moved,
    duplicated, deleted, retagged, retyped or nested 400 deep, references made circular,
    the file including itself, the text truncated or a character changed."""
    text = fuzzing.mutate_xml(scene.read_text(), rng, self_name="fuzz.xml")
    path = fuzzing.write_mutated_scene(scene, text, tmp_path)
    fuzzing.must_load_or_refuse(lambda: load_file(path))


_DICTS = {}


@fuzz(60)
@given(scene=st.sampled_from(fuzzing.XML_SCENES), rng=st.randoms(use_true_random=False))
def test02_mutated_scene_dicts(scene, rng):
    """The dicts of real scenes with values replaced by nan, inf, huge numbers, None,
    strings, lists, bytes or arbitrary objects, entries deleted, types changed, plugins
    moved, references and dicts made circular, keys that are not strings."""
    if scene not in _DICTS:
        _DICTS[scene] = load_xml(scene)
    d = fuzzing.mutate_dict(_DICTS[scene], rng)
    fuzzing.must_load_or_refuse(lambda: load_dict(d))


def _scene(tmp_path, name, body):
    p = tmp_path / name
    p.write_text(f'<scene version="3.0.0">{body}</scene>')
    return p


def test03_include_loops_and_depth(tmp_path, monkeypatch):
    """A file including itself, two including each other, and a chain one deeper than
    the limit are refused naming the limit; GPTRACE_MAX_INCLUDE_DEPTH moves it."""
    _scene(tmp_path, "self.xml", '<include filename="self.xml"/>')
    _scene(tmp_path, "a.xml", '<include filename="b.xml"/>')
    _scene(tmp_path, "b.xml", '<include filename="a.xml"/>')
    for name in ("self.xml", "a.xml"):
        with pytest.raises(SceneError, match="includes nested deeper than 15"):
            load_xml(tmp_path / name)
    for i in range(4):
        _scene(tmp_path, f"c{i}.xml", f'<include filename="c{i + 1}.xml"/>')
    _scene(tmp_path, "c4.xml", "")
    load_xml(tmp_path / "c0.xml")
    monkeypatch.setenv("GPTRACE_MAX_INCLUDE_DEPTH", "3")
    with pytest.raises(SceneError, match="deeper than 3 .*GPTRACE_MAX_INCLUDE_DEPTH"):
        load_xml(tmp_path / "c0.xml")


def test04_reference_cycles(tmp_path):
    """A texture that references itself, two that reference each other (XML), and a
    dict that contains itself."""
    tex = ('<texture type="checkerboard" id="t"><ref name="color0" id="{0}"/></texture>'
           '<texture type="checkerboard" id="u"><ref name="color0" id="{1}"/></texture>'
           '<shape type="sphere"><bsdf type="diffuse"><ref name="reflectance" id="t"/>'
           '</bsdf></shape>')
    for ids in (("t", "u"), ("u", "t")):
        with pytest.raises(SceneError, match="circular reference"):
            load_file(_scene(tmp_path, "cycle.xml", tex.format(*ids)))
    d = {"type": "scene", "shape": {"type": "sphere"}}
    d["shape"]["again"] = d["shape"]
    with pytest.raises(SceneError, match="contains itself"):
        load_dict(d)
    with pytest.raises(SceneError, match="'type' must be a string"):
        load_dict({"type": "scene", "s": {"type": ["sphere"]}})


def test05_limits_protect_the_machine(tmp_path, monkeypatch):
    """An absurd film is refused before anything is allocated, naming the variable
    that moves the limit; deep nesting is refused before Python's recursion limit."""
    film = ('<sensor type="perspective"><film type="hdrfilm">'
            '<integer name="width" value="{0}"/><integer name="height" value="{0}"/>'
            '</film></sensor>')
    with pytest.raises(SceneError, match="GPTRACE_MAX_FILM_PIXELS"):
        load_file(_scene(tmp_path, "film.xml", film.format(100000)))
    monkeypatch.setenv("GPTRACE_MAX_FILM_PIXELS", "100")
    with pytest.raises(SceneError, match="256 pixels in a film is more than the limit of 100"):
        load_file(_scene(tmp_path, "film.xml", film.format(16)))
    deep = "<bsdf type='twosided'>" * 80 + "</bsdf>" * 80
    with pytest.raises(SceneError, match="nested deeper than 64"):
        load_xml(_scene(tmp_path, "deep.xml", f"<shape type='sphere'>{deep}</shape>"))
    d = inner = {"type": "twosided"}
    for _ in range(80):
        inner["bsdf"] = {"type": "twosided"}
        inner = inner["bsdf"]
    with pytest.raises(SceneError, match="nested deeper than 64"):
        load_dict({"type": "scene", "s": {"type": "sphere", "b": d}})
