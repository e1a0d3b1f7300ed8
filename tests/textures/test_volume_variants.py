"""``volume`` in the spectral and mono variants against Mitsuba 3.9.1's
``llvm_ad_spectral`` and ``llvm_ad_mono`` textures: ``eval`` and ``eval_1`` at random
points and wavelengths (grids of one channel, placed or not; in mono of three, which
the spectral variant's gridvolume does not take yet; constant volumes of an rgb, a
float, a sampled spectrum and the default), and a constant volume's texture among
others in one kernel.

Measured (an AVX-512 Xeon): within 2e-6 of Mitsuba but the rgb constant's spectrum
(the sRGB model's fits, gptrace's table against Mitsuba's: 1.2e-5 relative) and the
three-channel grid's luminance (1e-6).
"""
import numpy as np
import pytest

from gptrace.backend import Array3f, Array4f, UInt32, dr
from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.loader import load_plugin
from gptrace.materials.bsdf import BSDFTable

from tests.variant_mitsuba import mi_variant  # noqa: F401  (fixture)
from ..adapters import array3
from ..materials.pairs import directions, lanes
from ..materials.spectral_pairs import wavelengths
from .volume_grids import TO_WORLD, _grids

N = 4096
SAMPLED = {"type": "spectrum", "value": [[400, 0.3], [550, 0.9], [700, 0.8]]}


def volumes(mi, folder, name):
    """(gptrace dict, Mitsuba dict) of each volume the variant has."""
    one, three = _grids(folder)
    t = TO_WORLD
    m = mi.ScalarTransform4f().translate(t["translate"]).rotate(t["axis"], t["angle"]) \
        .scale(t["scale"])
    vols = [{"type": "gridvolume", "filename": one},
            {"type": "gridvolume", "filename": one, "wrap_mode": "mirror", "to_world": m},
            {"type": "gridvolume", "filename": one, "filter_type": "nearest"},
            {"type": "constvolume", "value": {"type": "rgb", "value": [0.1, 0.2, 0.3]}},
            {"type": "constvolume", "value": 0.4}, {"type": "constvolume"},
            {"type": "constvolume", "value": SAMPLED}]
    if name == "mono":
        vols += [{"type": "gridvolume", "filename": three},
                 {"type": "gridvolume", "filename": three, "filter_type": "nearest",
                  "wrap_mode": "repeat"}]
    return [({"type": "volume", "volume": {k: (np.array(x.matrix) if k == "to_world" else x)
                                           for k, x in v.items()}},
             {"type": "volume", "volume": v}) for v in vols]


def points(mi, name, n=N):
    """Interactions (gptrace's, Mitsuba's) at n random points of [-0.2, 1.2]³, and in
    spectral random wavelengths."""
    p = np.random.default_rng(2).uniform(-0.2, 1.2, (3, n))
    si = dr.zeros(SurfaceInteraction, n)
    si.p = Array3f(*p)
    si_mi = dr.zeros(mi.SurfaceInteraction3f, n)
    si_mi.p = mi.Point3f(*p)
    if name == "spectral":
        wl = np.ascontiguousarray(wavelengths(n, 3).T)
        si.wavelengths, si_mi.wavelengths = Array4f(*wl), mi.Spectrum(*wl)
    return si, si_mi


def test01_eval_and_eval_1_match_mitsuba(mi_variant, tmp_path):
    mi, name = mi_variant
    width = {"spectral": 4, "mono": 1}[name]
    with variant.using(name):
        si, si_mi = points(mi, name)
        for ours_d, theirs_d in volumes(mi, tmp_path, name):
            ours, theirs = load_plugin(ours_d, "texture"), mi.load_dict(theirs_d)
            value = np.broadcast_to(np.array(ours.eval(si)), (width, N))
            ref = np.broadcast_to(np.array(theirs.eval(si_mi)), (width, N))
            np.testing.assert_allclose(value, ref, rtol=2e-5, atol=2e-6, err_msg=str(theirs_d))
            value_1 = np.broadcast_to(np.array(ours.eval_1(si)).ravel(), (N,))
            ref_1 = np.broadcast_to(np.array(theirs.eval_1(si_mi)).ravel(), (N,))
            np.testing.assert_allclose(value_1, ref_1, rtol=1e-6, atol=2e-6,
                                       err_msg=str(theirs_d))


def test02_constant_volumes_per_lane(mi_variant, tmp_path):
    """Diffuse BSDFs of a constant volume's texture, a grid's and a plain rgb in one
    kernel: each lane gets what its own BSDF gives alone."""
    mi, name = mi_variant
    one, _ = _grids(tmp_path)
    colour = {"type": "constvolume", "value": {"type": "rgb", "value": [0.7, 0.3, 0.2]}}
    textures = [{"type": "volume", "volume": colour},
                {"type": "volume", "volume": {"type": "gridvolume", "filename": one}},
                {"type": "rgb", "value": [0.2, 0.5, 0.8]}]
    with variant.using(name):
        bsdfs = [load_plugin({"type": "diffuse", "reflectance": t}) for t in textures]
        table = BSDFTable(bsdfs, bsdfs)
        assert len(table.table.groups) == 1
        si, _ = points(mi, name, 999)
        si.wi = array3(np.abs(directions(999, 1)) + [0, 0, 1e-3])
        si.sh_frame.n = Array3f(0, 0, 1)
        si.shape = dr.arange(UInt32, 999) % 3
        si.valid = dr.full(dr.mask_t(si.p.x), True, 999)
        wo = array3(np.abs(directions(999, 2)))
        value, _ = table.eval_pdf(si, wo)
        lane = np.arange(999) % 3
        for k, b in enumerate(bsdfs):
            alone, _ = b.eval_pdf(si, wo)
            here = lane == k
            assert np.allclose(lanes(value, 999)[here], lanes(alone, 999)[here], rtol=1e-6,
                               atol=1e-7), k
            assert np.any(lanes(alone, 999)[here] > 0)
