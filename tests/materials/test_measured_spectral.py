"""``measured`` in the spectral variant against Mitsuba 3.9.1's ``llvm_ad_spectral``
plugin reading the same spectral ``.bsdf`` files (a tabulated GGX whose table varies in
wavelength, isotropic and anisotropic with each reduction): eval, pdf and samples at
random (wi, wo) and wavelengths over 360..830 nm (outside the file's 400..700 too); RGB
files refused in spectral, as Mitsuba refuses them, and the plugin in mono (Mitsuba's
reads neither format there).

Measured (an AVX-512 Xeon): test_measured's agreement: eval within 1e-5 relative, pdf,
sample weights and densities 2e-3 (the warps' inversions near the normal).
"""
import numpy as np
import pytest

from gptrace.core import variant
from gptrace.errors import VariantError
from gptrace.loader import load_plugin
from tests.spectral_mitsuba import mi_spectral  # noqa: F401  (fixture)

from ..agreement import DISCRETE, assert_agree, assert_same
from . import bsdf_files
from .bsdf_files import FILES
from .pairs import directions, eval_pdf_local, mi_load, same_sample, sample_local
from .spectral_pairs import wavelengths

N = 4_000


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("spectral-bsdfs")
    return {name: bsdf_files.write(d / f"{name}.bsdf", spectral=True, **kw)
            for name, kw in FILES.items()}


@pytest.mark.parametrize("name", list(FILES))
def test01_matches_mitsuba(mi_spectral, files, name):
    d = {"type": "measured", "filename": files[name]}
    with variant.using("spectral"):
        ours = load_plugin(d)
    theirs = mi_load(mi_spectral, d)
    wl = wavelengths(N, 4)
    with variant.using("spectral"):
        value, pdf, ref_value, ref_pdf = eval_pdf_local(mi_spectral, ours, theirs,
                                                        directions(N, 1), directions(N, 2),
                                                        None, False, wl)
        wi = directions(N, 3)
        if ours.isotropic:   # Mitsuba's unset reduction turns its samples at the pole
            wi = wi[(wi[:, 0] != 0) | (wi[:, 1] != 0)]
        s, r = sample_local(mi_spectral, ours, theirs, wi, None, 5, False, wl[:len(wi)])
    assert value.shape[1] == 4 and np.ptp(value[pdf[:, 0] > 0], axis=1).max() > 0.1
    assert np.array_equal(pdf[:, 0] > 0, ref_pdf[:, 0] > 0)
    assert np.count_nonzero(pdf) > 0.2 * N
    # test_measured's tolerances and reasons.
    assert_agree(value, ref_value, 1e-5, 1e-7, "eval")
    assert_agree(pdf, ref_pdf, 2e-3, 1e-6, "pdf", 5 * DISCRETE)
    assert_same(s["ok"], r["ok"], "failures", DISCRETE)
    assert s["ok"].mean() > 0.3
    same = same_sample(s, r, 1e-3, "samples", 2 * DISCRETE)
    assert_agree(s["weight"][same], r["weight"][same], 2e-3, 1e-6, "weight", 5 * DISCRETE)
    assert_agree(s["pdf"][same], r["pdf"][same], 2e-3, 1e-6, "pdf", 5 * DISCRETE)


def test02_the_other_format_is_refused(mi_spectral, tmp_path):
    """An RGB file in spectral (and the plugin in mono) is a variant error, which the
    suite counts as a skip; Mitsuba refuses the same."""
    rgb = bsdf_files.write(tmp_path / "rgb.bsdf")
    with pytest.raises(Exception, match="RGB format"):
        mi_spectral.load_dict({"type": "measured", "filename": rgb})
    with variant.using("spectral"), pytest.raises(VariantError, match="an RGB measured file"):
        load_plugin({"type": "measured", "filename": rgb})
    spectral = bsdf_files.write(tmp_path / "spectral.bsdf", spectral=True)
    with variant.using("mono"), pytest.raises(VariantError, match="mono"):
        load_plugin({"type": "measured", "filename": spectral})
