"""``blendphase``: pointwise against Mitsuba's plugin (eval and pdf at random directions
and points, a constant weight and weights from one- and three-channel grids that stray
outside [0, 1]; sampled directions, weights and densities on the same uniform numbers),
χ² of sampling, the extreme weights, and bad input refused where Mitsuba refuses it."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_file, load_plugin
from gptrace.readers.vol import write_vol

from ..adapters import (ALPHA, array3, assert_phase_matches_mitsuba, chi2_p_value,
                        frame_towards, medium_interactions, mi_dict, numpy3, random_directions,
                        uniform)

N = 10_000
HG = {"type": "hg", "g": 0.8}
PAIRS = {
    "hg-rayleigh": (HG, {"type": "rayleigh"}),
    "tabphase-isotropic": ({"type": "tabphase", "values": "3, 1, 0.5, 0.2, 1, 4"},
                           {"type": "isotropic"}),
    "nested": ({"type": "blendphase", "weight": 0.25, "a": {"type": "hg", "g": -0.6},
                "b": {"type": "isotropic"}}, HG),
}


def weights(tmp_path):
    """The weights tested: a float, a grid of one channel and one of three, both placed
    over [-1, 1]³ and holding values in [-0.2, 1.2] (clamped where used)."""
    rng = np.random.default_rng(4)
    place = np.array([[2.0, 0, 0, -1], [0, 2, 0, -1], [0, 0, 2, -1], [0, 0, 0, 1]])
    out = {"float": 0.35}
    for channels in (1, 3):
        path = tmp_path / f"w{channels}.vol"
        write_vol(path, rng.uniform(-0.2, 1.2, (4, 5, 6, channels)))
        out[f"grid{channels}"] = {"type": "gridvolume", "filename": str(path),
                                  "to_world": place}
    return out


def blend(weight, pair):
    a, b = PAIRS[pair]
    return {"type": "blendphase", "weight": weight, "phase_0": a, "phase_1": b}


@pytest.mark.parametrize("pair", PAIRS)
@pytest.mark.parametrize("which", ["float", "grid1", "grid3"])
def test01_pointwise_against_mitsuba(mi, tmp_path, which, pair):
    """eval and pdf at random (wi, wo, p), and sample on the same (u1, u2): the same
    values, directions, weights and densities as Mitsuba's plugin; the density sampling
    reports is the mixture's at the sampled direction, in both."""
    d = blend(weights(tmp_path)[which], pair)
    ours, theirs = load_plugin(d), mi.load_dict(mi_dict(mi, d))
    p = np.random.default_rng(9).uniform(-1.1, 1.1, (N, 3))
    mei, (wo, _, pdf) = assert_phase_matches_mitsuba(mi, ours, theirs,
                                                     random_directions(N, 1), p)
    np.testing.assert_allclose(np.asarray(pdf), np.asarray(ours.eval_pdf(mei, wo)[1]),
                               rtol=2e-4)


WI = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])


def test02_sampling_chi2():
    """Sampled directions follow the density, histogrammed about -wi (where hg
    concentrates), for each pair; a blend weighted 0.4 is told from one weighted 0.35."""
    n = 200_000
    u1, u2 = uniform(n, 5)
    mei = medium_interactions(np.broadcast_to(WI, (n, 3)))[0]

    def pdf_of(phase):
        return lambda w: phase.eval_pdf(
            medium_interactions(np.broadcast_to(WI, (len(w.x), 3)))[0], w)[1]
    for pair in PAIRS:
        phase = load_plugin(blend(0.35, pair))
        samples = numpy3(phase.sample(mei, u1, u2)[0])
        assert chi2_p_value(samples, pdf_of(phase), (24, 48), frame=frame_towards(-WI),
                            what=pair) > ALPHA
    samples = numpy3(load_plugin(blend(0.4, "hg-rayleigh")).sample(mei, u1, u2)[0])
    assert chi2_p_value(samples, pdf_of(load_plugin(blend(0.35, "hg-rayleigh"))), (24, 48),
                        frame=frame_towards(-WI)) < 1e-6


def test03_extreme_weights_are_the_nested_phase_functions():
    """Weight 0 is the first phase function and 1 the second, in value, pdf and samples."""
    wi = random_directions(N, 11)
    mei = medium_interactions(wi)[0]
    wo = array3(random_directions(N, 12))
    u1, u2 = uniform(N, 13)
    for weight, k in ((0.0, 0), (1.0, 1), (-0.5, 0), (2.0, 1)):
        ours = load_plugin(blend(weight, "hg-rayleigh"))
        nested = load_plugin(PAIRS["hg-rayleigh"][k])
        for a, b in zip(ours.eval_pdf(mei, wo), nested.eval_pdf(mei, wo)):
            np.testing.assert_array_equal(np.asarray(a), np.asarray(b))
        s, r = ours.sample(mei, u1, u2), nested.sample(mei, u1, u2)   # u1 / 1, (u1 - 0) / 1
        np.testing.assert_array_equal(numpy3(s[0]), numpy3(r[0]))
        # The blend's pdf is eval_pdf at the sampled direction; hg's, its formula at the
        # sampled cosine (measured: within 9e-6).
        np.testing.assert_allclose(np.asarray(s[2]), np.asarray(r[2]), rtol=1e-4)


PHASE = """<scene version="3.0.0">
    <medium type="homogeneous" id="fog">
        <phase type="blendphase">
            {params}
        </phase>
    </medium>
</scene>
"""
ISO = '<phase type="isotropic"/>'


@pytest.mark.parametrize("params,message", [
    (ISO + ISO, r"missing required parameter 'weight'"),
    ('<float name="weight" value="0.5"/>' + ISO, r"needs two nested phase functions \(got 1\)"),
    ('<float name="weight" value="0.5"/>' + ISO * 3,
     "cannot have more than two nested phase functions"),
])
def test04_bad_blends(mi, tmp_path, params, message):
    """A blend without a weight or without exactly two phase functions is an error naming
    the file and the line, as Mitsuba refuses it."""
    path = tmp_path / "blend.xml"
    path.write_text(PHASE.format(params=params))
    with pytest.raises(SceneError, match=rf"blend.xml:\d+.*phase 'blendphase': {message}"):
        load_file(path)
    with pytest.raises(Exception, match="weight|child phase functions"):
        mi.load_file(str(path))


def test05_weights_of_other_kinds(tmp_path):
    """A six-channel grid as the weight is refused (Mitsuba's eval_1 of one is not
    documented); so is a nested plugin that is no phase function."""
    path = tmp_path / "w6.vol"
    write_vol(path, np.full((2, 2, 2, 6), 0.5))
    with pytest.raises(SceneError, match=r"'weight' must be a volume of 1 or 3 channel\(s\) "
                                         r"\(got 6\)"):
        load_plugin({"type": "blendphase", "weight": {"type": "gridvolume",
                                                      "filename": str(path)},
                     "a": {"type": "isotropic"}, "b": {"type": "isotropic"}})
    with pytest.raises(SceneError, match="nests phase functions only"):
        load_plugin({"type": "blendphase", "weight": 0.5, "a": {"type": "isotropic"},
                     "b": {"type": "diffuse"}})
