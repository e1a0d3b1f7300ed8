"""Emitters in the spectral variant against Mitsuba 3.9.1's ``llvm_ad_spectral``: the
pdf and weight of directions sampled from random reference points, the radiance of
escaped rays, at random wavelengths (tests/lights/spectral_emitters.py).

Measured (``python -m pytest -q tests/lights/test_spectral_emitters.py``): see each
test's bound; the weights of uniform emitters agree within the sRGB fits' 5e-5.
"""
import numpy as np
import pytest

from tests.spectral_mitsuba import mi_spectral  # noqa: F401  (fixture)

from .spectral_emitters import (escaped_both, load_both, reference_points, relative,
                                samples_both, write_palette_png)

RGB = {"type": "rgb", "value": [3.0, 1.5, 0.5]}
SPECTRUM = {"type": "spectrum", "value": [[400, 1.0], [500, 3.0], [600, 2.0], [700, 0.5]]}
TO_WORLD = [[0, 0, 1, 0.2], [0, 1, 0, 0.3], [-1, 0, 0, -0.1], [0, 0, 0, 1]]

DELTA = {   # name: emitter dict
    "point-rgb": {"type": "point", "position": [0.5, 1.0, -0.3], "intensity": RGB},
    "point-spectrum": {"type": "point", "position": [0.5, 1.0, -0.3],
                       "intensity": SPECTRUM},
    "point-default": {"type": "point", "position": [0.5, 1.0, -0.3]},
    "spot": {"type": "spot", "to_world": TO_WORLD, "intensity": RGB,
             "cutoff_angle": 60.0},
    "directional": {"type": "directional", "direction": [0.3, -1.0, 0.2],
                    "irradiance": RGB},
    "directional-float": {"type": "directional", "direction": [0.3, -1.0, 0.2],
                          "irradiance": 2.5},
    "projector": {"type": "projector", "to_world": TO_WORLD, "irradiance": RGB,
                  "fov": 70.0, "scale": 1.5},
    "constant": {"type": "constant", "radiance": RGB},
    "constant-spectrum": {"type": "constant", "radiance": SPECTRUM},
}


@pytest.mark.parametrize("name", DELTA)
def test_samples_match_mitsuba(mi_spectral, name):
    ours, theirs = load_both(mi_spectral, DELTA[name])
    (pdf, w, d), (pdf_ref, w_ref, d_ref) = samples_both(mi_spectral, ours, theirs,
                                                         reference_points())
    assert np.allclose(pdf, pdf_ref, rtol=1e-5, atol=0)
    assert np.any(w_ref > 0)
    assert np.allclose(d, d_ref, rtol=0, atol=1e-5)
    assert relative(w, w_ref) < 3e-4


@pytest.mark.parametrize("name", ["constant", "constant-spectrum"])
def test_environment_radiance_matches_mitsuba(mi_spectral, name):
    ours, theirs = load_both(mi_spectral, DELTA[name])
    d = reference_points(7)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    mine, ref = escaped_both(mi_spectral, ours, theirs, d)
    assert np.all(ref > 0) or name.endswith("spectrum")
    assert relative(mine, ref) < 3e-4


def test_directionalarea_is_dark_in_spectral(mi_spectral):
    """Its samples fail in both (a delta direction no reference point lies on)."""
    light = {"type": "rectangle", "emitter": {"type": "directionalarea", "radiance": RGB}}
    ours, theirs = load_both(mi_spectral, light)
    (pdf, w, _), (pdf_ref, w_ref, _) = samples_both(mi_spectral, ours, theirs,
                                                     reference_points())
    assert w.shape == w_ref.shape == (len(pdf), 4)
    assert not np.any(w) and not np.any(w_ref) and not np.any(pdf) and not np.any(pdf_ref)


@pytest.fixture(scope="module")
def png(tmp_path_factory):
    return write_palette_png(tmp_path_factory.mktemp("spectral-emitters") / "rgb.png")


TEXTURED = {   # name: emitter dict, its bitmap's parameter
    "spot-texture": ({"type": "spot", "to_world": TO_WORLD, "intensity": RGB,
                      "cutoff_angle": 50.0}, "texture"),
    "projector-bitmap": ({"type": "projector", "to_world": TO_WORLD, "fov": 70.0},
                         "irradiance"),
}


@pytest.mark.parametrize("name", TEXTURED)
def test_textured_samples_match_mitsuba(mi_spectral, png, name):
    """A bitmap on an emitter is the bitmap's spectrum, without D65 (Mitsuba's
    get_texture_impl returns a texture object as it is)."""
    emitter, key = TEXTURED[name]
    emitter = {**emitter, key: {"type": "bitmap", "filename": png}}
    ours, theirs = load_both(mi_spectral, emitter)
    (pdf, w, _), (pdf_ref, w_ref, _) = samples_both(mi_spectral, ours, theirs,
                                                     reference_points())
    assert np.allclose(pdf, pdf_ref, rtol=1e-5, atol=0) and np.any(w_ref > 0)
    assert relative(w, w_ref) < 3e-4



@pytest.fixture(scope="module")
def exr(tmp_path_factory):
    """A 12x7 map of the four colours at brightnesses from 0.05 to 40 (a sun), and a
    black texel: colours of one hue share their coefficients."""
    from gptrace.image_io import write_exr
    from .spectral_emitters import PALETTE
    rng = np.random.default_rng(4)
    colours = PALETTE[rng.integers(0, 4, (7, 12))] / 255.0
    hdr = colours * rng.uniform(0.05, 2.0, (7, 12, 1))
    hdr[2, 3] *= 20.0
    hdr[5, 9] = 0.0
    path = tmp_path_factory.mktemp("spectral-envmap") / "map.exr"
    write_exr(path, {c: hdr[..., k].astype(np.float32) for k, c in enumerate("RGB")})
    return str(path)


ROTATION = [[0.8, 0, 0.6, 0], [0, 1, 0, 0], [-0.6, 0, 0.8, 0], [0, 0, 0, 1]]


@pytest.mark.parametrize("extra", [{}, {"to_world": ROTATION, "scale": 0.7},
                                   {"mis_compensation": True}])
def test_envmap_matches_mitsuba(mi_spectral, exr, extra):
    """Radiance of escaped rays, and samples: Mitsuba's map of coefficients of the colour
    scaled to a largest component of ½ and that factor, spectra interpolated and times D65,
    sampled by the mean of the texels' spectra (srgb_model_mean · factor)."""
    ours, theirs = load_both(mi_spectral, {"type": "envmap", "filename": exr, **extra})
    d = reference_points(7)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    mine, ref = escaped_both(mi_spectral, ours, theirs, d)
    assert ref.max() > 0 and relative(mine, ref) < 3e-4
    (pdf, w, dirs), (pdf_ref, w_ref, d_ref) = samples_both(mi_spectral, ours, theirs,
                                                            reference_points())
    # The texels' means differ by the sRGB fits' 5e-6; less the MIS offset, by up to 2e-4.
    assert np.allclose(pdf, pdf_ref, rtol=5e-4, atol=0)
    assert np.allclose(dirs, d_ref, rtol=0, atol=1e-4)
    assert relative(w, w_ref) < 5e-4
