"""The ``radiancemeter`` and the ``irradiancemeter``: their rays and weights against
Mitsuba's, χ² tests of the irradiance meter's positions and directions, and bad input."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f, dr
from gptrace.core.ray import RAY_EPSILON
from gptrace.core.transform import look_at
from gptrace.loader import load_dict

from ..adapters import ALPHA
from ..chi2 import chi2_directions, chi2_planar
from .helpers import assert_rays_agree, both, ours, xml_error

LOOK = look_at([1.0, 2.0, 3.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]).matrix
ONE_PIXEL = {"type": "hdrfilm", "width": 1, "height": 1, "rfilter": {"type": "box"}}
METER = {"type": "irradiancemeter", "film": ONE_PIXEL}

CASES = {
    "radiancemeter-origin-direction": {"m": {"type": "radiancemeter", "origin": [1, 2, 3],
                                             "direction": [-0.3, 0.2, -1.0], "film": ONE_PIXEL}},
    "radiancemeter-to-world": {"m": {"type": "radiancemeter", "to_world": LOOK,
                                     "film": ONE_PIXEL}},
    # Shapes whose position sampling maps the film sample as Mitsuba's does (a mesh's
    # picks its triangle with the other coordinate: tests/shapes compares densities).
    "irradiancemeter-sphere": {"s": {"type": "sphere", "center": [0.3, 0.2, -0.1],
                                     "radius": 0.7, "sensor": METER}},
    "irradiancemeter-sphere-flipped": {"s": {"type": "sphere", "flip_normals": True,
                                             "sensor": METER}},
    "irradiancemeter-disk": {"s": {"type": "disk", "sensor": METER,
                                   "to_world": LOOK @ np.diag([2.0, 0.5, 1.0, 1.0])}},
}


@pytest.mark.parametrize("name", CASES)
def test01_rays_match_mitsuba(mi, name):
    """Largest differences measured (AMD EPYC, AVX2): origin 6.4e-7, direction 4.8e-7,
    weight 8.7e-8 (π in float32); the tolerances leave a 30x margin."""
    a, b, _, _ = both(mi, CASES[name])
    assert_rays_agree(a, b, maxt_rtol=1e-6)


def test02_one_pixel_stays_one_pixel():
    meter = load_dict({"type": "scene", **CASES["radiancemeter-to-world"]}).sensors[0]
    with pytest.raises(ValueError, match="films of 1 x 1 pixels"):
        meter.set_film_size(2, 2)
    assert meter.film.size == (1, 1)


def _rectangle_meter():
    """An irradiance meter on a 4 x 1 rectangle (two triangles) facing along LOOK's +z,
    and that rectangle's local frame (columns x, y, z) and centre."""
    m = LOOK @ np.diag([2.0, 0.5, 1.0, 1.0])
    scene = load_dict({"type": "scene", "r": {"type": "rectangle", "to_world": m,
                                              "sensor": METER}})
    return scene.sensors[0], m


def test03_positions_chi2():
    """The film sample picks points uniform by area on the shape (density 1/4 on the
    rectangle's local [-1, 1]²). Measured p = 0.83 (AMD EPYC, AVX2)."""
    meter, m = _rectangle_meter()
    inverse = np.linalg.inv(m)

    def sample(u):
        n = len(np.asarray(u.x))
        aperture = np.random.default_rng(7).random((2, n))
        rays = ours(meter, np.stack([np.asarray(u.x), np.asarray(u.y)]), aperture)
        p = rays["o"] - rays["d"] * RAY_EPSILON   # back onto the surface
        local = p @ inverse[:3, :3].T + inverse[:3, 3]
        return Array2f(local[:, 0], local[:, 1])

    def pdf(p):
        return np.where((np.abs(np.asarray(p.x)) <= 1) & (np.abs(np.asarray(p.y)) <= 1),
                        0.25, 0.0)

    assert chi2_planar(sample, pdf, ((-1.0, 1.0), (-1.0, 1.0)), n=100_000) > ALPHA


def test04_directions_chi2():
    """The aperture sample picks directions cosine-weighted about the shape's normal
    (density cos θ / π on the front hemisphere); the weight is π. Measured p = 0.65 (AMD
    EPYC, AVX2)."""
    meter, m = _rectangle_meter()
    normal = m[:3, 2] / np.linalg.norm(m[:3, 2])
    rays = ours(meter, np.full((2, 4), 0.5), np.full((2, 4), 0.25))
    assert np.all(rays["weight"] == np.pi)

    def sample(u):
        n = len(np.asarray(u.x))
        film = np.random.default_rng(8).random((2, n))
        d = ours(meter, film, np.stack([np.asarray(u.x), np.asarray(u.y)]))["d"]
        return Array3f(*d.T)

    def pdf(d):
        cos = d.x * normal[0] + d.y * normal[1] + d.z * normal[2]
        return dr.maximum(cos, 0.0) / np.pi

    assert chi2_directions(sample, pdf, n=100_000) > ALPHA


@pytest.mark.parametrize("body,expected", [
    (('<sensor type="radiancemeter"><film type="hdrfilm"><integer name="width" value="2"/>'
     '<integer name="height" value="1"/></film></sensor>'),
     ["<string>:2", '<sensor type="radiancemeter">', "films of 1 x 1 pixels", "2 x 1"]),
    ('<sensor type="radiancemeter"><point name="origin" value="0, 0, 1"/></sensor>',
     ["<string>:2", "give both 'origin' and 'direction'"]),
    (('<sensor type="radiancemeter"><point name="origin" value="0, 0, 1"/>\n'
     '<vector name="direction" value="0, 0, 0"/>\n<film type="hdrfilm">'
     '<integer name="width" value="1"/><integer name="height" value="1"/></film></sensor>'),
     ["<string>:2", "'direction' must not be the zero vector", "[0.0, 0.0, 0.0]"]),
    (('<shape type="sphere"><sensor type="irradiancemeter">\n'
     '<transform name="to_world"><translate x="1"/></transform></sensor></shape>'),
     ["<string>:2", '<sensor type="irradiancemeter">', "'to_world' transform is not allowed"]),
    ('<sensor type="irradiancemeter"/>',
     ["<string>:2", '<sensor type="irradiancemeter">', "must be nested in the shape"]),
])
def test05_bad_input(body, expected):
    xml_error(body, expected)
