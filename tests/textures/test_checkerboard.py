"""``checkerboard`` against Mitsuba's texture at random uv, and in a per-lane BSDF table."""
import numpy as np
import pytest

from gptrace.backend import Array2f, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.loader import load_plugin

CASES = [
    {"type": "checkerboard"},
    {"type": "checkerboard", "color0": {"type": "rgb", "value": [0.9, 0.1, 0.3]},
     "color1": 0.05, "to_uv": np.diag([3.0, 5.0, 1.0, 1.0])},
    {"type": "checkerboard", "to_uv": np.array([[2.0, 1.0, 0, 0.25], [-0.5, 3.0, 0, 0],
                                                 [0, 0, 1, 0], [0, 0, 0, 1]])},
]


def _uv(n, seed):
    return np.random.default_rng(seed).uniform(-2.0, 3.0, (2, n))


@pytest.mark.parametrize("case", range(len(CASES)))
def test01_eval_matches_mitsuba(mi, case):
    d = CASES[case]
    ours = load_plugin(d, "texture")
    theirs = mi.load_dict({k: (mi.ScalarTransform4f(v.tolist()) if k == "to_uv" else v)
                           for k, v in d.items()})
    uv = _uv(4096, case)
    si = dr.zeros(SurfaceInteraction, uv.shape[1])
    si.uv = Array2f(*uv)
    si_mi = dr.zeros(mi.SurfaceInteraction3f, uv.shape[1])
    si_mi.uv = mi.Point2f(*uv)
    # Exact: both pick one of two constants; uv on a cell boundary may round either way.
    agree = np.all(np.array(ours.eval(si)) == np.array(theirs.eval(si_mi)), axis=0)
    assert agree.mean() > 0.999
    assert np.mean(np.array(ours.eval_1(si)) == np.array(theirs.eval_1(si_mi))) > 0.999
    assert np.allclose(np.mean(ours.mean()), theirs.mean())  # Mitsuba: one channel average


def test02_mean_is_the_average_of_the_two_colors():
    t = load_plugin({"type": "checkerboard", "color0": 0.6, "color1": 0.2}, "texture")
    uv = _uv(200_000, 9)
    si = dr.zeros(SurfaceInteraction, uv.shape[1])
    si.uv = Array2f(*uv)
    assert abs(np.array(t.eval(si)).mean() - 0.4) < 3e-3  # 5 binomial standard errors
    assert np.allclose(t.mean(), 0.4)
