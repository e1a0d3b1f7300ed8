"""``sunsky`` and ``timed_sunsky`` in the spectral variant against Mitsuba 3.9.1's
``llvm_ad_spectral`` plugins, pointwise at random directions, wavelengths and times:
radiance, sampled directions, their densities and weights, ``pdf_direction``, a light
path's wavelengths and weights; the spectral tables are Mitsuba's datasets; the mono
variant is refused, as Mitsuba refuses it."""
import importlib.util
from pathlib import Path

import drjit as dr
import numpy as np
import pytest

from gptrace.backend import Array4f, Bool, Float
from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.core.transform import rotate
from gptrace.errors import VariantError
from gptrace.lights import sunsky_model as model
from gptrace.loader import load_dict
from gptrace.readers.tensor_file import read_tensor_file

from ..adapters import array3, interaction_at, mi_dict, mi_interaction, numpy3, uniform, unit
from ..spectral_mitsuba import mi_spectral  # noqa: F401  (fixture)

N = 3000
ROTATION = (rotate([0, 1, 0], 30) @ rotate([1, 0, 0], -20)).matrix
RGB = {"type": "rgb", "value": [0.2, 0.5, 0.8]}
#: A sampled albedo, 0 outside 350..700 nm (at the tables' 320 and 720 nm).
SAMPLED = {"type": "spectrum", "value": [(350.0, 0.1), (500.0, 0.6), (700.0, 0.3)]}
SUNSKY = [
    {"sun_direction": [0.3, 0.5, 0.6], "turbidity": 3.7, "albedo": RGB},
    {"sun_direction": [0.3, 0.5, 0.1], "turbidity": 7.2, "complex_sun": True},
    {"sun_direction": [-0.2, 0.1, 0.9], "turbidity": 1.0, "albedo": 0.0, "sun_aperture": 3.0,
     "complex_sun": True, "to_world": ROTATION, "sky_scale": 0.5},
    {"year": 2023, "month": 3, "day": 21, "hour": 17.25, "latitude": 48.85,
     "longitude": 2.35, "timezone": 1, "turbidity": 5.5, "sun_scale": 2.0,
     "albedo": SAMPLED},
]
TIMED = [
    {"turbidity": 6.5, "complex_sun": True, "sun_aperture": 3.0, "to_world": ROTATION},
    {"start_year": 2023, "start_month": 6, "start_day": 10, "end_year": 2023,
     "end_month": 7, "latitude": 48.85, "longitude": 2.35, "timezone": 1,
     "shutter_open": 0.5, "shutter_close": 2.5, "albedo": RGB, "sky_scale": 0.5},
]
CASES = ([("sunsky", kw) for kw in SUNSKY] + [("timed_sunsky", kw) for kw in TIMED])
IDS = [f"{name}{i}" for i, (name, _) in enumerate(CASES)]


def spectra(v, n: int = N) -> np.ndarray:
    """(n, 4) of a spectrum, gptrace's (Array4f) or Mitsuba's."""
    return np.broadcast_to(np.asarray(v, np.float64).reshape(4, -1).T, (n, 4))


def relative(a: np.ndarray, b: np.ndarray, keep=None) -> float:
    """The largest |a − b| / max(|b|, 10⁻⁶ of b's largest) over the rows ``keep``."""
    floor = 1e-6 * max(np.abs(b).max(), 1e-30)
    err = np.abs(a - b) / np.maximum(np.abs(b), floor)
    return float((err if keep is None else err[keep]).max())


class Case:
    """One emitter in gptrace's spectral variant and Mitsuba's, with random directions
    (half of them about the sun), wavelengths (330..830 nm: those past 720 nm are black
    in both) and times within the shutter."""

    def __init__(self, mi, index: int):
        name, kw = CASES[index]
        scene = {"type": "scene", "light": {"type": name, **kw},
                 "ball": {"type": "sphere", "radius": 0.2}}
        self.mi, self.timed = mi, name == "timed_sunsky"
        self.ours = load_dict(scene, variant="spectral")
        self.theirs = mi.load_dict(mi_dict(mi, scene))
        self.em = self.ours.emitters.emitters[0]
        rng = np.random.default_rng(index)
        self.t = rng.uniform(kw.get("shutter_open", 0.0), kw.get("shutter_close", 1.0),
                             N).astype(np.float32)
        self.wl = rng.uniform(330, 830, (N, 4)).astype(np.float32)
        d = unit(rng.normal(size=(N, 3)))
        if not self.timed:   # about the sun, to 1.5 of its aperture
            sun = self.em.to_world.astype(np.float64) @ self.em.sun_dir
            d[N // 2:] = unit(sun + rng.normal(size=(N - N // 2, 3))
                              * self.em.half_aperture)
        self.d = d

    def wavelengths(self) -> Array4f:
        return Array4f(*(Float(np.ascontiguousarray(self.wl[:, i])) for i in range(4)))

    def mi_wavelengths(self):
        return self.mi.Spectrum(*(self.mi.Float(np.ascontiguousarray(self.wl[:, i]))
                                  for i in range(4)))

    def off_limb(self) -> np.ndarray:
        """Directions not within 2% of the sun's rim (for ``sunsky``, whose sun is fixed):
        there a float32 ulp of the sun's direction moves a direction in or out of the
        disk, and the limb darkening has an unbounded slope (as test_sunsky.py)."""
        if self.timed:
            return np.ones(N, bool)
        sun = self.em.to_world.astype(np.float64) @ self.em.sun_dir
        gamma = np.arccos(np.clip(self.d @ sun, -1, 1))
        return np.abs(gamma / self.em.half_aperture - 1) > 0.02

    def escaped(self):
        """gptrace's and Mitsuba's interactions of rays along -d that left the scene."""
        si = dr.zeros(SurfaceInteraction, N)
        si.wi, si.valid, si.time = -array3(self.d), dr.zeros(Bool, N), Float(self.t)
        si.wavelengths = self.wavelengths()
        ref = dr.zeros(self.mi.SurfaceInteraction3f, N)
        ref.wi, ref.time = -self.mi.Vector3f(*np.float32(self.d).T), self.mi.Float(self.t)
        ref.wavelengths = self.mi_wavelengths()
        return si, ref


@pytest.fixture(scope="module", params=range(len(CASES)), ids=IDS)
def case(request, mi_spectral):   # noqa: F811
    with variant.using("spectral"):
        yield Case(mi_spectral, request.param)


def test01_radiance_matches_mitsuba(case):
    """The radiance at 3000 random directions (half about the sun), wavelengths and
    times is Mitsuba's: sunsky's to 2e-5 relative off the sun's rim (measured 2.7e-6;
    7.8e-6 with the rim), timed_sunsky's, whose sun moves, everywhere to 5e-5 (measured
    2.6e-6); 0 past 720 nm and below the horizon in both (timed_sunsky's uniform sun,
    which is not 0 from 720 to 760 nm, is met in test02)."""
    si, ref = case.escaped()
    Le = spectra(case.ours.emitters.eval(si))
    Le_ref = spectra(case.theirs.emitters()[0].eval(ref))
    assert np.any(Le_ref > 0)
    assert np.all(Le[case.wl > 720] == 0) and np.all(Le_ref[case.wl > 720] == 0)
    if case.timed:
        assert relative(Le, Le_ref) < 5e-5
    else:
        assert relative(Le, Le_ref, case.off_limb()) < 2e-5


def test02_samples_and_densities_match_mitsuba(case):
    """With the same u, time and wavelengths from random reference points: Mitsuba's
    directions (to 1e-4; measured 4.5e-5), densities (2e-4; 1.8e-5) and weights (1e-3;
    5.6e-4 where a sample lies on the rim of a complex sun, whose limb darkening's slope
    is unbounded there, as test_sunsky.py's 8.4e-4; 1.6e-5 elsewhere, past 720 nm too,
    where timed_sunsky's uniform sun fades to 0 at 760 nm), and ``pdf_direction`` at
    random directions (2e-5)."""
    mi = case.mi
    rng = np.random.default_rng(7)
    ref_p = rng.normal(size=(N, 3))
    _, u = uniform(N, 11)
    it = interaction_at(ref_p)
    it.time, it.wavelengths = Float(case.t), case.wavelengths()
    ds, weight = case.ours.emitters.sample_direction(it, u)
    it_ref = mi_interaction(mi, ref_p)
    it_ref.time, it_ref.wavelengths = mi.Float(case.t), case.mi_wavelengths()
    ds_ref, w_ref = case.theirs.emitters()[0].sample_direction(
        it_ref, mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
    pdf, pdf_ref = np.asarray(ds.pdf, np.float64), np.asarray(ds_ref.pdf, np.float64)
    w, w_ref = spectra(weight), spectra(w_ref)
    ok = pdf_ref > 0
    assert ok.mean() > 0.3
    d_ref = np.asarray(ds_ref.d, np.float64).reshape(3, -1).T
    assert np.abs(numpy3(ds.d)[ok] - d_ref[ok]).max() < 1e-4
    assert relative(pdf, pdf_ref) < 2e-4
    assert relative(w, w_ref) < 1e-3

    si, _ = case.escaped()
    probe = dr.zeros(mi.DirectionSample3f, N)
    probe.d, probe.time = mi.Vector3f(*np.float32(case.d).T), mi.Float(case.t)
    p = np.asarray(case.ours.emitters.pdf_direction(interaction_at(np.zeros((N, 3))), si))
    p_ref = np.asarray(case.theirs.emitters()[0].pdf_direction(
        mi_interaction(mi, np.zeros((N, 3))), probe))
    keep = case.off_limb()
    assert relative(p, p_ref, keep) < 2e-5


def test03_light_path_wavelengths_match_mitsuba(case):
    """A light path's wavelengths (sunsky: by the sun's and sky's irradiance; timed:
    uniform on [360, 720] nm) and their weights Le / p(λ), with Mitsuba's u: in
    ``sample_wavelengths`` λ to 5e-3 nm (1e-5 relative: the density's inversion in
    float32; measured 2.6e-3 nm) and weights to 1e-4 (measured 2e-5, λ's offset); in
    ``sample_ray`` the same λ and weights to 1e-3 (measured 3.9e-4, on a complex sun's
    rim as in test02)."""
    mi = case.mi
    u1, u = uniform(N, 5)
    si, ref = case.escaped()
    lam, weight = case.em.sample_wavelengths(si, u1)
    lam_ref, w_ref = case.theirs.emitters()[0].sample_wavelengths(ref,
                                                                  mi.Float(np.asarray(u1)))
    assert np.abs(spectra(lam) - spectra(lam_ref)).max() < 5e-3
    assert relative(spectra(weight), spectra(w_ref), case.off_limb()) < 1e-4

    _, u_pos = uniform(N, 6)
    ray, weight = case.ours.emitters.sample_ray(u1, u_pos, u, time=Float(case.t))
    ray_ref, w_ref = case.theirs.emitters()[0].sample_ray(
        mi.Float(case.t), mi.Float(np.asarray(u1)),
        mi.Point2f(np.asarray(u_pos.x), np.asarray(u_pos.y)),
        mi.Point2f(np.asarray(u.x), np.asarray(u.y)))
    w, w_ref = spectra(weight), spectra(w_ref)
    assert np.any(w_ref > 0)
    assert np.abs(spectra(ray.wavelengths) - spectra(ray_ref.wavelengths)).max() < 5e-3
    assert relative(w, w_ref) < 1e-3


def test04_spectral_tables_are_mitsubas():
    """The spectral tables are Mitsuba's spectral datasets in float32, and the RGB
    file's sampling tables come from the same irradiances."""
    data = Path(importlib.util.find_spec("mitsuba").origin).parent / "data" / "sunsky"
    sets = read_tensor_file(data / "sunsky_datasets.bin")
    sampling = read_tensor_file(data / "sampling_data.bin")
    t = model.spectral_tables()
    for ours, theirs in (("sky_params", "sky_params_spec"), ("sky_rad", "sky_rad_spec"),
                         ("sun_rad", "sun_rad_spec"), ("sun_ld", "sun_ld_spec")):
        assert t[ours].dtype == np.float32
        assert np.array_equal(t[ours], sets[theirs].astype(np.float32)), ours
    for k in ("sun_irradiance", "sky_irradiance"):
        assert np.array_equal(t[k], sampling[k].astype(np.float32)), k


@pytest.mark.parametrize("name", ["sunsky", "timed_sunsky"])
def test05_mono_is_refused_as_by_mitsuba(mi_spectral, name):   # noqa: F811
    """Mitsuba 3.9.1 renders the sun and sky in its RGB and spectral variants only
    (sunsky.h throws in mono); gptrace's loader refuses the mono variant."""
    with pytest.raises(VariantError, match=f"{name}.*mono variant, as in Mitsuba 3.9.1"):
        load_dict({"type": "scene", "light": {"type": name}}, variant="mono")
    previous = mi_spectral.variant()
    mi_spectral.set_variant("llvm_ad_mono")
    try:
        with pytest.raises(Exception, match="Spectral or RGB"):
            mi_spectral.load_dict({"type": name})
    finally:
        mi_spectral.set_variant(previous)
