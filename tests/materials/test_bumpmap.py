"""``bumpmap``: the texture gradient (the default central differences of
``Texture.eval_1_grad``), the perturbed frame against the displaced surface's normal,
eval, pdf and samples against Mitsuba's plugin on the same inputs at random surface
geometry (a linear height field, whose gradient both know exactly, and a PNG read by
both renderers' bitmap), χ² of its sampling, energy, per-lane parameters and bad input.

Test-only height textures, registered into a copy of the registry: ``ramp_for_test``
(``c + a u + b v``: Mitsuba's bilinear bitmap of its samples at the texel centres is the
same function inside the outer half texels) and ``wave_for_test`` (a smooth sine whose
gradient is known).
"""
import re

import numpy as np
import pytest

from gptrace import registry
from gptrace.backend import Array2f, Array3f, dr
from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.materials.bumpmap import BumpMap
from gptrace.textures.texture import ConstantTexture, Texture

from ..adapters import ALPHA, array3, columns, numpy3, uniform, unit
from ..agreement import assert_agree
from .pairs import (DIFFUSE, ROUGH, WIDE, assert_per_lane, assert_samples_match, directions,
                    eval_pdf_both, geometry, interaction, interactions, sample_both,
                    smooth_part_chi2)

N = 10_000
RAMP = (0.3, 0.8, -1.7)   # c, a, b
WAVE = (0.05, 2.0, 1.0)   # amplitude, frequencies in u and v


class Ramp(Texture):
    """``c + a u + b v``; its gradient by the default central differences."""

    def __init__(self, props):
        self.c, self.a, self.b = (props.float(k, v) for k, v in zip("cab", RAMP))

    def eval_1(self, si, active=True):
        return self.c + self.a * si.uv.x + self.b * si.uv.y

    def eval(self, si, active=True):
        v = self.eval_1(si, active)
        return Array3f(v, v, v)


class ExactRamp(Ramp):
    """The same, with its exact gradient (as Mitsuba's bitmap has)."""

    def eval_1_grad(self, si, active=True):
        return self.eval_1(si, active), Array2f(self.a, self.b)


class Wave(Texture):
    """``A sin(2π (k_u u + k_v v))``."""

    def __init__(self, props):
        pass

    def eval_1(self, si, active=True):
        amp, ku, kv = WAVE
        return amp * dr.sin(2 * np.pi * (ku * si.uv.x + kv * si.uv.y))

    def eval(self, si, active=True):
        v = self.eval_1(si, active)
        return Array3f(v, v, v)


def wave_gradient(uv) -> np.ndarray:
    amp, ku, kv = WAVE
    c = amp * 2 * np.pi * np.cos(2 * np.pi * (ku * uv[:, 0] + kv * uv[:, 1]))
    return np.stack([ku * c, kv * c], axis=1)


@pytest.fixture(autouse=True)
def textures(monkeypatch):
    registry.supported()
    monkeypatch.setattr(registry, "_plugins", {k: dict(v) for k, v in registry._plugins.items()})
    registry.register("texture", "ramp_for_test")(Ramp)
    registry.register("texture", "exact_ramp_for_test")(ExactRamp)
    registry.register("texture", "wave_for_test")(Wave)


def bumpmap(texture="exact_ramp_for_test", **kw):
    """A bump map of the test texture ``texture`` (a name, or a dict)."""
    height = {"type": texture} if isinstance(texture, str) else texture
    return load_plugin({"type": "bumpmap", "height": height, **kw})


def interior_uv(n: int, seed: int, res=(8, 6)) -> np.ndarray:
    """uv where a bilinear bitmap of ``res`` texels (clamped) is linear: inside the
    half texel along its border."""
    lo = 0.5 / np.asarray(res) + 1e-3
    return np.random.default_rng(seed).uniform(lo, 1 - lo, (n, 2))


def mi_ramp(mi, res=(8, 6)):
    """Mitsuba's bitmap of the ramp sampled at the texel centres (row 0: v < 1/H)."""
    (c, a, b), (w, h) = RAMP, res
    j, i = np.meshgrid(np.arange(w), np.arange(h))
    data = (c + a * (j + 0.5) / w + b * (i + 0.5) / h).astype(np.float32)[..., None]
    return {"type": "bitmap", "data": mi.TensorXf(data), "raw": True, "wrap_mode": "clamp"}


# --- The gradient ---------------------------------------------------------------------

def test01_finite_difference_gradient(mi):
    """Texture.eval_1_grad's default: the value, and a gradient within 1e-4 of the
    analytic one for a smooth texture (h²/6 f‴ = 1.6e-5 here; the float32 rounding of
    sin's argument, up to 19 rad, over 2h: 3e-5; seen: 5.5e-5); a linear one's to 1e-4
    relative, that of a constant exactly 0, of a
    checkerboard 0 away from its edges. Mitsuba's bitmap of the ramp has the ramp's
    gradient and value (the premise of the comparisons below)."""
    uv = interior_uv(N, 1)
    si = interaction(directions(N, 2), uv)
    wave = load_plugin({"type": "wave_for_test"}, "texture")
    value, grad = wave.eval_1_grad(si)
    assert np.allclose(np.asarray(value), np.asarray(wave.eval_1(si)))
    assert np.allclose(columns(grad), wave_gradient(uv), rtol=0, atol=1e-4)
    _, grad = load_plugin({"type": "ramp_for_test"}, "texture").eval_1_grad(si)
    assert np.allclose(columns(grad), np.broadcast_to(RAMP[1:], (N, 2)), rtol=1e-4)
    value, grad = ConstantTexture(0.4).eval_1_grad(si)
    assert np.all(columns(grad) == 0) and np.allclose(np.asarray(value), 0.4)
    checker = load_plugin({"type": "checkerboard"}, "texture")
    _, grad = checker.eval_1_grad(si)
    edge = np.any(np.abs(((uv + 0.25) % 0.5) - 0.25) < 2 * Texture.GRAD_STEP, axis=1)
    assert np.all(columns(grad)[~edge] == 0) and (~edge).mean() > 0.9

    ref = mi.load_dict(mi_ramp(mi))
    mi_si = interactions(mi, directions(N, 2), uv)[1]
    (c, a, b) = RAMP
    assert np.allclose(np.asarray(ref.eval_1(mi_si)), c + a * uv[:, 0] + b * uv[:, 1],
                       rtol=0, atol=1e-6)
    assert np.allclose(columns(ref.eval_1_grad(mi_si)), np.broadcast_to([a, b], (N, 2)),
                       rtol=1e-5)


# --- The plugin ----------------------------------------------------------------------

def test02_create_and_defaults():
    """scale 1 by default; the texture nested under any name; smooth when the nested BSDF
    is; bump maps of different textures share a kernel."""
    b = bumpmap(bsdf=DIFFUSE)
    assert isinstance(b, BumpMap) and b.name == "bumpmap" and b.smooth and b.scale == 1.0
    assert isinstance(b.height, ExactRamp) and b.sides() == (b, None)
    assert b.flip_invalid_normals and b.use_shadowing_function
    assert not bumpmap(bsdf={"type": "conductor"}).smooth
    assert bumpmap(bsdf=DIFFUSE).static_key() == b.static_key()


@pytest.mark.parametrize("d,message", [
    ({"bsdf": DIFFUSE}, "needs exactly 1 nested texture plugin(s) (got 0)"),
    ({"h": {"type": "checkerboard"}}, "needs exactly 1 nested bsdf plugin(s) (got 0)"),
    ({"h": {"type": "checkerboard"}, "g": {"type": "checkerboard"}, "bsdf": DIFFUSE},
     "needs exactly 1 nested texture plugin(s) (got 2)"),
    ({"h": {"type": "checkerboard"}, "bsdf": DIFFUSE, "scale": "big"},
     "parameter 'scale' must be a number"),
])
def test03_bad_input(mi, d, message):
    """Mitsuba rejects the same inputs (checked here too)."""
    with pytest.raises(SceneError, match=re.escape(message)):
        load_plugin({"type": "bumpmap", **d})
    with pytest.raises(Exception):
        mi.load_dict({"type": "bumpmap", **d})


def test04_frame_is_the_displaced_surface_normal():
    """On the plane p = (u, v, 0) displaced by scale h(u, v) the normal is
    (-scale h_u, -scale h_v, 1) normalised; for stretched, sheared tangents and a tilted
    shading normal, ∂p'/∂u × ∂p'/∂v from dp_du + n (scale h_u - n·dp_du), likewise in v,
    turned to the geometric normal's side. The frame's s is Mitsuba 3.9.1's: dp_du
    (world space) made orthogonal to the local normal."""
    uv = interior_uv(N, 3)
    wi = np.broadcast_to(unit([0.2, 0.1, 0.9]), (N, 3))
    b = bumpmap("wave_for_test", bsdf=DIFFUSE, scale=1.5, flip_invalid_normals=False)
    local, _ = b.frames(interaction(wi, uv), True)
    g = 1.5 * wave_gradient(uv)
    expected = unit(np.stack([-g[:, 0], -g[:, 1], np.ones(N)], axis=1))
    # The gradient's 1e-4 (test01), in a normal of slope up to 0.9.
    assert np.allclose(numpy3(local.n), expected, atol=1e-4)

    # The same with the ramp's exact gradient, at random geometry.
    b = bumpmap(bsdf=DIFFUSE, scale=1.5, flip_invalid_normals=False)
    g = 1.5 * np.broadcast_to(RAMP[1:], (N, 2))
    geo = geometry(N, 4)
    local, si_p = b.frames(interaction(wi, uv, geo), True)
    n = geo["n"]
    du = geo["dp_du"] + n * (g[:, :1] - np.sum(n * geo["dp_du"], 1, keepdims=True))
    dv = geo["dp_dv"] + n * (g[:, 1:] - np.sum(n * geo["dp_dv"], 1, keepdims=True))
    world = np.cross(du, dv)
    world *= np.where(np.sum(world * geo["ng"], 1, keepdims=True) < 0, -1, 1)
    normal = unit(np.stack([np.sum(world * geo[k], 1) for k in "stn"], axis=1))
    # float32 (seen: 2e-7); s and t go through a Gram-Schmidt step that loses precision
    # where dp_du is nearly along the normal (seen: 7e-6).
    assert np.allclose(numpy3(local.n), normal, atol=1e-6)
    s = unit(geo["dp_du"] - normal * np.sum(normal * geo["dp_du"], 1, keepdims=True))
    assert np.allclose(numpy3(local.s), s, atol=2e-5)
    assert np.allclose(numpy3(local.t), np.cross(normal, s), atol=2e-5)
    # The nested BSDF's frame is that one in world space.
    assert np.allclose(numpy3(si_p.sh_frame.n),
                       sum(normal[:, k:k + 1] * geo[a] for k, a in enumerate("stn")), atol=1e-6)


CASES = {
    "diffuse": {"bsdf": DIFFUSE},
    "rough-scaled": {"bsdf": ROUGH, "scale": 0.3},
    "no-flip": {"bsdf": DIFFUSE, "scale": 2.0, "flip_invalid_normals": False},
    "no-shadowing": {"bsdf": ROUGH, "scale": 0.5, "use_shadowing_function": False},
    "conductor": {"bsdf": {"type": "conductor", "material": "Cu"}, "scale": 0.7},
    "twosided": {"bsdf": {"type": "twosided", "bsdf": ROUGH}, "scale": -0.8},
}


def compare(mi, ours, theirs, uv, seed):
    """eval, pdf and samples of gptrace's and Mitsuba's bump maps at random geometry and
    (wi, wo) on both sides, grazing and normal directions included."""
    geo = geometry(N, seed)
    wi, wo = directions(N, seed + 1), directions(N, seed + 2)
    value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs,
                                                   interactions(mi, wi, uv, geo), wo)
    # The frame is the same float32 arithmetic from the same gradient (agreeing to ~1e-7);
    # the rough conductor's narrow lobe (α = 0.1) amplifies that to 2e-5 relative (seen).
    assert_agree(value, ref_value, 2e-4, 1e-6, "eval")
    assert_agree(pdf, ref_pdf, 2e-4, 1e-6, "pdf")
    assert np.array_equal(pdf > 0, ref_pdf > 0)
    s, r = sample_both(mi, ours, theirs, interactions(mi, directions(N, seed + 3), uv, geo))
    # The nested sampler's tolerances (test_roughconductor: 1e-5 in wo, 1e-3 relative in
    # the weight and density of a sample near grazing); the frame adds ~1e-6 (seen 2e-5).
    assert_samples_match(s, r, 1e-3, 5e-5, "samples")


@pytest.mark.parametrize("case", list(CASES))
def test05_matches_mitsuba(mi, case):
    """The linear height field (its exact gradient) against Mitsuba's bitmap of it."""
    ours = bumpmap(**CASES[case])
    theirs = mi.load_dict({"type": "bumpmap", "height": mi_ramp(mi), **CASES[case]})
    compare(mi, ours, theirs, interior_uv(N, 5), 6)


def test06_png_matches_mitsuba(mi, tmp_path):
    """A height field from an 8-bit grey PNG (bilinear, raw, repeated), read by both
    renderers' bitmap, at random uv."""
    PIL = pytest.importorskip("PIL.Image")
    rng = np.random.default_rng(7)
    path = tmp_path / "height.png"
    PIL.fromarray(rng.integers(0, 256, (7, 9)).astype(np.uint8), "L").save(path)
    d = {"type": "bumpmap", "scale": 0.05, "bsdf": ROUGH,
         "height": {"type": "bitmap", "filename": str(path), "raw": True}}
    uv = np.random.default_rng(8).uniform(-1, 2, (N, 2))
    compare(mi, load_plugin(d), mi.load_dict(d), uv, 9)


@pytest.mark.parametrize("nested,wi", [(WIDE, [0.3, 0.2, 0.9]), (DIFFUSE, [-0.6, 0.1, 0.3]),
                                       ({"type": "twosided", "bsdf": WIDE}, [0.4, 0.3, -0.6])])
def test07_sampling_chi2(nested, wi):
    """Sampled wo follow the pdf (χ²) at one random surface point on the wave."""
    b = bumpmap("wave_for_test", bsdf=nested, scale=4.0)
    assert smooth_part_chi2(b, wi, uv=[0.1, 0.3], geo=geometry(1, 10)) > ALPHA


def test08_energy_and_invariance():
    """With a white diffuse BSDF the albedo (mean sample weight) is at most 1; a constant
    height, or scale 0, leaves the nested BSDF as it is."""
    n = 100_000
    b = bumpmap("wave_for_test", bsdf={"type": "diffuse", "reflectance": 1.0}, scale=6.0)
    for wi in ([0, 0, 1], [0.7, 0.2, 0.3], [-0.9, 0.1, 0.1]):
        wi = np.broadcast_to(unit(wi), (n, 3))
        _, weight = b.sample(interaction(wi, interior_uv(n, 11)), *uniform(n, 12))
        w = numpy3(weight)[:, 0]
        assert np.all(w <= 1 + 1e-6) and w.mean() <= 1
    wi, wo = directions(N, 13), directions(N, 14)
    plain = numpy3(load_plugin(ROUGH).eval_pdf(interaction(wi), array3(wo))[0])
    level = {"type": "exact_ramp_for_test", "a": 0.0, "b": 0.0, "c": 0.3}
    for flat in (bumpmap(level, bsdf=ROUGH), bumpmap(bsdf=ROUGH, scale=0.0)):
        value = numpy3(flat.eval_pdf(interaction(wi, interior_uv(N, 15)), array3(wo))[0])
        assert np.allclose(value, plain, rtol=1e-5, atol=1e-7)


def test09_per_lane_parameters():
    """Bump maps of different scales, nested BSDFs and height textures share one kernel,
    each lane getting its own (gradients included: ``GatheredTexture.eval_1_grad``)."""
    a, b = bumpmap(bsdf=DIFFUSE, scale=0.5), bumpmap(bsdf=ROUGH, scale=2.0)
    b.height = a.height  # one texture instance, as a referenced texture is
    c = bumpmap("wave_for_test", bsdf=DIFFUSE)
    assert_per_lane([a, b, c], 1536, groups=1, geo=geometry(1536, 19))
