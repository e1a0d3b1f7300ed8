"""The sensors' shutter (``shutter_open``, ``shutter_close``) as Mitsuba 3.9.1 reads it:
an open shutter draws the ray's time as the path's next 1D sample, after the film and
aperture samples, and changes nothing else (no Mitsuba 3.9.1 scene moves); a shutter
that closes before it opens is refused, as Mitsuba refuses it. Also the film's
``banner``, which Mitsuba reads and ignores."""
import numpy as np
import pytest

from gptrace.backend import Array3f, Bool
from gptrace.loader import load_dict
from gptrace.render.loop import trace_pass
from gptrace.render.passes import PassSpec

from .helpers import xml_error


class FirstDraws:
    """An integrator whose radiance is the path's next two 1D samples (and 0)."""

    def sample(self, scene, sampler, ray):
        a, b = sampler.next_1d(), sampler.next_1d()
        return Array3f(a, b, 0.0), Bool(True)


def first_draws(sensor: dict) -> np.ndarray:
    """(pixels, 2): each pixel's two draws after the camera's, at 1 spp."""
    film = {"type": "hdrfilm", "width": 6, "height": 4, "rfilter": {"type": "box"}}
    scene = load_dict({"type": "scene", "sensor": {**sensor, "film": film}})
    scene.integrator = FirstDraws()
    sums = trace_pass(scene, PassSpec(0, 3, 1, 0), freeze=False).buffers[0].reshape(-1, 4)
    return sums[:, :2] / sums[:, 3:]


@pytest.mark.parametrize("sensor", [{"type": "perspective"},
                                    {"type": "thinlens", "aperture_radius": 0.1}])
def test01_an_open_shutter_takes_one_sampler_dimension(sensor):
    """With the shutter open for a while, the integrator's first draw is the one that
    came second without it: the time sample sits between the camera's samples and the
    path's, as in Mitsuba's render_sample. A shutter open for no time draws nothing."""
    closed = first_draws(sensor)
    assert np.array_equal(first_draws({**sensor, "shutter_open": 0.4, "shutter_close": 0.4}),
                          closed)
    opened = first_draws({**sensor, "shutter_open": 0.2, "shutter_close": 0.7})
    assert np.array_equal(opened[:, 0], closed[:, 1])
    assert not np.array_equal(opened[:, 0], closed[:, 0])


def test02_the_image_does_not_depend_on_the_shutter(mi):
    """A scene with an open shutter renders as Mitsuba's, whose time moves nothing
    either: the same image mean within 4 standard errors of the two renderers' passes."""
    from gptrace.render import render
    scene = {"type": "scene",
             "sensor": {"type": "perspective", "shutter_open": -0.5, "shutter_close": 2.0,
                        "film": {"type": "hdrfilm", "width": 16, "height": 16}},
             "ball": {"type": "sphere", "bsdf": {"type": "diffuse"}},
             "light": {"type": "constant"}, "integrator": {"type": "path"}}
    ours = load_dict(scene)
    theirs = mi.load_dict(scene)
    a = [render(ours, spp=64, seed=s, min_passes=1).image.mean() for s in range(8)]
    b = [float(np.mean(np.asarray(mi.render(theirs, spp=64, seed=s)))) for s in range(8)]
    se = np.hypot(np.std(a, ddof=1), np.std(b, ddof=1)) / np.sqrt(8)
    assert abs(np.mean(a) - np.mean(b)) < 4 * se + 1e-6, (np.mean(a), np.mean(b), se)


def test03_a_shutter_that_closes_before_it_opens_is_refused():
    xml_error('<sensor type="perspective"><float name="shutter_open" value="0.5"/>'
              '<float name="shutter_close" value="0.2"/></sensor>',
              ["<string>:2", "sensor 'perspective'", "'shutter_close' 0.2",
               "'shutter_open' 0.5"])


def test04_the_film_banner_is_read_and_ignored():
    scene = load_dict({"type": "scene", "sensor": {
        "type": "perspective", "film": {"type": "hdrfilm", "banner": False}}})
    assert scene.film.size == (768, 576)


def test05_the_light_tracer_draws_the_time_first():
    """``ptracer`` draws the time as a light path's first sample where the shutter is
    open (Mitsuba's ptracer): its image changes sample by sample and keeps its mean
    (within 4 standard errors of 8 renders each)."""
    from gptrace.loader import load_file, load_plugin
    from gptrace.render import render
    from gptrace.validation.suite import SCENES

    def means(open_time):
        scene = load_file(SCENES / "rect-light.xml", res=16)
        scene.integrator = load_plugin({"type": "ptracer"}, "integrator")
        scene.camera.shutter_open_time = open_time
        images = [render(scene, spp=16, seed=s, min_passes=1).image for s in range(8)]
        return images, [im.mean() for im in images]

    closed, a = means(0.0)
    opened, b = means(0.5)
    assert not np.array_equal(closed[0], opened[0])
    se = np.hypot(np.std(a, ddof=1), np.std(b, ddof=1)) / np.sqrt(8)
    assert abs(np.mean(a) - np.mean(b)) < 4 * se, (np.mean(a), np.mean(b), se)
