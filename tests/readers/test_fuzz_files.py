"""Fuzzing the file readers: truncated and corrupted OBJ, PLY, serialized, EXR, PNG and
RGBE files, loaded through their plugins, end in a correct load or a ``SceneError``."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from gptrace.errors import SceneError
from gptrace.loader import load_plugin

from . import fuzzing
from .test_fuzz_scenes import fuzz


@fuzz(150)
@given(mesh=st.sampled_from(fuzzing.MESHES), rng=st.randoms(use_true_random=False))
def test01_corrupted_meshes(tmp_path, mesh, rng):
    """Truncated, bytes changed or inserted, a header count or coordinate replaced by
    nan, inf, 1e39, -1 or a huge number."""
    path = fuzzing.write_bytes(tmp_path, "fuzz" + mesh.suffix,
                               fuzzing.mutate_bytes(mesh.read_bytes(), rng))
    fuzzing.must_load_or_refuse(
        lambda: load_plugin({"type": mesh.suffix[1:], "filename": str(path)}, "shape"))


@fuzz(150)
@given(image=st.sampled_from(fuzzing.IMAGES), rng=st.randoms(use_true_random=False))
def test02_corrupted_images(tmp_path, image, rng):
    """The bitmap texture on damaged EXR, PNG and RGBE files."""
    path = fuzzing.write_bytes(tmp_path, "fuzz" + image.suffix,
                               fuzzing.mutate_bytes(image.read_bytes(), rng))
    fuzzing.must_load_or_refuse(
        lambda: load_plugin({"type": "bitmap", "filename": str(path)}, "texture"))


def test03_absurd_sizes_are_refused_before_allocation(tmp_path, monkeypatch):
    """Headers that claim more than the file holds, or more than the limits allow, are
    refused at once (no allocation of their size), naming the limit's variable."""
    ply = tmp_path / "big.ply"
    ply.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                    b"property float x\nproperty float y\nproperty float z\n"
                    b"element face 1000000000\nproperty list uchar int vertex_indices\n"
                    b"end_header\n" + np.zeros(9, "<f4").tobytes() + bytes(13))
    with pytest.raises(SceneError, match="truncated PLY file .*1000000000 rows"):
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
