"""The ``distant`` sensor: its rays against Mitsuba's for each kind of target, where they
start, and its bad input."""
import numpy as np
import pytest

from gptrace.core.transform import look_at

from .helpers import assert_rays_agree, both, xml_error

ONE_PIXEL = {"type": "hdrfilm", "width": 1, "height": 1, "rfilter": {"type": "box"}}
DIRECTION = [0.3, -1.0, 0.2]
STAGE = {"c": {"type": "cube"}, "b": {"type": "sphere", "center": [1.5, 0.2, 0.0]}}

CASES = {
    "no-target": {"type": "distant", "direction": DIRECTION},
    "point": {"type": "distant", "direction": DIRECTION, "target": [0.5, 0.1, -0.2]},
    "shape": {"type": "distant", "target": {"type": "disk", "to_world": np.diag([2.0, 2.0, 2.0, 1.0])},
              "to_world": look_at([0, 0, 0], DIRECTION, [0, 0, 1]).matrix},
}


@pytest.mark.parametrize("name", CASES)
def test01_rays_match_mitsuba(mi, name):
    """The aperture sample picks the target point. Largest differences measured (AMD
    EPYC, AVX2): origin 4.8e-7, direction 1.2e-7; the tolerances leave a 40x margin."""
    a, b, _, _ = both(mi, {"sensor": dict(CASES[name], film=ONE_PIXEL), **STAGE})
    assert_rays_agree(a, b)


def test02_rays_start_outside_the_scene(mi):
    """Every origin lies outside the scene's bounding sphere, and every ray points into
    the scene."""
    a, _, _, _ = both(mi, {"sensor": dict(CASES["shape"], film=ONE_PIXEL), **STAGE})
    lo, hi = np.array([-1.0, -1.0, -1.0]), np.array([2.5, 1.2, 1.0])
    centre, radius = (lo + hi) / 2, np.linalg.norm(hi - lo) / 2
    assert np.all(np.linalg.norm(a["o"] - centre, axis=1) > radius)
    assert np.all(a["d"] @ (np.array(DIRECTION) / np.linalg.norm(DIRECTION)) > 1 - 1e-6)


@pytest.mark.parametrize("body,expected", [
    (('<sensor type="distant"><vector name="direction" value="0, 0, 1"/>\n'
     '<transform name="to_world"><translate x="1"/></transform>\n'
     '<film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/>'
     '</film></sensor>'),
     ["<string>:2", '<sensor type="distant">', "either 'direction' or 'to_world'"]),
    (('<sensor type="distant"><string name="target" value="origin"/>\n'
     '<film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/>'
     '</film></sensor>'),
     ["<string>:2", "'target' must be a point or a nested shape", "'origin'"]),
    (('<sensor type="distant"><bsdf type="diffuse" name="target"/>\n'
     '<film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/>'
     '</film></sensor>'),
     ["<string>:2", "unexpected nested plugin 'diffuse'"]),
    ('<sensor type="distant"/>', ["<string>:2", "films of 1 x 1 pixels", "768 x 576"]),
])
def test03_bad_input(body, expected):
    xml_error(body, expected)
