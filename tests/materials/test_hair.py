"""``hair``: defaults, eval, pdf and samples against Mitsuba's plugin on the same inputs
(pigments, sigma_a with scale, textured sigma_a, the roughness range, scale tilt, named
indices), χ² of its sampling, the white furnace, per-lane parameters and bad input."""
import re

import numpy as np
import pytest

from gptrace.backend import dr
from gptrace.errors import SceneError
from gptrace.loader import load, load_plugin
from gptrace.materials.hair import Hair

from ..adapters import (ALPHA, BSDFAdapter, array3, chi2_p_value, frame_towards,
                        mi_bsdf_eval_pdf, numpy3, unit)
from ..agreement import DISCRETE, assert_agree, assert_same
from .pairs import (p3_samples, assert_per_lane, directions, eval_pdf_local, local_at, mi_load,
                    same_sample, sample_local, uv_points)

N = 10_000

CASES = {
    "default": {},
    "white": {"sigma_a": 0.0},
    "blonde": {"eumelanin": 0.2, "pheomelanin": 0.4},
    "sigma-scale": {"sigma_a": {"type": "rgb", "value": [0.2, 0.25, 0.7]}, "scale": 2.0,
                    "scale_tilt": 5.0},
    "smooth": {"longitudinal_roughness": 0.1, "azimuthal_roughness": 0.05,
               "eumelanin": 0.4},
    "rough": {"longitudinal_roughness": 0.9, "azimuthal_roughness": 1.0,
              "pheomelanin": 0.8, "int_ior": 1.33, "ext_ior": "vacuum"},
    "no-tilt": {"scale_tilt": 0.0, "sigma_a": 0.5},
}


def hair(**kw):
    return load_plugin({"type": "hair", **kw})


def test01_create_and_defaults():
    """Mitsuba's defaults: eumelanin 1.3, pheomelanin 0.2, roughness 0.3 and 0.3, a tilt
    of 2°, η = amber / air; Chiang's eqs. 7 and 8 for v and s."""
    b = hair()
    assert isinstance(b, Hair) and b.name == "hair" and b.smooth
    assert np.allclose(b.sigma_a.constant, 1.3 * np.array([0.419, 0.697, 1.37]) +
                       0.2 * np.array([0.187, 0.4, 1.05]), rtol=1e-6)
    assert b.scale == 1.0 and b.eta == pytest.approx(1.55 / 1.000277, rel=1e-7)
    assert b.v == pytest.approx((0.726 * 0.3 + 0.812 * 0.09 + 3.7 * 0.3 ** 20) ** 2, rel=1e-6)
    assert b.s == pytest.approx(np.sqrt(np.pi / 8) * (0.265 * 0.3 + 1.194 * 0.09), rel=1e-5)
    assert b.sin_a == pytest.approx(np.sin(np.radians(2)), rel=1e-6)
    assert b.sin_4a == pytest.approx(np.sin(np.radians(8)), rel=1e-5)


@pytest.mark.parametrize("case", list(CASES))
def test02_matches_mitsuba(mi, case):
    """eval and pdf on random (wi, wo) (both sides, grazing and tangent-plane directions
    among them); samples from random wi with the same uniform numbers: wo, weight, pdf."""
    d = {"type": "hair", **CASES[case]}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo = directions(N, 1), directions(N, 2)
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo)
    assert np.array_equal(pdf[:, 0] > 0, ref_pdf[:, 0] > 0)
    assert np.count_nonzero(pdf) > 0.99 * N
    # The same float32 formulas; the largest relative difference seen is 8e-5 (Xeon
    # AVX-512 and AVX2), from the atan2, acos and exp of the two libraries and I0's
    # series summed in another order: 5e-4 for both.
    assert_agree(value, ref_value, 5e-4, 1e-7, "eval")
    assert_agree(pdf, ref_pdf, 5e-4, 1e-7, "pdf")

    wi = directions(N, 3)
    s, r = sample_local(mi, ours, theirs, wi)
    # Mitsuba's p = 3 samples are in the cross section (its quirk, left out); of the
    # others, a lobe choice u1 against the cumulated shares may flip by an ulp.
    p3 = p3_samples(r)
    assert p3.mean() < 0.05
    keep = ~p3
    assert_same(s["ok"][keep], r["ok"][keep], "failures", DISCRETE)
    s_, r_ = ({k: v[keep] for k, v in x.items()} for x in (s, r))
    same = same_sample(s_, r_, 1e-4, "samples", 5 * DISCRETE)
    assert same.mean() > 0.95
    # The weight eval / pdf and the density agree as eval and pdf do, but where the
    # sampled direction is within 1e-4: near a narrow lobe (κ up to 1e4) that is 1e-3.
    assert_agree(s_["weight"][same], r_["weight"][same], 2e-3, 1e-6, "weight", DISCRETE)
    assert_agree(s_["pdf"][same], r_["pdf"][same], 2e-3, 1e-6, "pdf", DISCRETE)
    assert not s["delta"].any() and np.all(s["eta"] == 1)
    # The sample's density is what eval_pdf gives its direction.
    ok = s["ok"]
    _, p = ours.eval_pdf(local_at(wi[ok]), array3(s["wo"][ok]))
    assert_agree(np.asarray(p), s["pdf"][ok], 1e-3, 1e-6, "sampled pdf", DISCRETE,
                 against="eval_pdf")


def test03_textured_sigma_a(mi):
    """A checkerboard sigma_a, looked up at random uv, and scale."""
    d = {"type": "hair", "scale": 3.0,
         "sigma_a": {"type": "checkerboard", "color0": 0.1,
                     "color1": {"type": "rgb", "value": [0.9, 0.3, 0.05]}}}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo, uv = directions(N, 4), directions(N, 5), uv_points(N, 6)
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo, uv)
    # As test02; a uv on a cell boundary may round either way in each renderer.
    assert_agree(value, ref_value, 5e-4, 1e-7, "eval", DISCRETE)
    assert_agree(pdf, ref_pdf, 5e-4, 1e-7, "pdf", DISCRETE)
    assert len(np.unique(np.round(value[:, 0] / np.maximum(pdf[:, 0], 1e-30), 3))) > 100


CHI2_CASES = ["default", "white", "sigma-scale", "rough", "no-tilt"]
CHI2_WI = [unit([0.4, 0.3, 0.8]), unit([-0.7, -0.6, 0.2]), unit([0.1, 0.95, 0.05])]


@pytest.mark.parametrize("case", CHI2_CASES)
def test04_sampling_chi2(case):
    """Sampled wo follow pdf (χ²) from a steep, a grazing and a near-tangent wi; samples
    land only where the density is positive. (Mitsuba's own fail this where the p = 3
    lobe carries weight: its samples of that lobe all have sin θo = 0.)

    The histogram's pole is the fibre axis, its cells bands of θo and of φo: the
    azimuthal lobes (s down to 0.12) need 64 x 32 cells there for the test's integration
    of the density to be accurate (at 32 x 16 a near-tangent wi fails from that alone)."""
    bsdf = hair(**CASES[case])
    axis = frame_towards([0.0, 1.0, 0.0])
    for wi in CHI2_WI:
        adapter = BSDFAdapter(bsdf, wi)
        # Level ALPHA per test, of 15: a correct sampler fails about 1.5 % of runs (the
        # seeds are fixed, so the outcome is deterministic).
        p = chi2_p_value(adapter.sample(200_000)[0], adapter.pdf, (64, 32), axis)
        assert p > ALPHA, wi


def test05_white_furnace():
    """With σa = 0 nothing is absorbed: the lobes' attenuations sum to 1, so the value is
    the density and every sample's weight is 1; the albedo ∫ f |cos θo| dωo, from
    uniform directions on the sphere, is 1 (Chiang §4: the model conserves energy)."""
    bsdf = hair(sigma_a=0.0, longitudinal_roughness=0.6, azimuthal_roughness=0.6)
    rng = np.random.default_rng(3)
    n = 400_000
    for wi in CHI2_WI:
        _, weight, pdf = BSDFAdapter(bsdf, wi).sample(50_000, seed=4)
        ok = pdf > 0
        assert ok.mean() > 0.999
        assert np.allclose(weight[ok], 1.0, rtol=2e-4)
        wo = unit(rng.normal(size=(n, 3)))
        v = numpy3(BSDFAdapter(bsdf, wi).eval_pdf(array3(wo))[0])[:, 0] * 4 * np.pi
        assert abs(v.mean() - 1.0) < 5 * v.std() / np.sqrt(n), (wi, v.mean())
    # Absorption only removes energy.
    dark = hair(longitudinal_roughness=0.6, azimuthal_roughness=0.6)
    _, weight, _ = BSDFAdapter(dark, CHI2_WI[0]).sample(50_000, seed=5)
    assert 0 < weight.mean() < 0.5


def test06_per_lane_parameters():
    """Hair BSDFs that differ in their parameters share one kernel and give on each lane
    what each gives alone: float32 arithmetic contracted into FMAs differently with
    literals than with gathered values, which the sampled direction's chain of
    sincos, asin and atan2 turns into 7e-6 relative at most (of wo, 5e-7): 2e-5."""
    assert_per_lane([hair(), hair(eumelanin=0.1, longitudinal_roughness=0.5),
                     hair(sigma_a={"type": "rgb", "value": [0.5, 1.0, 2.0]}, scale=0.5,
                          scale_tilt=-3.0, azimuthal_roughness=0.8)], 3 * 512,
                    rtol=2e-5, atol=1e-6)


@pytest.mark.parametrize("d,message,mitsuba_refuses", [
    ({"longitudinal_roughness": -0.1}, "'longitudinal_roughness' must lie in [0, 1]", True),
    ({"azimuthal_roughness": 1.5}, "'azimuthal_roughness' must lie in [0, 1]", True),
    ({"sigma_a": 0.5, "eumelanin": 1.0}, "not both", True),
    ({"int_ior": 1.2, "ext_ior": 1.2}, "must differ", True),
    ({"int_ior": "unobtainium"}, "unknown material 'unobtainium'", True),
    ({"eta": 1.5}, "unsupported parameter(s) 'eta'", True),
    ({"sigma_a": -1.0}, "'sigma_a' must be non-negative (got [-1.0, -1.0, -1.0])", False),
    ({"sigma_a": {"type": "rgb", "value": [0.5, -0.2, 1.0]}}, "'sigma_a' must be non-negative",
     False),
    ({"eumelanin": 1.0, "scale": 2.0}, "'scale' scales 'sigma_a', which is not given", False),
    ({"eumelanin": -0.5}, "'eumelanin' must be a non-negative concentration (got -0.5)", False),
    ({"sigma_a": 1.0, "scale": -2.0}, "'scale' must be non-negative (got -2)", False),
])
def test07_bad_input(mi, d, message, mitsuba_refuses):
    """Errors name the parameter and the value; what Mitsuba refuses is refused, and so
    is negative absorption, which Mitsuba accepts (and then amplifies light), and a
    ``scale`` beside pigments, which Mitsuba reads and ignores."""
    with pytest.raises(SceneError, match=re.escape(message)):
        hair(**d)
    if mitsuba_refuses:
        with pytest.raises(Exception):
            mi.load_dict({"type": "hair", **d})
    else:
        mi.load_dict({"type": "hair", **d})


def test08_error_names_file_element_and_value(tmp_path):
    """A negative concentration in a scene file: the error gives file:line, the plugin
    and the value."""
    scene = tmp_path / "bad.xml"
    scene.write_text('<scene version="3.0.0">\n  <shape type="sphere">\n'
                     '    <bsdf type="hair">\n      <float name="eumelanin" value="-2"/>\n'
                     '    </bsdf>\n  </shape>\n</scene>\n')
    with pytest.raises(SceneError, match=r"bad\.xml:3.*hair.*'eumelanin'.*-2"):
        load(str(scene))


def test09_mitsuba_samples_p3_in_the_cross_section(mi):
    """The disagreement with Mitsuba 3.9.1 (materials/hair.py): its samples of the p = 3
    lobe all have sin θo = 0, as many of them as that lobe's share of the luminance
    (its density, as gptrace's, says they follow M(θi, θo; v_3)), so χ² rejects its
    samples against its own pdf where gptrace's pass; gptrace draws none there."""
    d = {"type": "hair", "sigma_a": 0.0}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    n, wi = 200_000, unit([0.3, 0.4, 0.8])
    s, r = sample_local(mi, ours, theirs, np.broadcast_to(wi, (n, 3)), seed=7)
    share = np.asarray(ours._lobe_pdf(ours._incident(local_at(wi[None]), True)[5])[3])[0]
    assert 1e-3 < share < 1e-2
    k = np.count_nonzero(p3_samples(r))
    assert abs(k - share * n) < 5 * np.sqrt(share * n)
    assert np.count_nonzero(s["wo"][:, 1] == 0) <= 1
    wo = np.where(r["ok"][:, None], r["wo"], np.nan)
    axis = frame_towards([0.0, 1.0, 0.0])
    p = chi2_p_value(wo, lambda w: mi_bsdf_eval_pdf(mi, theirs, np.broadcast_to(
        wi, (dr.width(w), 3)), numpy3(w))[1], (64, 32), axis, what="Mitsuba's samples")
    assert p < 1e-6
