"""``twosided``: which BSDF each side uses, mirrored directions on the back, sampling
there (χ²), and Mitsuba's values."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable

from ..adapters import (ALPHA, BSDFAdapter, array3, local_interaction, mi_bsdf_eval_pdf,
                        numpy3, random_directions)

FRONT, BACK = [0.2, 0.4, 0.6], [0.7, 0.5, 0.1]


def rgb(v):
    return {"type": "rgb", "value": v}


def front_back():
    return {"type": "twosided", "front": {"type": "diffuse", "reflectance": rgb(FRONT)},
            "back": {"type": "diffuse", "reflectance": rgb(BACK)}}


def one_nested():
    return {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": rgb(FRONT)}}


def table(d):
    """The BSDF table of one shape bound to ``d``: it resolves the two sides."""
    bsdf = load_plugin(d)
    return BSDFTable([bsdf], [bsdf])


def table_eval_pdf(d, wi, wo):
    value, pdf = table(d).eval_pdf(local_interaction(wi), array3(wo))
    return numpy3(value), np.asarray(pdf, np.float64)


def test01_sides():
    """One nested BSDF serves both sides; two are the front and the back; a third, or a
    nested twosided, is an error."""
    one = load_plugin(one_nested())
    assert one.sides()[0] is one.sides()[1]
    two = load_plugin(front_back())
    front, back = two.sides()
    assert np.allclose(front.reflectance.constant, FRONT)
    assert np.allclose(back.reflectance.constant, BACK)
    three = dict(front_back(), third={"type": "diffuse"})
    with pytest.raises(SceneError, match="one or two nested BSDFs"):
        load_plugin(three)
    with pytest.raises(SceneError, match="cannot nest another twosided"):
        load_plugin({"type": "twosided", "inner": one_nested()})


@pytest.mark.parametrize("make, back_rho", [(one_nested, FRONT), (front_back, BACK)])
def test02_back_side_mirrors(make, back_rho):
    """From the back (wi.z < 0) the back BSDF is evaluated with both directions mirrored:
    a diffuse lobe below the surface; nothing crosses the surface."""
    wi, wo = random_directions(4000, 1), random_directions(4000, 2)
    value, pdf = table_eval_pdf(make(), wi, wo)
    rho = np.where(wi[:, 2:] > 0, FRONT, back_rho)
    same = wi[:, 2] * wo[:, 2] > 0
    cos_o = np.where(same, np.abs(wo[:, 2]), 0.0)
    # ρ |cos θo| / π in float32: 1e-6 absolute is ~10 ulp.
    assert np.allclose(value, rho * cos_o[:, None] / np.pi, rtol=0, atol=1e-6)
    assert np.allclose(pdf, cos_o / np.pi, rtol=0, atol=1e-6)


def test03_back_side_sampling_chi2():
    """Samples from the back lie below the surface and follow the table's pdf (χ²); their
    weight is the back reflectance."""
    adapter = BSDFAdapter(table(front_back()), [0.3, -0.5, -0.6])
    assert adapter.chi2() > ALPHA
    wo, weight, pdf = adapter.sample(10_000)
    assert np.all(pdf > 0) and np.all(wo[:, 2] < 0)
    assert np.allclose(weight, BACK, rtol=0, atol=1e-7)  # ρ itself, up to float32 rounding


@pytest.mark.parametrize("make", [one_nested, front_back])
def test04_matches_mitsuba(mi, make):
    """eval and pdf agree with Mitsuba's ``twosided`` on random (wi, wo) on both sides."""
    wi, wo = random_directions(5000, 3), random_directions(5000, 4)
    value, pdf = table_eval_pdf(make(), wi, wo)
    ref_value, ref_pdf = mi_bsdf_eval_pdf(mi, mi.load_dict(make()), wi, wo)
    # Both compute ρ cos/π in float32 from the same inputs: 1e-6 absolute is ~10 ulp.
    assert np.allclose(value, ref_value, rtol=0, atol=1e-6)
    assert np.allclose(pdf, ref_pdf, rtol=0, atol=1e-6)
    assert np.array_equal(pdf > 0, ref_pdf > 0)
