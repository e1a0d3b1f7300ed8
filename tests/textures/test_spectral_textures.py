"""Textures in the spectral variant against Mitsuba 3.9.1's ``llvm_ad_spectral``: the
spectrum at random uv and wavelengths of ``checkerboard`` (of rgb, float and sampled
values) and of the spectrum plugins given as such (``blackbody``, ``regular``,
``irregular``), on an emitter and elsewhere.

Measured (``python -m pytest -q tests/textures/test_spectral_textures.py``): within the
bounds asserted below.
"""
import numpy as np
import pytest

from gptrace.backend import Array2f, Array4f, Float, dr
from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.loader import load_plugin
from tests.spectral_mitsuba import mi_spectral, spectral_si  # noqa: F401  (fixture)

N = 2000
RNG = np.random.default_rng(8)
WL = RNG.uniform(360, 830, (N, 4)).astype(np.float32)
UV = RNG.uniform(-1.5, 1.5, (2, N)).astype(np.float32)


def spectrum(v) -> np.ndarray:
    return np.broadcast_to(np.asarray(v, np.float64).reshape(4, -1).T, (N, 4))


def ours_eval(texture) -> np.ndarray:
    si = dr.zeros(SurfaceInteraction, N)
    si.uv = Array2f(*UV)
    si.wavelengths = Array4f(*(Float(np.ascontiguousarray(WL[:, i])) for i in range(4)))
    return spectrum(texture.eval(si))


def theirs_eval(mi, texture) -> np.ndarray:
    si = spectral_si(mi, WL)
    si.uv = mi.Point2f(*UV)
    return spectrum(texture.eval(si))


def close(mine, ref, rtol) -> bool:
    scale = np.abs(ref).max()
    return scale > 0 and np.abs(mine - ref).max() <= rtol * scale


CHECKERS = {
    "rgb": {"color0": {"type": "rgb", "value": [0.8, 0.2, 0.1]},
            "color1": {"type": "rgb", "value": [0.1, 0.3, 0.9]}},
    "float-spectrum": {"color0": 0.7, "color1": {"type": "spectrum",
                                                  "value": [[400, 0.1], [550, 0.9],
                                                            [700, 0.4]]}},
    "defaults": {},
}


@pytest.mark.parametrize("name", CHECKERS)
def test_checkerboard_matches_mitsuba(mi_spectral, name):
    d = {"type": "checkerboard", **CHECKERS[name]}
    with variant.using("spectral"):
        mine = ours_eval(load_plugin(d, "texture"))
    assert close(mine, theirs_eval(mi_spectral, mi_spectral.load_dict(d)), 5e-5)


PLUGINS = [
    {"type": "blackbody", "temperature": 3200.0},
    {"type": "blackbody", "temperature": 6504.0},
    {"type": "irregular", "wavelengths": "380, 450, 520.5, 610, 790",
     "values": "0.2, 1.5, 0.7, 3.0, 0.1"},
    {"type": "regular", "wavelength_min": 420.0, "wavelength_max": 680.0,
     "values": "0.9, 0.1, 0.6, 0.3"},
]


@pytest.mark.parametrize("d", PLUGINS, ids=lambda d: d["type"])
@pytest.mark.parametrize("kind", ["reflectance", "emission"])
def test_spectrum_plugins_match_mitsuba(mi_spectral, d, kind):
    """Given as such, on an emitter or elsewhere: Mitsuba's plugin, unchanged."""
    from gptrace.properties import Properties, SceneContext
    with variant.using("spectral"):
        props = Properties({"type": "x", "v": d}, "bsdf", SceneContext({}, "test"), "x")
        mine = ours_eval(props.texture("v", 1.0, kind))
    ref = theirs_eval(mi_spectral, mi_spectral.load_dict(d))
    assert close(mine, ref, 2e-6)
    if d["type"] == "blackbody":
        theirs = np.asarray(mi_spectral.load_dict(d).mean()).item()
        with variant.using("spectral"):
            ours = props.texture("v", 1.0, kind).mean()[0]
        assert abs(ours / theirs - 1) < 1e-5


def test_spectrum_plugins_are_refused_in_rgb():
    from gptrace.errors import SceneError
    with pytest.raises(SceneError, match="cannot be evaluated in an RGB variant"):
        load_plugin({"type": "diffuse", "reflectance": PLUGINS[0]})
