"""``roughdielectric``: defaults, eval, pdf and samples lane by lane against Mitsuba's
(both distributions, anisotropy, both sampling modes, both sides, textured roughness and
factors), sampling against the density (χ²), weights against eval / pdf, energy,
reciprocity, per-lane parameters, and bad input."""
import functools

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.microfacet import BECKMANN, GGX
from gptrace.materials.roughdielectric import RoughDielectric

from ..adapters import (ALPHA, BSDFAdapter, array3, local_interaction, numpy3,
                        random_directions, uniform, unit)
from ..agreement import DISCRETE, agreeing, assert_agree, assert_same
from .glass import (CHECKER, TEXTURED, assert_table_matches_instances, both, directions,
                    eval_pdf_both, interaction, sample_both, uniforms)

N = 10_000


def rough(**params):
    return {"type": "roughdielectric", **params}


CASES = {
    "beckmann": rough(alpha=0.3),
    "ggx": rough(distribution="ggx", alpha=0.3),
    "beckmann-aniso": rough(alpha_u=0.1, alpha_v=0.4),
    "ggx-aniso": rough(distribution="ggx", alpha_u=0.4, alpha_v=0.15),
    "beckmann-all-normals": rough(alpha=0.3, sample_visible=False),
    "ggx-aniso-all-normals": rough(distribution="ggx", alpha_u=0.2, alpha_v=0.5,
                                   sample_visible=False),
    "smooth-ish": rough(distribution="ggx", alpha=0.02),
    "inverted": rough(distribution="ggx", alpha=0.25, int_ior=1.0, ext_ior="diamond"),
    "textured": rough(distribution="ggx",
                      alpha=dict(CHECKER, color0=0.15, color1=0.45),
                      **TEXTURED),
}


def test01_create_and_defaults():
    """Mitsuba's defaults: Beckmann, alpha 0.1, visible normals, bk7 in air; the
    distribution and sampling mode select the kernel; a non-delta BSDF."""
    bsdf = load_plugin(rough())
    assert isinstance(bsdf, RoughDielectric) and bsdf.smooth
    assert bsdf.distribution == BECKMANN and bsdf.sample_visible
    assert bsdf.alpha_u is bsdf.alpha_v and np.allclose(bsdf.alpha_u.constant, 0.1)
    assert bsdf.eta == float(np.float32(np.float32(1.5046) / np.float32(1.000277)))
    assert bsdf.static_key() == (BECKMANN, True)
    assert load_plugin(CASES["ggx-aniso-all-normals"]).static_key() == (GGX, False)
    assert bsdf.sides() == (bsdf, None)


#: Relative tolerances against Mitsuba (see test02), and where directions graze.
RTOL, RTOL_GRAZING, GRAZING = 5e-4, 1e-2, 1e-2
#: Outlier budget of Beckmann's sampled directions: its Newton inversion is
#: ill-conditioned in the far tails (``test_microfacet``).
BECKMANN_TAILS = 5e-3


def rtol(grazing) -> np.ndarray:
    """The relative tolerance of each lane: :data:`RTOL`, or where ``grazing``
    :data:`RTOL_GRAZING` (with 1e-7 absolute, for values that vanish)."""
    return np.where(grazing, RTOL_GRAZING, RTOL)


@functools.lru_cache(maxsize=None)
def samples(mi, case):
    """The BSDFs of ``case`` and their samples from directions(), for test02 and test03."""
    d = CASES[case]
    ours, theirs = both(mi, d)
    wi = directions(N, 3 + len(case))
    u1, u2, uv = uniforms(N, len(case))
    return d, ours, theirs, wi, uv, sample_both(mi, ours, theirs, wi, u1, u2, uv)


@pytest.mark.parametrize("case", list(CASES))
def test02_samples_match_mitsuba(mi, case):
    """From 10⁴ incident directions on both sides (normal, grazing, near the critical
    angle) with the same uniform numbers: the same samples (valid or not), directions,
    densities, eta and weights.

    Both compute the same float32 formulas, but with differently contracted arithmetic
    and their own transcendental functions: the sampled directions agree to 1e-5, and
    weights and densities to 5e-4 relative (the microfacet tests allow 2e-4 for each of
    D, G1 and the visible-normal density, which multiply here; the largest seen is
    1.7e-4), except where wi or wo grazes the surface (|cos θ| < 1e-2, ~2 % of the
    lanes): G1 and 1 / cos θ there amplify the rounding of the inputs themselves, 1e-2
    (the largest seen is 1e-3). Beckmann's Newton inversion is ill-conditioned in
    the far tails (``test_microfacet``): its directions agree on all but 0.5 % of the
    samples, GGX's on all but 0.1 %."""
    d, ours, theirs, wi, uv, (a, b) = samples(mi, case)
    valid, valid_m = a.pdf > 0, np.any(b.weight > 0, axis=1)
    assert_same(valid, valid_m, "failures", DISCRETE)
    both = valid & valid_m
    assert_agree(a.wo[both], b.wo[both], 0, 1e-5, "wo",
                 DISCRETE if d.get("distribution") == GGX else BECKMANN_TAILS)
    close = both & agreeing(a.wo, b.wo, 0, 1e-5)
    grazing = ((np.abs(wi[:, 2]) < GRAZING) | (np.abs(b.wo[:, 2]) < GRAZING))[close]
    assert_agree(a.pdf[close], b.pdf[close], rtol(grazing), 1e-7, "pdf")
    assert np.array_equal(a.eta[close], b.eta[close])
    assert not a.delta.any() and not a.null.any()
    if d.get("sample_visible", True):
        weight_m = b.weight
    else:
        # Mitsuba 3.9.1's weight here omits the ratio D / D' of the density of its own
        # widened sampling lobe, so it is not its own f |cos θo| / pdf; gptrace's is
        # (test04), and is compared with Mitsuba's eval / pdf.
        (value_m, pdf_m) = eval_pdf_both(mi, ours, theirs, wi, b.wo, uv)[1]
        weight_m = value_m / np.where(pdf_m > 0, pdf_m, 1.0)[:, None]
    assert_agree(a.weight[close], weight_m[close], rtol(grazing), 1e-7, "weight")


@pytest.mark.parametrize("case", list(CASES))
def test03_eval_pdf_match_mitsuba(mi, case):
    """eval and pdf at Mitsuba's sampled directions (where the lobes have their mass)
    and at 10⁴ uniformly random ones, both sides; tolerances as in test02."""
    d, ours, theirs, wi, uv, (_, b) = samples(mi, case)
    for wo in (b.wo, directions(N, 11 + len(case))):
        (value, pdf), (value_m, pdf_m) = eval_pdf_both(mi, ours, theirs, wi, wo, uv)
        grazing = (np.abs(wi[:, 2]) < GRAZING) | (np.abs(wo[:, 2]) < GRAZING)
        assert_agree(pdf, pdf_m, rtol(grazing), 1e-7, "pdf")
        assert_agree(value, value_m, rtol(grazing), 1e-7, "eval")
        assert_same(pdf > 0, pdf_m > 0, "support", DISCRETE)


CHI2_CASES = [  # (case, wi): both sides, grazing, both sampling modes, inverted indices
    ("ggx", [0.48, -0.3, 0.82]), ("ggx", [0.3, 0.2, -0.9]), ("beckmann", [0.9, 0.1, 0.2]),
    ("beckmann-all-normals", [0.5, 0.4, -0.6]), ("ggx-aniso-all-normals", [-0.3, 0.5, 0.7]),
    ("ggx-aniso", [0.2, 0.6, -0.7]), ("inverted", [0.7, 0.0, -0.5]),
]


def lobe(case, alpha_scale=1.0):
    """The BSDF of ``case`` with roughness made wider, for the χ² grid to resolve it."""
    d = dict(CASES[case])
    for k in ("alpha", "alpha_u", "alpha_v"):
        if k in d:
            d[k] = min(1.0, d[k] * alpha_scale)
    return load_plugin(d)


def fast_then_slow(cases, fast: int = 2):
    """Parameters: the first ``fast`` cases always, the others as slow tests."""
    return cases[:fast] + [pytest.param(*(c if isinstance(c, tuple) else (c,)),
                                        marks=pytest.mark.slow) for c in cases[fast:]]


@pytest.mark.parametrize("case, wi", fast_then_slow(CHI2_CASES))
def test04_sampling_matches_pdf(case, wi):
    """χ² of 2·10⁵ sampled directions against eval_pdf's density over the whole sphere
    (reflection and refraction, wi on either side); no sample where the density is 0.
    Roughnesses are doubled so that the lobes span several cells of the 48 x 24 grid
    (narrower ones are shown equal to Mitsuba's pointwise, test02). At each sample,
    eval_pdf gives the sample's density and weight f |cos θo| / pdf again, to float32
    rounding: the half-vector recomputed from (wi, wo) loses digits where wi + η wo is
    short (refraction near the critical angle; 1e-3 relative, the largest seen 3e-4),
    and the weight, in which D cancels, agrees to 1e-4 (the largest seen 5e-6)."""
    bsdf = lobe(case, 2.0)
    adapter = BSDFAdapter(bsdf, wi)
    assert adapter.chi2(res=(48, 24)) > ALPHA
    wo, weight, pdf = adapter.sample(20_000, seed=7)
    ok = pdf > 0
    value, pdf_eval = adapter.eval_pdf(array3(wo[ok]))
    value, pdf_eval = numpy3(value), np.asarray(pdf_eval)
    assert np.all(np.abs(pdf_eval - pdf[ok]) <= 1e-3 * pdf[ok])
    assert np.all(np.abs(value / pdf_eval[:, None] - weight[ok]) <= 1e-4 * weight[ok])


@pytest.mark.parametrize("case", fast_then_slow(
    ["ggx", "beckmann-all-normals", "ggx-aniso", "inverted"], fast=1))
def test05_white_furnace(case):
    """Albedo ≤ 1 from either side: the mean sample weight, with refraction's radiance
    scaling undone (times bs.eta²), is at most 1 (within 5 standard errors), and equals
    the integral of eval over the sphere (likewise scaled) estimated by uniform
    directions; a smooth-ish interface loses almost nothing (> 0.97)."""
    bsdf = load_plugin(CASES[case])
    n = 400_000
    for wi in ([0.6, 0.0, 0.8], [0.2, -0.5, -0.7]):
        adapter = BSDFAdapter(bsdf, wi)
        u1, u2 = uniform(n, 3)
        bs, weight = bsdf.sample(adapter.interaction(n), u1, u2)
        w = numpy3(weight)[:, 0] * np.asarray(bs.eta) ** 2
        mean, se = w.mean(), w.std() / np.sqrt(n)
        assert mean <= 1 + 5 * se
        wo = random_directions(n, 4)
        value = numpy3(adapter.eval_pdf(array3(wo))[0])[:, 0]
        side = wi[2] > 0
        eta_o = np.where(np.sign(wo[:, 2]) == np.sign(wi[2]), 1.0,
                         bsdf.eta if side else 1 / bsdf.eta)
        e = value * eta_o ** 2 * 4 * np.pi
        assert abs(e.mean() - mean) < 5 * np.hypot(se, e.std() / np.sqrt(n))
    smooth = BSDFAdapter(load_plugin(CASES["smooth-ish"]), [0.6, 0.0, 0.8])
    _, weight, pdf = smooth.sample(n)
    assert weight[:, 0].mean() > 0  # sanity
    u1, u2 = uniform(n, 5)
    bs, weight = smooth.bsdf.sample(smooth.interaction(n), u1, u2)
    assert np.mean(numpy3(weight)[:, 0] * np.asarray(bs.eta) ** 2) > 0.97


def test06_reciprocity():
    """Swapping wi and wo: the reflection's f = eval / |cos θo| is symmetric; the
    refraction's satisfies f(wo, wi) = η² f(wi, wo), η the relative index seen from wi
    (radiance's 1/η² scaling is what breaks plain symmetry: Veach 1997, eq. 5.14).
    float32: 1e-3 relative (the largest seen 3e-4) and 1e-6 absolute for the far tails
    (f < 1e-3, where up to 2e-3 relative is seen; the lobes' peaks are ~1), away from
    directions that graze the surface or the microfacet (|cos| < 0.05): a refraction
    that grazes the microfacet is one at its critical angle, where 1 - F has an infinite
    derivative (errors of 1e-2 are seen there)."""
    bsdf = load_plugin(CASES["ggx-aniso"])
    wi, wo = random_directions(N, 5), random_directions(N, 6)
    eta = np.where(wi[:, 2] > 0, bsdf.eta, 1 / bsdf.eta)
    m = unit(wi + wo * np.where(wi[:, 2] * wo[:, 2] > 0, 1.0, eta)[:, None])
    keep = np.all(np.abs([wi[:, 2], wo[:, 2], np.sum(wi * m, axis=1), np.sum(wo * m, axis=1)])
                  > 0.05, axis=0)
    wi, wo, eta = wi[keep], wo[keep], eta[keep]
    f_io = numpy3(bsdf.eval(local_interaction(wi), array3(wo)))[:, 0] / np.abs(wo[:, 2])
    f_oi = numpy3(bsdf.eval(local_interaction(wo), array3(wi)))[:, 0] / np.abs(wi[:, 2])
    scale = np.where(wi[:, 2] * wo[:, 2] > 0, 1.0, eta ** 2)
    assert np.mean(f_io > 0) > 0.3
    assert np.allclose(f_oi, scale * f_io, rtol=1e-3, atol=1e-6)


def test07_per_lane_parameters():
    """Rough dielectrics of one distribution and sampling mode share a kernel, each lane
    with its own roughness and index, as each instance alone; another distribution gets
    a kernel of its own."""
    assert_table_matches_instances([
        load_plugin(rough(distribution="ggx", alpha=0.1, int_ior=1.33)),
        load_plugin(rough(distribution="ggx", alpha_u=0.4, alpha_v=0.2, int_ior="diamond")),
        load_plugin(rough(alpha=0.2))], groups=2)


def test08_textured_roughness_varies():
    """A checkerboard roughness gives each lane the roughness of its square (the
    lanes agree with a plain BSDF of that roughness); Mitsuba's agreement is in test02."""
    textured = load_plugin(rough(distribution="ggx", alpha=dict(CHECKER, color0=0.15,
                                                                 color1=0.45)))
    wi, wo = random_directions(4000, 9), random_directions(4000, 10)
    uv = np.random.default_rng(3).random((4000, 2))
    value = numpy3(textured.eval(interaction(wi, uv), array3(wo)))
    cells = np.floor(uv * 8) % 2  # to_uv scales by 4, and frac > 0.5 halves each unit
    # eval_1 of Mitsuba 3.9.1's checkerboard picks color0 where the halves differ.
    alpha = np.where(cells[:, 0] != cells[:, 1], 0.15, 0.45)
    for a in (0.15, 0.45):
        plain = numpy3(load_plugin(rough(distribution="ggx", alpha=a)).eval(
            local_interaction(wi), array3(wo)))
        here = alpha == a
        assert np.allclose(value[here], plain[here], rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("params, message", [
    ({"int_ior": 1.5, "ext_ior": 1.5}, "must differ"),
    ({"alpha": -0.1}, "must be positive"),
    ({"alpha": 0.1, "alpha_u": 0.2, "alpha_v": 0.2}, "not both"),
    ({"alpha_u": 0.2}, "must be given together"),
    ({"distribution": "phong"}, "is not 'beckmann' or 'ggx'"),
    ({"int_ior": "unobtainium"}, "unknown material"),
    ({"sample_visible": "maybe"}, "must be a boolean"),
])
def test09_bad_input(params, message):
    with pytest.raises(SceneError, match=message):
        load_plugin(rough(**params))


def test10_zero_roughness_is_clamped():
    """alpha = 0 is accepted, as in Mitsuba, and means the 1e-4 floor of every
    microfacet distribution; GGX and Beckmann are case-insensitive names."""
    bsdf = load_plugin(rough(alpha=0.0, distribution="GGX"))
    assert bsdf.distribution == GGX
    _, weight, pdf = BSDFAdapter(bsdf, [0.6, 0.0, 0.8]).sample(1000)
    assert np.all(np.isfinite(weight)) and np.median(pdf) > 1e6  # nearly a delta
