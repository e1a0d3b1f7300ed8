"""``ptracer`` in the spectral variant: light paths' wavelengths drawn from the emitters'
own emission, against Mitsuba 3.9.1's ``llvm_ad_spectral`` on the same uniform numbers
(each emitter's ``sample_ray`` through the scene's emitter table: wavelengths, weights,
origins and directions; ``sample_wavelengths`` of the emitters a camera sees), and the
sampled wavelengths' densities by χ² where they differ from the camera's (uniform,
D65, sampled spectra, Wien's approximation for a blackbody), with the mean weight of a
blackbody its radiance's integral. The images: the quick suite's ``ptracer*`` entries in
``--variant spectral`` and ``--variant mono`` (docs: tests/test_validation.py).

Measured (``python -m pytest -q tests/integrators/test_ptracer_spectral.py``, 34 tests,
10 s): the wavelengths of uniform, D65 and sampled spectra bit-identical to Mitsuba's,
a blackbody's within 0.003 nm (its Newton iteration stops within 1e-5 of the
integral); weights within 1e-5 (sampled spectra and blackbodies 4e-7), the envmap's and
a textured spot's within 2e-5, a projector's bitmap within 8e-5 (its texels' means
carry the sRGB fits' 1e-5).
"""
import warnings

import drjit as dr
import numpy as np
import pytest

from gptrace.backend import PCG32, Array2f, Float
from gptrace.core import variant
from gptrace.core.spectrum import CIE_MAX, CIE_MIN, cie_d65
from gptrace.lights.emitter import lookup_at, sample_emission
from gptrace.loader import load_dict, load_file
from gptrace.render import render
from gptrace.textures.blackbody import C0, C1
from gptrace.validation.stats import chi2_test
from gptrace.validation.suite import SCENES

from tests.spectral_mitsuba import mi_spectral  # noqa: F401  (fixture)

from ..adapters import ALPHA, array3, mi_dict, numpy3
from ..lights.spectral_emitters import write_palette_png

N = 2000
SKY = str(SCENES / "images" / "sky.exr")
RGB = {"type": "rgb", "value": [3.0, 1.5, 0.5]}
SPECTRUM = {"type": "spectrum", "value": [[400, 1.0], [500, 3.0], [600, 2.0], [700, 0.5]]}
#: Evenly spaced (Mitsuba's regular spectrum), with an empty stretch inside it.
REGULAR = {"type": "spectrum", "value": [[400, 1.0], [450, 3.0], [500, 2.0], [550, 0.5],
                                         [600, 0.0], [650, 0.0], [700, 2.0]]}
BLACKBODY = {"type": "blackbody", "temperature": 3000.0}
BALL = {"type": "sphere", "radius": 0.2}


def point(intensity, position=(0.0, 1.0, 0.0)):
    light = {"type": "point", "position": list(position)}
    return light if intensity is None else {**light, "intensity": intensity}


def lamp(radiance, **shape):
    return {"type": "sphere", "radius": 0.5, **shape,
            "emitter": {"type": "area", "radiance": radiance}}


CASES = {   # name: the scene's plugins (one emitter, or a group of several)
    "point-rgb": {"light": point(RGB), "ball": BALL},
    "point-float": {"light": point(2.0), "ball": BALL},
    "point-default": {"light": point(None), "ball": BALL},
    "point-uniform": {"light": point({"type": "spectrum", "value": 2.0}), "ball": BALL},
    "point-irregular": {"light": point(SPECTRUM), "ball": BALL},
    "point-regular": {"light": point(REGULAR), "ball": BALL},
    "point-d65": {"light": point({"type": "d65", "scale": 2.0}), "ball": BALL},
    "point-blackbody": {"light": point(BLACKBODY), "ball": BALL},
    "spot": {"light": {"type": "spot", "intensity": RGB, "cutoff_angle": 40.0},
             "ball": BALL},
    "directional": {"light": {"type": "directional", "direction": [0.3, -1.0, 0.2],
                              "irradiance": RGB}, "ball": BALL},
    "constant": {"light": {"type": "constant", "radiance": RGB}, "ball": BALL},
    "constant-spectrum": {"light": {"type": "constant", "radiance": SPECTRUM},
                          "ball": BALL},
    "projector": {"light": {"type": "projector", "irradiance": RGB, "fov": 40.0,
                            "scale": 2.0}, "ball": BALL},
    "envmap": {"light": {"type": "envmap", "filename": SKY, "scale": 0.8}, "ball": BALL},
    "area-rgb": {"lamp": lamp(RGB)},
    "area-spectrum": {"lamp": lamp(SPECTRUM)},
    "area-blackbody": {"lamp": lamp({"type": "blackbody", "temperature": 4500.0})},
    "directionalarea": {"lamp": {"type": "disk", "emitter": {"type": "directionalarea",
                                                             "radiance": RGB}}},
    # Groups: each lane's own constant or sampled spectrum (a GatheredTexture).
    "points": {"a": point(SPECTRUM), "b": point(REGULAR, (0, 1, 1)),
               "c": point(RGB, (0, 1, 2)), "ball": BALL},
    "areas": {"a": lamp(SPECTRUM), "b": lamp(RGB, center=[2.0, 0.0, 0.0])},
}
#: Where Mitsuba's float32 steps differ: the blackbody's Newton iteration (nm), the
#: textures' bilinear lookups (relative weight).
WAVELENGTH_ATOL = {"point-blackbody": 0.01, "area-blackbody": 0.01}
WEIGHT_RTOL = {"envmap": 5e-5, "spot-texture": 5e-5, "projector-bitmap": 2e-4}


def uniforms(seed: int = 1):
    rng = np.random.default_rng(seed)
    return (rng.uniform(size=N).astype(np.float32),
            rng.uniform(size=(2, N)).astype(np.float32),
            rng.uniform(size=(2, N)).astype(np.float32))


def spectra(v) -> np.ndarray:
    return np.broadcast_to(np.asarray(v, np.float64).reshape(4, -1).T, (N, 4))


def rays_both(mi, plugins: dict):
    """gptrace's and Mitsuba's (wavelengths, weight, origin, direction) of the scene's
    emitter table's ``sample_ray`` (Mitsuba's ``sample_emitter_ray``; a single
    emitter's own ``sample_ray``, which its table calls) on the same numbers."""
    scene = {"type": "scene", **plugins}
    u1, u2, u3 = uniforms()
    with variant.using("spectral"):
        ours = load_dict(scene, variant="spectral")
        ray, w = ours.emitters.sample_ray(Float(u1), Array2f(*u2), Array2f(*u3))
        dr.eval(ray, w)
        mine = (spectra(ray.wavelengths), spectra(w), numpy3(ray.o), numpy3(ray.d))
    theirs = mi.load_dict(mi_dict(mi, scene))
    args = (mi.Float(u1), mi.Point2f(*u2), mi.Point2f(*u3))
    if len(theirs.emitters()) == 1:
        # Directly: a blackbody's sampler cannot run in a symbolic call (it reduces).
        mray, mw = theirs.emitters()[0].sample_ray(0.0, *args)
    else:
        mray, mw, _ = theirs.sample_emitter_ray(mi.Float(0.0), *args, mi.Bool(True))
    return mine, (spectra(mray.wavelengths), spectra(mw), numpy3(mray.o), numpy3(mray.d))


def assert_rays_agree(name, mine, ref):
    (lam, w, o, d), (lam_ref, w_ref, o_ref, d_ref) = mine, ref
    assert np.all(np.isfinite(w)) and np.any(w_ref > 0)
    assert np.abs(lam - lam_ref).max() <= WAVELENGTH_ATOL.get(name, 1e-4)
    assert np.allclose(w, w_ref, rtol=WEIGHT_RTOL.get(name, 2e-5),
                       atol=1e-6 * np.abs(w_ref).max())
    assert np.allclose(o, o_ref, atol=2e-5) and np.allclose(d, d_ref, atol=5e-5)


@pytest.mark.parametrize("name", CASES)
def test01_sample_ray_matches_mitsuba(mi_spectral, name):
    """Wavelengths from the emission's ``sample_spectrum`` at the pick's reused number
    (``math::sample_shifted``): uniform for an rgb or a float (``d65`` with a colour)
    and a constant spectrum, the D65 table's distribution for a plain ``d65`` and the
    envmap, the spectrum's own for sampled ones, Wien's for a blackbody; the weight the
    RGB variant's with Le / p(λ) for Le."""
    assert_rays_agree(name, *rays_both(mi_spectral, CASES[name]))


@pytest.fixture(scope="module")
def palette(tmp_path_factory):
    return write_palette_png(tmp_path_factory.mktemp("ptracer-spectral") / "rgb.png")


@pytest.mark.parametrize("name", ["spot-texture", "projector-bitmap"])
def test02_textured_sample_ray_matches_mitsuba(mi_spectral, palette, name):
    """A spot's projected bitmap at the wavelengths its intensity drew; a projector's
    bitmap drawn uniformly in λ (Mitsuba's bitmap ``sample_spectrum``), its image point
    by the texels' spectral means (``srgb_model_mean``, Mitsuba's distribution). Those
    means differ from Mitsuba's by its sRGB fits' 1e-5, which moves the points a
    bilinear tent draws near its ends by up to 1e-5 (weights there by 3e-3): the
    projector's bitmap is ``nearest`` here, its points uniform within their texel."""
    bitmap = {"type": "bitmap", "filename": palette}
    light = ({"type": "spot", "intensity": RGB, "cutoff_angle": 40.0, "texture": bitmap}
             if name == "spot-texture" else
             {"type": "projector", "irradiance": {**bitmap, "filter_type": "nearest"},
              "fov": 40.0})
    assert_rays_agree(name, *rays_both(mi_spectral, {"light": light, "ball": BALL}))


@pytest.mark.parametrize("name", ["constant", "constant-spectrum", "envmap", "area-rgb"])
def test03_sample_wavelengths_matches_mitsuba(mi_spectral, name):
    """What the camera sees of an emitter (the visible emitters' splats): wavelengths
    and Le / p(λ) at a point, an environment's towards ``-si.wi`` (Mitsuba's envmap
    reads the point's uv, given here as gptrace maps the direction)."""
    scene = {"type": "scene", "ball": BALL, **CASES[name]}
    rng = np.random.default_rng(2)
    u = rng.uniform(size=N).astype(np.float32)
    d = rng.normal(size=(N, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    with variant.using("spectral"):
        e = load_dict(scene, variant="spectral").emitters.emitters[0]
        si = lookup_at(None, N, array3(0.5 * d))
        si.wi = -array3(d)
        lam, w = e.sample_wavelengths(si, Float(u))
        uv = e._uv(e._apply(e.to_local, array3(d))) if name == "envmap" else None
        lam, w = spectra(lam), spectra(w)
    mi = mi_spectral
    msi = dr.zeros(mi.SurfaceInteraction3f, N)
    msi.p = mi.Point3f(*np.float32(0.5 * d).T)
    msi.wi = -mi.Vector3f(*np.float32(d).T)
    if uv is not None:
        msi.uv = mi.Point2f(np.asarray(uv.x), np.asarray(uv.y))
    lam_ref, w_ref = mi.load_dict(mi_dict(mi, scene)).emitters()[0].sample_wavelengths(
        msi, mi.Float(u))
    assert np.array_equal(lam, spectra(lam_ref))
    assert np.allclose(w, spectra(w_ref), rtol=2e-5, atol=0)


def wien(lam, t):
    x = lam * 1e-9
    return np.exp(-C1 / (x * t)) / x ** 5


DENSITIES = {   # name: (emission, its wavelength density up to a factor, on nm)
    "uniform": (RGB, lambda lam: np.ones_like(lam)),
    "d65": ({"type": "d65"}, cie_d65),
    "irregular": (SPECTRUM, lambda lam: np.interp(lam, *np.asarray(SPECTRUM["value"]).T,
                                                  left=0, right=0)),
    "regular": (REGULAR, lambda lam: np.interp(lam, *np.asarray(REGULAR["value"]).T,
                                               left=0, right=0)),
    "blackbody": (BLACKBODY, lambda lam: wien(lam, 3000.0)),
}


def sampled_wavelengths(emission, n: int, seed: int = 3):
    """(wavelengths (n, 4), weights (n, 4)) a point light of ``emission`` draws."""
    with variant.using("spectral"):
        scene = load_dict({"type": "scene", "light": point(emission), "ball": BALL},
                          variant="spectral")
        e = scene.emitters.emitters[0]
        u = PCG32(n, seed).next_float32()
        lam, w = sample_emission(e.intensity, lookup_at(None, n), u)
        return (np.asarray(lam, np.float64).reshape(4, -1).T,
                np.broadcast_to(np.asarray(w, np.float64).reshape(4, -1).T, (n, 4)))


@pytest.mark.parametrize("name", DENSITIES)
def test04_wavelength_density_chi2(name):
    """The first of each path's four wavelengths (the others are its shifts) against
    the density it is drawn from, on 94 bins of 5 nm."""
    emission, density = DENSITIES[name]
    n = 200_000
    lam, _ = sampled_wavelengths(emission, n)
    edges = np.linspace(CIE_MIN, CIE_MAX, 95)
    fine = np.linspace(CIE_MIN, CIE_MAX, 94 * 64 + 1)
    mass = np.array([np.trapezoid(density(fine[k * 64:(k + 1) * 64 + 1]),
                                  fine[k * 64:(k + 1) * 64 + 1]) for k in range(94)])
    observed, _ = np.histogram(lam[:, 0], edges)
    _, _, p = chi2_test(observed, mass / mass.sum() * n)
    assert p > ALPHA, p


def test05_blackbody_weights_integrate_its_radiance():
    """The mean of Le / p(λ) over the sampled wavelengths is ∫ B(λ) dλ on 360..830 nm
    (Planck's law in float64), to 0.1%: the weight undoes the sampling density."""
    _, w = sampled_wavelengths(BLACKBODY, 100_000)
    lam = np.linspace(CIE_MIN, CIE_MAX, 20001)
    x = lam * 1e-9
    planck = 1e-9 * C0 / (x ** 5 * (np.exp(C1 / (x * 3000.0)) - 1))
    assert w.mean() == pytest.approx(np.trapezoid(planck, lam), rel=1e-3)


@pytest.mark.parametrize("v", ["spectral", "mono"])
def test06_renders_in_variant(v):
    """A small light-traced image of delta lights (a textured spot, a directional light
    and a projector) in each variant: finite and lit."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # mono films record luminance
        scene = load_file(SCENES / "ptracer-lights.xml", res=16, variant=v)
    result = render(scene, spp=4, seed=1)
    assert np.all(np.isfinite(result.image)) and result.image.mean() > 0
