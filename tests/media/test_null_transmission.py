"""The null transmission that ``volpath``'s shadow rays carry through surfaces, pointwise
against Mitsuba's ``eval_null_transmission`` on random incident directions."""
import numpy as np
import pytest

from gptrace.loader import load_plugin

from ..adapters import local_interaction, numpy3, random_directions

BSDFS = [{"type": "null"}, {"type": "diffuse"},
         {"type": "mask", "opacity": 0.3, "bsdf": {"type": "diffuse"}},
         {"type": "thindielectric", "int_ior": 1.7,
          "specular_transmittance": {"type": "rgb", "value": [0.9, 0.5, 0.2]}},
         {"type": "blendbsdf", "weight": 0.25, "a": {"type": "null"},
          "b": {"type": "thindielectric"}}]


@pytest.mark.parametrize("d", BSDFS, ids=lambda d: d["type"])
def test01_against_mitsuba(mi, d):
    wi = random_directions(2000, 9)
    ours = numpy3(load_plugin(d).eval_null_transmission(local_interaction(wi)))
    si = mi.SurfaceInteraction3f()
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
    theirs = numpy3(mi.load_dict(d).eval_null_transmission(si))
    np.testing.assert_allclose(np.broadcast_to(ours, theirs.shape), theirs, atol=1e-6)
