"""``sggx``: pointwise against Mitsuba's plugin (eval, pdf and projected area at random
directions and points of grids of fixed and of random matrices; sampling where Mitsuba
samples as it evaluates, wi = ±z), χ² of sampling at any wi (and Mitsuba's failing
there), the projected area as the integral of the visible normals, the media's σt scaled
by it as Mitsuba's, and bad input."""
import numpy as np
import pytest

from gptrace.backend import Float, UInt32, dr
from gptrace.core.ray import Ray
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.readers.vol import write_vol

from ..adapters import (ALPHA, array3, assert_phase_matches_mitsuba, chi2_p_value,
                        medium_interactions, numpy3, random_directions, uniform)

N = 10_000


def random_matrices(rng, cells: int) -> np.ndarray:
    """``cells`` random positive definite matrices (cells, 6), largest eigenvalue 1."""
    a = rng.normal(size=(cells, 3, 3))
    m = a @ a.transpose(0, 2, 1) + 0.05 * np.eye(3)
    m /= np.linalg.eigvalsh(m)[:, 2][:, None, None]
    return np.stack([m[:, 0, 0], m[:, 1, 1], m[:, 2, 2], m[:, 0, 1], m[:, 0, 2], m[:, 1, 2]], -1)


def grids(folder) -> dict:
    """S grids: two of one matrix everywhere (a diagonal one, and Mitsuba's test's skewed
    one) and one of random matrices."""
    rng = np.random.default_rng(3)
    cases = {"diagonal": np.tile([0.15, 1.0, 0.8, 0.0, 0.0, 0.0], (2, 2, 2, 1)),
             "skewed": np.tile([1.0, 0.35, 0.32, 0.52, 0.44, 0.2], (2, 2, 2, 1)),
             "random": random_matrices(rng, 3 * 4 * 5).reshape(3, 4, 5, 6)}
    out = {}
    for name, data in cases.items():
        write_vol(folder / f"{name}.vol", data)
        out[name] = {"type": "sggx", "S": {"type": "gridvolume",
                                           "filename": str(folder / f"{name}.vol")}}
    return out


@pytest.fixture(scope="module")
def phases(tmp_path_factory):
    return grids(tmp_path_factory.mktemp("sggx"))


@pytest.mark.parametrize("name", ["diagonal", "skewed", "random"])
def test01_pointwise_against_mitsuba(mi, phases, name):
    """At random wi, wo and points (in the grid and beyond it): eval, pdf and the
    projected area equal Mitsuba's (measured: within 1.2e-5 and 2e-6 relative, Intel
    Xeon with AVX-512). Sampling on the same numbers at wi = ±z, where Mitsuba's frame
    is the paper's: the same normals, so the same directions (measured: within 3e-6),
    weights and densities (1.2e-5)."""
    ours, theirs = load_plugin(phases[name]), mi.load_dict(phases[name])
    wi = random_directions(N, 1)
    p = np.random.default_rng(8).uniform(-0.1, 1.1, (N, 3))
    ours_mei, _ = assert_phase_matches_mitsuba(mi, ours, theirs, wi, p, eval_rtol=1e-4,
                                               sample=False)
    _, theirs_mei = medium_interactions(wi, p)
    np.testing.assert_allclose(np.asarray(ours.projected_area(ours_mei)),
                               np.asarray(theirs.projected_area(theirs_mei(mi))), rtol=1e-5)
    axis = np.array([0.0, 0.0, 1.0]) * np.where(wi[:, 2:3] > 0, 1.0, -1.0)
    assert_phase_matches_mitsuba(mi, ours, theirs, axis, p, eval_rtol=1e-4,
                                 sample_pdf_rtol=1e-4, wo_atol=5e-5)


WI = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])


def samples_and_density(sample, eval_pdf, wi, n=200_000):
    """(directions drawn at ``wi``, the density function) of a phase function given by
    its sample and eval_pdf on (N, 3) incident directions."""
    u1, u2 = uniform(n, 5)
    d = sample(np.broadcast_to(wi, (n, 3)), u1, u2)
    return d, lambda w: eval_pdf(np.broadcast_to(wi, (len(w.x), 3)), w)


@pytest.mark.parametrize("name", ["diagonal", "skewed", "random"])
def test02_sampling_chi2(mi, phases, name):
    """gptrace's samples follow its density at wi = z and at an oblique wi; Mitsuba
    3.9.1's follow its own density at wi = z and not at the oblique wi (p < 1e-6: its
    sggx_sample takes S in the transposed frame)."""
    ours, theirs = load_plugin(phases[name]), mi.load_dict(phases[name])
    ctx = mi.PhaseFunctionContext(None)
    centre = (0.5, 0.5, 0.5)

    def ours_sample(wi, u1, u2):
        return numpy3(ours.sample(medium_interactions(wi, centre)[0], u1, u2)[0])

    def ours_pdf(wi, w):
        return ours.eval_pdf(medium_interactions(wi, centre)[0], w)[1]

    def theirs_sample(wi, u1, u2):
        return numpy3(theirs.sample(ctx, medium_interactions(wi, centre)[1](mi),
                                    mi.Float(np.asarray(u1)),
                                    mi.Point2f(np.asarray(u2.x), np.asarray(u2.y)))[0])

    def theirs_pdf(wi, w):
        wo = mi.Vector3f(np.asarray(w.x), np.asarray(w.y), np.asarray(w.z))
        return np.asarray(theirs.eval_pdf(ctx, medium_interactions(wi, centre)[1](mi), wo)[1])

    for wi, mitsuba_right in ((np.array([0.0, 0.0, 1.0]), True), (WI, False)):
        d, pdf = samples_and_density(ours_sample, ours_pdf, wi)
        assert chi2_p_value(d, pdf, (24, 24), what=f"{name} at {wi}") > ALPHA
        d, pdf = samples_and_density(theirs_sample, theirs_pdf, wi)
        p_value = chi2_p_value(d, pdf, (24, 24), what=f"Mitsuba's {name} at {wi}")
        assert (p_value > ALPHA) if mitsuba_right else (p_value < 1e-6)


def test03_projected_area_and_normalisation(phases):
    """σ(wi) = ∫ ⟨wi, ωm⟩₊ D(ωm) dωm (Heitz et al. 2015, eq. 2) and ∫ p(wi, wo) dwo = 1,
    by midpoint quadrature over (φ, cos θ) to 2e-3."""
    from gptrace.phase.sggx import ndf
    phase = load_plugin(phases["skewed"])
    n_phi, n_mu = 400, 800
    phi = (np.arange(n_phi) + 0.5) / n_phi * 2 * np.pi
    mu = (np.arange(n_mu) + 0.5) / n_mu * 2 - 1
    P, M = np.meshgrid(phi, mu, indexing="ij")
    s = np.sqrt(1 - M ** 2)
    w = np.stack([np.cos(P) * s, np.sin(P) * s, M], axis=-1).reshape(-1, 3)
    cell = (2 * np.pi / n_phi) * (2 / n_mu)
    for wi in (WI, np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])):
        mei = medium_interactions(np.broadcast_to(wi, w.shape), (0.5, 0.5, 0.5))[0]
        values = phase.S.eval_6(mei.p)
        d = np.asarray(ndf(array3(w), values), np.float64)
        area = np.sum(np.maximum(w @ wi, 0) * d) * cell
        sigma = float(np.asarray(phase.projected_area(mei))[0])
        assert abs(area / sigma - 1) < 2e-3
        p = np.asarray(phase.eval_pdf(mei, array3(w))[0], np.float64)
        assert abs(np.sum(p) * cell - 1) < 2e-3


def test04_media_scale_sigma_t_by_the_projected_area(mi, phases):
    """A heterogeneous and a homogeneous medium of sggx flakes: tentative collisions,
    σt (the density times σ(wi) at the collision) and the majorant (heterogeneous: not
    scaled; homogeneous: σ(wi) at the origin, as Mitsuba asks it there) equal Mitsuba's
    on random rays through the grid."""
    S = phases["random"]["S"]
    rng = np.random.default_rng(12)
    n = 4096
    o, d = rng.uniform(0.1, 0.9, (n, 3)), random_directions(n, 13)
    u = rng.uniform(0, 1, n).astype(np.float32)
    channel = rng.integers(0, 3, n).astype(np.uint32)
    for medium in ({"type": "heterogeneous", "sigma_t": {"type": "constvolume", "value": 3.0},
                    "albedo": 0.6, "phase": {"type": "sggx", "S": S}},
                   {"type": "homogeneous", "sigma_t": 2.5, "albedo": 0.6,
                    "phase": {"type": "sggx", "S": S}}):
        ours, theirs = load_plugin(medium), mi.load_dict(medium)
        mei = ours.sample_interaction(Ray(array3(o), array3(d), dr.full(Float, dr.inf, n)),
                                      Float(u), UInt32(channel), True)
        ref = theirs.sample_interaction(mi.Ray3f(mi.Point3f(*o.T), mi.Vector3f(*d.T)),
                                        mi.Float(u), mi.UInt32(channel), True)
        valid = np.isfinite(np.asarray(mei.t))
        assert valid.mean() > 0.5
        np.testing.assert_array_equal(valid, np.isfinite(np.asarray(ref.t)))
        np.testing.assert_allclose(np.asarray(mei.t)[valid], np.asarray(ref.t)[valid],
                                   rtol=1e-5)
        for name in ("sigma_t", "combined_extinction"):
            a, b = (np.broadcast_to(numpy3(getattr(m, name)), (n, 3))[valid]
                    for m in (mei, ref))
            np.testing.assert_allclose(a, b, rtol=1e-5, err_msg=f"{medium['type']} {name}")


def test05_bad_input(mi, tmp_path, phases):
    """No S, a constant S, one of three channels, a cell that is no positive
    semi-definite matrix, the unread 'diffuse' flag (Mitsuba refuses the first three
    when rendering or loading, and 'diffuse' as unreferenced), and, in a heterogeneous
    medium, flakes whose projected area exceeds 1."""
    write_vol(tmp_path / "s3.vol", np.full((2, 2, 2, 3), 0.5))
    bad = np.tile([1.0, 1.0, 1.0, 0.0, 0.0, 0.0], (2, 2, 2, 1))
    bad[1, 1, 1] = [1.0, 1.0, 1.0, 2.0, 0.0, 0.0]   # eigenvalues -1, 1, 3
    write_vol(tmp_path / "bad.vol", bad)
    write_vol(tmp_path / "big.vol", np.tile([2.0, 1.0, 1.0, 0.0, 0.0, 0.0], (2, 2, 2, 1)))
    grid = {"type": "gridvolume"}
    for d, message in (
            ({}, r"missing required parameter 'S'"),
            ({"S": {"type": "constvolume", "value": 1.0}}, "'S' must be a six-channel gridvolume"),
            ({"S": {**grid, "filename": str(tmp_path / "s3.vol")}},
             r"'S' must be a volume of 6 channel\(s\) \(got 3\)"),
            ({"S": {**grid, "filename": str(tmp_path / "bad.vol")}},
             r"'S': cell 7 .* is no positive semi-definite matrix"),
            ({**phases["diagonal"], "diffuse": True}, r"unsupported parameter\(s\) 'diffuse'")):
        with pytest.raises(SceneError, match=rf"phase 'sggx': {message}"):
            load_plugin({"type": "sggx", **{k: v for k, v in d.items() if k != "type"}})
    with pytest.raises(Exception, match="unreferenced"):
        mi.load_dict({**phases["diagonal"], "diffuse": True})
    big = {"type": "sggx", "S": {**grid, "filename": str(tmp_path / "big.vol")}}
    with pytest.raises(SceneError, match=r"medium 'heterogeneous': its microflake phase "
                                         r"function's projected area reaches 1.41421"):
        load_plugin({"type": "heterogeneous", "phase": big})
    load_plugin({"type": "homogeneous", "phase": big})   # its majorant is scaled


FURNACE = """<scene version="3.0.0">
    <integrator type="volpath"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="1.5, 2, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
        <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="24"/>
            <rfilter type="box"/></film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
    <medium type="heterogeneous" id="flakes">
        <volume type="gridvolume" name="sigma_t">
            <string name="filename" value="{volumes}/smoke.vol"/>
            <transform name="to_world"><scale value="1.6"/><translate value="-0.8, -0.8, -0.8"/></transform>
        </volume>
        <float name="albedo" value="1"/>
        <float name="scale" value="10"/>
        <phase type="sggx">
            <volume type="gridvolume" name="S">
                <string name="filename" value="{volumes}/sggx.vol"/>
                <transform name="to_world"><scale value="1.6"/><translate value="-0.8, -0.8, -0.8"/></transform>
            </volume>
        </phase>
    </medium>
    <shape type="cube">
        <transform name="to_world"><scale value="0.8"/></transform>
        <bsdf type="null"/>
        <ref name="interior" id="flakes"/>
    </shape>
</scene>
"""


def test06_white_furnace(mi, tmp_path):
    """A non-absorbing SGGX medium (the suite scene's grids) under a uniform environment
    of radiance 1 looks exactly 1 everywhere: gptrace's image mean is 1 to its standard
    error (measured: 1.0002 ± 0.0002 at 256 spp); Mitsuba 3.9.1's, whose samples do not
    follow its density, is about 3% darker (measured: 0.9706 at 1024 spp)."""
    from gptrace.loader import load_file
    from gptrace.render import render
    from gptrace.scenes import HERE
    path = tmp_path / "furnace.xml"
    path.write_text(FURNACE.format(volumes=HERE / "validation" / "volumes"))
    result = render(load_file(path), seed=0)
    image, stderr = np.asarray(result.image), np.asarray(result.stderr)
    error = np.sqrt(np.sum(stderr ** 2)) / image.size
    assert abs(image.mean() - 1.0) < max(5 * error, 1e-3)
    assert np.asarray(mi.render(mi.load_file(str(path)), seed=0)).mean() < 0.985
