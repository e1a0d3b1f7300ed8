"""Image readers and writers: PNG and JPEG against Pillow, OpenEXR against the ``OpenEXR``
package, RGBE files built byte by byte here and written by Mitsuba; every reader against
Mitsuba's ``Bitmap``; the validation scenes' images against ``make_images.py``."""
import struct
import warnings

import numpy as np
import pytest
from PIL import Image as PILImage

from gptrace.core.color import srgb_decode
from gptrace.image_io import save_render, write_exr, write_png, write_rgbe
from gptrace.readers.exr import read_exr
from gptrace.readers.image import XYZ_TO_SRGB, read_image, read_rgbe

RNG = np.random.default_rng(7)
U8 = RNG.integers(0, 256, (5, 7, 4), dtype=np.uint8)
F = RNG.uniform(0, 3, (5, 7, 4)).astype(np.float32)


def mi_pixels(mi, path) -> np.ndarray:
    """Mitsuba's ``Bitmap`` of a file, (H, W, C) as stored."""
    a = np.array(mi.Bitmap(str(path)))
    return a if a.ndim == 3 else a[..., None]


@pytest.mark.parametrize("mode, channels, layout", [
    ("L", 1, "Y"), ("LA", 2, "YA"), ("RGB", 3, "RGB"), ("RGBA", 4, "RGBA")])
def test01_png_layouts(tmp_path, mi, mode, channels, layout):
    """8-bit PNGs read as stored (Pillow round trip), sRGB encoded, in Mitsuba's layout
    and bit-identical to Mitsuba's Bitmap."""
    path = tmp_path / "a.png"
    data = U8[..., :channels]
    PILImage.fromarray(data[..., 0] if channels == 1 else data, mode).save(path)
    im = read_image(path)
    assert (im.layout, im.srgb, im.pixels.dtype) == (layout, True, np.uint8)
    assert np.array_equal(im.pixels, data)
    assert np.array_equal(im.pixels, mi_pixels(mi, path))
    write_png(tmp_path / "b.png", data)  # the writer, read back by Pillow
    back = np.asarray(PILImage.open(tmp_path / "b.png"))
    assert np.array_equal(back.reshape(data.shape), data)


def test02_png_palette_bilevel_and_16_bit_grey(tmp_path, mi):
    """A palette PNG gives its colours, a 1-bit PNG 0 or 255, a 16-bit grey PNG its 16-bit
    values (all as Mitsuba reads them)."""
    rgb = PILImage.fromarray(U8[..., :3])
    rgb.convert("P", palette=PILImage.Palette.ADAPTIVE, colors=8).save(tmp_path / "p.png")
    im = read_image(tmp_path / "p.png")
    assert im.layout == "RGB" and np.array_equal(im.pixels, mi_pixels(mi, tmp_path / "p.png"))
    PILImage.fromarray(U8[..., 0] > 127).save(tmp_path / "bw.png")
    im = read_image(tmp_path / "bw.png")
    assert im.layout == "Y" and set(np.unique(im.pixels)) <= {0, 255}
    assert np.array_equal(im.pixels, mi_pixels(mi, tmp_path / "bw.png"))
    grey16 = (RNG.integers(0, 65536, (5, 7))).astype(np.uint16)
    PILImage.fromarray(grey16).save(tmp_path / "g16.png")  # mode I;16
    im = read_image(tmp_path / "g16.png")
    assert (im.layout, im.pixels.dtype, im.srgb) == ("Y", np.uint16, True)
    assert np.array_equal(im.pixels[..., 0], grey16)
    assert np.array_equal(im.pixels, mi_pixels(mi, tmp_path / "g16.png"))


def test03_16_bit_colour_png_is_a_clear_error(tmp_path, mi):
    """Pillow would read a 16-bit RGB PNG as 8-bit: refused, naming the file."""
    path = tmp_path / "c16.png"
    mi.Bitmap(RNG.integers(0, 65536, (4, 4, 3)).astype(np.uint16),
              mi.Bitmap.PixelFormat.RGB).write(str(path))
    with pytest.raises(ValueError, match="c16.png.*16-bit colour PNG"):
        read_image(path)


def test04_jpeg(tmp_path, mi):
    """JPEG: Pillow's decoding, which is Mitsuba's to the bit (both use libjpeg)."""
    for mode, data in (("RGB", U8[..., :3]), ("L", U8[..., 0])):
        path = tmp_path / f"a-{mode}.jpg"
        PILImage.fromarray(data, mode).save(path, quality=85)
        im = read_image(path)
        assert im.srgb and im.layout == ("RGB" if mode == "RGB" else "Y")
        assert np.array_equal(im.pixels.reshape(data.shape), np.asarray(PILImage.open(path)))
        assert np.array_equal(im.pixels, mi_pixels(mi, path))


@pytest.mark.parametrize("names, layout", [
    ("RGB", "RGB"), ("RGBA", "RGBA"), ("Y", "Y"), ("YA", "YA"), ("XYZ", "XYZ"),
    (("diffuse.R", "diffuse.G", "diffuse.B"), "RGB")])
@pytest.mark.parametrize("half", [False, True])
def test05_exr(tmp_path, mi, names, layout, half):
    """EXR: channels in Mitsuba's order whatever their order in the file, half data kept
    as half, one layer's prefix ignored; linear (not sRGB); equal to Mitsuba's Bitmap."""
    path = tmp_path / "a.exr"
    write_exr(path, {n: F[..., k] for k, n in enumerate(names)}, half=half)
    im = read_image(path)
    assert (im.layout, im.srgb) == (layout, False)
    assert im.pixels.dtype == (np.float16 if half else np.float32)
    expected = F[..., :len(names)].astype(np.float16 if half else np.float32)
    assert np.array_equal(im.pixels, expected)
    assert np.array_equal(im.pixels, mi_pixels(mi, path))
    assert all(v.dtype == np.float32 for v in read_exr(path).values())


def test06_exr_without_a_known_layout_is_a_clear_error(tmp_path, mi):
    path = tmp_path / "odd.exr"
    write_exr(path, {"depth": F[..., 0], "normal.x": F[..., 1]})
    with pytest.raises(ValueError, match=r"odd.exr.*unsupported OpenEXR channels"):
        read_image(path)
    with pytest.raises(RuntimeError):  # Mitsuba's bitmap texture refuses it too
        mi.load_dict({"type": "bitmap", "filename": str(path)})


def rgbe_file(rows: list[bytes], w: int, h: int, header=b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n",
              resolution=None) -> bytes:
    res = resolution or f"-Y {h} +X {w}".encode()
    return header + b"\n" + res + b"\n" + b"".join(rows)


def rle_channel(values) -> bytes:
    """One channel of a scanline in new-style runs: runs of equal bytes as (128 + n, b),
    the rest as literals (n, b1..bn)."""
    out, i, v = b"", 0, list(values)
    while i < len(v):
        j = i
        while j < len(v) and v[j] == v[i] and j - i < 127:
            j += 1
        if j - i >= 3:
            out += bytes([128 + j - i, v[i]])
            i = j
        else:
            k = i + 1
            while k < len(v) and k - i < 128 and not (
                    k + 2 < len(v) and v[k] == v[k + 1] == v[k + 2]):
                k += 1
            out += bytes([k - i]) + bytes(v[i:k])
            i = k
    return out


def test07_rgbe_flat_and_run_length_encoded(tmp_path, mi):
    """Flat scanlines and run-length encoded ones, built byte by byte: each pixel is
    m · 2^(E − 136) (0 where E = 0); Mitsuba reads the same files alike."""
    w, h = 9, 3
    rgbe = RNG.integers(0, 256, (h, w, 4)).astype(np.uint8)
    rgbe[0, :5] = [10, 20, 30, 130]  # a run
    rgbe[1, 2, 3] = 0                # zero exponent: black
    expected = np.where(rgbe[..., 3:] > 0,
                        rgbe[..., :3] * 2.0 ** (rgbe[..., 3:].astype(int) - 136), 0.0)
    flat = rgbe_file([rgbe.tobytes()], w, h)
    rle = rgbe_file([bytes([2, 2, 0, w]) + b"".join(rle_channel(row[:, c]) for c in range(4))
                     for row in rgbe], w, h)
    for name, data in (("flat.hdr", flat), ("rle.hdr", rle)):
        (tmp_path / name).write_bytes(data)
        im = read_rgbe(tmp_path / name)
        assert (im.layout, im.srgb, im.pixels.dtype) == ("RGB", False, np.float32)
        assert np.array_equal(im.pixels, expected.astype(np.float32)), name
        assert np.array_equal(read_image(tmp_path / name).pixels, mi_pixels(mi, tmp_path / name))


def test08_rgbe_written_by_mitsuba_and_by_gptrace(tmp_path, mi):
    """Mitsuba's run-length encoded output reads as Mitsuba reads it; gptrace's flat output
    reads back as Mitsuba reads it, within RGBE's 8-bit mantissa of the input."""
    data = (RNG.uniform(0, 1, (6, 40, 3)) ** 3 * 40).astype(np.float32)
    data[2, 3:30] = [1.0, 2.0, 3.0]  # runs
    mi.Bitmap(data, mi.Bitmap.PixelFormat.RGB).write(str(tmp_path / "mi.hdr"))
    theirs = mi_pixels(mi, tmp_path / "mi.hdr")
    assert np.array_equal(read_image(tmp_path / "mi.hdr").pixels, theirs)
    write_rgbe(tmp_path / "ours.hdr", data)
    ours = read_image(tmp_path / "ours.hdr").pixels
    assert np.array_equal(ours, mi_pixels(mi, tmp_path / "ours.hdr"))
    # Each component keeps 8 bits below the largest one's leading power of two.
    assert np.all(np.abs(ours - data) <= data.max(axis=2, keepdims=True) / 128)


def test09_rgbe_orientation_xyze_and_errors(tmp_path):
    """A '+Y' file stores its bottom row first and '-X' its columns right to left; an XYZE
    file is XYZ; bad files fail naming the file."""
    rgbe = RNG.integers(1, 256, (3, 4, 4)).astype(np.uint8)
    ref = rgbe[..., :3] * 2.0 ** (rgbe[..., 3:].astype(int) - 136)
    flipped = rgbe[::-1, ::-1]
    (tmp_path / "f.hdr").write_bytes(rgbe_file([flipped.tobytes()], 4, 3, resolution=b"+Y 3 -X 4"))
    assert np.allclose(read_image(tmp_path / "f.hdr").pixels, ref, rtol=1e-7)
    (tmp_path / "x.hdr").write_bytes(rgbe_file([rgbe.tobytes()], 4, 3,
                                               header=b"#?RGBE\nFORMAT=32-bit_rle_xyze\n"))
    assert read_image(tmp_path / "x.hdr").layout == "XYZ"
    (tmp_path / "short.hdr").write_bytes(rgbe_file([rgbe.tobytes()[:-5]], 4, 3))
    with pytest.raises(ValueError, match="short.hdr: truncated or corrupt Radiance RGBE file"):
        read_image(tmp_path / "short.hdr")
    (tmp_path / "res.hdr").write_bytes(rgbe_file([rgbe.tobytes()], 4, 3, resolution=b"+X 4 -Y 3"))
    with pytest.raises(ValueError, match="res.hdr.*resolution"):
        read_image(tmp_path / "res.hdr")


def test10_missing_and_unknown_files_name_the_file(tmp_path):
    with pytest.raises(ValueError, match="nothing.png"):
        read_image(tmp_path / "nothing.png")
    (tmp_path / "notes.txt").write_text("not an image")
    with pytest.raises(ValueError, match="notes.txt"):
        read_image(tmp_path / "notes.txt")
    PILImage.fromarray(U8[..., :3]).save(tmp_path / "a.gif")
    with pytest.raises(ValueError, match="a.gif.*unsupported image format GIF"):
        read_image(tmp_path / "a.gif")


def test11_linear_values(tmp_path):
    """``linear``: 8-bit data decoded by the sRGB curve (or only scaled when raw), XYZ
    turned into RGB with Mitsuba's matrix, alpha dropped; grey stays one channel."""
    PILImage.fromarray(U8, "RGBA").save(tmp_path / "a.png")
    im = read_image(tmp_path / "a.png")
    lin = im.linear()
    assert lin.shape == (5, 7, 3) and lin.dtype == np.float32
    # float32 of the exact curve (IEC 61966-2-1) at float32 inputs: within 2 ulp.
    v = U8[..., :3] / 255.0
    exact = np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)
    assert np.allclose(lin, exact, rtol=3e-7, atol=0)
    assert np.allclose(im.linear(raw=True), U8[..., :3] / 255.0, rtol=1e-7, atol=0)
    write_exr(tmp_path / "xyz.exr", {n: F[..., k] for k, n in enumerate("XYZ")})
    rgb = read_image(tmp_path / "xyz.exr").linear()
    assert np.allclose(rgb, F[..., :3] @ XYZ_TO_SRGB.T, rtol=1e-6, atol=1e-6)
    PILImage.fromarray(U8[..., :2], "LA").save(tmp_path / "la.png")
    assert read_image(tmp_path / "la.png").linear().shape == (5, 7, 1)
    # The curve itself: continuous at its knee, 0 and 1 fixed.
    assert np.allclose(srgb_decode([0.0, 0.04045, 1.0]), [0.0, 0.04045 / 12.92, 1.0])


def test12_save_render_writes_exr_and_png(tmp_path):
    """The render output: linear EXR channels and an sRGB PNG preview, read back."""
    image = F[..., :3]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        paths = save_render(tmp_path / "r.exr", image, 0.1 * image)
    ch = read_exr(paths[0])
    assert np.array_equal(np.stack([ch[c] for c in "RGB"], -1), image)
    assert np.allclose(ch["stderr.G"], 0.1 * image[..., 1])
    png = np.asarray(PILImage.open(paths[1]))
    assert png.shape == image.shape and png.dtype == np.uint8


def test13_validation_images_are_up_to_date(tmp_path, monkeypatch):
    """The committed images are what ``make_images.py`` writes (pixel for pixel)."""
    import importlib.util

    from gptrace.scenes import HERE
    spec = importlib.util.spec_from_file_location("make_images",
                                                  HERE / "validation" / "make_images.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    monkeypatch.setattr(mod, "OUT", tmp_path)
    mod.main()
    made = sorted(f.name for f in tmp_path.iterdir())
    assert made == sorted(f.name for f in (HERE / "validation" / "images").iterdir())
    for name in made:
        a, b = read_image(tmp_path / name), read_image(HERE / "validation" / "images" / name)
        assert a.layout == b.layout and np.array_equal(a.pixels, b.pixels), name


def test14_png_header_fields_of_the_16_bit_check(tmp_path):
    """The 16-bit colour check reads IHDR's bit depth and colour type at bytes 24, 25."""
    write_png(tmp_path / "a.png", U8[..., :3])
    head = (tmp_path / "a.png").read_bytes()[:26]
    assert head[12:16] == b"IHDR" and struct.unpack(">II", head[16:24]) == (7, 5)
    assert (head[24], head[25]) == (8, 2)


def test15_integer_data_by_code_table_and_histogram():
    """8- and 16-bit data: ``linear`` (each code decoded once, then looked up) is the
    decode of every texel, bit for bit; ``histogram`` counts every texel once, by code."""
    from gptrace.readers.image import Image
    for pixels in (U8, RNG.integers(0, 65536, (4, 6, 1), dtype=np.uint16)):
        im = Image(pixels, "RGBA" if pixels.shape[2] == 4 else "Y", True, "test")
        for raw in (False, True):
            v = im.normalised()
            per_texel = (v if raw else srgb_decode(v)).astype(np.float32)
            assert np.array_equal(im.linear(raw).view(np.uint32), per_texel.view(np.uint32))
        counts = im.histogram()
        c = im.colour()
        assert counts.shape == (c.shape[2], np.iinfo(c.dtype).max + 1)
        assert np.all(counts.sum(axis=1) == im.width * im.height)
        codes = np.arange(counts.shape[1])
        assert np.allclose(counts @ codes / (im.width * im.height),
                           c.reshape(-1, c.shape[2]).mean(axis=0), rtol=1e-15)
