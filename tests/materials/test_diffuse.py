"""``diffuse``: defaults, the Lambertian values, its sampling (χ²), Mitsuba's values,
and per-lane parameters of several instances."""
import numpy as np

from gptrace.backend import Array3f, UInt32, dr
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.materials.diffuse import Diffuse

from ..adapters import (ALPHA, BSDFAdapter, array3, local_interaction, mi_bsdf_eval_pdf,
                        numpy3, random_directions, uniform)
from ..chi2 import chi2_direction_points

RHO = [0.2, 0.4, 0.6]


def diffuse(rho=RHO):
    return load_plugin({"type": "diffuse", "reflectance": {"type": "rgb", "value": rho}})


def test01_create_and_defaults():
    """The registry builds ``diffuse``; its default reflectance is 0.5, as Mitsuba's."""
    bsdf = load_plugin({"type": "diffuse"})
    assert isinstance(bsdf, Diffuse) and bsdf.name == "diffuse" and bsdf.smooth
    assert np.array_equal(bsdf.reflectance.constant, [0.5, 0.5, 0.5])
    assert np.allclose(diffuse().reflectance.constant, RHO)
    assert bsdf.sides() == (bsdf, None)  # one-sided


def test02_eval_pdf_analytic():
    """f |cos θo| = ρ cos θo / π and pdf = cos θo / π above the horizon, 0 below it
    (on either side of wi or wo)."""
    wi, wo = random_directions(4000, 1), random_directions(4000, 2)
    value, pdf = diffuse().eval_pdf(local_interaction(wi), array3(wo))
    value, pdf = numpy3(value), np.asarray(pdf)
    up = (wi[:, 2] > 0) & (wo[:, 2] > 0)
    cos_o = np.where(up, wo[:, 2], 0.0)
    # float32 evaluation of a product of values <= 1: 1e-6 absolute is ~10 ulp.
    assert np.allclose(value, np.outer(cos_o / np.pi, RHO), rtol=0, atol=1e-6)
    assert np.allclose(pdf, cos_o / np.pi, rtol=0, atol=1e-6)
    assert np.all(value[~up] == 0) and np.all(pdf[~up] == 0)


def test03_sampling_chi2():
    """Sampled wo follow the pdf (χ²); each weight is f |cos θo| / pdf = ρ exactly; the
    sample's pdf is what eval_pdf gives its direction. From below the horizon every
    sample fails (pdf and weight 0)."""
    adapter = BSDFAdapter(diffuse(), [0.8, -0.3, 0.2])
    assert adapter.chi2() > ALPHA
    wo, weight, pdf = adapter.sample(20_000)
    assert np.all(pdf > 0)
    assert np.allclose(weight, RHO, rtol=0, atol=1e-7)  # ρ itself, up to its float32 rounding
    value, pdf_eval = adapter.eval_pdf(array3(wo))
    # Same float32 formula, evaluated on the sampled direction: agreement to ~10 ulp.
    assert np.allclose(np.asarray(pdf_eval), pdf, rtol=1e-5, atol=0)
    assert np.allclose(numpy3(value) / pdf[:, None], weight, rtol=1e-5)
    _, weight, pdf = BSDFAdapter(diffuse(), [0.3, 0.1, -0.9]).sample(1000)
    assert np.all(pdf == 0) and np.all(weight == 0)


def test04_matches_mitsuba(mi):
    """eval and pdf agree with Mitsuba's ``diffuse`` on random (wi, wo), both sides."""
    wi, wo = random_directions(5000, 3), random_directions(5000, 4)
    value, pdf = diffuse().eval_pdf(local_interaction(wi), array3(wo))
    ref_bsdf = mi.load_dict({"type": "diffuse", "reflectance": {"type": "rgb", "value": RHO}})
    ref_value, ref_pdf = mi_bsdf_eval_pdf(mi, ref_bsdf, wi, wo)
    # Both compute ρ cos/π in float32 from the same inputs: 1e-6 absolute is ~10 ulp.
    assert np.allclose(numpy3(value), ref_value, rtol=0, atol=1e-6)
    assert np.allclose(np.asarray(pdf), ref_pdf, rtol=0, atol=1e-6)
    assert np.array_equal(np.asarray(pdf) > 0, ref_pdf > 0)


def test05_per_lane_parameters():
    """Two diffuse BSDFs in one table share one kernel; each lane gets the reflectance
    of the shape it hit, in eval and in sample; a lane without a BSDF gets 0."""
    a, b = diffuse([0.1, 0.2, 0.3]), diffuse([0.9, 0.8, 0.7])
    table = BSDFTable([a, b], [a, b])
    assert len(table.table.groups) == 1  # one class, one static key: gathered per lane
    n = 64
    si = BSDFAdapter(table, [0.3, 0.2, 0.9]).interaction(n)
    si.shape = dr.arange(UInt32, n) % 2
    wo = Array3f(0.0, 0.6, 0.8)
    value, _ = table.eval_pdf(si, wo)
    lanes = np.arange(n) % 2
    rho = np.where(lanes[:, None] == 0, [0.1, 0.2, 0.3], [0.9, 0.8, 0.7])
    # ρ cos θo / π in float32: 1e-6 absolute is ~10 ulp.
    assert np.allclose(numpy3(value), rho * 0.8 / np.pi, rtol=0, atol=1e-6)
    u1, u2 = uniform(n, 5)
    _, weight = table.sample(si, u1, u2)
    assert np.allclose(numpy3(weight), rho, rtol=0, atol=1e-7)  # the weight is ρ itself

    # The dispatch itself: an index past the table selects no plugin and yields 0.
    index = UInt32([0, 1, 2, 7])
    out = table.table.dispatch(index, True, lambda bsdf, here: bsdf.reflectance.eval(None, here),
                               Array3f(0.0))
    assert np.allclose(numpy3(out), [[0.1, 0.2, 0.3], [0.9, 0.8, 0.7], [0, 0, 0], [0, 0, 0]],
                       atol=1e-7)


def test06_chi2_has_power():
    """The test rejects a wrong density: cosine samples against a uniform hemisphere."""
    wo = BSDFAdapter(diffuse(), [0, 0, 1]).sample(200_000)[0]
    p = chi2_direction_points(wo, lambda w: dr.select(w.z > 0, 1 / (2 * np.pi), 0.0))
    assert p < 1e-6
