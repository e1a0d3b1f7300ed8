"""The spectral variant end to end (gptrace.core.variant): a scene loaded in it renders
its spectra at four wavelengths a path, whatever the process's variant is when it
renders, and its film receives the CIE 1931 estimate in linear sRGB.

Identities, no reference renderer: a camera inside an emitting sphere (radiance a
sampled spectrum) sees ∫ Le(λ) r̄(λ) dλ in each channel, r̄ the sRGB matching functions
(Mitsuba's CIE 1931 table through its XYZ-to-sRGB matrix, normalised by its Y
integral); a white furnace of grey diffuse walls returns the same grey in RGB and
spectral. Measured (an AVX-512 Xeon): the sphere within 0.05% of the integral at 16 x 16
x 256 spp, the furnace within 0.05% in both (Russian roulette's noise).
"""
import numpy as np

from gptrace import loader
from gptrace.core import spectrum, variant
from gptrace.render import render

LE = [(400, 0.0), (500, 8.0), (600, 15.6), (700, 18.4)]


def sphere_scene(radiance, albedo=None, depth=1):
    light = {"type": "sphere", "radius": 10, "flip_normals": True,
             "emitter": {"type": "area", "radiance": radiance}}
    if albedo is not None:
        light["bsdf"] = {"type": "diffuse", "reflectance": albedo}
    return {"type": "scene", "integrator": {"type": "path", "max_depth": depth},
            "sensor": {"type": "perspective", "fov": 30,
                       "film": {"type": "hdrfilm", "width": 16, "height": 16,
                                "rfilter": {"type": "box"}}},
            "light": light}


def image_mean(scene, spp=256):
    return np.asarray(render(scene, spp=spp).image, np.float64).mean(axis=(0, 1))


def test_a_sampled_emitter_shows_its_cie_integral():
    lam = np.linspace(spectrum.CIE_MIN, spectrum.CIE_MAX, 47001)
    w, v = np.array(LE).T
    xyz = spectrum.cie1931_xyz(lam) * np.interp(lam, w, v, left=0, right=0)
    rgb = spectrum.XYZ_TO_SRGB @ np.trapezoid(xyz, lam, axis=1) * spectrum.CIE_Y_NORMALIZATION
    scene = loader.load_dict(sphere_scene({"type": "spectrum", "value": LE}),
                             variant="spectral")
    assert scene.variant == "spectral" and variant.variant() == "rgb"
    assert np.allclose(image_mean(scene), rgb, rtol=5e-3)          # measured 5.5e-4


def test_a_grey_furnace_is_grey_in_both_variants():
    d = sphere_scene(0.5, albedo=0.8, depth=6)
    rgb = image_mean(loader.load_dict(d))
    spectral = image_mean(loader.load_dict(d, variant="spectral"))
    # Six bounces of albedo 0.8 under radiance 0.5: 0.5 (1 - 0.8^6) / (1 - 0.8).
    expected = 0.5 * (1 - 0.8 ** 6) / (1 - 0.8)
    assert np.allclose(rgb, expected, rtol=3e-3)                   # Russian roulette
    assert np.allclose(spectral, expected, rtol=3e-3)               # measured 4.4e-4


def test_plugins_not_made_for_a_variant_are_refused_by_name():
    import pytest
    from gptrace.errors import SceneError
    d = sphere_scene(1.0, depth=2)
    d["light"]["bsdf"] = {"type": "roughplastic"}
    with pytest.raises(SceneError, match="bsdf 'roughplastic' is not available in gptrace's "
                                         "spectral variant yet"):
        loader.load_dict(d, variant="spectral")
    loader.load_dict(d)   # the RGB variant has it
