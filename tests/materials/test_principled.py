"""``principled``: defaults, the lobes a scene turns on (as Mitsuba decides them), eval,
pdf and samples lane by lane against Mitsuba's plugin (every lobe, anisotropy, both
sides, textured parameters), sampling against the density (χ²), the white-furnace
bound of the lobes that conserve energy, reciprocity, per-lane parameters and bad
input."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.principled import Principled

from ..agreement import assert_agree
from .glass import CHECKER, both, directions, eval_pdf_both
from .principled_family import (ATOL, FURNACE_COSINES, RGB, RTOL, albedo,
                                assert_matches_mitsuba, assert_per_lane,
                                assert_sampling_matches_pdf, both_ways, checker, principled)

N = 10_000


CASES = {
    "default": principled(),
    "plastic-like": principled(base_color=RGB, roughness=0.3, specular=0.8, sheen=0.4),
    "metal": principled(base_color=RGB, metallic=1.0, roughness=0.35),
    "metal-anisotropic": principled(base_color=RGB, metallic=0.8, roughness=0.5,
                                    anisotropic=0.7),
    "glass": principled(spec_trans=1.0, roughness=0.25, eta=1.33),
    "glass-inverted": principled(spec_trans=0.7, roughness=0.4, eta=0.75,
                                 base_color=RGB),
    "clearcoat": principled(base_color=0.2, roughness=0.6, clearcoat=0.8,
                            clearcoat_gloss=0.4),
    "everything": principled(base_color=RGB, metallic=0.3, specular=0.6, roughness=0.3,
                             spec_tint=0.4, anisotropic=0.5, sheen=0.3, sheen_tint=0.2,
                             clearcoat=0.6, clearcoat_gloss=0.3, spec_trans=0.4,
                             flatness=0.3),
    "rates": principled(base_color=RGB, spec_trans=0.3, clearcoat=0.5,
                        diffuse_reflectance_sampling_rate=0.3,
                        main_specular_sampling_rate=2.0, clearcoat_sampling_rate=0.5),
    # Sheen where the diffuse lobe is off (spec_trans 1): Mitsuba still adds it.
    "sheen-glass": principled(spec_trans=1.0, sheen=0.5, sheen_tint=0.5, base_color=RGB),
    # Lobes present with value 0 (a float 0 would leave them out): the code paths of
    # the flags with nothing to add, and from inside the reflection/refraction split of
    # a transmission lobe of weight 0.
    "zero-lobes": principled(spec_trans={"type": "rgb", "value": [0.0, 0.0, 0.0]},
                             clearcoat=0, metallic=0),
    "textured": principled(
        base_color=CHECKER, roughness=checker(0.15, 0.6), metallic=checker(0.0, 0.9, 2.0),
        spec_trans=checker(0.5, 0.0, 3.0), anisotropic=checker(0.8, 0.1),
        clearcoat=checker(0.7, 0.2), clearcoat_gloss=checker(0.9, 0.1, 2.0),
        sheen=checker(0.6, 0.0), sheen_tint=checker(0.3, 1.0), spec_tint=checker(0.5, 0.2),
        flatness=checker(0.4, 1.0)),
    # rgb values of scalar parameters: Mitsuba averages the channels (eval_1).
    "rgb-scalars": principled(roughness={"type": "rgb", "value": [0.1, 0.3, 0.8]},
                              metallic={"type": "rgb", "value": [0.2, 0.6, 0.4]}),
}


def test01_create_and_defaults():
    """Mitsuba's defaults: base colour 0.5, roughness 0.5, specular 0.5 (η = 1.5), every
    optional lobe off and every sampling rate 1; a non-delta, one-sided BSDF."""
    b = load_plugin(principled())
    assert isinstance(b, Principled) and b.smooth and b.sides() == (b, None)
    assert np.array_equal(b.base_color.constant, [0.5] * 3)
    assert np.array_equal(b.roughness.constant, [0.5] * 3)
    assert b.eta == pytest.approx(1.5, rel=1e-6)
    assert (b.diffuse_rate, b.specular_rate, b.clearcoat_rate) == (1.0, 1.0, 1.0)
    assert b.static_key() == (False,) * len(Principled.FLAGS)
    assert load_plugin(principled(eta=1.2)).eta == pytest.approx(1.2, rel=1e-7)


@pytest.mark.parametrize("params, clearcoat, spec_trans", [
    ({}, False, False),
    ({"clearcoat": 0.0, "spec_trans": 0.0}, False, False),   # float 0: left out
    ({"clearcoat": 0, "spec_trans": 0}, True, True),         # an integer 0 is "given"
    ({"clearcoat": 0.3, "spec_trans": {"type": "rgb", "value": [0.0, 0.0, 0.0]}}, True, True),
    ({"spec_trans": CHECKER}, False, True),
])
def test02_lobes_present_as_in_mitsuba(mi, params, clearcoat, spec_trans):
    """The optional lobes are in the kernel exactly where Mitsuba's plugin has their
    components (its ``get_flag``: given, and not as the float 0)."""
    ours, theirs = both(mi, principled(**params))
    assert (ours.has["clearcoat"], ours.has["spec_trans"]) == (clearcoat, spec_trans)
    assert theirs.component_count() == 2 + clearcoat + spec_trans


def test03_eta_from_specular():
    """η = 2 / (1 − sqrt(0.08 specular)) − 1; an index-matched interface becomes 1.001
    (specular 1e-3) where there is transmission, and stays matched where there is none."""
    s = np.float32(0.8)
    eta = np.float32(2) / (np.float32(1) - np.sqrt(np.float32(0.08) * s)) - np.float32(1)
    assert load_plugin(principled(specular=0.8)).eta == float(eta)
    assert load_plugin(principled(eta=1.0, spec_trans=0.5)).eta == float(np.float32(1.001))
    assert load_plugin(principled(eta=1.0)).eta == 1.0
    assert load_plugin(principled(specular=0.0)).eta == 1.0
    assert load_plugin(principled(specular=0.0, spec_trans=0.5)).eta == pytest.approx(
        2 / (1 - np.sqrt(0.08e-3)) - 1, rel=1e-6)


#: The cases the quick test run keeps: every lobe, both sides, textured parameters.
QUICK_CASES = ("everything", "textured")


@pytest.mark.parametrize("case", [
    pytest.param(c, marks=() if c in QUICK_CASES else pytest.mark.slow) for c in CASES])
def test04_matches_mitsuba(mi, case):
    """eval, pdf and samples against Mitsuba's (:func:`assert_matches_mitsuba`)."""
    assert_matches_mitsuba(mi, CASES[case], len(case))


def wider(case, roughness=0.5):
    """The BSDF of ``case`` with a wider main lobe, for the χ² grid to resolve it."""
    return {**CASES[case], "roughness": roughness}


CHI2_CASES = [  # (case, wi): every lobe, both sides of the transmissive ones, grazing
    (CASES["default"], [0.48, -0.3, 0.82]),
    (CASES["metal-anisotropic"], [0.5, 0.4, 0.77]),
    (wider("glass"), [0.3, 0.2, 0.93]),
    (CASES["glass"], [0.8, 0.1, -0.59]),
    (wider("glass-inverted"), [0.2, 0.6, -0.77]),
    (CASES["glass-inverted"], [0.7, 0.1, 0.7]),
    (CASES["clearcoat"], [0.9, 0.0, 0.2]),
    (CASES["everything"], [0.4, 0.3, 0.87]),
    (CASES["everything"], [-0.5, 0.2, -0.84]),
    (CASES["rates"], [0.1, -0.7, 0.7]),
]
#: The case the quick test run keeps: all of a transmitting lobe's sampling, from inside.
QUICK_CHI2 = (3,)


@pytest.mark.parametrize("case", [
    pytest.param(k, marks=() if k in QUICK_CHI2 else pytest.mark.slow)
    for k in range(len(CHI2_CASES))])
def test05_sampling_matches_pdf(case):
    """Samples follow the density (:func:`assert_sampling_matches_pdf`). Main lobes
    narrower than roughness 0.5 in refraction are shown equal to Mitsuba's pointwise
    (test04) instead."""
    assert_sampling_matches_pdf(*CHI2_CASES[case], len(CHI2_CASES))


FURNACE = [principled(base_color=1.0, metallic=1.0, roughness=0.3),
           principled(base_color=1.0, metallic=1.0, roughness=0.7, anisotropic=0.8),
           principled(base_color=1.0, spec_trans=1.0, roughness=0.3),
           principled(base_color=1.0, spec_trans=1.0, roughness=0.6, eta=0.7),
           principled(base_color=0.0, roughness=0.2, clearcoat=1.0, clearcoat_gloss=0.5),
           principled(base_color=0.6, metallic=0.2, spec_trans=0.3, clearcoat=0.5,
                      sheen=0.5, roughness=0.4)]


@pytest.mark.slow
@pytest.mark.parametrize("case", range(len(FURNACE)))
def test06_white_furnace(case):
    """Albedo ≤ 1 (5 standard errors) from every angle, both sides, for the lobes that
    conserve energy: a white metal, white glass (entering and leaving a denser medium),
    a black dielectric with a clearcoat, and a mixed material of base colour 0.6.

    The diffuse lobe does not: Burley's retro-reflection adds light at grazing angles,
    and the diffuse and specular lobes are not coupled, so a white base reflects up to
    1.56 (roughness 1, cos θi = 0.02) in Mitsuba as here (test04 equates them)."""
    bsdf = load_plugin(FURNACE[case])
    for c in FURNACE_COSINES:
        mean, se = albedo(bsdf, [np.sqrt(1 - c * c), 0.0, c])
        assert mean <= 1 + 5 * se, (c, mean)
        if c < 0 and not bsdf.has["spec_trans"]:
            assert mean == 0  # one-sided without transmission


def test07_reciprocity():
    """Swapping wi and wo: every reflection lobe's f = eval / |cos θo| is symmetric; the
    transmission's satisfies f(wo, wi) = η² f(wi, wo), η the relative index seen from wi
    (radiance's 1/η² scaling breaks plain symmetry: Veach 1997, eq. 5.14). float32 away
    from grazing (|cos θ| > 0.05): 1e-3 relative, as refraction's half-vector loses
    digits where wi + η wo is short (the largest seen 3e-4), and 1e-6 absolute."""
    bsdf = load_plugin(CASES["everything"])
    wi, wo, f_io, f_oi = both_ways(bsdf)
    eta = np.where(wi[:, 2] > 0, bsdf.eta, 1 / bsdf.eta)
    scale = np.where(wi[:, 2] * wo[:, 2] > 0, 1.0, eta ** 2)[:, None]
    assert np.mean(f_io[:, 0] > 0) > 0.3 and np.mean((f_io[:, 0] > 0) & (scale[:, 0] > 1)) > 0.05
    assert np.allclose(f_oi, scale * f_io, rtol=1e-3, atol=1e-6)


def test08_per_lane_parameters():
    """Principled materials with the same lobes share one kernel, each lane with its own
    parameters (textured ones too), as each instance alone; other lobe sets get kernels
    of their own (:func:`assert_per_lane`)."""
    assert_per_lane([CASES["everything"],
                     principled(base_color=CHECKER, metallic=0.7, specular=0.3, roughness=0.6,
                                spec_tint=0.1, anisotropic=0.2, sheen=0.9, sheen_tint=0.7,
                                clearcoat=0.2, clearcoat_gloss=0.8, spec_trans=0.9,
                                flatness=0.6, main_specular_sampling_rate=0.5),
                     CASES["glass"], principled(spec_trans=0.5, roughness=0.1, eta=2.0)],
                    groups=2)


@pytest.mark.parametrize("params, message", [
    ({"eta": 1.5, "specular": 0.5}, "not both"),
    ({"eta": 0.0}, "must be positive"),
    ({"specular": -0.1}, r"\[0, 12.5\)"),
    ({"specular": 13.0}, r"\[0, 12.5\)"),
    ({"eta": "bk7"}, "must be a number"),
    ({"base_color": {"type": "rgb", "value": [1.2, 0.5, 0.5]}}, "reflectance"),
    ({"roughness": {"type": "rgb", "value": [0.5, -0.1, 0.5]}}, "reflectance"),
    ({"clearcoat_sampling_rate": -1.0}, "must not be negative"),
    ({"alpha": 0.1}, "unsupported parameter"),
])
def test09_bad_input(params, message):
    with pytest.raises(SceneError, match=message):
        load_plugin(principled(**params))


def test10_plain_numbers_are_unbounded(mi):
    """A plain number is a uniform value, bounds-checked by neither renderer (a base
    colour of 2 doubles the diffuse lobe); an rgb is a reflectance in [0, 1]."""
    ours, theirs = both(mi, principled(base_color=2.0, roughness=1.5))
    wi, wo = directions(2000, 1), directions(2000, 2)
    uv = np.zeros((2000, 2))
    (value, pdf), (value_m, pdf_m) = eval_pdf_both(mi, ours, theirs, wi, wo, uv)
    assert_agree(value, value_m, RTOL, ATOL, "eval")
    assert_agree(pdf, pdf_m, RTOL, ATOL, "pdf")
    with pytest.raises(Exception, match="range"):
        mi.load_dict(principled(base_color={"type": "rgb", "value": [2.0, 0.5, 0.5]}))
