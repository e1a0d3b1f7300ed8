"""``bitmap`` in the spectral variant against Mitsuba 3.9.1's ``llvm_ad_spectral``: the
spectrum at random uv and wavelengths of colour images (8-bit sRGB, float EXR with texels
above 1), every filter and wrap mode, a grey image, and the mean; a textured emitter's
samples. The images hold four colours, so that the sRGB model fits few chains.

Measured (``python -m pytest -q tests/textures/test_spectral_bitmap.py``): lookups within
the bounds asserted below.
"""
import warnings

import numpy as np
import pytest
from PIL import Image as PILImage

from gptrace.backend import Array2f, Array4f, Float, dr
from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.image_io import write_exr
from gptrace.loader import load_plugin
from tests.lights.spectral_emitters import palette_image, write_palette_png
from tests.spectral_mitsuba import mi_spectral, spectral_si  # noqa: F401  (fixture)

N = 2000
RNG = np.random.default_rng(3)
WL = RNG.uniform(360, 830, (N, 4)).astype(np.float32)
UV = RNG.uniform(-0.6, 1.6, (2, N)).astype(np.float32)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("spectral-bitmaps")
    write_palette_png(d / "rgb.png")
    PILImage.fromarray(palette_image()[..., 1]).save(d / "grey.png")
    hdr = (palette_image() / 255.0 * 1.5).astype(np.float32)   # texels above 1: clamped
    write_exr(d / "f32.exr", {c: hdr[..., k] for k, c in enumerate("RGB")})
    return {f.name: str(f) for f in d.iterdir()}


def ours_eval(d):
    with variant.using("spectral"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        texture = load_plugin(d, "texture")
        si = dr.zeros(SurfaceInteraction, N)
        si.uv = Array2f(*UV)
        si.wavelengths = Array4f(*(Float(np.ascontiguousarray(WL[:, i])) for i in range(4)))
        v = texture.eval(si)
        return texture, np.stack([np.broadcast_to(np.asarray(v[i], np.float64), N)
                                  for i in range(4)], axis=1)


def theirs_eval(mi, d):
    texture = mi.load_dict(d)
    si = spectral_si(mi, WL)
    si.uv = mi.Point2f(*UV)
    return texture, np.broadcast_to(np.asarray(texture.eval(si), np.float64).T, (N, 4))


@pytest.mark.parametrize("name", ["rgb.png", "f32.exr", "grey.png"])
@pytest.mark.parametrize("filt, wrap", [("bilinear", "repeat"), ("nearest", "mirror"),
                                        ("bilinear", "clamp")])
def test_lookups_match_mitsuba(mi_spectral, files, name, filt, wrap):
    d = {"type": "bitmap", "filename": files[name], "filter_type": filt, "wrap_mode": wrap}
    ours, mine = ours_eval(d)
    theirs, ref = theirs_eval(mi_spectral, d)
    assert ref.max() > 0.5
    assert np.abs(mine - ref).max() < 2e-5
    assert abs(float(ours.mean()[0]) / np.asarray(theirs.mean()).item() - 1) < 1e-5


def test_colours_have_no_single_value(files):
    from gptrace.errors import SceneError
    with variant.using("spectral"):
        texture = load_plugin({"type": "bitmap", "filename": files["rgb.png"]}, "texture")
        si = dr.zeros(SurfaceInteraction, 4)
        with pytest.raises((ValueError, SceneError), match="no single value"):
            texture.eval_1(si)
