"""The ``thinlens`` camera: its rays against Mitsuba's on random film and aperture
samples, its focal plane, a χ² test of its aperture sampling, and its bad input."""
import numpy as np
import pytest

from gptrace.backend import Array2f
from gptrace.core.transform import look_at
from gptrace.loader import load_plugin

from ..adapters import ALPHA
from ..agreement import assert_agree
from ..chi2 import chi2_planar
from .helpers import assert_rays_agree, both, ours, samples, xml_error

TO_WORLD = look_at([1.5, 2.0, -3.0], [0.2, 0.1, 0.4], [0.2, 1.0, 0.1]).matrix


def film(w, h):
    return {"type": "hdrfilm", "width": w, "height": h, "rfilter": {"type": "box"}}


CASES = {  # name -> the sensor dict
    "focused": {"type": "thinlens", "aperture_radius": 0.3, "focus_distance": 2.5, "fov": 50,
                "near_clip": 0.1, "far_clip": 100.0, "to_world": TO_WORLD, "film": film(64, 48)},
    "fov-y-default-focus": {"type": "thinlens", "aperture_radius": 0.05, "fov": 30,
                            "fov_axis": "y", "film": film(48, 64)},
    "focal-length": {"type": "thinlens", "aperture_radius": 1.0, "focus_distance": 0.5,
                     "focal_length": "35mm", "to_world": TO_WORLD, "film": film(40, 40)},
}


@pytest.mark.parametrize("name", CASES)
def test01_rays_match_mitsuba(mi, name):
    """Origins, directions, lengths and weights of 4096 random film and aperture samples.
    Largest differences measured (AMD EPYC, AVX2): origin 4.8e-7, direction 2.4e-7,
    maxt 2.9e-7 relative; the tolerances leave a 40x margin for other CPUs."""
    a, b, _, _ = both(mi, {"camera": CASES[name]})
    assert_rays_agree(a, b)


def test02_focal_plane_is_sharp():
    """Every ray of one film sample meets the pinhole ray of that sample at local depth
    ``focus_distance``, whatever the aperture sample."""
    d = CASES["focused"]
    lens = load_plugin(d)
    pinhole = load_plugin({k: v for k, v in d.items() if k not in ("aperture_radius",
                                                                  "focus_distance")}
                          | {"type": "perspective"})
    film_uv, aperture = samples(2048, 3)
    rays = ours(lens, film_uv, aperture)
    ref = ours(pinhole, film_uv, aperture)
    R, t = TO_WORLD[:3, :3], TO_WORLD[:3, 3]

    def at_focus(o, dirs):
        lo, ld = (o - t) @ R, dirs @ R   # local coordinates
        return o + dirs * ((d["focus_distance"] - lo[:, 2]) / ld[:, 2])[:, None]

    assert_agree(at_focus(rays["o"], rays["d"]), at_focus(ref["o"], ref["d"]), atol=2e-5,
                 what="in-focus point")


def test03_aperture_sampling_chi2():
    """The points where the rays cross the lens plane (local z = 0), in units of the
    aperture radius, are uniform on the unit disk (density 1/π). Measured p = 0.84 (AMD
    EPYC, AVX2)."""
    d = CASES["focused"]
    lens = load_plugin(d)
    R, t, r = TO_WORLD[:3, :3], TO_WORLD[:3, 3], d["aperture_radius"]

    def sample(u):
        n = len(np.asarray(u.x))
        film_uv = np.random.default_rng(5).random((2, n))
        rays = ours(lens, film_uv, np.stack([np.asarray(u.x), np.asarray(u.y)]))
        lo, ld = (rays["o"] - t) @ R, rays["d"] @ R
        p = lo - ld * (lo[:, 2] / ld[:, 2])[:, None]
        return Array2f(p[:, 0] / r, p[:, 1] / r)

    def pdf(p):
        x, y = np.asarray(p.x), np.asarray(p.y)
        return np.where(x * x + y * y <= 1.0, 1.0 / np.pi, 0.0)

    assert chi2_planar(sample, pdf, ((-1.0, 1.0), (-1.0, 1.0)), n=100_000) > ALPHA


@pytest.mark.parametrize("body,expected", [
    ('<sensor type="thinlens"><float name="fov" value="40"/></sensor>',
     ["<string>:2", '<sensor type="thinlens">', "missing required parameter 'aperture_radius'"]),
    ('<sensor type="thinlens"><float name="aperture_radius" value="-0.1"/></sensor>',
     ["<string>:2", '<sensor type="thinlens">', "aperture_radius must not be negative",
      "-0.1"]),
    (('<sensor type="thinlens"><float name="aperture_radius" value="0.1"/>\n'
     '<float name="focus_distance" value="-2"/></sensor>'),
     ["<string>:2", "focus_distance must be positive", "-2"]),
    (('<sensor type="thinlens"><float name="aperture_radius" value="0.1"/>\n'
     '<float name="fov" value="190"/></sensor>'),
     ["<string>:2", "fov must lie in (0, 180)", "190"]),
    (('<sensor type="thinlens"><float name="aperture_radius" value="0.1"/>\n'
     '<transform name="to_world"><scale value="2"/></transform></sensor>'),
     ["<string>:2", "to_world must not scale"]),
    (('<sensor type="thinlens"><float name="aperture_radius" value="0.1"/>\n'
     '<float name="principal_point_offset_x" value="0.1"/></sensor>'),
     ["<string>:2", "unsupported parameter(s) 'principal_point_offset_x'"]),
])
def test04_bad_input(body, expected):
    """Each message names the file, the line, the element and the value."""
    xml_error(body, expected)


def test05_zero_aperture_warns_and_becomes_epsilon():
    """As Mitsuba: a zero radius becomes float32's epsilon, with a warning."""
    with pytest.warns(UserWarning, match="zero aperture radius"):
        lens = load_plugin({"type": "thinlens", "aperture_radius": 0.0})
    assert lens.aperture_radius == 2.0 ** -24
