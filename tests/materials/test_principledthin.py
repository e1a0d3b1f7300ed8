"""``principledthin``: defaults, the lobes a scene turns on (as Mitsuba decides them),
eval, pdf and samples lane by lane against Mitsuba's plugin (every lobe, anisotropy,
both sides, textured parameters), sampling against the density (χ²), the
white-furnace bound, reciprocity, per-lane parameters and bad input. The helpers that
compare with Mitsuba are ``test_principled``'s."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.principledthin import PrincipledThin

from .glass import CHECKER, both
from .principled_family import (FURNACE_COSINES, RGB, albedo, assert_matches_mitsuba,
                                assert_per_lane, assert_sampling_matches_pdf, both_ways, checker)


def thin(**params):
    return {"type": "principledthin", **params}


CASES = {
    "default": thin(),
    "documented": thin(base_color=RGB, roughness=0.15, spec_tint=0.1, anisotropic=0.5,
                       spec_trans=0.8, diff_trans=0.3, eta=1.33),
    "leaf": thin(base_color=RGB, roughness=0.6, diff_trans=1.4, sheen=0.5, sheen_tint=0.6,
                 flatness=0.4),
    "specular": thin(spec_trans=1.0, roughness=0.3, eta=1.8),
    "everything": thin(base_color=RGB, roughness=0.4, spec_tint=0.3, anisotropic=0.2,
                       spec_trans=0.5, diff_trans=1.2, eta=1.6, sheen=0.6, sheen_tint=0.4,
                       flatness=0.5),
    "rates": thin(base_color=RGB, spec_trans=0.4, diff_trans=0.8,
                  specular_reflectance_sampling_rate=0.5,
                  specular_transmittance_sampling_rate=2.0,
                  diffuse_reflectance_sampling_rate=0.3,
                  diffuse_transmittance_sampling_rate=1.5),
    # (gptrace's checkerboard bounds float colours to [0, 1], so η < 1 here.)
    "textured": thin(base_color=CHECKER, roughness=checker(0.2, 0.7), spec_trans=checker(0.2, 0.9),
                     eta=checker(0.7, 0.9, 2.0), diff_trans=checker(0.5, 0.0, 3.0),
                     anisotropic=checker(0.6, 0.0), sheen=checker(0.0, 0.8),
                     spec_tint=checker(0.4, 0.1), flatness=checker(1.0, 0.2)),
}
#: The cases the quick test run keeps: every lobe, textured parameters.
QUICK_CASES = ("everything", "textured")


def test01_create_and_defaults():
    """Mitsuba's defaults: base colour 0.5, roughness 0.5, η 1.5 (a texture), every
    optional lobe off, every sampling rate 1; a non-delta BSDF, the same on both sides."""
    b = load_plugin(thin())
    assert isinstance(b, PrincipledThin) and b.smooth and b.sides() == (b, None)
    assert np.array_equal(b.eta.constant, [1.5] * 3)
    assert np.array_equal(b.base_color.constant, [0.5] * 3)
    assert b.static_key() == (False,) * len(PrincipledThin.FLAGS)
    assert (b.spec_reflect_rate, b.spec_trans_rate, b.diffuse_reflect_rate,
            b.diffuse_trans_rate) == (1.0,) * 4


@pytest.mark.parametrize("params, spec_trans", [
    ({}, False), ({"spec_trans": 0.0}, False), ({"spec_trans": 0}, True),
    ({"spec_trans": CHECKER, "diff_trans": 0.0}, True)])
def test02_lobes_present_as_in_mitsuba(mi, params, spec_trans):
    """The specular transmission lobe is in the kernel exactly where Mitsuba's plugin
    has its component (given, and not as the float 0)."""
    ours, theirs = both(mi, thin(**params))
    assert ours.has["spec_trans"] == spec_trans
    assert theirs.component_count() == 3 + spec_trans


@pytest.mark.parametrize("case", [
    pytest.param(c, marks=() if c in QUICK_CASES else pytest.mark.slow) for c in CASES])
def test03_matches_mitsuba(mi, case):
    """eval, pdf and samples against Mitsuba's on 10⁴ inputs, tolerances as in
    ``test_principled.assert_matches_mitsuba`` (the largest differences seen here: 9e-7
    relative for eval and pdf; 6e-5 for sampled directions, in the far tail of the
    documented example's transmission, α = 0.006; 7e-5 for weights and densities, 1e-3
    where wi or wo grazes)."""
    assert_matches_mitsuba(mi, CASES[case], len(case))


CHI2_CASES = [  # (case, wi): every lobe, both sides
    (CASES["default"], [0.48, -0.3, 0.82]),
    (CASES["leaf"], [0.3, 0.5, -0.81]),
    (CASES["specular"], [0.6, 0.2, 0.77]),
    ({**CASES["documented"], "roughness": 0.5}, [-0.2, 0.7, -0.68]),
    (CASES["everything"], [0.1, 0.2, 0.97]),
    (CASES["rates"], [0.9, 0.1, -0.3]),
]


@pytest.mark.parametrize("case", [
    pytest.param(k, marks=() if k == 4 else pytest.mark.slow) for k in range(len(CHI2_CASES))])
def test04_sampling_matches_pdf(case):
    """Samples follow the density (χ², 48 x 24 cells). The documented example's
    roughness is raised from 0.15 to 0.5 for the grid to resolve its lobes; at 0.15 it
    is equal to Mitsuba's pointwise (test03)."""
    assert_sampling_matches_pdf(*CHI2_CASES[case], len(CHI2_CASES))


@pytest.mark.slow
@pytest.mark.parametrize("d, exact", [
    (thin(base_color=1.0, spec_trans=1.0, roughness=0.3), False),
    (thin(base_color=1.0, spec_trans=1.0, roughness=0.6, eta=2.0, anisotropic=0.5), False),
    (thin(base_color=1.0, diff_trans=2.0), True),
    (thin(base_color=0.6, spec_trans=0.5, diff_trans=1.0, roughness=0.4, sheen=0.5), False)])
def test05_white_furnace(d, exact):
    """Albedo ≤ 1 (5 standard errors) from every angle and both sides: white specular
    sheets and a mixed one of base colour 0.6; ``diff_trans`` 2 is a white Lambertian
    transmitter, albedo 1 (every weight is 1, to float32 rounding). As in
    ``principled``, Burley's diffuse reflection alone exceeds 1 for a white base."""
    bsdf = load_plugin(d)
    for c in FURNACE_COSINES:
        mean, se = albedo(bsdf, [np.sqrt(1 - c * c), 0.0, c])
        assert mean <= 1 + 5 * se, (c, mean)
        if exact:
            assert mean == pytest.approx(1.0, abs=1e-6)


def test06_reciprocity():
    """Swapping wi and wo: reflection is symmetric, f(wi, wo) = f(wo, wi) (a thin sheet
    neither bends light nor changes its medium), and so is the specular transmission
    where it is nonzero both ways. It is nonzero one way only for about a third of the
    transmitted pairs: Mitsuba tests the transmitted direction itself, not its mirror
    image, against the microfacet (wo·h < 0), which does not hold for both directions
    of a pair (test03 shows gptrace equal to Mitsuba there). float32 rounding away from
    grazing: 1e-4 relative, 1e-6 absolute (the largest seen 2e-6)."""
    wi, wo, f_io, f_oi = both_ways(load_plugin(CASES["everything"]))
    reflected = wi[:, 2] * wo[:, 2] > 0
    assert np.allclose(f_oi[reflected], f_io[reflected], rtol=1e-4, atol=1e-6)
    # Specular transmission alone (no diffuse transmission to fill in).
    wi, wo, f_io, f_oi = both_ways(load_plugin(thin(spec_trans=1.0, roughness=0.4,
                                                    anisotropic=0.5)))
    transmitted = wi[:, 2] * wo[:, 2] < 0
    both_on = transmitted & (f_io[:, 0] > 0) & (f_oi[:, 0] > 0)
    assert both_on.sum() > 0.25 * transmitted.sum()
    assert np.allclose(f_oi[both_on], f_io[both_on], rtol=1e-4, atol=1e-6)


def test07_per_lane_parameters():
    """Sheets with the same lobes share one kernel, each lane with its own parameters
    (textured ones too), as each instance alone; other lobe sets get their own."""
    assert_per_lane([CASES["everything"],
                     thin(base_color=CHECKER, roughness=0.7, spec_tint=0.6, anisotropic=0.7,
                          spec_trans=0.2, diff_trans=0.4, eta=1.2, sheen=0.2, sheen_tint=0.9,
                          flatness=0.1, diffuse_transmittance_sampling_rate=0.4),
                     CASES["default"], thin(roughness=0.2)], groups=2)


@pytest.mark.parametrize("params, message", [
    ({"eta": 0.0}, "must be positive"),
    ({"eta": "bk7"}, "could not convert"),
    ({"base_color": {"type": "rgb", "value": [1.2, 0.5, 0.5]}}, "reflectance"),
    ({"diffuse_transmittance_sampling_rate": -1.0}, "must not be negative"),
    ({"specular": 0.5}, "unsupported parameter"),
])
def test08_bad_input(params, message):
    with pytest.raises(SceneError, match=message):
        load_plugin(thin(**params))
