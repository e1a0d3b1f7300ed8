"""``tabphase``: pointwise against Mitsuba's plugin (eval, pdf, and sample on the same
uniform numbers, 10⁴ random inputs, tables with empty intervals, flat intervals and two
entries), χ² of sampling, normalisation, its CDF inverted, and bad tables refused where
Mitsuba refuses them, naming the file, the line and the value."""
import numpy as np
import pytest

from gptrace.backend import Float
from gptrace.core.distribution import ContinuousDistribution
from gptrace.errors import SceneError
from gptrace.loader import load_file, load_plugin

from ..adapters import (ALPHA, array3, assert_phase_matches_mitsuba, chi2_p_value,
                        frame_towards, medium_interactions, numpy3, random_directions, uniform)

TABLES = {
    "forward": "0.05, 0.06, 0.08, 0.1, 0.15, 0.25, 0.5, 1.2, 3.5, 9.0",
    "empty-ends": "0 0 0.3 1.5 0.2 0 0 0.8 0 0",     # empty intervals inside and at both ends
    "flat": "1, 1, 1, 2, 2, 0.5, 0.5",               # equal neighbours: the linear case
    "two": "3 1",
    "backward-unnormalised": "40 12 5 2 1 1 1 1 2 3 4 5 5 5 5 5",
}
N = 10_000


def both(mi, values):
    d = {"type": "tabphase", "values": values}
    return load_plugin(d), mi.load_dict(d)


@pytest.mark.parametrize("name", TABLES)
def test01_pointwise_against_mitsuba(mi, name):
    """eval and pdf at random (wi, wo), and sample at random (wi, u2): the same
    direction, weight and pdf as Mitsuba's plugin (measured: eval and pdf equal to the
    bit, directions within 1.8e-7; Intel Xeon with AVX-512)."""
    ours, theirs = both(mi, TABLES[name])
    assert_phase_matches_mitsuba(mi, ours, theirs, random_directions(N, 1),
                                 sample_pdf_rtol=2e-5)


WI = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])


def test02_sampling_chi2():
    """Sampled directions follow the density (histogrammed about -wi), a table with
    empty intervals included; a table that differs in one entry is told apart."""
    u1, u2 = uniform(200_000, 5)
    mei = medium_interactions(np.broadcast_to(WI, (200_000, 3)))[0]
    for name in ("forward", "empty-ends", "flat"):
        phase = load_plugin({"type": "tabphase", "values": TABLES[name]})
        samples = numpy3(phase.sample(mei, u1, u2)[0])

        def pdf(w, phase=phase):
            return phase.eval_pdf(medium_interactions(np.broadcast_to(WI, (len(w.x), 3)))[0],
                                  w)[1]
        assert chi2_p_value(samples, pdf, (16, 40), frame=frame_towards(-WI),
                            what=name) > ALPHA
    wrong = load_plugin({"type": "tabphase", "values": TABLES["forward"].replace("3.5", "3.1")})
    samples = numpy3(load_plugin({"type": "tabphase", "values": TABLES["forward"]})
                     .sample(mei, u1, u2)[0])
    assert chi2_p_value(samples, lambda w: wrong.eval_pdf(
        medium_interactions(np.broadcast_to(WI, (len(w.x), 3)))[0], w)[1], (16, 40),
        frame=frame_towards(-WI)) < 1e-6


def test03_normalised_and_oriented():
    """∫ p dω = 1 (the trapezoid rule on the table's nodes is exact for its linear
    interpolant), and the last value is forward scattering (wo = -wi)."""
    for values in TABLES.values():
        y = np.array(values.replace(",", " ").split(), float)
        mu = np.linspace(-1, 1, len(y))
        wo = -np.stack([np.sqrt(1 - mu ** 2), np.zeros_like(mu), mu], axis=1)
        mei = medium_interactions(np.tile([0, 0, 1.0], (len(mu), 1)))[0]
        p = np.asarray(load_plugin({"type": "tabphase", "values": values})
                       .eval_pdf(mei, array3(wo))[0], np.float64)
        assert abs(2 * np.pi * np.trapezoid(p, mu) - 1) < 1e-6
        np.testing.assert_allclose(p / p.max(), y / y.max(), rtol=1e-5, atol=1e-6)


def test04_cdf_inverted():
    """The sampled μ inverts the normalised CDF (the integral of the interpolant, computed
    here in float64) to within 2e-6 over a grid of u, stays in the intervals with mass,
    and the distribution's density is the interpolant."""
    y = np.array(TABLES["empty-ends"].split(), float)
    d = ContinuousDistribution(-1.0, 1.0, y)
    u = np.linspace(0.0, 1.0, 20_001, dtype=np.float32)
    mu = np.asarray(d.sample(Float(u)), np.float64)
    nodes = np.linspace(-1, 1, len(y))
    cdf_nodes = np.concatenate([[0], np.cumsum(0.5 * (y[1:] + y[:-1]) * (nodes[1] - nodes[0]))])
    k = np.clip(np.searchsorted(nodes, mu, side="right") - 1, 0, len(y) - 2)
    t = mu - nodes[k]
    slope = (y[k + 1] - y[k]) / (nodes[1] - nodes[0])
    cdf = (cdf_nodes[k] + y[k] * t + 0.5 * slope * t * t) / cdf_nodes[-1]
    assert np.max(np.abs(cdf - u)) < 2e-6
    eps = 1e-6   # the table's mass lies in [nodes[1], nodes[8]], none in (nodes[5], nodes[6])
    assert np.all((mu >= nodes[1] - eps) & (mu <= nodes[8] + eps))
    assert not np.any((mu > nodes[5] + eps) & (mu < nodes[6] - eps))
    grid = np.linspace(-1, 1, 1001, dtype=np.float32)
    np.testing.assert_allclose(np.asarray(d.eval_pdf(Float(grid))), np.interp(grid, nodes, y),
                               rtol=1e-5, atol=1e-6)


def test05_samples_and_pdf_agree():
    """The pdf ``sample`` returns is ``eval_pdf`` at the sampled direction, its weight 1."""
    phase = load_plugin({"type": "tabphase", "values": TABLES["backward-unnormalised"]})
    wi = random_directions(N, 7)
    mei = medium_interactions(wi)[0]
    wo, weight, pdf = phase.sample(mei, *uniform(N, 8))
    np.testing.assert_allclose(np.asarray(pdf), np.asarray(phase.eval_pdf(mei, wo)[1]),
                               rtol=2e-4)
    assert np.all(np.asarray(weight) == 1.0)


PHASE = """<scene version="3.0.0">
    <medium type="homogeneous" id="fog">
        <phase type="tabphase">
            {param}
        </phase>
    </medium>
</scene>
"""


@pytest.mark.parametrize("param,message,refused_by_mitsuba", [
    ('<string name="values" value="1"/>', r"needs at least two values \(got 1\)", True),
    ('<string name="values" value=" , "/>', r"needs at least two values \(got 0\)", True),
    ('<string name="values" value="1, 0.5, -0.25"/>', r"entry 3 of 3 \(-0.25\) is negative",
     True),
    ('<string name="values" value="0 0 0"/>', "all values are zero: no probability mass", True),
    ('<string name="values" value="1, 2, x"/>', r"could not parse 'x' as a number", True),
    ('<float name="values" value="1"/>', r"'values' must be a string", True),
    ('', r"missing required parameter 'values'", True),
    ('<string name="values" value="nan 1"/>', r"entry 1 of 2 \(nan\) is not finite", True),
    ('<string name="values" value="1 inf"/>', r"entry 2 of 2 \(inf\) is not finite", False),
    ('<string name="values" value="0.5abc 1"/>', r"could not parse '0.5abc'", False),
])
def test06_bad_tables(mi, tmp_path, param, message, refused_by_mitsuba):
    """Tables that are no density are errors naming the file, the line, the element and
    the value; Mitsuba 3.9.1 refuses the same ones, except the last two, which it loads
    (and renders as Inf, or reads as 0.5)."""
    path = tmp_path / "tab.xml"
    path.write_text(PHASE.format(param=param))
    with pytest.raises(SceneError, match=rf"tab.xml:\d+.*phase 'tabphase': .*{message}"):
        load_file(path)
    try:
        mi.load_file(str(path))
        refused = False
    except Exception:   # Mitsuba raises RuntimeError or its own exception types
        refused = True
    assert refused == refused_by_mitsuba
