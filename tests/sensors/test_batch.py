"""The ``batch`` sensor: its rays against Mitsuba's (sensors side by side, each on its
strip of the film), the aperture sample drawn when a sensor needs one, and bad input."""
import numpy as np
import pytest

from gptrace.core.transform import look_at
from gptrace.loader import load_plugin

from .helpers import assert_rays_agree, both, ours, xml_error


def film(w, h):
    return {"type": "hdrfilm", "width": w, "height": h, "rfilter": {"type": "box"}}


BATCH = {"type": "batch", "film": film(96, 32),
         "a": {"type": "perspective", "fov": 40, "film": film(5, 5)},
         "b": {"type": "thinlens", "aperture_radius": 0.2, "fov": 30,
               "to_world": look_at([1, 2, 3], [0, 0, 0], [0, 1, 0]).matrix},
         "c": {"type": "orthographic"}}


def test01_rays_match_mitsuba(mi):
    """Each sensor gets a 32 x 32 strip (the perspective one's own 5 x 5 film resized).
    Largest differences measured (AMD EPYC, AVX2): origin 2.4e-7, direction 1.8e-7,
    maxt 2.8e-7 relative."""
    a, b, _, _ = both(mi, {"camera": BATCH})
    assert_rays_agree(a, b)


def test02_strips_and_samples():
    batch = load_plugin(BATCH)
    assert [s.film.size for s in batch.sensors] == [(32, 32)] * 3
    assert batch.needs_aperture_sample
    batch.set_film_size(48, 16)   # as gptrace validate --res does
    assert [s.film.size for s in batch.sensors] == [(16, 16)] * 3
    with pytest.raises(ValueError, match=r"width \(47\) must be a multiple"):
        batch.set_film_size(47, 16)
    assert batch.film.size == (48, 16)   # a refused size leaves the film as it was
    assert not load_plugin({k: v for k, v in BATCH.items() if k != "b"}
                           | {"film": film(64, 32)}).needs_aperture_sample


@pytest.mark.parametrize("body,expected", [
    (('<sensor type="batch"><sensor type="perspective"/><sensor type="perspective"/>\n'
     '<film type="hdrfilm"><integer name="width" value="5"/></film></sensor>'),
     ["<string>:2", '<sensor type="batch">', "width (5) must be a multiple", "sensors (2)"]),
    ('<sensor type="batch"/>', ["<string>:2", "at least one nested sensor"]),
    ('<sensor type="batch"><shape type="sphere" name="ball"/></sensor>',
     ["<string>:2", "nested shape 'ball' carries no sensor"]),
])
def test03_bad_input(body, expected):
    xml_error(body, expected)


def test04_sensor_index_per_lane():
    """With two sensors, film sample u goes to sensor min(floor(2 u), 1) at 2 u - floor(2 u)
    (u = 1 to the last sensor at 0)."""
    batch = load_plugin({k: v for k, v in BATCH.items() if k != "b"} | {"film": film(64, 32)})
    u = np.array([[0.0, 0.25, 0.5, 0.75, 1.0], [0.5] * 5])
    local = np.array([[0.0, 0.5, 0.0, 0.5, 0.0], [0.5] * 5])
    got = ours(batch, u, u)
    pinhole, ortho = (ours(s, local, u) for s in batch.sensors)
    for k, which in enumerate([pinhole, pinhole, ortho, ortho, ortho]):
        assert np.allclose(got["o"][k], which["o"][k]) and np.allclose(got["d"][k], which["d"][k])
