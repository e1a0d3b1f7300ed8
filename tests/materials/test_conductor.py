"""``conductor``: defaults and named materials, samples (direction, weight, density, lobe
flags) against Mitsuba's plugin on the same inputs, a textured case, energy bounds,
per-lane parameters and bad input.

It has only a delta lobe, so there is no density to test its sampling against with χ²:
its one direction is compared with Mitsuba's (and with the mirror direction) instead.
The helpers that drive both renderers' BSDFs at given (wi, uv) are in
:mod:`tests.materials.pairs`.
"""
import re

import numpy as np
import pytest

from gptrace.backend import UInt32, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.conductor import Conductor
from gptrace.materials.ior import CONDUCTORS

from ..adapters import BSDFAdapter, numpy3, uniform, unit
from ..agreement import DISCRETE, assert_agree
from .pairs import N, directions, eval_pdf_local, local_at, mi_load, sample_local, uv_points

RGB = {"type": "rgb", "value": [0.2, 1.1, 2.5]}
CASES = {
    "mirror": {"type": "conductor"},
    "Au": {"type": "conductor", "material": "Au"},
    "Cr": {"type": "conductor", "material": "Cr",
           "specular_reflectance": {"type": "rgb", "value": [0.9, 0.5, 0.7]}},
    "eta-k-rgb": {"type": "conductor", "eta": RGB, "k": {"type": "rgb", "value": [3.0, 0.5, 1.5]}},
    "eta-only": {"type": "conductor", "eta": 1.7},
    "spectra": {"type": "conductor",
                "eta": {"type": "spectrum", "value": [[400, 0.3], [550, 0.9], [700, 1.4]]},
                "k": {"type": "spectrum", "value": 3.2}},
}


def test01_create_and_defaults():
    """The default is Mitsuba's ideal mirror (material 'none': eta 0, k 1, F = 1) with
    specular_reflectance 1; a named material takes its (eta, k) from the table."""
    bsdf = load_plugin({"type": "conductor"})
    assert isinstance(bsdf, Conductor) and bsdf.name == "conductor" and not bsdf.smooth
    assert bsdf.sides() == (bsdf, None)  # one-sided
    assert np.array_equal(bsdf.eta.constant, [0, 0, 0])
    assert np.array_equal(bsdf.k.constant, [1, 1, 1])
    assert np.array_equal(bsdf.specular_reflectance.constant, [1, 1, 1])
    au = load_plugin({"type": "conductor", "material": "Au"})
    assert np.allclose(au.eta.constant, CONDUCTORS["Au"][0])
    assert np.allclose(au.k.constant, CONDUCTORS["Au"][1])
    assert np.array_equal(load_plugin(CASES["eta-only"]).k.constant, [1, 1, 1])  # k defaults


@pytest.mark.parametrize("case", list(CASES))
def test02_matches_mitsuba(mi, case):
    """On random wi (both sides, grazing, normal incidence) with the same uniform numbers:
    the sample is Mitsuba's (the mirror direction, its weight F · specular_reflectance,
    pdf 1, a delta lobe, eta 1) wherever Mitsuba's carries light, and carries none
    elsewhere (from behind); eval and pdf are 0 everywhere, as Mitsuba's."""
    ours, theirs = load_plugin(CASES[case]), mi_load(mi, CASES[case])
    wi = directions(N, 1)
    s, r = sample_local(mi, ours, theirs, wi)
    assert np.array_equal(s["ok"], wi[:, 2] > 0) and np.array_equal(r["ok"], s["ok"])
    ok = s["ok"]
    # Mirroring only flips signs: bit-exact.
    assert np.array_equal(s["wo"][ok], r["wo"][ok])
    assert np.array_equal(s["wo"], np.float32(wi) * [-1, -1, 1])
    # The same float32 Fresnel formula: bit-identical in every case here; 1e-5 relative
    # leaves room for a compiler contracting it into FMAs differently.
    assert np.allclose(s["weight"], r["weight"], rtol=1e-5, atol=1e-7)
    assert np.all(s["weight"][~ok] == 0)
    assert np.all(s["pdf"][ok] == 1) and np.all(r["pdf"][ok] == 1)
    assert np.all(s["delta"]) and np.all(r["delta"][ok])
    assert np.all(s["eta"] == 1) and np.all(r["eta"][ok] == 1)

    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, directions(N, 2))
    assert np.all(value == 0) and np.all(pdf == 0)
    assert np.all(ref_value == 0) and np.all(ref_pdf == 0)


def test03_textured_matches_mitsuba(mi):
    """Textured eta, k and specular_reflectance (checkerboards) at random uv: the same
    weights as Mitsuba's."""
    d = {"type": "conductor",
         "eta": {"type": "checkerboard", "color0": 0.2,
                 "color1": {"type": "rgb", "value": [0.9, 0.4, 0.1]}},
         "k": {"type": "checkerboard", "color0": 0.8, "color1": 0.3,
               "to_uv": np.diag([3.0, 2.0, 1.0, 1.0])},
         "specular_reflectance": {"type": "checkerboard", "color0": 0.9, "color1": 0.6}}
    theirs = mi_load(mi, d)
    wi, uv = directions(N, 3), uv_points(N, 4)
    s, r = sample_local(mi, load_plugin(d), theirs, wi, uv)
    assert np.array_equal(s["ok"], r["ok"])
    # As test02; uv on a cell boundary may round either way in each renderer (a lookup
    # is a discrete outcome: none differ on the Xeon, AVX-512, or the EPYC, AVX2).
    assert_agree(s["weight"], r["weight"], 1e-5, 1e-7, "weight", DISCRETE)
    assert len(np.unique(np.round(s["weight"][s["ok"]], 4), axis=0)) > 100  # it varies


def test04_energy():
    """The weight is F · specular_reflectance per channel: in [0, 1] for every index and
    angle, 1 for the ideal mirror, the same from wi and from its reflection, and at
    normal incidence the textbook value ((n - 1)² + k²) / ((n + 1)² + k²)."""
    wi = directions(N, 5)
    up = wi[:, 2] > 0
    for case, d in CASES.items():
        weight = numpy3(load_plugin(d).sample(local_at(wi), *uniform(N, 6))[1])
        assert np.all(weight >= 0) and np.all(weight <= 1 + 1e-6), case
        assert np.all(weight[~up] == 0), case
    mirror = numpy3(load_plugin(CASES["mirror"]).sample(local_at(wi), *uniform(N, 6))[1])
    assert np.all(mirror[up] == 1)
    # Reciprocity of the delta lobe: from the reflected direction it reflects back to wi,
    # with the same weight (F depends on cos θ alone, which reflection keeps).
    gold = load_plugin(CASES["Au"])
    bs, weight = gold.sample(local_at(wi[up]), *uniform(int(up.sum()), 6))
    bs_back, weight_back = gold.sample(local_at(numpy3(bs.wo)), *uniform(int(up.sum()), 6))
    assert np.array_equal(numpy3(bs_back.wo), np.float32(wi[up]))
    assert np.array_equal(numpy3(weight_back), numpy3(weight))
    eta, k = np.array([0.2, 1.1, 2.5]), np.array([3.0, 0.5, 1.5])
    normal = ((eta - 1) ** 2 + k ** 2) / ((eta + 1) ** 2 + k ** 2)
    _, weight, _ = BSDFAdapter(load_plugin(CASES["eta-k-rgb"]), [0, 0, 1]).sample(4)
    assert np.allclose(weight, normal, rtol=1e-6)  # float32 rounding of the same value


def test05_per_lane_parameters():
    """Conductors of different materials share one kernel; each lane reflects with the
    index of the shape it hit."""
    au, cu = load_plugin(CASES["Au"]), load_plugin({"type": "conductor", "material": "Cu"})
    table = BSDFTable([au, cu], [au, cu])
    assert len(table.table.groups) == 1
    n = 64
    wi = np.broadcast_to(unit([0.3, -0.2, 0.7]), (n, 3))
    si = local_at(wi)
    si.shape = dr.arange(UInt32, n) % 2
    _, weight = table.sample(si, *uniform(n, 7))
    one = [numpy3(b.sample(local_at(wi[:1]), *uniform(1, 7))[1])[0] for b in (au, cu)]
    expected = np.where((np.arange(n) % 2)[:, None] == 0, one[0], one[1])
    assert np.allclose(numpy3(weight), expected, rtol=1e-6)  # the same float32 arithmetic
    assert not np.allclose(one[0], one[1])


@pytest.mark.parametrize("d,message", [
    ({"material": "Au", "eta": 1.5}, "not both"),
    ({"material": "Au", "k": 2.0}, "not both"),  # Mitsuba: k is then unused, an error
    ({"material": "Unobtainium"}, "unknown conductor material 'Unobtainium'"),
    ({"material": "None"}, "unknown conductor material"),  # names are case-sensitive
    ({"specular_reflectance": {"type": "rgb", "value": [1.2, 0.5, 0.5]}}, "must lie in [0, 1]"),
    ({"eta": "gold"}, "'eta'"),
    ({"roughness": 0.1}, "unsupported parameter(s) 'roughness'"),
])
def test06_bad_input(mi, d, message):
    """Mitsuba rejects the same inputs (checked here too)."""
    with pytest.raises(SceneError, match=re.escape(message)):
        load_plugin({"type": "conductor", **d})
    with pytest.raises(Exception):
        mi.load_dict({"type": "conductor", **d})
