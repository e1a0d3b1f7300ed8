"""Scene values in the spectral variant (gptrace.core.spectral_value, Properties.texture)
against Mitsuba 3.9.1's ``llvm_ad_spectral``: the texture each value becomes, evaluated at
random wavelengths, on an emitter and elsewhere (``Properties::get_texture_impl``).

Measured (``python -m pytest -q tests/textures/test_spectral_values.py``, an AVX-512
Xeon): every value within 4.9e-5 (relative) of Mitsuba's texture (the sRGB fits' own
difference), D65 and sampled spectra within 3e-7.
"""
import numpy as np
import pytest

from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.backend import Array4f, Float
from gptrace.properties import Properties, SceneContext
from tests.spectral_mitsuba import mi_spectral, spectral_si  # noqa: F401  (fixture)

WL = np.random.default_rng(5).uniform(360, 830, (500, 4)).astype(np.float32)
PAIRS = [[400, 0.1], [480, 0.7], [555, 0.25], [700, 0.9]]

CASES = [   # (value, kind, what Mitsuba makes of it: a plugin dict)
    (0.3, "reflectance", {"type": "uniform", "value": 0.3}),
    (2.5, "emission", {"type": "d65", "color": [2.5, 2.5, 2.5]}),
    ({"type": "rgb", "value": [0.2, 0.6, 0.1]}, "reflectance",
     {"type": "srgb", "color": [0.2, 0.6, 0.1]}),
    ({"type": "rgb", "value": [1.7, 0.4, 0.9]}, "unbounded",   # clamped, as Mitsuba
     {"type": "srgb", "color": [1.7, 0.4, 0.9], "unbounded": True}),
    ({"type": "rgb", "value": [10.0, 4.0, 1.0]}, "emission",
     {"type": "d65", "color": [10.0, 4.0, 1.0]}),
    ({"type": "spectrum", "value": 0.7}, "emission", {"type": "uniform", "value": 0.7}),
    ({"type": "spectrum", "value": PAIRS}, "reflectance",
     {"type": "irregular", "wavelengths": "400, 480, 555, 700",
      "values": "0.1, 0.7, 0.25, 0.9"}),
    ({"type": "d65", "scale": 3.0}, "emission", {"type": "d65", "scale": 3.0}),
    ({"type": "srgb", "color": [0.9, 0.1, 0.3]}, "emission",
     {"type": "srgb", "color": [0.9, 0.1, 0.3]}),
]


def ours(value, kind):
    with variant.using("spectral"):
        props = Properties({"type": "x", "v": value}, "bsdf", SceneContext({}, "test"), "x")
        texture = props.texture("v", 0.5, kind)
        si = SurfaceInteraction()
        si.wavelengths = Array4f(*(Float(np.ascontiguousarray(WL[:, i])) for i in range(4)))
        v = texture.eval(si)
        return np.stack([np.broadcast_to(np.asarray(v[i], np.float64), len(WL))
                         for i in range(4)], axis=1)


@pytest.mark.parametrize("value, kind, theirs", CASES)
def test_values_become_mitsubas_spectra(mi_spectral, value, kind, theirs):
    mi = mi_spectral
    ref = np.asarray(mi.load_dict(theirs).eval(spectral_si(mi, WL)), np.float64).T
    ref = np.broadcast_to(ref, (len(WL), 4))
    mine = ours(value, kind)
    big = np.abs(ref) > 1e-3 * np.abs(ref).max()
    assert np.abs(mine[big] / ref[big] - 1).max() <= 3e-4
    assert np.abs(mine[~big]).max(initial=0) <= 2e-3 * np.abs(ref).max()


def test_decreasing_wavelengths_are_refused():
    from gptrace.errors import SceneError
    with pytest.raises(SceneError, match="wavelengths must be strictly increasing"):
        ours({"type": "spectrum", "value": [[500, 0.1], [450, 0.2]]}, "reflectance")
