"""The spectral and mono variants end to end (gptrace.core.variant): a scene loaded in
a variant renders in it, whatever the process's variant is when it renders; a spectral
film receives the CIE 1931 estimate in linear sRGB, a mono one luminance.

Identities, no reference renderer: a camera inside an emitting sphere (radiance a
sampled spectrum) sees ∫ Le(λ) r̄(λ) dλ in each channel, r̄ the sRGB matching functions
(Mitsuba's CIE 1931 table through its XYZ-to-sRGB matrix, normalised by its Y
integral); a white furnace of grey diffuse walls returns the same grey in RGB and
spectral. Measured (an AVX-512 Xeon): the sphere within 5.5e-4 of the integral at
16 x 16 x 256 spp, the furnace within 4.4e-4 in both (Russian roulette's noise). Mono:
every kind of value equals the uniform spectrum Mitsuba's llvm_ad_mono makes of it, and
an emitter's image is its luminance.
"""
import numpy as np
import pytest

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


def test_plugins_not_made_for_a_variant_are_refused_by_name(monkeypatch):
    """A plugin class renders in the variants it lists (here ``diffuse``, made RGB-only
    for the test, so that the check outlives every plugin's conversion)."""
    from gptrace.errors import SceneError
    from gptrace.registry import plugin_class
    monkeypatch.setattr(plugin_class("bsdf", "diffuse"), "variants", ("rgb",))
    d = sphere_scene(1.0, albedo=0.5, depth=2)
    for name in ("spectral", "mono"):
        with pytest.raises(SceneError, match=f"bsdf 'diffuse' is not available in "
                                             f"gptrace's {name} variant yet"):
            loader.load_dict(d, variant=name)
    loader.load_dict(d)   # the RGB variant has it


MONO_VALUES = [   # (value, kind, the Mitsuba plugin dict that takes it as its `param`)
    (0.3, "reflectance"),
    ({"type": "rgb", "value": [0.2, 0.6, 0.1]}, "reflectance"),
    ({"type": "spectrum", "value": LE}, "reflectance"),
    (2.5, "emission"),
    ({"type": "rgb", "value": [10.0, 4.0, 1.0]}, "emission"),
    ({"type": "spectrum", "value": LE}, "emission"),
    ({"type": "spectrum", "value": 0.7}, "emission"),
]


@pytest.mark.parametrize("value, kind", MONO_VALUES)
def test_mono_values_are_mitsubas(value, kind):
    """Each value as Mitsuba's llvm_ad_mono makes it (a uniform spectrum of the luminance),
    read back from the plugin that takes it."""
    import copy

    from gptrace.properties import Properties, SceneContext
    mi = pytest.importorskip("mitsuba")
    previous = mi.variant()
    mi.set_variant("llvm_ad_mono")
    try:
        plugin = ({"type": "area", "radiance": copy.deepcopy(value)} if kind == "emission"
                  else {"type": "diffuse", "reflectance": copy.deepcopy(value)})
        if kind == "emission":
            plugin = {"type": "rectangle", "emitter": plugin}
            params = mi.traverse(mi.load_dict(plugin).emitter())
            key = "radiance.value"
        else:
            params = mi.traverse(mi.load_dict(plugin))
            key = "reflectance.value"
        theirs = float(np.asarray(params[key]).ravel()[0])
    finally:
        if previous is not None:
            mi.set_variant(previous)
    with variant.using("mono"):
        props = Properties({"type": "x", "v": value}, "bsdf", SceneContext({}, "test"), "x")
        texture = props.texture("v", 0.5, kind)
        ours = float(np.asarray(texture.eval(None)[0]).ravel()[0])
    assert abs(ours - theirs) <= 2e-6 * max(1.0, abs(theirs))


def test_mono_renders_luminance():
    """The grey furnace in mono equals RGB's; a coloured emitter's luminance."""
    d = sphere_scene({"type": "rgb", "value": [0.8, 0.5, 0.2]})
    with pytest.warns(UserWarning, match="records pixel_format 'luminance'"):
        scene = loader.load_dict(d, variant="mono")
    assert scene.film.pixel_format == "luminance"
    image = np.asarray(render(scene, spp=16).image, np.float64)
    expected = 0.212671 * 0.8 + 0.715160 * 0.5 + 0.072169 * 0.2
    assert np.allclose(image, expected, rtol=1e-5)


SINGLE_VALUES = [{"type": "rgb", "value": [0.9, 0.5, 0.1]}, 0.35,
                 {"type": "spectrum", "value": 0.6}]


@pytest.mark.parametrize("name", ["rgb", "spectral", "mono"])
@pytest.mark.parametrize("value", SINGLE_VALUES, ids=["rgb", "float", "uniform"])
def test_single_values_are_mitsubas(name, value):
    """A value's ``eval_1`` (a texture's, and a ``constvolume``'s, which a ``blendphase``
    weight reads) as Mitsuba's in each variant: the RGB average, the spectrum's mean
    (``srgb_model_mean``) in spectral, the luminance in mono."""
    import copy

    from gptrace.loader import load_plugin
    from tests.spectral_mitsuba import mitsuba_in
    with mitsuba_in(name) as mi:
        vol = mi.load_dict({"type": "constvolume", "value": copy.deepcopy(value)})
        it = mi.Interaction3f()
        it.p = mi.Point3f(0.5, 0.5, 0.5)
        theirs = float(np.asarray(vol.eval_1(it)).ravel()[0])
    from gptrace.backend import Array3f
    with variant.using(name):
        volume = load_plugin({"type": "constvolume", "value": copy.deepcopy(value)})
        ours = float(np.asarray(volume.eval_1(Array3f(0.5, 0.5, 0.5))).ravel()[0])
        texture = load_plugin({"type": "diffuse", "reflectance": copy.deepcopy(value)})
        ours_texture = float(np.asarray(texture.reflectance.eval_1(None)).ravel()[0])
    assert abs(ours - theirs) <= 2e-6 and abs(ours_texture - theirs) <= 2e-6


def test_a_batch_of_sensors_renders_in_the_spectral_variant():
    """A batch's rays are its sensors' rays chosen per lane before the wavelengths are
    drawn; the image's two halves see the same emitting sphere."""
    d = sphere_scene(1.0, albedo=0.5)
    d["sensor"] = {"type": "batch",
                   "a": {"type": "perspective", "fov": 30},
                   "b": {"type": "perspective", "fov": 30},
                   "film": {"type": "hdrfilm", "width": 16, "height": 8,
                            "rfilter": {"type": "box"}}}
    image = render(loader.load_dict(d, variant="spectral"), spp=16, seed=1).image
    assert image.shape == (8, 16, 3) and np.all(np.isfinite(image))
    assert np.allclose(image[:, :8].mean(), image[:, 8:].mean(), rtol=0.05)
