"""The ``orthographic`` camera: its rays against Mitsuba's on random film samples
(extents set by a scaling ``to_world``), its image extent, and its bad input."""
import numpy as np
import pytest

from gptrace.core.transform import look_at
from gptrace.loader import load_plugin

from .helpers import assert_rays_agree, both, ours, samples, xml_error

LOOK = look_at([1.0, 2.0, 3.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]).matrix


def film(w, h):
    return {"type": "hdrfilm", "width": w, "height": h, "rfilter": {"type": "box"}}


CASES = {
    "scaled": {"type": "orthographic", "near_clip": 0.5, "far_clip": 50.0,
               "to_world": LOOK @ np.diag([2.0, 3.0, 1.5, 1.0]), "film": film(64, 48)},
    "default": {"type": "orthographic", "film": film(32, 48)},
}


@pytest.mark.parametrize("name", CASES)
def test01_rays_match_mitsuba(mi, name):
    """Largest differences measured (AMD EPYC, AVX2): origin 4.8e-7, direction 6e-8,
    maxt 0; tolerances as the perspective camera's."""
    a, b, _, _ = both(mi, {"camera": CASES[name]})
    assert_rays_agree(a, b, maxt_rtol=1e-6)


def test02_extent_and_orientation():
    """The film's corners map to local (±1, ±1/aspect) scaled by to_world: the top-left
    corner (u, v) = (0, 0) is the local +x (left), +y (top) corner; rays are parallel."""
    cam = load_plugin(CASES["scaled"])
    film_uv = np.array([[0.0, 1.0, 0.5], [0.0, 1.0, 0.5]])
    rays = ours(cam, film_uv, film_uv)
    local = (rays["o"] - LOOK[:3, 3]) @ LOOK[:3, :3]
    aspect = 64 / 48
    np.testing.assert_allclose(local, [[2.0, 3.0 / aspect, 0.75], [-2.0, -3.0 / aspect, 0.75],
                                       [0.0, 0.0, 0.75]], atol=1e-5)
    np.testing.assert_allclose(rays["d"], np.tile(LOOK[:3, 2], (3, 1)), atol=1e-6)


def test03_resized_film_keeps_the_horizontal_extent():
    cam = load_plugin(CASES["default"])
    cam.set_film_size(64, 16)
    rays = ours(cam, *samples(8, 2))
    assert np.all(np.abs(rays["o"][:, 0]) <= 1) and np.all(np.abs(rays["o"][:, 1]) <= 0.25)


@pytest.mark.parametrize("body,expected", [
    ('<sensor type="orthographic"><float name="near_clip" value="-1"/></sensor>',
     ["<string>:2", '<sensor type="orthographic">', "need 0 < near_clip < far_clip", "-1"]),
    ('<sensor type="orthographic"><float name="fov" value="30"/></sensor>',
     ["<string>:2", "unsupported parameter(s) 'fov'"]),
    (('<sensor type="orthographic"><transform name="to_world">'
     '<matrix value="1 0 0 0 0 1 0 0 0 0 0 0 0 0 0 1"/></transform></sensor>'),
     ["<string>:2", "<matrix>", "transform matrix is singular"]),
])
def test04_bad_input(body, expected):
    xml_error(body, expected)
