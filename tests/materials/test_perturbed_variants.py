"""``normalmap`` and ``bumpmap`` in the spectral and mono variants against Mitsuba 3.9.1's
``llvm_ad_spectral`` and ``llvm_ad_mono`` plugins: eval, pdf and samples at random
surface geometry, directions and (in spectral) wavelengths, for the normal maps'
``eval_3`` (a raw PNG, in mono also a decoded one; an ``rgb``, whose sRGB coefficients
Mitsuba's spectral variant reads as the normal; a float) and bump maps of colour and
grey PNGs; per-lane dispatch of several normal maps; the textures both refuse.

Measured (an AVX-512 Xeon): eval, pdf, sample weights and densities within 1e-4
relative of Mitsuba on every lane but the outlier budget's.
"""
import numpy as np
import pytest

from gptrace.backend import Array4f, UInt32, dr
from gptrace.core import variant
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable

from tests.variant_mitsuba import mi_variant  # noqa: F401  (fixture)
from ..adapters import array3, unit, uniform
from ..agreement import DISCRETE, assert_agree, assert_same
from .pairs import (DIFFUSE, ROUGH, assert_samples_match, directions, eval_pdf_both,
                    geometry, interaction, interactions, lanes, mi_load, rgb, sample_both,
                    uv_points)
from .spectral_pairs import wavelengths

N = 4_000
#: Luminance 0.77 (mono: a normal 54 degrees from n); spectral: its sRGB coefficients.
TILT = rgb([0.6, 0.8, 0.9])


@pytest.fixture(scope="module")
def images(tmp_path_factory):
    """8-bit PNGs: a normal map (colour), a height field in colour and in grey."""
    PIL = pytest.importorskip("PIL.Image")
    rng = np.random.default_rng(8)
    folder = tmp_path_factory.mktemp("perturbed")
    n = unit(rng.normal(size=(6, 5, 3)) * [0.4, 0.4, 1] + [0, 0, 1.2])
    paths = {"normals": folder / "normals.png", "colour": folder / "colour.png",
             "grey": folder / "grey.png"}
    PIL.fromarray(np.round((n + 1) / 2 * 255).astype(np.uint8), "RGB").save(paths["normals"])
    PIL.fromarray(rng.integers(0, 256, (7, 9, 3), dtype=np.uint8), "RGB").save(paths["colour"])
    PIL.fromarray(rng.integers(0, 256, (8, 6), dtype=np.uint8), "L").save(paths["grey"])
    return {k: str(v) for k, v in paths.items()}


def bitmap(path, raw=True):
    return {"type": "bitmap", "filename": path, "raw": raw}


def both_interactions(mi, name, wi, uv, geo, seed):
    si, ref = interactions(mi, wi, uv, geo)
    if name == "spectral":
        wl = wavelengths(len(wi), seed)
        si.wavelengths = Array4f(*np.ascontiguousarray(wl.T))
        ref.wavelengths = mi.Spectrum(*np.ascontiguousarray(wl.T))
    return si, ref


def compare(mi_variant, d, seed=1, min_ok=0.25):
    """eval, pdf and samples of gptrace's and Mitsuba's plugin ``d`` agree lane by lane
    at random geometry, uv, (wi, wo) and wavelengths."""
    mi, name = mi_variant
    with variant.using(name):
        ours = load_plugin(d)
    theirs = mi_load(mi, d)
    geo, uv = geometry(N, seed), uv_points(N, seed + 4)
    wi, wo = directions(N, seed + 1), directions(N, seed + 2)
    with variant.using(name):
        value, pdf, ref_value, ref_pdf = eval_pdf_both(
            mi, ours, theirs, both_interactions(mi, name, wi, uv, geo, seed + 5), wo)
        s, r = sample_both(mi, ours, theirs, both_interactions(
            mi, name, directions(N, seed + 3), uv, geo, seed + 6))
    width = {"spectral": 4, "mono": 1}[name]
    assert value.shape[1] == width and s["weight"].shape[1] == width
    # The sRGB model's fits of the nested reflectance (5e-5) and the frame's float32
    # arithmetic through a narrow lobe (test_normalmap: 7e-6).
    assert_agree(value, ref_value, 1e-4, 1e-6, f"{d['type']}: eval", DISCRETE)
    assert_agree(pdf, ref_pdf, 1e-4, 1e-6, f"{d['type']}: pdf", DISCRETE)
    assert_same(pdf > 0, ref_pdf > 0, "support", DISCRETE)
    assert_samples_match(s, r, 1e-3, 2e-5, d["type"], DISCRETE, min_ok)
    return value


NORMALMAPS = {
    "png-raw": lambda p: bitmap(p["normals"]),
    "rgb": lambda p: TILT,           # spectral: the colour's sRGB coefficients
    "float": lambda p: 0.6,
}


@pytest.mark.parametrize("case", list(NORMALMAPS))
@pytest.mark.parametrize("nested", [ROUGH, DIFFUSE], ids=["roughconductor", "diffuse"])
def test01_normalmap_matches_mitsuba(mi_variant, images, case, nested):
    compare(mi_variant, {"type": "normalmap", "normalmap": NORMALMAPS[case](images),
                         "bsdf": nested})


def test02_normalmap_of_a_decoded_png_in_mono(mi_variant, images):
    """In mono a bitmap's eval_3 is its linear colour, decoded from sRGB unless raw."""
    if mi_variant[1] != "mono":
        pytest.skip("spectral refuses it (test05)")
    compare(mi_variant, {"type": "normalmap", "normalmap": bitmap(images["normals"], False),
                         "bsdf": ROUGH})


@pytest.mark.parametrize("height", [("colour", True), ("grey", True), ("grey", False)],
                         ids=["colour-raw", "grey-raw", "grey"])
def test03_bumpmap_matches_mitsuba(mi_variant, images, height):
    """Bump maps of the bilinear gradient of a raw colour image's luminance, of a grey
    one's value (in mono also a decoded colour image's luminance)."""
    name, raw = height
    compare(mi_variant, {"type": "bumpmap", "height": bitmap(images[name], raw),
                         "scale": 0.05, "bsdf": ROUGH})
    if mi_variant[1] == "mono":
        compare(mi_variant, {"type": "bumpmap", "height": bitmap(images["colour"], False),
                             "scale": 0.05, "bsdf": DIFFUSE})


def test04_per_lane_normal_maps(mi_variant, images):
    """Three normal maps (an image, an rgb, a float) in one kernel: each lane gets what
    its own normal map gives alone (to float32 rounding: literals against gathered
    values, amplified near grazing in a weight to 2.6e-6 absolute, seen)."""
    _, name = mi_variant
    n = 2048
    with variant.using(name):
        bsdfs = [load_plugin({"type": "normalmap", "normalmap": m, "bsdf": ROUGH})
                 for m in (bitmap(images["normals"]), TILT, 0.6)]
        table = BSDFTable(bsdfs, bsdfs)
        assert len(table.table.groups) == 1
        si = interaction(directions(n, 1), uv_points(n, 2), geometry(n, 3))
        if name == "spectral":
            si.wavelengths = Array4f(*np.ascontiguousarray(wavelengths(n, 4).T))
        si.shape = dr.arange(UInt32, n) % 3
        wo = array3(directions(n, 5))
        u1, u2 = uniform(n, 6)
        (value, pdf), (bs, weight) = table.eval_pdf(si, wo), table.sample(si, u1, u2)
        lane = np.arange(n) % 3
        for k, b in enumerate(bsdfs):
            (v1, p1), (bs1, w1) = b.eval_pdf(si, wo), b.sample(si, u1, u2)
            here = lane == k
            drawn = here & (lanes(bs1.pdf, n)[:, 0] > 0)
            for a, c, where in ((value, v1, here), (pdf, p1, here), (weight, w1, here),
                                (bs.pdf, bs1.pdf, here), (bs.wo, bs1.wo, drawn)):
                assert np.allclose(lanes(a, n)[where], lanes(c, n)[where], rtol=1e-5,
                                   atol=1e-5), k


@pytest.mark.parametrize("case", ["checkerboard", "grey", "decoded", "spectrum"])
def test05_refused(mi_variant, images, case):
    """Textures without Mitsuba's eval_3 in the variant are refused when loading (Mitsuba
    refuses them when evaluating)."""
    mi, name = mi_variant
    texture = {"checkerboard": {"type": "checkerboard"}, "grey": bitmap(images["grey"]),
               "decoded": bitmap(images["normals"], False),
               "spectrum": {"type": "spectrum", "value": [[400, 0.3], [700, 0.8]]}}[case]
    if name == "mono" and case in ("decoded", "spectrum"):
        pytest.skip("mono has them (test02; a spectrum is its luminance there)")
    with variant.using(name), pytest.raises(SceneError, match="no three channels"):
        load_plugin({"type": "normalmap", "normalmap": texture, "bsdf": DIFFUSE})
