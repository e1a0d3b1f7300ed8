"""Emitters in the spectral variant against Mitsuba 3.9.1's ``llvm_ad_spectral``: the
samples and radiance of one emitter, at random reference points and wavelengths (the
helpers of tests/lights/test_spectral_emitters.py)."""
import drjit as dr
import numpy as np

from gptrace.backend import Array4f, Float
from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.loader import load_dict

from ..adapters import array3, interaction_at, mi_dict, mi_interaction, numpy3, uniform

N = 2000
#: Four colours in a 4x4 image (the sRGB model fits a few chains for them).
PALETTE = np.array([[230, 40, 30], [20, 180, 60], [40, 60, 220], [250, 250, 250]], np.uint8)
INDEX = np.array([[0, 1, 2, 3], [3, 0, 1, 2], [2, 3, 0, 1], [1, 2, 3, 0]])


def palette_image() -> np.ndarray:
    """The 4x4 image of the four colours (uint8 sRGB)."""
    return PALETTE[INDEX]


def write_palette_png(path) -> str:
    from PIL import Image
    Image.fromarray(palette_image()).save(path)
    return str(path)
WL = np.random.default_rng(5).uniform(360, 830, (N, 4)).astype(np.float32)


def wavelengths() -> Array4f:
    return Array4f(*(Float(np.ascontiguousarray(WL[:, i])) for i in range(4)))


def mi_wavelengths(mi):
    return mi.Spectrum(*(mi.Float(np.ascontiguousarray(WL[:, i])) for i in range(4)))


def spectra(v) -> np.ndarray:
    """(N, 4) of a spectrum, gptrace's (Array4f) or Mitsuba's."""
    return np.broadcast_to(np.asarray(v, np.float64).reshape(4, -1).T, (N, 4))


def load_both(mi, emitter: dict, extra: dict | None = None):
    """(gptrace scene in spectral, Mitsuba scene) of ``emitter`` and a small sphere."""
    scene = {"type": "scene", "light": emitter,
             "ball": {"type": "sphere", "radius": 0.2}, **(extra or {})}
    return load_dict(scene, variant="spectral"), mi.load_dict(mi_dict(mi, scene))


def reference_points(seed: int = 2) -> np.ndarray:
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(N, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True) * rng.uniform(0.3, 3, (N, 1))


def samples_both(mi, ours, theirs, ref_p, seed: int = 3):
    """((pdf, weight (N, 4)) of gptrace, the same of Mitsuba) of a direction sampled from
    each reference point with the same u and wavelengths."""
    _, u = uniform(N, seed)
    with variant.using("spectral"):
        ref = interaction_at(ref_p)
        ref.wavelengths = wavelengths()
        ds, weight = ours.emitters.sample_direction(ref, u)
        dr.eval(ds, weight)
        mine = (np.asarray(ds.pdf, np.float64), spectra(weight), numpy3(ds.d))
    it = mi_interaction(mi, ref_p)
    it.wavelengths = mi_wavelengths(mi)
    ds_ref, w_ref = theirs.emitters()[0].sample_direction(
        it, mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
    d_ref = np.asarray(ds_ref.d, np.float64).reshape(3, -1).T
    return mine, (np.asarray(ds_ref.pdf, np.float64), spectra(w_ref), d_ref)


def escaped_both(mi, ours, theirs, d):
    """gptrace's and Mitsuba's radiance (N, 4) of an environment seen along the world
    directions ``d`` (N, 3) by rays that escaped."""
    with variant.using("spectral"):
        si = dr.zeros(SurfaceInteraction, N)
        si.wi = -array3(d)
        si.wavelengths = wavelengths()
        mine = spectra(ours.emitters.eval(si))
    si_mi = dr.zeros(mi.SurfaceInteraction3f, N)
    si_mi.wi = -mi.Vector3f(*np.float32(d).T)
    si_mi.wavelengths = mi_wavelengths(mi)
    return mine, spectra(theirs.emitters()[0].eval(si_mi))


def relative(a, b, floor: float = 1e-3) -> float:
    """The largest |a / b − 1| where |b| exceeds ``floor`` of its largest, and the largest
    |a| elsewhere relative to that largest (one number: the worse)."""
    scale = np.abs(b).max()
    big = np.abs(b) > floor * scale
    return max(np.abs(a[big] / b[big] - 1).max(initial=0),
               np.abs(a[~big] - b[~big]).max(initial=0) / scale)
