"""Fuzzing the file readers: truncated and corrupted OBJ, PLY, serialized, OpenEXR, PNG,
JPEG, BMP, TGA, RGBE and ``.vol`` files, loaded through their plugins, end in a correct
load or a ``SceneError`` whose message says what is wrong with the file: one that ends
early or has bytes changed is named and called truncated or corrupt."""
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from gptrace.cli import main
from gptrace.errors import SceneError
from gptrace.loader import load_file, load_plugin
from gptrace.readers.exr import read_exr_file

from . import fuzzing
from .fuzzing import fuzz

#: What each reader calls its format in its messages, by file suffix.
FORMATS = {".exr": "OpenEXR", ".hdr": "Radiance RGBE", ".png": "PNG", ".jpg": "JPEG",
           ".bmp": "BMP", ".tga": "TGA", ".ply": "PLY", ".serialized": "serialized",
           ".vol": ".vol"}


def sample(file) -> tuple[str, bytes]:
    """(name, bytes) of a committed file (a path) or of a generated one (its name)."""
    if isinstance(file, str):
        return file, fuzzing.generated_files()[file]
    return file.name, file.read_bytes()


def load(path):
    """The plugin that reads ``path``: a mesh shape (``ellipsoids`` for a PLY file of
    ellipsoids, which has no faces), a grid volume or a bitmap texture."""
    suffix = path.suffix
    if suffix == ".ply" and "ellipsoids" in path.name:
        return load_plugin({"type": "ellipsoids", "filename": str(path)}, "shape")
    if suffix in (".obj", ".ply", ".serialized"):
        return load_plugin({"type": suffix[1:], "filename": str(path)}, "shape")
    if suffix == ".vol":
        return load_plugin({"type": "gridvolume", "filename": str(path)}, "volume")
    return load_plugin({"type": "bitmap", "filename": str(path)}, "texture")


def refusal(path) -> str:
    """The message of the ``SceneError`` that loading ``path`` must end in."""
    result = fuzzing.must_load_or_refuse(lambda: load(path))
    assert isinstance(result, SceneError), f"{path.name} loaded"
    return str(result)


def damaged(path, fmt: str) -> str:
    """The pattern of a reader's message for the damaged file ``path`` of format ``fmt``."""
    return (rf"{re.escape(str(path))}( \(mesh 0\))?: "
            rf"truncated or corrupt {re.escape(fmt)} file \(")


@fuzz(150)
@given(mesh=st.sampled_from(fuzzing.MESHES), rng=st.randoms(use_true_random=False))
def test01_corrupted_meshes(tmp_path, mesh, rng):
    """Truncated, bytes changed or inserted, a header count or coordinate replaced by
    nan, inf, 1e39, -1 or a huge number."""
    path = fuzzing.write_bytes(tmp_path, "fuzz" + mesh.suffix,
                               fuzzing.mutate_bytes(mesh.read_bytes(), rng))
    fuzzing.must_load_or_refuse(lambda: load(path))


@fuzz(150)
@given(image=st.sampled_from(fuzzing.IMAGES + sorted(fuzzing.generated_files())),
       rng=st.randoms(use_true_random=False))
def test02_corrupted_images(tmp_path, image, rng):
    """The bitmap texture on damaged EXR, PNG, JPEG, BMP, TGA and RGBE files."""
    name, data = sample(image)
    path = fuzzing.write_bytes(tmp_path, "fuzz" + name[name.rindex("."):],
                               fuzzing.mutate_bytes(data, rng))
    fuzzing.must_load_or_refuse(lambda: load(path))


@fuzz(60)
@given(volume=st.sampled_from(fuzzing.VOLUMES), rng=st.randoms(use_true_random=False))
def test03_corrupted_volumes(tmp_path, volume, rng):
    """The grid volume on damaged ``.vol`` files."""
    path = fuzzing.write_bytes(tmp_path, "fuzz.vol",
                               fuzzing.mutate_bytes(volume.read_bytes(), rng))
    fuzzing.must_load_or_refuse(lambda: load(path))


def test04_absurd_sizes_are_refused_before_allocation(tmp_path, monkeypatch):
    """Headers that claim more than the file holds, or more than the limits allow, are
    refused at once (no allocation of their size), naming the limit's variable."""
    ply = tmp_path / "big.ply"
    ply.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                    b"property float x\nproperty float y\nproperty float z\n"
                    b"element face 1000000000\nproperty list uchar int vertex_indices\n"
                    b"end_header\n" + np.zeros(9, "<f4").tobytes() + bytes(13))
    with pytest.raises(SceneError, match="truncated or corrupt PLY file .*1000000000 rows"):
        load_plugin({"type": "ply", "filename": str(ply)}, "shape")
    hdr = tmp_path / "big.hdr"
    hdr.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1000000 +X 1000000\n" + bytes(64))
    with pytest.raises(SceneError, match="GPTRACE_MAX_IMAGE_PIXELS"):
        load_plugin({"type": "bitmap", "filename": str(hdr)}, "texture")
    monkeypatch.setenv("GPTRACE_MAX_FILE_BYTES", "100")
    with pytest.raises(SceneError, match="GPTRACE_MAX_FILE_BYTES"):
        load_plugin({"type": "ply", "filename": str(ply)}, "shape")
    monkeypatch.setenv("GPTRACE_MAX_FILE_BYTES", "")
    monkeypatch.setenv("GPTRACE_MAX_MESH_ELEMENTS", "2")
    with pytest.raises(SceneError, match="GPTRACE_MAX_MESH_ELEMENTS"):
        load_plugin({"type": "ply", "filename": str(ply)}, "shape")


#: Files cut short at these lengths must be refused: every reader's sample, less the OBJ
#: file (a text format without counts: cut at a line's end it is a smaller mesh, else its
#: last line is short of numbers, which the message names by line) and prism.serialized,
#: whose first mesh ends before its file does.
TRUNCATED = [f for f in fuzzing.IMAGES + fuzzing.MESHES + fuzzing.VOLUMES
             if f.suffix != ".obj" and f.name != "prism.serialized"]
TRUNCATED += sorted(fuzzing.generated_files())


@pytest.mark.parametrize("file", TRUNCATED, ids=lambda f: sample(f)[0])
def test05_truncated_files_say_so(tmp_path, file):
    """Cut to 0, 2 and 30 bytes (in the header) and at a quarter, half and three quarters:
    the message names the file and calls it a truncated or corrupt file of its format (an
    empty image file has none yet; a TGA file of 2 bytes cannot be told from a foreign
    one: TGA has no signature)."""
    name, data = sample(file)
    suffix = name[name.rindex("."):]
    images = suffix not in (".ply", ".serialized", ".vol")
    for cut in (0, 2, 30, len(data) // 4, len(data) // 2, 3 * len(data) // 4):
        if suffix == ".tga" and cut == 2:
            continue
        path = fuzzing.write_bytes(tmp_path, f"cut{cut}-{name}", data[:cut])
        fmt = "image" if images and cut == 0 else FORMATS[suffix]
        assert re.search(damaged(path, fmt), refusal(path)), (cut, refusal(path))


def _at(data: bytes, pos: int, new: bytes) -> bytes:
    return data[:pos] + new + data[pos + len(new):]


def _after(data: bytes, marker: bytes) -> int:
    return data.index(marker) + len(marker)


def _corruptions():
    """(sample, what is changed, the changed bytes, what the message says) of each reader."""
    f = {p.name: p.read_bytes() for p in fuzzing.IMAGES + fuzzing.MESHES + fuzzing.VOLUMES}
    f.update(fuzzing.generated_files())
    exr, half, png = f["sky.exr"], f["half.exr"], f["tiles.png"]
    jpg, bmp, rle = f["noise.jpg"], f["noise.bmp"], f["rle.hdr"]
    ply, ascii_ply = f["icosphere.ply"], f["prism.ply"]
    run = _after(rle, b"+X 20\n") + 4  # the first run count of scanline 0
    faces = _after(ply, b"end_header\n") + 42 * 24  # after 42 vertices of 6 floats
    cannot_decode = "the pixels of its {} image cannot be decoded"
    return [
        ("sky.exr", "pixel data zeroed", _at(exr, len(exr) // 2, bytes(16)),
         "the pixels of its 64x32 image of 3 channels cannot be read"),
        ("half.exr", "pixel data zeroed", _at(half, len(half) // 2, bytes(64)),
         "the pixels of its 24x40 image of 4 channels cannot be read"),
        ("sky.exr", "an attribute renamed", _at(exr, exr.index(b"channels"), b"chXnnels"),
         "its header cannot be read from its 1961 bytes"),
        ("tiles.png", "compressed pixels changed",
         _at(png, _after(png, b"IDAT") + 6, b"\0\xff\0"), cannot_decode.format("24x16")),
        ("tiles.png", "width zeroed", _at(png, 16, bytes(4)), "its header cannot be read"),
        ("noise.jpg", "sample precision 99", _at(jpg, _after(jpg, b"\xff\xc0") + 2, b"\x63"),
         "its header cannot be read"),
        ("noise.jpg", "a Huffman table changed",
         _at(jpg, _after(jpg, b"\xff\xc4") + 2, b"\xff" * 8), cannot_decode.format("40x24")),
        ("noise.bmp", "7 bits a pixel", _at(bmp, 28, b"\x07\0"), "its header cannot be read"),
        ("noise.bmp", "pixel offset past the end", _at(bmp, 10, b"\xff\xff\0\0"),
         cannot_decode.format("40x24")),
        ("rle.hdr", "a run of 0", _at(rle, run, b"\0"), "a bad run length in scanline 0"),
        ("rle.hdr", "a run past the row", _at(rle, run, b"\xc8"),
         "a bad run length in scanline 0"),
        ("icosphere.ply", "vertex count 92", _at(ply, _after(ply, b"element vertex "), b"9"),
         "element 'vertex' needs 2208 bytes at offset 225, the file has 2273"),
        ("icosphere.ply", "a face of 255 corners", _at(ply, faces, b"\xff"),
         "the data ends in element 'face' row 3"),
        ("prism.ply", "face count 9", _at(ascii_ply, _after(ascii_ply, b"element face "), b"9"),
         "the data ends in element 'face' row 8"),
        ("icosphere.serialized", "the zlib header changed",
         _at(f["icosphere.serialized"], 6, b"\xff\xff"),
         "its compressed data cannot be inflated while reading flags"),
        ("smoke.vol", "x resolution 13", _at(f["smoke.vol"], 8, (13).to_bytes(4, "little")),
         "6912 bytes of data, expected 7488 for 13x12x12x1 float32"),
    ]


@pytest.mark.parametrize("name, data, detail", [
    pytest.param(name, data, detail, id=f"{name}, {change}")
    for name, change, data, detail in _corruptions()])
def test06_corrupted_files_say_so(tmp_path, name, data, detail):
    """A byte or a few changed where each reader finds it: the message names the file,
    calls it truncated or corrupt and says what it expected."""
    path = fuzzing.write_bytes(tmp_path, name, data)
    fmt = FORMATS[name[name.rindex("."):]]
    assert re.search(damaged(path, fmt) + re.escape(detail), refusal(path)), refusal(path)


def test07_exr_reader_of_every_caller(tmp_path):
    """The one OpenEXR reader: a render's layers by full name and its header, and, cut
    short, the message every caller passes on (textures, ``gptrace diff``, the tests)."""
    data = fuzzing.generated_files()["render.exr"]
    exr = read_exr_file(fuzzing.write_bytes(tmp_path, "render.exr", data))
    assert sorted(exr.channels) == ["B", "G", "R", "stderr.B", "stderr.G", "stderr.R"]
    assert exr.size == (24, 40) and exr.header["gptrace:version"]
    for cut in (0, 3, 200, len(data) // 2, len(data) - 1):
        path = fuzzing.write_bytes(tmp_path, f"cut{cut}.exr", data[:cut])
        with pytest.raises(ValueError, match=damaged(path, "OpenEXR")):
            read_exr_file(path)
    # Its header whole, a file cut in its pixels still gives the header alone.
    assert read_exr_file(path, pixels=False).header["dataWindow"][1].tolist() == [23, 39]


def test08_scene_with_a_truncated_envmap(tmp_path, capsys):
    """A scene whose environment map is a truncated EXR, loaded through the loader and
    rendered by ``gptrace render``: the message names the emitter and the file and says
    the file is truncated or corrupt; the command exits with 2."""
    sky = fuzzing.ROOT / "scenes" / "validation" / "images" / "sky.exr"
    env = fuzzing.write_bytes(tmp_path, "sky.exr", sky.read_bytes()[:980])
    scene = tmp_path / "scene.xml"
    scene.write_text('<scene version="3.0.0"><emitter type="envmap" id="sky">'
                     '<string name="filename" value="sky.exr"/></emitter></scene>')
    expected = (r"emitter 'envmap': " + damaged(env, "OpenEXR")
                + r"the pixels of its 64x32 image of 3 channels cannot be read from its "
                  r"980 bytes\)")
    with pytest.raises(SceneError) as e:
        load_file(scene)
    assert re.search(expected, str(e.value)), str(e.value)
    assert not any(t in str(e.value) for t in fuzzing.INTERNAL_TEXT), str(e.value)
    capsys.readouterr()
    assert main(["render", str(scene), "-o", str(tmp_path / "out.exr")]) == 2
    assert re.search("gptrace: error: .*" + expected, capsys.readouterr().err)
