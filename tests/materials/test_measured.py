"""``measured``: RGL ``.bsdf`` files written by the tests (a tabulated GGX, isotropic and
anisotropic with each reduction, with and without the Jacobian flag) read as Mitsuba
reads them; eval, pdf and samples against Mitsuba's plugin reading the same file, χ² of
the sampling, the tensor file reader against ``mitsuba.tensor_io`` and bad files."""
import re

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load, load_plugin
from gptrace.materials.measured import Measured
from gptrace.readers.tensor_file import read_tensor_file
from gptrace.scenes import HERE

from ..adapters import ALPHA, BSDFAdapter, array3, chi2_p_value, numpy3, unit
from ..agreement import DISCRETE, assert_agree, assert_same
from . import bsdf_files
from .pairs import (assert_per_lane, directions, eval_pdf_local, mi_load, same_sample,
                    sample_local)

N = 10_000
FILES = bsdf_files.FILES


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("bsdfs")
    return {name: bsdf_files.write(d / f"{name}.bsdf", **kw) for name, kw in FILES.items()}


def measured(filename):
    return load_plugin({"type": "measured", "filename": filename})


def both(mi, filename):
    """(gptrace's, Mitsuba's) measured BSDF of ``filename``."""
    return measured(filename), mi_load(mi, {"type": "measured", "filename": filename})


def test01_reads_the_file(files):
    """Isotropy from phi_i's size, the reduction 2π / (φi's range), the Jacobian flag and
    the description, as Mitsuba's constructor derives them."""
    iso, quarter, half, full = (measured(files[k]) for k in
                                ("iso", "aniso-quarter", "aniso-half", "aniso-full"))
    assert isinstance(iso, Measured) and iso.isotropic and iso.reduction == 1 and iso.jacobian
    assert not quarter.isotropic and quarter.reduction == 4
    assert half.reduction == 2 and full.reduction == 1
    assert iso.description == "gptrace test material: tabulated GGX"


def test02_tensor_file_matches_mitsuba_reader(mi, files):
    """Every field, its dtype, shape and values, as ``mitsuba.tensor_io.read`` gives them."""
    ours = read_tensor_file(files["aniso-half"])
    theirs = mi.tensor_io.read(files["aniso-half"])
    assert ours.keys() == theirs.keys()
    for k, v in theirs.items():
        assert ours[k].dtype == v.dtype and ours[k].shape == v.shape, k
        assert np.array_equal(ours[k], v), k


@pytest.mark.parametrize("name", list(FILES))
def test03_matches_mitsuba(mi, files, name):
    """eval and pdf on random (wi, wo) of the sphere; samples from random wi with the same
    uniform numbers: direction, weight and density."""
    ours, theirs = both(mi, files[name])
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, directions(N, 1),
                                                    directions(N, 2))
    assert np.array_equal(pdf[:, 0] > 0, ref_pdf[:, 0] > 0)
    assert np.count_nonzero(pdf) > 0.2 * N
    # The same float32 tables and formulas: eval within 1e-6 relative, pdf within 3.4e-4
    # (its 1/(u sin θm) near the normal, where the interpolated vndf falls as u does,
    # turns the atan2 and asin of the two libraries into that): 1e-5 and 2e-3. With AVX2
    # code, wi = wo = n (0.4 % of the lanes) differ by 25 %: there m = normalize(wi + wo)
    # is the normal to rounding (its reciprocal square root), and u ~ √θm turns that
    # rounding into a density of vndf(u) / max(2π² u sin θm, 1e-6).
    assert_agree(value, ref_value, 1e-5, 1e-7, "eval")
    assert_agree(pdf, ref_pdf, 2e-3, 1e-6, "pdf", 5 * DISCRETE)

    wi = directions(N, 3)
    if ours.isotropic:
        # Mitsuba 3.9.1 leaves an isotropic file's reduction unset, and on this build it
        # is 2 or more: it negates ωi's x and y where y ≥ 0 and the sample's back. At
        # the pole, where atan2(±0, ±0) = 0, that turns its samples by π.
        wi = wi[(wi[:, 0] != 0) | (wi[:, 1] != 0)]
    s, r = sample_local(mi, ours, theirs, wi)
    assert_same(s["ok"], r["ok"], "failures", DISCRETE)
    assert s["ok"].mean() > 0.3
    # The two warps invert piecewise quadratics by square roots, ill-conditioned where
    # a patch's values nearly agree: directions within 1e-3 but on a few lanes (a CDF
    # search that an ulp sends to the neighbouring cell), weight and density within
    # 2e-3 but where the density is steep near the normal (up to 2.4 %).
    same = same_sample(s, r, 1e-3, "samples", 2 * DISCRETE)
    assert_agree(s["weight"][same], r["weight"][same], 2e-3, 1e-6, "weight", 5 * DISCRETE)
    assert_agree(s["pdf"][same], r["pdf"][same], 2e-3, 1e-6, "pdf", 5 * DISCRETE)
    assert not s["delta"].any() and np.all(s["eta"] == 1)


def test04_without_jacobian(mi, tmp_path):
    """jacobian = 0: the value is the rgb table alone, as Mitsuba's."""
    fields = bsdf_files.ggx_fields()
    fields["jacobian"] = np.array([0], np.uint8)
    path = str(tmp_path / "nojac.bsdf")
    bsdf_files.write_tensor_file(path, fields)
    ours, theirs = both(mi, path)
    assert not ours.jacobian
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, directions(N, 4),
                                                    directions(N, 5))
    assert_agree(value, ref_value, 1e-5, 1e-7, "eval")
    assert value[pdf[:, 0] > 0].max() < 1.0      # the table's colour, not a lobe


@pytest.mark.parametrize("name", ["iso", "aniso-quarter", "aniso-half"])
def test05_sampling_chi2(files, name):
    """Sampled wo follow pdf (χ²) from a steep, an oblique and a grazing wi, in each
    quadrant that a reduction mirrors; samples land only where the density is positive."""
    bsdf = measured(files[name])
    for wi in (unit([0.1, 0.05, 0.99]), unit([-0.5, 0.3, 0.8]), unit([0.6, -0.7, 0.3])):
        adapter = BSDFAdapter(bsdf, wi)
        p = chi2_p_value(adapter.sample(200_000)[0], adapter.pdf, (48, 24))
        assert p > ALPHA, wi


def test06_sampling_is_the_density():
    """The density of a sample is what eval_pdf gives its direction, and the weight
    eval / pdf, but on 0.1 % of the samples or so, near the normal, where eval_pdf's
    inverse of the warp does not return the sample's uniforms to float32 precision."""
    path = bsdf_files.make_bsdfs.OUT / "ggx-aniso.bsdf"
    bsdf = measured(str(path))
    adapter = BSDFAdapter(bsdf, unit([0.3, -0.4, 0.7]))
    wo, weight, pdf = adapter.sample(20_000)
    ok = pdf > 0
    value, p = adapter.eval_pdf(array3(wo[ok]))
    assert_agree(np.asarray(p), pdf[ok], 2e-3, 1e-6, "pdf", 5 * DISCRETE)
    assert_agree(numpy3(value) / np.asarray(p)[:, None], weight[ok], 2e-3, 1e-6, "weight",
                 5 * DISCRETE)


def test07_per_lane_files(files, tmp_path):
    """Files of one layout share a kernel, each lane reading its own file's tables (the
    instances' tables end to end); another layout gets a kernel of its own."""
    other = bsdf_files.write(tmp_path / "other.bsdf", alpha_x=0.6)
    bsdfs = [measured(files["iso"]), measured(other), measured(files["aniso-quarter"])]
    assert_per_lane(bsdfs, 3 * 512, groups=2)


BAD = [
    (lambda p: p.write_bytes(b"tensor_fi"), "truncated or corrupt tensor file", True),
    (lambda p: p.write_bytes(b"not_a_tensor_file_at_all"), "not a tensor file", True),
    (lambda p: bsdf_files.truncated(p, 5000), "truncated or corrupt tensor file (field 'vndf'",
     False),
    (lambda p: bsdf_files.truncated(p, 150),
     "truncated or corrupt tensor file", True),
    (lambda p: bsdf_files.with_fields(p, {}, drop=["sigma"]), "field 'sigma' is missing", True),
    (lambda p: bsdf_files.with_fields(p, {"ndf": np.ones((4, 4))}),
     "field 'ndf' is float64 of shape (4, 4), expected float32", True),
    (lambda p: bsdf_files.with_fields(p, {"vndf": np.ones((1, 5, 16, 16), np.float32)}),
     "field 'vndf' has shape (1, 5, 16, 16), which does not begin with (1, 6)", True),
    (lambda p: bsdf_files.with_fields(p, {"rgb": np.ones((1, 6, 2, 16, 16), np.float32)}),
     "field 'rgb' has shape (1, 6, 2, 16, 16)", True),
    (lambda p: bsdf_files.with_dtype_code(p, "theta_i", 42),
     "field 'theta_i' has dtype code 42", True),
    (lambda p: bsdf_files.write(p, spectral=True), "a spectral measured file", True),
    (lambda p: bsdf_files.with_fields(p, {"luminance": -np.ones((1, 6, 16, 16), np.float32)}),
     "field 'luminance' holds negative values (minimum -1)", False),
    (lambda p: bsdf_files.with_fields(p, {"ndf": np.full((16, 16), np.nan, np.float32)}),
     "field 'ndf' holds non-finite values", False),
    (lambda p: bsdf_files.with_fields(p, {"ndf": np.ones((1, 16), np.float32)}),
     "field 'ndf': Marginal2D: resolution 16 x 1; each must be ≥ 2", True),
    (lambda p: bsdf_files.with_fields(p, {"luminance": np.zeros((1, 6, 16, 16), np.float32)}),
     "field 'luminance': Marginal2D: a slice of the density integrates to zero", False),
]


@pytest.mark.parametrize("make,message,mitsuba_refuses", BAD)
def test08_bad_files(mi, tmp_path, make, message, mitsuba_refuses):
    """A malformed file: the error names the file, the field and what is wrong. Mitsuba
    refuses the same files (its messages do not name the field), but negative,
    non-finite or all-zero tables and a file cut off inside its data, which it accepts:
    those are not handed to Mitsuba here, as reading them can crash its process (a
    segmentation fault seen in a test run)."""
    path = tmp_path / "bad.bsdf"
    make(path)
    with pytest.raises(SceneError, match=re.escape(str(path)) + ".*" + re.escape(message)):
        measured(str(path))
    if mitsuba_refuses:
        with pytest.raises(Exception):
            mi.load_dict({"type": "measured", "filename": str(path)})


def test09_error_names_file_element_and_value(tmp_path):
    """A scene whose measured BSDF names a malformed file: file:line, the plugin, the
    .bsdf file and the field."""
    bad = tmp_path / "bad.bsdf"
    bsdf_files.with_fields(bad, {}, drop=["theta_i"])
    scene = tmp_path / "bad.xml"
    scene.write_text('<scene version="3.0.0">\n  <shape type="sphere">\n'
                     '    <bsdf type="measured">\n'
                     f'      <string name="filename" value="{bad.name}"/>\n'
                     '    </bsdf>\n  </shape>\n</scene>\n')
    with pytest.raises(SceneError,
                       match=r"bad\.xml:3.*measured.*bad\.bsdf: field 'theta_i' is missing"):
        load(str(scene))


def test10_generated_files_are_up_to_date(tmp_path, monkeypatch):
    """``bsdfs/*.bsdf`` are what ``make_bsdfs.py`` writes, byte for byte."""
    monkeypatch.setattr(bsdf_files.make_bsdfs, "OUT", tmp_path)
    bsdf_files.make_bsdfs.main()
    written = sorted(tmp_path.iterdir())
    assert [f.name for f in written] == ["ggx-aniso.bsdf", "ggx-iso.bsdf"]
    for f in written:
        assert f.read_bytes() == (HERE / "validation" / "bsdfs" / f.name).read_bytes(), f.name
        assert f.stat().st_size < 200_000
