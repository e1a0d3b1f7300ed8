"""``bitmap``: lookups against Mitsuba's texture at random uv for every filter, wrap mode,
storage format and file kind; its gradient; a textured BSDF against Mitsuba's, alone and
gathered per lane; bounds, warnings and errors."""
import warnings

import numpy as np
import pytest
from PIL import Image as PILImage

from gptrace.backend import Array2f, Array3f, UInt32, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.errors import SceneError
from gptrace.image_io import write_exr, write_rgbe
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable
from gptrace.readers.xml import load_xml

from ..adapters import array3, columns, local_interaction, numpy3, random_directions

RNG = np.random.default_rng(11)
#: A to_uv with rotation, shear, scale and offset: lookups on both sides of [0, 1]².
TO_UV = np.array([[2.0, 0.5, 0, 0.25], [-0.3, 1.5, 0, 0.1], [0, 0, 1, 0], [0, 0, 0, 1]])


#: The image files of :func:`make_files` that the lookups are tested on.
FILES = ["rgb.png", "grey.png", "la.png", "rgba.png", "row.png", "rgb.jpg", "f32.exr",
         "f16.exr", "y.exr", "rgbe.hdr"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Small images of every kind the texture reads, by name."""
    return make_files(tmp_path_factory.mktemp("bitmaps"))


def make_files(d) -> dict:
    """Write the test images into the folder ``d``; their paths by name (the pointwise
    error table of ``tests/pointwise.py`` reads the same files)."""
    u8 = RNG.integers(0, 256, (5, 7, 4), dtype=np.uint8)
    hdr = (RNG.uniform(0, 1, (6, 5, 3)) ** 2 * 3).astype(np.float32)
    PILImage.fromarray(u8[..., :3]).save(d / "rgb.png")
    PILImage.fromarray(u8[..., 0]).save(d / "grey.png")
    PILImage.fromarray(u8[..., :2], "LA").save(d / "la.png")
    PILImage.fromarray(u8, "RGBA").save(d / "rgba.png")
    PILImage.fromarray(u8[:1, :3, :3]).save(d / "row.png")  # 3x1: repeated to 3x2
    PILImage.fromarray(u8[..., :3]).save(d / "rgb.jpg", quality=90)
    write_exr(d / "f32.exr", {c: hdr[..., k] for k, c in enumerate("RGB")})
    write_exr(d / "f16.exr", {c: hdr[..., k] for k, c in enumerate("RGB")}, half=True)
    write_exr(d / "y.exr", {"Y": hdr[..., 0]})
    write_rgbe(d / "rgbe.hdr", hdr)
    return {f.name: str(f) for f in d.iterdir()}


def equal(a, b) -> bool:
    """Bit-identical Dr.Jit or Mitsuba arrays (a width-1 array standing for a constant)."""
    a, b = np.array(a), np.array(b)
    return np.array_equal(a, np.broadcast_to(b, a.shape))


def interactions(mi, uv):
    si = dr.zeros(SurfaceInteraction, uv.shape[1])
    si.uv = Array2f(*uv)
    si_mi = dr.zeros(mi.SurfaceInteraction3f, uv.shape[1])
    si_mi.uv = mi.Point2f(*uv)
    return si, si_mi


def both(mi, d):
    """(gptrace texture, Mitsuba texture) of the dict ``d`` (warnings silenced: HDR data
    exceed [0, 1], which both report)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ours = load_plugin(d, "texture")
    theirs = mi.load_dict({k: mi.ScalarTransform4f(v.tolist()) if k == "to_uv" else v
                           for k, v in d.items()})
    return ours, theirs


@pytest.mark.parametrize("name", FILES)
@pytest.mark.parametrize("raw", [False, True])
def test01_lookups_match_mitsuba(mi, files, name, raw):
    """eval, eval_1, eval_1_grad and mean are Mitsuba's, bit for bit, at 10^4 random uv
    through a to_uv, for each filter and wrap mode: both look up the same Dr.Jit texture
    (8-bit data decoded by its sRGB curve at each lookup) at the same float32 point."""
    uv = RNG.uniform(-1.5, 2.5, (2, 10_000))
    for filt in ("bilinear", "nearest"):
        for wrap in ("repeat", "mirror", "clamp"):
            d = {"type": "bitmap", "filename": files[name], "filter_type": filt,
                 "wrap_mode": wrap, "raw": raw, "to_uv": TO_UV}
            ours, theirs = both(mi, d)
            si, si_mi = interactions(mi, uv)
            case = f"{name} {filt} {wrap} raw={raw}"
            assert equal(ours.eval(si), theirs.eval(si_mi)), case
            assert equal(ours.eval_1(si), theirs.eval_1(si_mi)), case
            value, grad = ours.eval_1_grad(si)
            assert equal(value, ours.eval_1(si))
            assert equal(grad, theirs.eval_1_grad(si_mi)), case
            # Mitsuba's mean is a float32 sum on its device: 1e-6 relative.
            assert np.allclose(ours.mean(), theirs.mean()[0], rtol=1e-6, atol=0), case


@pytest.mark.parametrize("name", ["rgb.png", "f32.exr", "f16.exr"])
@pytest.mark.parametrize("fmt", ["variant", "fp16"])
def test02_storage_formats(mi, files, name, fmt):
    """``format``: fp16 rounds every texel to half precision, variant keeps float32 —
    as Mitsuba stores them. The values agree exactly but for 8-bit data held as float32,
    which Mitsuba decodes with its own sRGB curve: within 3e-6 relative (the two curves'
    float32 approximations of IEC 61966-2-1)."""
    uv = RNG.uniform(-0.5, 1.5, (2, 10_000))
    ours, theirs = both(mi, {"type": "bitmap", "filename": files[name], "format": fmt,
                             "to_uv": TO_UV})
    si, si_mi = interactions(mi, uv)
    a, b = np.array(ours.eval(si)), np.array(theirs.eval(si_mi))
    if fmt == "variant" and name.endswith(".png"):
        assert np.allclose(a, b, rtol=3e-6, atol=1e-9)
    else:
        assert equal(a, b)


def test03_gradient_is_the_derivative_of_eval_1(files):
    """Inside a texel's bilinear patch, eval_1_grad is the central difference of eval_1
    through an axis-aligned to_uv (Mitsuba's chain rule scales both partials of u by the
    width and both of v by the height, exact only then or for square images; gradients
    are Mitsuba's, test01); nearest filtering has no gradient."""
    to_uv = np.diag([2.0, 3.0, 1.0, 1.0])
    to_uv[:2, 3] = [0.25, -0.1]
    t = load_plugin({"type": "bitmap", "filename": files["rgb.png"], "to_uv": to_uv}, "texture")
    uv = RNG.uniform(0.1, 0.9, (2, 4000))
    h = 1e-3
    si = dr.zeros(SurfaceInteraction, uv.shape[1])
    fd = []
    for k in range(2):
        step = np.zeros((2, 1))
        step[k] = h
        si.uv = Array2f(*(uv + step))
        hi = np.array(t.eval_1(si))
        si.uv = Array2f(*(uv - step))
        fd.append((hi - np.array(t.eval_1(si))) / (2 * h))
    si.uv = Array2f(*uv)
    grad = np.array(t.eval_1_grad(si)[1])
    # Where the ±h points stay in one patch the difference is exact up to float32
    # rounding of eval_1 over 2h (~1e-7 / 2e-3 = 5e-5 times the values' scale).
    same = np.all(np.abs(np.array(fd) - grad) < 1e-3 * (1 + np.abs(grad)), axis=0)
    assert same.mean() > 0.8  # the rest straddle a patch edge, where the slope changes
    near = load_plugin({"type": "bitmap", "filename": files["rgb.png"],
                        "filter_type": "nearest"}, "texture")
    assert np.all(np.array(near.eval_1_grad(si)[1]) == 0)


def test04_layouts_and_mean(files):
    """Grey images repeat their channel in RGB; alpha is dropped; the mean is that of
    eval_1 over the texels (luminance, for colour), in every channel."""
    grey = load_plugin({"type": "bitmap", "filename": files["grey.png"],
                        "filter_type": "nearest"}, "texture")
    la = load_plugin({"type": "bitmap", "filename": files["la.png"],
                      "filter_type": "nearest"}, "texture")
    assert grey.channels == la.channels == 1
    uv = RNG.uniform(0, 1, (2, 1000))
    si = dr.zeros(SurfaceInteraction, 1000)
    si.uv = Array2f(*uv)
    rgb = np.array(grey.eval(si))
    assert np.array_equal(rgb[0], rgb[1]) and np.array_equal(rgb[0], rgb[2])
    assert np.array_equal(rgb, np.array(la.eval(si)))
    rgba = load_plugin({"type": "bitmap", "filename": files["rgba.png"]}, "texture")
    color = load_plugin({"type": "bitmap", "filename": files["rgb.png"]}, "texture")
    assert np.array_equal(np.array(rgba.eval(si)), np.array(color.eval(si)))
    texels = np.array(PILImage.open(files["rgb.png"])) / 255.0
    lin = np.where(texels <= 0.04045, texels / 12.92, ((texels + 0.055) / 1.055) ** 2.4)
    lum = lin @ [0.212671, 0.715160, 0.072169]
    assert np.allclose(color.mean(), lum.mean(), rtol=1e-6)  # float32 texels: 1e-6


def local_interactions_at(uv, wi):
    si = local_interaction(wi)
    si.uv = Array2f(*uv)
    return si


def test05_textured_diffuse_matches_mitsuba(mi, files):
    """A diffuse BSDF whose reflectance is a bitmap gives Mitsuba's eval and pdf at random
    uv and directions (both sides), values above 1 included: like Mitsuba, gptrace takes
    a bitmap with texels outside [0, 1] as a reflectance (with a warning), unclamped."""
    n = 10_000
    wi, wo = random_directions(n, 5), random_directions(n, 6)
    uv = RNG.uniform(-1, 2, (2, n))
    d = {"type": "diffuse", "reflectance": {"type": "bitmap", "filename": files["f32.exr"]}}
    with pytest.warns(UserWarning, match="f32.exr.*outside \\[0, 1\\]"):
        ours = load_plugin(d)
    value, pdf = ours.eval_pdf(local_interactions_at(uv, wi), array3(wo))
    theirs = mi.load_dict(d)
    si = dr.zeros(mi.SurfaceInteraction3f, n)
    si.wi = mi.Vector3f(*np.float32(wi).T)
    si.uv = mi.Point2f(*uv)
    si.sh_frame = mi.Frame3f(mi.Normal3f(0.0, 0.0, 1.0))
    ref_value, ref_pdf = theirs.eval_pdf(mi.BSDFContext(), si, mi.Vector3f(*np.float32(wo).T))
    # The same texel values times ρ cos/π in float32: 1e-6 relative is a few ulp.
    assert np.allclose(numpy3(value), columns(ref_value), rtol=1e-6, atol=1e-9)
    assert np.allclose(np.asarray(pdf), np.asarray(ref_pdf), rtol=1e-6, atol=1e-9)
    assert numpy3(value).max() * np.pi > 1  # a reflectance above 1 somewhere, as given


def test06_gathered_per_lane(files):
    """Two diffuse BSDFs in one table, one textured, one constant: each lane gets its own
    shape's reflectance, the bitmap looked up on its lanes only."""
    tex = {"type": "bitmap", "filename": files["rgb.png"], "filter_type": "nearest"}
    a = load_plugin({"type": "diffuse", "reflectance": tex})
    b = load_plugin({"type": "diffuse", "reflectance": 0.25})
    table = BSDFTable([a, b], [a, b])
    assert len(table.table.groups) == 1
    n = 256
    uv = RNG.uniform(0, 1, (2, n))
    si = local_interactions_at(uv, np.tile([0.0, 0.0, 1.0], (n, 1)))
    si.shape = dr.arange(UInt32, n) % 2
    value, _ = table.eval_pdf(si, Array3f(0.0, 0.0, 1.0))
    direct, _ = a.eval_pdf(si, Array3f(0.0, 0.0, 1.0))
    lanes = np.arange(n) % 2 == 0
    assert np.array_equal(numpy3(value)[lanes], numpy3(direct)[lanes])
    assert np.allclose(numpy3(value)[~lanes], 0.25 / np.pi, rtol=1e-6)


def test07_bad_input_is_a_clear_error(tmp_path, files):
    """Missing and unreadable files name the scene file, line and element; bad options
    name the option and value."""
    with pytest.raises(SceneError, match="missing required parameter 'filename'"):
        load_plugin({"type": "bitmap"}, "texture")
    for key, value in (("filter_type", "cubic"), ("wrap_mode", "wrap"), ("format", "fp32")):
        with pytest.raises(SceneError, match=f"'{key}' must be one of .*'{value}'"):
            load_plugin({"type": "bitmap", "filename": files["rgb.png"], key: value}, "texture")
    scene = tmp_path / "scene.xml"
    scene.write_text('<scene version="3.0.0">\n<shape type="sphere">\n<bsdf type="diffuse">\n'
                     '<texture type="bitmap" name="reflectance">\n'
                     '<string name="filename" value="nowhere.png"/>\n'
                     '</texture></bsdf></shape></scene>\n')
    from gptrace.loader import load_dict
    with pytest.raises(SceneError, match=r"scene.xml:4.*bitmap.*nowhere.png.*No such file"):
        load_dict(load_xml(str(scene)))
    odd = tmp_path / "odd.exr"
    write_exr(odd, {"Z": np.zeros((2, 2)), "W": np.zeros((2, 2))})
    with pytest.raises(SceneError, match=r"bitmap.*odd.exr.*unsupported OpenEXR channels"):
        load_plugin({"type": "bitmap", "filename": str(odd)}, "texture")


def test08_range_warning_follows_mitsuba(files):
    """Texels outside [0, 1] warn unless raw (Mitsuba's warning); 8-bit data never do."""
    with pytest.warns(UserWarning, match="outside"):
        load_plugin({"type": "bitmap", "filename": files["rgbe.hdr"]}, "texture")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_plugin({"type": "bitmap", "filename": files["rgbe.hdr"], "raw": True}, "texture")
        load_plugin({"type": "bitmap", "filename": files["rgb.png"]}, "texture")
