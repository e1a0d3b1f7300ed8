"""Film splatting and normalisation against Mitsuba's ImageBlock, filter by filter; crop
windows, sample borders, pixel formats and alpha against the EXR channels Mitsuba writes."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f, UInt32
from gptrace.core import color
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_file, load_plugin
from gptrace.render import render


def _film(w, h, rfilter):
    return load_plugin({"type": "hdrfilm", "width": w, "height": h, "rfilter": rfilter})


@pytest.mark.parametrize("rfilter,tol", [
    ({"type": "box"}, 1e-5), ({"type": "tent"}, 1e-5), ({"type": "tent", "radius": 1.5}, 1e-5),
    # Filters with negative lobes: the weight sums and the ratio stay Mitsuba's.
    ({"type": "mitchell"}, 1e-5), ({"type": "mitchell", "B": 0.2, "C": 0.7}, 1e-5),
    ({"type": "catmullrom"}, 1e-5), ({"type": "lanczos"}, 1e-5),
    ({"type": "lanczos", "lobes": 2}, 1e-5),
    # Mitsuba evaluates the Gaussian's exponential with a polynomial on the CPU.
    ({"type": "gaussian", "stddev": 0.5}, 2e-3)])
def test01_splat_matches_mitsuba(mi, rfilter, tol):
    W, H, spp = 13, 9, 160
    rng = np.random.default_rng(2)
    # Lane i is sample i % spp of pixel i // spp (row-major), as the render loop lays out.
    pixel = np.arange(W * H * spp) // spp
    pos = np.stack([pixel % W, pixel // W]) + rng.random((2, W * H * spp))
    n = pos.shape[1]
    val = rng.random((3, n))
    block = mi.ImageBlock([W, H], [0, 0], 4, mi.load_dict(rfilter), border=False)
    block.put(mi.Point2f(pos[0], pos[1]), [mi.Float(v) for v in val] + [mi.Float(1.0)])
    ref = np.array(block.tensor()).reshape(H, W, 4)
    ref = ref[..., :3] / ref[..., 3:]

    film = _film(W, H, rfilter)
    buf = film.accumulate(Array2f(pos[0], pos[1]), Array3f(val[0], val[1], val[2]), spp)
    img = film.develop(np.array(buf))
    assert np.abs(img - ref).max() < tol


def test02_box_is_plain_pixel_mean():
    film = _film(2, 1, {"type": "box"})
    pos = Array2f([0.5, 0.9, 1.2, 1.7], [0.5, 0.1, 0.2, 0.9])
    buf = film.accumulate(pos, Array3f([1.0, 3.0, 5.0, 7.0], 0.0, 0.0), 2)
    img = film.develop(np.array(buf))
    assert img[0, 0, 0] == 2.0 and img[0, 1, 0] == 6.0


def test03_huge_film_rejected_before_allocation():
    """A film too large for the device buffers is refused by name and size."""
    with pytest.raises(SceneError, match=r"film 'hdrfilm': 1000000000x576"):
        load_plugin({"type": "hdrfilm", "width": 10 ** 9, "height": 576})


# --------------------------------------------------------------------------------------
# Crop windows, sample borders and pixel formats: the EXR written, against Mitsuba's
# --------------------------------------------------------------------------------------

FILM_SCENE = """<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="1"/></integrator>
  <sensor type="perspective">
    <film type="hdrfilm">
      <integer name="width" value="16"/><integer name="height" value="12"/>
      <string name="component_format" value="float32"/>{film}
      <rfilter type="{rfilter}"/>
    </film>
    <sampler type="independent"><integer name="sample_count" value="512"/></sampler>
    <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <float name="fov" value="40"/>
  </sensor>
  <shape type="sphere">
    <point name="center" x="0.5" y="0.3" z="0"/><float name="radius" value="0.9"/>
    <emitter type="area"><rgb name="radiance" value="{radiance}"/></emitter>
  </shape>
</scene>"""
RADIANCE = (1.0, 0.5, 0.2)
CROP = ('<integer name="crop_offset_x" value="3"/><integer name="crop_offset_y" value="2"/>'
        '<integer name="crop_width" value="9"/><integer name="crop_height" value="7"/>')
BORDER = '<boolean name="sample_border" value="true"/>'


def _fmt(name):
    return f'<string name="pixel_format" value="{name}"/>'


def _film_scene(folder, film, rfilter):
    path = folder / "film.xml"
    path.write_text(FILM_SCENE.format(film=film, rfilter=rfilter,
                                      radiance=", ".join(map(str, RADIANCE))))
    return path


@pytest.mark.parametrize("fmt,film,rfilter", [
    ("rgba", "", "box"),
    ("xyza", CROP, "gaussian"),
    ("luminance_alpha", CROP + BORDER, "gaussian"),
    ("luminance", CROP + BORDER, "lanczos"),
    ("xyz", CROP, "mitchell"),
    ("rgb", CROP + BORDER, "tent")], ids=lambda v: v if len(v) < 16 else "")
def test04_written_channels_match_mitsuba(mi, tmp_path, fmt, film, rfilter):
    """``gptrace render`` writes the channels Mitsuba's film writes (names and crop-window
    shape), plus ``stderr.*`` of the colour channels, and their values agree: to 2% of
    the largest value in pixels where ours have no noise (Mitsuba's samples may graze the
    edge there), and in the edge pixels within their noise, pooled: Σ (ours - Mitsuba's)²
    against Σ 2 se² (ours) over the first colour channel must stay below 6. Measured
    (AMD EPYC, AVX2): 0.56 to 2.69 over these cases at seed 0, 0.26 to 3.85 over seeds 0
    to 9 (few edge pixels, and se from 4 passes, make it spread); a crop offset 1 pixel
    off gives 3300, a border not sampled 35. Alpha is the filtered mean of
    ``valid``: with one emitter of radiance (1, 0.5, 0.2) seen directly it is R, and the
    colour channels are fixed multiples of it, in both renderers."""
    from gptrace.cli import main
    from gptrace.readers.exr import read_exr
    path = _film_scene(tmp_path, _fmt(fmt) + film, rfilter)
    ours_exr, theirs_exr = tmp_path / "ours.exr", tmp_path / "theirs.exr"
    assert main(["render", str(path), "-o", str(ours_exr), "--quiet", "--no-png",
                 "--no-checkpoint"]) == 0
    scene = mi.load_file(str(path))
    mi.render(scene)
    scene.sensors()[0].film().write(str(theirs_exr))
    ours, theirs = read_exr(ours_exr), read_exr(theirs_exr)
    colour = [c for c in theirs if c != "A"]
    assert sorted(ours) == sorted(list(theirs) + [f"stderr.{c}" for c in colour])
    shape = (7, 9) if film else (12, 16)
    for c in colour:
        o, t, se = ours[c], theirs[c], ours[f"stderr.{c}"]
        assert o.shape == t.shape == shape
        # Noise-free here; Mitsuba's samples may still graze the sphere's edge there.
        quiet = se == 0
        np.testing.assert_allclose(o[quiet], t[quiet], rtol=0, atol=0.02 * t.max())
    # One channel: the others are multiples of it here, not independent evidence.
    o, t, se = ours[colour[0]], theirs[colour[0]], ours[f"stderr.{colour[0]}"]
    noisy = se > 0
    ratio = float(((o - t)[noisy] ** 2).sum() / (2 * se[noisy] ** 2).sum())
    assert noisy.sum() >= 10 and ratio < 6.0, ratio
    if "A" in theirs:
        k = {"R": 1.0, "Y": float(np.dot(color.SRGB_TO_XYZ[1], RADIANCE))}
        first = "R" if "R" in theirs else "Y"
        for img in (ours, theirs):
            np.testing.assert_allclose(img[first], k[first] * img["A"], rtol=1e-5, atol=1e-6)


def test05_sample_border_reaches_the_edge_pixels():
    """With ``sample_border`` the samples of a border of ceil(radius - 0.5) pixels
    reach the image's edge pixels: the lanes cover the image and the border, and a
    sample-grid pixel maps back to its image pixel."""
    film = load_plugin({"type": "hdrfilm", "width": 16, "height": 12, "crop_offset_x": 3,
                        "crop_offset_y": 2, "crop_width": 9, "crop_height": 7,
                        "sample_border": True, "rfilter": {"type": "lanczos"}})
    assert film.size == (16, 12) and film.crop_size == (9, 7) and film.border == 3
    assert film.sample_grid == (15, 13)
    pos = film.sample_position(UInt32([0, 15 * 13 - 1]), Array2f(0.25, 0.5))
    np.testing.assert_allclose(np.array(pos), [[-2.75, 11.25], [-2.5, 9.5]])
    uv = film.film_uv(Array2f(0.0, 0.0))
    np.testing.assert_allclose(np.array(uv), [[3 / 16], [2 / 12]])
    assert list(film.grid_pixel(UInt32([0, 9 * 7 - 1]))) == [3 * 15 + 3, 9 * 15 + 11]
    box = load_plugin({"type": "hdrfilm", "sample_border": True, "rfilter": {"type": "box"}})
    assert box.border == 0


def test06_xyz_is_mitsubas_matrix_within_colour_sciences():
    """Mitsuba's sRGB -> XYZ matrix, which the film uses, agrees with colour-science's
    to 3e-4, and its Y row is gptrace's luminance."""
    import colour
    m = np.asarray(color.SRGB_TO_XYZ)
    assert np.abs(m - colour.RGB_COLOURSPACES["sRGB"].matrix_RGB_to_XYZ).max() < 3e-4
    assert tuple(m[1]) == color.LUMINANCE


@pytest.mark.parametrize("film,message", [
    ('<integer name="crop_offset_x" value="10"/><integer name="crop_width" value="8"/>',
     r"crop window offset \(10, 0\) size \(8, 12\) does not lie within the 16x12 film"),
    ('<integer name="crop_height" value="0"/>',
     r"crop window offset \(0, 0\) size \(16, 0\)"),
    ('<integer name="crop_offset_y" value="-1"/>',
     r"crop window offset \(0, -1\)"),
    (_fmt("rgbw"), r"pixel_format 'rgbw' is not one of luminance, luminance_alpha, rgb")])
def test07_bad_film_input_names_file_element_and_value(tmp_path, film, message):
    path = _film_scene(tmp_path, film, "box")
    with pytest.raises(SceneError, match=message) as e:
        load_file(path)
    assert "film.xml" in str(e.value) and "hdrfilm" in str(e.value)


def test07b_component_formats_are_mitsubas(mi):
    """float16, float32 and uint32 load (they shape only Mitsuba's file: gptrace writes
    float32); anything else is refused by both."""
    for comp in ("float16", "float32", "uint32"):
        mi.load_dict({"type": "hdrfilm", "component_format": comp})
        load_plugin({"type": "hdrfilm", "component_format": comp})
    with pytest.raises(Exception, match="uint32"):
        mi.load_dict({"type": "hdrfilm", "component_format": "float64"})
    with pytest.raises(SceneError, match="component_format 'float64' is not one of float16, "
                                         "float32, uint32"):
        load_plugin({"type": "hdrfilm", "component_format": "float64"})


def _alpha_scene(integrator, environment):
    """An emitting, a diffuse and a ``null`` sphere, with or without a constant sky."""
    d = {"type": "scene", "integrator": integrator,
         "sensor": {"type": "perspective", "fov": 45,
                    "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 4],
                                          [0, 0, 0, 1.0]]),
                    "film": {"type": "hdrfilm", "width": 16, "height": 12,
                             "pixel_format": "rgba", "rfilter": {"type": "box"}},
                    "sampler": {"type": "independent", "sample_count": 64}},
         "lamp": {"type": "sphere", "radius": 0.5, "center": [0.6, 0.3, 0.0],
                  "emitter": {"type": "area", "radiance": {"type": "rgb", "value": 4.0}}},
         "ball": {"type": "sphere", "radius": 0.7, "center": [-0.5, -0.2, 0.3]},
         "clear": {"type": "sphere", "radius": 0.3, "center": [0.2, -0.8, 0.5],
                   "bsdf": {"type": "null"}}}
    if environment:
        d["sky"] = {"type": "constant", "radiance": {"type": "rgb", "value": 0.5}}
    return d


@pytest.mark.parametrize("environment", [False, True], ids=["no-sky", "sky"])
@pytest.mark.parametrize("integrator", [
    {"type": "path"}, {"type": "path", "hide_emitters": True}, {"type": "direct"},
    {"type": "volpath", "hide_emitters": True}, {"type": "depth"}],
    ids=lambda d: "-".join(str(v) for v in d.values()))
def test08_alpha_is_mitsubas_for_each_integrator(mi, integrator, environment):
    """Alpha, the filtered mean of the integrator's ``valid``, against Mitsuba's rgba
    film: rays that escape count only where an environment lights them (path, volpath),
    a ``null`` surface seen directly makes no ray valid, hidden emitters are looked
    through. The pixels differ only by the noise of the edges' coverage: mean absolute
    difference below 0.03 (measured 0 to 0.0133, AMD EPYC, AVX2; a ray valid wherever it
    escapes gives 0.67)."""
    d = _alpha_scene(integrator, environment)
    ours = render(load_dict(d), spp=64).aovs["A"]
    d["sensor"]["to_world"] = mi.ScalarTransform4f(d["sensor"]["to_world"].tolist())
    theirs = np.array(mi.render(mi.load_dict(d), spp=64))[..., 3]
    assert np.abs(ours - theirs).mean() < 0.03
