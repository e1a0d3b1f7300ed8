"""Render output: tone-mapping identities, the sRGB encoding, EXR metadata, atomic writes."""
import os

import numpy as np
import pytest

from gptrace.core.color import srgb_decode, srgb_encode
from gptrace.films.tonemap import AGX_INSET, AGX_OUTSET, AGX_SIGMOID, OPERATORS, tonemap
from gptrace.image_io import preview_8bit, save_render, write_exr, write_png
from gptrace.readers.exr import read_exr, read_exr_metadata

GREY = np.repeat(np.geomspace(1e-4, 1e4, 200)[:, None], 3, axis=1)


@pytest.mark.parametrize("op", OPERATORS)
def test01_operators_are_monotone_bounded_and_exposure_scales(op):
    """On a grey ramp every operator is non-decreasing, stays in [0, 1] and keeps grey
    grey; exposure EV is a scale by 2^EV before it; NaN maps to 0, +inf to its white."""
    y = tonemap(GREY, op)
    assert np.all((y >= 0) & (y <= 1))
    assert np.all(np.diff(y[:, 1]) >= 0) and y[-1, 1] > y[0, 1]
    assert np.allclose(y[:, 0], y[:, 1], atol=2e-3) and np.allclose(y[:, 2], y[:, 1], atol=2e-3)
    for ev in (-2.5, 1.0, 3.0):
        assert np.allclose(tonemap(GREY, op, ev), tonemap(GREY * 2.0 ** ev, op), rtol=1e-12)
    rgb = np.random.default_rng(1).uniform(0, 50, (64, 3))
    assert np.all((tonemap(rgb, op) >= 0) & (tonemap(rgb, op) <= 1))
    special = tonemap(np.array([[np.nan] * 3, [np.inf] * 3, [-np.inf] * 3]), op)
    assert np.allclose(special[0], 0) and np.allclose(special[2], 0)
    assert np.allclose(special[1], tonemap(np.full((1, 3), 1e30), op))


def test02_known_values():
    """Reinhard's L/(1+L) on luminance; Narkowicz's rational fit; the clamp; AgX's
    sigmoid end points and matrices (mutual inverses, grey-preserving)."""
    x = np.array([[1.0, 1.0, 1.0], [3.0, 3.0, 3.0], [0.25, 0.25, 0.25]])
    assert np.allclose(tonemap(x, "reinhard")[:, 0], [0.5, 0.75, 0.2])
    # Luminance drives Reinhard: pure red 0.5 (luminance 0.5 * 0.212671) keeps its hue.
    red = tonemap(np.array([[0.5, 0.0, 0.0]]), "reinhard")
    assert np.allclose(red, [[0.5 / (1 + 0.5 * 0.212671), 0, 0]])
    assert np.allclose(tonemap(x, "aces")[:, 0],
                       [2.54 / 3.16, 3 * 7.56 / (3 * 7.88 + 0.14), 0.25 * 0.6575 / 0.439375])
    assert np.allclose(tonemap(x, "clamp")[:, 0], [1.0, 1.0, 0.25])
    assert np.polyval(AGX_SIGMOID, 0.0) == pytest.approx(-0.00232)
    assert np.polyval(AGX_SIGMOID, 1.0) == pytest.approx(0.99858, abs=1e-5)
    assert np.allclose(AGX_INSET @ AGX_OUTSET, np.eye(3), atol=1e-6)
    assert np.allclose(AGX_INSET.sum(0), 1.0, atol=2e-4)
    with pytest.raises(ValueError, match="unknown tone mapping"):
        tonemap(x, "filmic")


def test03_srgb_encoding_is_iec_61966_2_1():
    """The linear segment below 0.0031308, the 1/2.4 power above it, clipped to [0, 1]."""
    x = np.array([-1.0, 0.0, 0.001, 0.0031308, 0.18, 0.5, 1.0, 7.0])
    ref = np.where(x <= 0.0031308, 12.92 * np.clip(x, 0, 1),
                   1.055 * np.clip(x, 0, 1) ** (1 / 2.4) - 0.055)
    assert np.allclose(srgb_encode(x), ref, rtol=1e-12, atol=1e-12)
    assert preview_8bit(np.full((2, 2), 0.18)).tolist() == [[118, 118], [118, 118]]
    assert preview_8bit(np.full((1, 1, 3), 0.18), exposure=1.0)[0, 0, 0] == round(
        255 * float(srgb_encode(0.36)))



def test03b_srgb_curves_are_colour_sciences():
    """Both directions equal colour-science's ``eotf_inverse_sRGB`` / ``eotf_sRGB`` on
    random values, around both knees, and out of [0, 1] (decoding is sign-preserving)."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # colour warns when matplotlib is missing
        import colour
    rng = np.random.default_rng(5)
    knees = np.array([0.0031308, 0.040449936])
    x = np.concatenate([rng.uniform(0, 1, 4000), rng.uniform(-2, 3, 1000),
                        knees, np.nextafter(knees, 0), np.nextafter(knees, 1), [0.0, 1.0]])
    assert np.allclose(srgb_encode(x), colour.models.eotf_inverse_sRGB(np.clip(x, 0, 1)),
                       rtol=1e-13, atol=1e-15)
    assert np.allclose(srgb_decode(x), colour.models.eotf_sRGB(x), rtol=1e-13, atol=1e-15)
    # The two pieces miss each other by 3e-8 at the knee, so the round trip skips it.
    y = x[np.abs(x - knees[0]) > 1e-6]
    assert np.allclose(srgb_decode(srgb_encode(y)), np.clip(y, 0, 1), rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("op", OPERATORS)
def test03c_the_preview_in_blocks_of_rows_is_the_whole_images(op, monkeypatch):
    """Mapping 64 rows at a time gives the bytes of mapping the image at once."""
    import gptrace.image_io as image_io

    rng = np.random.default_rng(8)
    img = rng.lognormal(-1.0, 1.5, (150, 7, 3)) * (rng.random((150, 7, 1)) > 0.02)
    grey = img[..., 0]
    blocked = preview_8bit(img, 0.5, op), preview_8bit(grey, 0.5, op)
    monkeypatch.setattr(image_io, "_PREVIEW_ROWS", 10**6)
    assert np.array_equal(blocked[0], preview_8bit(img, 0.5, op))
    assert np.array_equal(blocked[1], preview_8bit(grey, 0.5, op))

def test04_exr_keeps_linear_values_and_metadata(tmp_path):
    """``save_render``: the EXR holds the linear image (not tone mapped) and the spp,
    seed, time, version and caller's attributes; the PNG is tone mapped as asked."""
    import gptrace
    from PIL import Image

    image = np.random.default_rng(2).uniform(0, 8, (5, 7, 3)).astype(np.float32)
    paths = save_render(tmp_path / "r.exr", image, 0.1 * image, tonemap="aces", exposure=-1.0,
                        metadata={"spp": 64, "seed": 3, "render_seconds": 1.25,
                                  "scene": "cbox.xml"})
    ch = read_exr(paths[0])
    assert np.array_equal(np.stack([ch[c] for c in "RGB"], -1), image)
    meta = read_exr_metadata(paths[0])
    assert meta == {"spp": 64, "seed": 3, "render_seconds": 1.25, "scene": "cbox.xml",
                    "version": gptrace.__version__}
    png = np.asarray(Image.open(paths[1]))
    assert np.array_equal(png, preview_8bit(image, -1.0, "aces"))


@pytest.mark.parametrize("writer", ["exr", "png"])
def test05_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch, writer):
    """The writer fails midway through the temporary file: the file under the final name
    is the old one, whole, and the folder holds nothing else."""
    import OpenEXR
    from PIL import Image

    out = tmp_path / f"r.{writer}"
    img = np.full((4, 4, 3), 0.5, np.float32)
    if writer == "exr":
        write_exr(out, {"R": img[..., 0]})
    else:
        write_png(out, np.full((4, 4, 3), 7, np.uint8))
    before = out.read_bytes()

    def fail_midway(self, path, *args, **kwargs):
        with open(path, "wb") as f:
            f.write(before[: len(before) // 2])
        raise OSError("disk full")

    monkeypatch.setattr(OpenEXR.File if writer == "exr" else Image.Image,
                        "write" if writer == "exr" else "save", fail_midway)
    with pytest.raises(OSError, match="disk full"):
        if writer == "exr":
            write_exr(out, {"R": 2 * img[..., 0]})
        else:
            write_png(out, np.full((4, 4, 3), 9, np.uint8))
    assert out.read_bytes() == before
    assert os.listdir(tmp_path) == [out.name]


def test06_render_command_writes_metadata_and_the_chosen_preview(tmp_path):
    """``gptrace render --tonemap agx --exposure 1``: the EXR's header names the spp,
    seed, passes, time, scene and version; the PNG is the AgX preview of its values."""
    from PIL import Image

    from gptrace.cli import main

    out = tmp_path / "box.exr"
    assert main(["render", "-D", "res=8", "--spp", "4", "--seed", "5", "-q", "-o", str(out),
                 "--tonemap", "agx", "--exposure", "1"]) == 0
    meta = read_exr_metadata(out)
    assert meta["spp"] == 4 and meta["seed"] == 5 and meta["passes"] == 4
    assert meta["render_seconds"] > 0 and meta["scene"].endswith("cornell-box.xml")
    ch = read_exr(out)
    rgb = np.stack([ch[c] for c in "RGB"], -1)
    png = np.asarray(Image.open(tmp_path / "box.png"))
    assert np.array_equal(png, preview_8bit(rgb, 1.0, "agx"))


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o027, 0o640)])
def test07_outputs_get_a_new_files_usual_permissions(tmp_path, umask, mode):
    """The atomic writes (EXR, PNG, checkpoint) leave 0666 less the umask, as
    ``open(path, "w")`` does, not the temporary file's 0600; reading the umask leaves
    it as it was."""
    from gptrace.image_io import plain_file_mode
    from gptrace.render.checkpoint import ARRAYS, Checkpoint

    old = os.umask(umask)
    try:
        assert plain_file_mode() == mode
        assert os.umask(umask) == umask
        write_exr(tmp_path / "a.exr", {"R": np.zeros((2, 3), np.float32)})
        write_png(tmp_path / "a.png", np.zeros((2, 3, 3), np.float32))
        cp = Checkpoint(str(tmp_path / "a.checkpoint"), {"scene": "x"})
        cp.write({k: np.zeros(4, np.float32) for k in ARRAYS}, {})
        plain = tmp_path / "plain"
        plain.write_bytes(b"")
        for name in ("a.exr", "a.png", "a.checkpoint"):
            assert (tmp_path / name).stat().st_mode & 0o777 == mode, name
        assert plain.stat().st_mode & 0o777 == mode
    finally:
        os.umask(old)
