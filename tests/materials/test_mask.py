"""``mask``: defaults and bad input, eval, pdf and samples against Mitsuba's plugin on the
same inputs (smooth, rough, delta and two-sided nested BSDFs, textured and out-of-range
opacity), χ² of the nested lobe's sampling, energy, reciprocity and per-lane parameters.

The helpers that drive both renderers' BSDFs at full surface interactions are in
:mod:`tests.materials.pairs`.
"""
import re

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.twosided import TwoSided
from gptrace.materials.mask import Mask

from ..adapters import ALPHA, local_interaction, numpy3, uniform, unit
from ..agreement import assert_agree
from .pairs import (CHECKER, DIFFUSE, ROUGH, N, assert_per_lane, assert_samples_match, directions,
                    eval_pdf_both, interactions, mi_load, reciprocal, rgb, sample_both,
                    smooth_part_chi2, uv_points)

CASES = {
    "diffuse": {"opacity": 0.3, "bsdf": DIFFUSE},
    "default-opacity": {"bsdf": DIFFUSE},
    "rough-textured": {"opacity": CHECKER, "bsdf": ROUGH},
    "conductor": {"opacity": 0.6, "bsdf": {"type": "conductor", "material": "Cu"}},
    "dielectric": {"opacity": 0.45, "bsdf": {"type": "dielectric"}},
    "twosided": {"opacity": rgb([0.2, 0.4, 0.9]), "leaf": {"type": "twosided", "bsdf": DIFFUSE}},
    "over-one": {"opacity": 1.5, "bsdf": DIFFUSE},     # clamped to 1
    "below-zero": {"opacity": -0.5, "bsdf": DIFFUSE},  # clamped to 0
}


def mask(**kw):
    return load_plugin({"type": "mask", **kw})


def test01_create_and_defaults():
    """Opacity 0.5 by default and any value accepted (clamped when used, as Mitsuba
    does); smooth when the nested BSDF is; a nested twosided BSDF is called through
    its two sides."""
    m = mask(bsdf=DIFFUSE)
    assert isinstance(m, Mask) and m.name == "mask" and m.smooth
    assert np.array_equal(m.opacity.constant, [0.5] * 3) and m.sides() == (m, None)
    assert not mask(bsdf={"type": "conductor"}).smooth
    assert mask(bsdf={"type": "conductor"}).static_key() != m.static_key()
    leaf = mask(**CASES["twosided"])
    assert isinstance(leaf.nested, TwoSided) and leaf.nested.front is leaf.nested.back


@pytest.mark.parametrize("d,message", [
    ({}, "needs exactly 1 nested bsdf plugin(s) (got 0)"),
    ({"a": DIFFUSE, "b": DIFFUSE}, "needs exactly 1 nested bsdf plugin(s) (got 2)"),
    ({"bsdf": DIFFUSE, "alpha": 0.5}, "unsupported parameter(s) 'alpha'"),
    ({"bsdf": {"type": "nosuchbsdf"}}, "unsupported bsdf plugin 'nosuchbsdf'"),
    ({"bsdf": DIFFUSE, "opacity": "half"}, "'opacity'"),
])
def test02_bad_input(mi, d, message):
    """Mitsuba rejects the same inputs (checked here too)."""
    with pytest.raises(SceneError, match=re.escape(message)):
        mask(**d)
    with pytest.raises(Exception):
        mi.load_dict({"type": "mask", **d})


@pytest.mark.parametrize("case", list(CASES))
def test03_matches_mitsuba(mi, case):
    """eval and pdf on random (wi, wo) on both sides, grazing and normal directions
    included, at random uv; samples from random wi with the same uniform numbers: the
    nested lobe (pdf times the opacity, the nested weight) where ``u1 < opacity``, else
    the null lobe (wo = -wi, pdf 1 - opacity, weight 1)."""
    d = {"type": "mask", **CASES[case]}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    wi, wo, uv = directions(N, 1), directions(N, 2), uv_points(N, 3)
    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs,
                                                   interactions(mi, wi, uv), wo)
    # The nested BSDF's float32 formulas times the same float32 opacity: the largest
    # difference seen is 2e-6 relative (the rough conductor's, test_roughconductor; Xeon
    # AVX-512 and EPYC AVX2).
    assert_agree(value, ref_value, 2e-5, 1e-7, "eval")
    assert_agree(pdf, ref_pdf, 2e-5, 1e-7, "pdf")
    assert np.array_equal(pdf > 0, ref_pdf > 0)
    wi = directions(N, 4)
    s, r = sample_both(mi, ours, theirs, interactions(mi, wi, uv))
    # The nested sampler's tolerances (test_roughconductor: 1e-5 in wo, 1e-3 relative in
    # the weight and density of a sample near grazing).
    assert_samples_match(s, r, 1e-3, 1e-5, case)
    assert np.all(s["delta"][s["null"]])
    assert np.array_equal(s["wo"][s["null"]], -np.float32(wi[s["null"]]))


def test04_lobe_choice():
    """The null lobe is taken where u1 >= opacity, from either side, and passes wi
    straight through; the nested one where u1 < opacity, with u1 / opacity."""
    opacity = 0.3
    m = mask(opacity=opacity, bsdf=DIFFUSE)
    wi = directions(N, 5)
    u1, u2 = uniform(N, 6)
    bs, weight = m.sample(local_interaction(wi), u1, u2)
    null = np.asarray(u1) >= np.float32(opacity)
    assert np.array_equal(np.asarray(bs.null), null)
    assert np.array_equal(numpy3(bs.wo)[null], -np.float32(wi[null]))
    assert np.all(numpy3(weight)[null] == 1)
    assert np.allclose(np.asarray(bs.pdf)[null], 1 - opacity, rtol=1e-6)
    nested = load_plugin(DIFFUSE)
    bs_n, w_n = nested.sample(local_interaction(wi), u1 / np.float32(opacity), u2)
    up = ~null & (wi[:, 2] > 0)
    assert np.array_equal(numpy3(bs.wo)[up], numpy3(bs_n.wo)[up])
    assert np.array_equal(numpy3(weight)[up], numpy3(w_n)[up])
    assert np.allclose(np.asarray(bs.pdf)[up], opacity * np.asarray(bs_n.pdf)[up], rtol=1e-6)


@pytest.mark.parametrize("nested,wi", [(DIFFUSE, [0.3, 0.2, 0.9]), (ROUGH, [0.8, -0.3, 0.4]),
                                       ({"type": "twosided", "bsdf": ROUGH}, [0.3, 0.5, -0.6])])
def test05_sampling_chi2(nested, wi):
    """The nested lobe's samples follow the pdf (opacity times the nested density; the
    null samples, a fraction 1 - opacity, count as failed)."""
    assert smooth_part_chi2(mask(opacity=0.7, bsdf=nested), wi) > ALPHA


def test06_energy_and_reciprocity():
    """The albedo (the mean sample weight, null lobe included) is opacity times the
    nested BSDF's plus 1 - opacity: at most 1. f(wi, wo) = f(wo, wi)."""
    n = 100_000
    for opacity in (0.0, 0.25, 0.8, 1.0):
        for wi in ([0, 0, 1], [0.7, 0.2, 0.3], [0.4, 0.1, -0.5]):
            wi = unit(wi)
            m = mask(opacity=opacity, bsdf={"type": "diffuse", "reflectance": 0.9})
            u1, u2 = uniform(n, 7)
            _, weight = m.sample(local_interaction(np.broadcast_to(wi, (n, 3))), u1, u2)
            albedo = numpy3(weight)[:, 0].mean()
            expected = (1 - opacity) + (opacity * 0.9 if wi[2] > 0 else 0.0)
            assert albedo <= 1 + 1e-6
            assert abs(albedo - expected) < 5 * np.sqrt(opacity * (1 - opacity) / n) + 1e-6
    f_io, f_oi = reciprocal(mask(opacity=CHECKER, bsdf=ROUGH))
    assert np.count_nonzero(f_io[:, 0]) > N / 5
    # float32; dividing by a cosine near 1e-3 amplifies the rounding of the half vector.
    assert np.allclose(f_io, f_oi, rtol=1e-4, atol=1e-6)


def test07_per_lane_parameters():
    """Masks that differ in opacity and nested BSDF share one kernel; each lane gets its
    own mask's opacity and nested BSDF, in eval and in sample."""
    assert_per_lane([mask(opacity=0.3, bsdf=DIFFUSE), mask(opacity=CHECKER, bsdf=ROUGH)], 2048)
