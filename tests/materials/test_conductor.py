"""``conductor``: defaults and named materials, samples (direction, weight, density, lobe
flags) against Mitsuba's plugin on the same inputs, a textured case, energy bounds,
per-lane parameters and bad input.

It has only a delta lobe, so there is no density to test its sampling against with χ²:
its one direction is compared with Mitsuba's (and with the mirror direction) instead.
The helpers here that drive Mitsuba's BSDFs at given (wi, uv) serve ``roughconductor``'s
tests as well.
"""
import re

import numpy as np
import pytest

from gptrace.backend import Array2f, UInt32, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.conductor import Conductor
from gptrace.materials.ior import CONDUCTORS

from ..adapters import BSDFAdapter, array3, columns, local_interaction, numpy3, uniform, unit

N = 10_000


def directions(n: int, seed: int) -> np.ndarray:
    """n unit directions (N, 3) on both sides of the surface, with normal incidence,
    grazing ones (|z| down to 1e-6) and directions in the tangent plane among them."""
    w = np.random.default_rng(seed).normal(size=(n, 3))
    w[:40] = [0.0, 0.0, 1.0]
    w[40:80, 2] = np.geomspace(1e-6, 1e-2, 40)             # grazing, above
    w[80:120, 2] = -np.geomspace(1e-6, 1e-2, 40)           # grazing, below
    w[120:140, 2] = 0.0                                    # in the tangent plane
    w[140:160] = [0.0, 0.0, -1.0]
    return unit(w)


def uv_points(n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-1.0, 2.0, (n, 2))


def interaction(wi, uv=None):
    """gptrace's local interaction with incident directions ``wi`` (and ``uv``)."""
    si = local_interaction(wi)
    if uv is not None:
        si.uv = Array2f(*np.float32(uv).T)
    return si


def mi_interaction(mi, wi, uv=None):
    """Mitsuba's surface interaction with local frame (s, t, n) = (x, y, z)."""
    si = dr.zeros(mi.SurfaceInteraction3f, len(wi))
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.sh_frame = mi.Frame3f(mi.Normal3f(0.0, 0.0, 1.0))
    if uv is not None:
        si.uv = mi.Point2f(*np.float32(uv).T)
    return si


def lanes(v, n: int) -> np.ndarray:
    """A per-lane result (scalar or 3-vector, possibly a width-1 literal) as (n, k)."""
    return np.broadcast_to(columns(v), (n, columns(v).shape[1]))


def eval_pdf_both(mi, ours, theirs, wi, wo, uv=None):
    """(value, pdf) of gptrace's and Mitsuba's BSDF at (wi, wo): four (N, k) arrays."""
    value, pdf = ours.eval_pdf(interaction(wi, uv), array3(wo))
    ref_value, ref_pdf = theirs.eval_pdf(mi.BSDFContext(), mi_interaction(mi, wi, uv),
                                         mi.Vector3f(*np.float32(wo).T))
    dr.eval(value, pdf, ref_value, ref_pdf)
    n = len(wi)
    return lanes(value, n), lanes(pdf, n), lanes(ref_value, n), lanes(ref_pdf, n)


def sample_both(mi, ours, theirs, wi, uv=None, seed: int = 5):
    """Samples of both BSDFs from ``wi`` with the same uniform numbers, as dicts of (N, k)
    arrays: wo, weight, pdf, delta, eta, and ``ok`` (a sample that carries light)."""
    n = len(wi)
    u1, u2 = uniform(n, seed)
    bs, weight = ours.sample(interaction(wi, uv), u1, u2)
    ref_bs, ref_weight = theirs.sample(mi.BSDFContext(), mi_interaction(mi, wi, uv),
                                       mi.Float(np.asarray(u1)),
                                       mi.Point2f(np.asarray(u2.x), np.asarray(u2.y)))
    dr.eval(bs, weight, ref_bs, ref_weight)
    delta = int(mi.BSDFFlags.Delta)
    ours_ = {"wo": lanes(bs.wo, n), "weight": lanes(weight, n), "pdf": lanes(bs.pdf, n)[:, 0],
             "delta": lanes(bs.delta, n)[:, 0] > 0, "eta": lanes(bs.eta, n)[:, 0]}
    ref = {"wo": lanes(ref_bs.wo, n), "weight": lanes(ref_weight, n),
           "pdf": lanes(ref_bs.pdf, n)[:, 0],
           "delta": (lanes(ref_bs.sampled_type, n)[:, 0].astype(np.uint32) & delta) > 0,
           "eta": lanes(ref_bs.eta, n)[:, 0]}
    ours_["ok"] = ours_["pdf"] > 0
    ref["ok"] = np.any(ref["weight"] != 0, axis=1)
    return ours_, ref


def mi_load(mi, d):
    """Mitsuba's plugin of dict ``d``, every ``to_uv`` array as a ``ScalarTransform4f``."""
    def convert(x):
        if isinstance(x, dict):
            return {k: (mi.ScalarTransform4f(np.asarray(v).tolist()) if k == "to_uv"
                        else convert(v)) for k, v in x.items()}
        return x
    return mi.load_dict(convert(d))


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
    s, r = sample_both(mi, ours, theirs, wi)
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

    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs, wi, directions(N, 2))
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
    s, r = sample_both(mi, load_plugin(d), theirs, wi, uv)
    assert np.array_equal(s["ok"], r["ok"])
    # As test02; uv on a cell boundary may round either way in each renderer.
    close = np.all(np.isclose(s["weight"], r["weight"], rtol=1e-5, atol=1e-7), axis=1)
    assert close.mean() > 0.999
    assert len(np.unique(np.round(s["weight"][s["ok"]], 4), axis=0)) > 100  # it varies


def test04_energy():
    """The weight is F · specular_reflectance per channel: in [0, 1] for every index and
    angle, 1 for the ideal mirror, the same from wi and from its reflection, and at
    normal incidence the textbook value ((n - 1)² + k²) / ((n + 1)² + k²)."""
    wi = directions(N, 5)
    up = wi[:, 2] > 0
    for case, d in CASES.items():
        weight = numpy3(load_plugin(d).sample(interaction(wi), *uniform(N, 6))[1])
        assert np.all(weight >= 0) and np.all(weight <= 1 + 1e-6), case
        assert np.all(weight[~up] == 0), case
    mirror = numpy3(load_plugin(CASES["mirror"]).sample(interaction(wi), *uniform(N, 6))[1])
    assert np.all(mirror[up] == 1)
    # Reciprocity of the delta lobe: from the reflected direction it reflects back to wi,
    # with the same weight (F depends on cos θ alone, which reflection keeps).
    gold = load_plugin(CASES["Au"])
    bs, weight = gold.sample(interaction(wi[up]), *uniform(int(up.sum()), 6))
    bs_back, weight_back = gold.sample(interaction(numpy3(bs.wo)), *uniform(int(up.sum()), 6))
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
    si = interaction(wi)
    si.shape = dr.arange(UInt32, n) % 2
    _, weight = table.sample(si, *uniform(n, 7))
    one = [numpy3(b.sample(interaction(wi[:1]), *uniform(1, 7))[1])[0] for b in (au, cu)]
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
