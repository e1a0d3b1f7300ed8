"""Mitsuba 3.9.1, llvm_ad_spectral: an ``unbounded`` srgb colour is clamped to [0, 1].

An ``rgb`` conductor ``eta`` of (0.2, 1.1, 2.5) is upsampled as (0.2, 1, 1): the srgb
spectrum and the conductor's reflectance are bit-identical to those of (0.2, 1, 1), while
the RGB variant keeps 1.1 and 2.5. Expected: a spectrum whose sRGB colour is the colour
given (an emitter's colour is upsampled so: the coefficients of rgb / (2 max) times
2 max).

    python scenes/findings/srgb-unbounded-clamped.py
"""
try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_spectral")
print(f"Mitsuba {mi.__version__}, llvm_ad_spectral (and llvm_ad_rgb for the last line)")
LAM = [400.0, 500.0, 600.0, 700.0]
GIVEN, CLAMPED = [0.2, 1.1, 2.5], [0.2, 1.0, 1.0]


def srgb_at(color):
    t = mi.load_dict({"type": "srgb", "color": color, "unbounded": True})
    si = mi.SurfaceInteraction3f()
    si.wavelengths = mi.Spectrum(LAM)
    return np.array(t.eval(si)).ravel(), t.mean()


def conductor_at(eta, variant):
    mi.set_variant(variant)
    bsdf = mi.load_dict({"type": "conductor", "eta": {"type": "rgb", "value": eta},
                         "k": {"type": "rgb", "value": [0.0, 0.0, 0.0]}})
    si = mi.SurfaceInteraction3f()
    si.wi = mi.Vector3f(0, 0, 1)
    si.n = mi.Normal3f(0, 0, 1)
    si.sh_frame = mi.Frame3f(si.n)
    if variant == "llvm_ad_spectral":
        si.wavelengths = mi.Spectrum(LAM)
    _, weight = bsdf.sample(mi.BSDFContext(), si, 0.5, mi.Point2f(0.5, 0.5))
    return np.array(weight).ravel()


for color in (GIVEN, CLAMPED):
    value, mean = srgb_at(color)
    print(f"srgb {color}, unbounded, at {LAM} nm: {np.round(value, 6)}, mean {float(np.ravel(mean)[0]):.6f}")
spectral = [conductor_at(e, "llvm_ad_spectral") for e in (GIVEN, CLAMPED)]
print(f"conductor eta {GIVEN} (spectral), normal reflectance at {LAM} nm: {np.round(spectral[0], 6)}")
print(f"conductor eta {CLAMPED} (spectral):                              {np.round(spectral[1], 6)}")
print(f"bit-identical: {np.array_equal(spectral[0], spectral[1])}")
rgb = conductor_at(GIVEN, "llvm_ad_rgb")
fresnel = ((np.array(GIVEN) - 1) / (np.array(GIVEN) + 1)) ** 2
print(f"conductor eta {GIVEN} (RGB variant): {np.round(rgb, 6)}; Fresnel ((eta-1)/(eta+1))^2 = {np.round(fresnel, 6)}")
