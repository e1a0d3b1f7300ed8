"""Samplers, films and reconstruction filters declared at the top level with an id and
referenced from a sensor (or, for a filter, from a film), in XML (``<ref id="..."/>``)
and in the dict interface (``{"type": "ref", "id": ...}``), as Mitsuba reads them."""
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_dict
from gptrace.readers.xml import load_xml_string

from .helpers import xml_error

XML = """<scene version="3.0.0">
    <sampler type="stratified" id="samples"><integer name="sample_count" value="9"/></sampler>
    <rfilter type="tent" id="soft"><float name="radius" value="0.75"/></rfilter>
    <film type="hdrfilm" id="small">
        <integer name="width" value="12"/><integer name="height" value="7"/>
        <ref id="soft"/>
    </film>
    <sensor type="perspective"><ref id="samples"/><ref id="small"/></sensor>
    <sensor type="thinlens">
        <float name="aperture_radius" value="0.1"/>
        <ref name="sampler" id="samples"/>
        <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/>
            <ref id="soft"/></film>
    </sensor>
</scene>
"""

DICT = {
    "type": "scene",
    "samples": {"type": "stratified", "sample_count": 9},
    "soft": {"type": "tent", "radius": 0.75},
    "small": {"type": "hdrfilm", "width": 12, "height": 7, "rfilter": {"type": "ref", "id": "soft"}},
    "camera": {"type": "perspective", "sampler": {"type": "ref", "id": "samples"},
               "film": {"type": "ref", "id": "small"}},
    "lens": {"type": "thinlens", "aperture_radius": 0.1,
             "sampler": {"type": "ref", "id": "samples"},
             "film": {"type": "hdrfilm", "width": 4, "height": 4,
                      "rfilter": {"type": "ref", "id": "soft"}}},
}


def _summary(sensors):
    return [(type(s.sampler).__name__, s.sampler.sample_count, tuple(s.film.size),
             type(s.film.rfilter).__name__, s.film.rfilter.radius) for s in sensors]


def _mitsuba_summary(scene):
    return [(s.sampler().sample_count(), tuple(int(x) for x in s.film().size()),
             s.film().rfilter().radius()) for s in scene.sensors()]


@pytest.mark.parametrize("form", ["xml", "dict"])
def test01_referenced_plugins_as_mitsuba(mi, form):
    """Both sensors get the referenced sampler (each its own instance, sized to its own
    film) and the filter; the first the referenced film."""
    ours = load_dict(load_xml_string(XML) if form == "xml" else DICT)
    ref = mi.load_string(XML) if form == "xml" else mi.load_dict(DICT)
    got = _summary(ours.sensors)
    assert got == [("StratifiedSampler", 9, (12, 7), "TentFilter", 0.75),
                   ("StratifiedSampler", 9, (4, 4), "TentFilter", 0.75)]
    assert [(g[1], g[2], g[4]) for g in got] == _mitsuba_summary(ref)
    assert ours.sensors[0].sampler is not ours.sensors[1].sampler


def test02_unused_declaration_is_an_error():
    """A top-level sampler, film or filter that nothing references would be ignored:
    it is an error that names it (Mitsuba ignores it silently)."""
    message = xml_error('<sampler type="independent" id="spare"/>')
    assert "<string>:2" in message and "the sampler 'spare' is not used" in message
    message = xml_error('<rfilter type="box" id="unused_box"/>')
    assert "the rfilter 'unused_box' is not used: nest it in a film" in message


def test03_bad_references():
    assert "reference to unknown id 'nowhere'" in str(pytest.raises(SceneError, load_dict, {
        "type": "scene", "s": {"type": "perspective", "sampler": {"type": "ref",
                                                                  "id": "nowhere"}}}).value)
    # A filter belongs to a film, not to the sensor (Mitsuba: an unreferenced property).
    message = xml_error('<rfilter type="box" id="b"/>\n<sensor type="perspective">'
                        '<ref id="b"/></sensor>')
    assert "<string>:3" in message and "unexpected nested plugin 'box'" in message
    message = xml_error('<sampler type="independent" id="a"/>\n'
                        '<sampler type="independent" id="b"/>\n'
                        '<sensor type="perspective"><ref id="a"/><ref id="b"/></sensor>')
    assert "<string>:4" in message and "only one sampler can be specified" in message
