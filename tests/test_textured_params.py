"""Texture-driven parameters (issue 20; docs/validation.md "Texture-driven parameters"):
every BSDF, emitter and medium parameter takes a texture (a volume) where Mitsuba 3.9.1's
plugin reads one, and only there, and each textured BSDF parameter, a checkerboard on
its own, gives per lane the value of its square at the interaction's uv, as Mitsuba's
plugin does on the same inputs."""
from pathlib import Path

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin

from .adapters import array3, columns, uniform
from .agreement import DISCRETE, assert_agree
from .materials.pairs import (directions, eval_pdf_local, local_at, mi_load, same_sample,
                              sample_local)

N = 4000
SCENES = Path(__file__).resolve().parents[1] / "scenes" / "validation"
IMAGES = SCENES / "images"
VOLUME = {"type": "gridvolume", "filename": str(SCENES / "volumes" / "smoke.vol")}
RGB = {"type": "rgb", "value": [0.9, 0.4, 0.2]}
DIFFUSE = {"type": "diffuse"}
ROUGH = {"type": "roughconductor", "alpha": 0.2}

#: The audit: (kind, plugin, parameter, how Mitsuba 3.9.1 reads it, what else the plugin
#: needs). "texture": any texture; "uniform": read as a texture, a spatially varying one
#: refused; "varying": a spatially varying texture, a number refused; "float"/"ior": a
#: number (an ior also a name); "volume": any volume;
#: "constant volume": a volume, constant by Mitsuba's documentation, which does not
#: check it (gptrace refuses a varying one).
AUDIT = [
    ("bsdf", "diffuse", "reflectance", "texture", {}),
    *[("bsdf", p, q, "texture", {"eta": 0.5} if q == "k" else {})
      for p in ("conductor", "roughconductor") for q in ("eta", "k", "specular_reflectance")],
    ("bsdf", "roughconductor", "alpha", "texture", {}),
    ("bsdf", "roughconductor", "alpha_u", "texture", {"alpha_v": 0.1}),
    ("bsdf", "roughconductor", "alpha_v", "texture", {"alpha_u": 0.1}),
    *[("bsdf", p, q, "texture", {}) for p in ("dielectric", "thindielectric", "roughdielectric")
      for q in ("specular_reflectance", "specular_transmittance")],
    *[("bsdf", p, q, "ior", {})
      for p in ("dielectric", "thindielectric", "roughdielectric", "plastic", "roughplastic")
      for q in ("int_ior", "ext_ior")],
    ("bsdf", "roughdielectric", "alpha", "texture", {}),
    ("bsdf", "roughdielectric", "alpha_u", "texture", {"alpha_v": 0.1}),
    ("bsdf", "roughdielectric", "alpha_v", "texture", {"alpha_u": 0.1}),
    *[("bsdf", p, q, "texture", {}) for p in ("plastic", "roughplastic")
      for q in ("diffuse_reflectance", "specular_reflectance")],
    ("bsdf", "roughplastic", "alpha", "float", {}),  # its tables are built for one alpha
    *[("bsdf", "principled", q, "texture", {"clearcoat": 0.8} if q == "clearcoat_gloss" else
       {"sheen": 0.8, "base_color": RGB} if q == "sheen_tint" else
       {"base_color": RGB} if q == "spec_tint" else {})
      for q in ("base_color", "roughness", "anisotropic", "metallic", "spec_trans", "spec_tint",
                "sheen", "sheen_tint", "clearcoat", "clearcoat_gloss", "flatness")],
    *[("bsdf", "principled", q, "float", {})
      for q in ("eta", "specular", "diffuse_reflectance_sampling_rate",
                "main_specular_sampling_rate", "clearcoat_sampling_rate")],
    *[("bsdf", "principledthin", q, "texture",
       {"sheen": 0.8, "base_color": RGB} if q == "sheen_tint" else
       {"base_color": RGB, "spec_trans": 0.6} if q == "spec_tint" else
       {"spec_trans": 0.6} if q in ("eta", "anisotropic") else {})
      for q in ("base_color", "roughness", "anisotropic", "spec_trans", "spec_tint", "sheen",
                "sheen_tint", "flatness", "diff_trans", "eta")],
    *[("bsdf", "principledthin", q, "float", {})
      for q in ("diffuse_reflectance_sampling_rate", "specular_reflectance_sampling_rate")],
    ("bsdf", "mask", "opacity", "texture", {"bsdf": ROUGH}),
    ("bsdf", "blendbsdf", "weight", "texture", {"a": DIFFUSE, "b": ROUGH}),
    ("bsdf", "normalmap", "normalmap", "texture", {"bsdf": DIFFUSE}),
    ("bsdf", "hair", "sigma_a", "texture", {}),
    *[("bsdf", "hair", q, "float", {})
      for q in ("eumelanin", "pheomelanin", "longitudinal_roughness", "azimuthal_roughness",
                "scale_tilt")],
    ("emitter", "area", "radiance", "texture", {}),
    ("emitter", "directionalarea", "radiance", "texture", {}),
    ("emitter", "projector", "irradiance", "texture", {}),
    ("emitter", "projector", "scale", "float", {}),
    ("emitter", "point", "intensity", "uniform", {}),
    ("emitter", "spot", "intensity", "uniform", {}),
    ("emitter", "spot", "cutoff_angle", "float", {}),
    ("emitter", "spot", "texture", "varying", {}),
    ("emitter", "envmap", "scale", "float", {"filename": str(IMAGES / "sky.exr")}),
    ("emitter", "directional", "irradiance", "uniform", {}),
    ("emitter", "constant", "radiance", "uniform", {}),
    ("emitter", "sunsky", "albedo", "uniform", {}),
    *[("emitter", "sunsky", q, "float", {})
      for q in ("sun_scale", "sky_scale", "sun_aperture")],  # turbidity: 0.5 is out of range
    ("emitter", "timed_sunsky", "albedo", "uniform", {}),
    *[("emitter", "timed_sunsky", q, "float", {})
      for q in ("sun_scale", "sky_scale", "sun_aperture")],
    ("phase", "hg", "g", "float", {}),
    ("medium", "homogeneous", "sigma_t", "constant volume", {}),
    ("medium", "homogeneous", "albedo", "volume", {}),
    ("medium", "heterogeneous", "sigma_t", "volume", {}),
    ("medium", "heterogeneous", "albedo", "volume", {}),
    *[("medium", p, "scale", "float", {}) for p in ("homogeneous", "heterogeneous")],
]


def _accepts(load) -> bool:
    try:
        load()
    except (SceneError, RuntimeError, ValueError, TypeError):
        return False
    return True


@pytest.mark.parametrize("kind, plugin, name, how, extra", AUDIT,
                         ids=[f"{p}-{q}" for _, p, q, _, _ in AUDIT])
def test01_takes_a_texture_where_mitsuba_does(mi, kind, plugin, name, how, extra):
    """A checkerboard (a grid volume, for a medium) is accepted by both renderers where
    the audit says textured, refused by both elsewhere; a homogeneous medium's sigma_t,
    which Mitsuba documents as constant and does not check, is refused by gptrace. Both
    accept the parameter as a number (but a spot's projected texture), so a refusal is
    the texture's."""
    number = {"type": plugin, name: 1.5 if how == "ior" else 0.5, **extra}
    for accepts in (_accepts(lambda: mi_load(mi, number)),
                    _accepts(lambda: load_plugin(number, kind))):
        assert accepts == (how != "varying")
    varying = VOLUME if kind == "medium" else {"type": "checkerboard"}
    d = {"type": plugin, name: dict(varying), **extra}
    mitsuba, ours = _accepts(lambda: mi_load(mi, d)), _accepts(lambda: load_plugin(d, kind))
    assert mitsuba == (how in ("texture", "varying", "volume", "constant volume")), how
    assert ours == (how in ("texture", "varying", "volume")), how


#: The colours of each textured parameter's checkerboard (the default: 0.2 and 0.7).
COLOURS = {"eta": (0.2, 1.5), "k": (1.0, 3.0)}
#: The audit's BSDF rows compared pointwise here; hair's sigma_a (its fibre frame) and
#: normalmap (a shading frame from the texture) are compared in their own tests.
POINTWISE = [(p, q, extra) for kind, p, q, how, extra in AUDIT
             if kind == "bsdf" and how == "texture" and p not in ("hair", "normalmap")]


def _checker(plugin, name):
    c0, c1 = (1.3, 1.8) if (plugin, name) == ("principledthin", "eta") else \
        COLOURS.get(name, (0.2, 0.7))
    return c0, c1, {"type": "checkerboard", "color0": c0, "color1": c1,
                    "to_uv": np.diag([4.0, 4.0, 1.0, 1.0])}


def _ours(bsdf, wi, wo, uv) -> np.ndarray:
    """gptrace's eval, pdf and sample weight (sample_local's uniform numbers) per lane."""
    value, pdf = bsdf.eval_pdf(local_at(wi, uv), array3(wo))
    _, weight = bsdf.sample(local_at(wi, uv), *uniform(len(wi), 5))
    return np.column_stack([np.broadcast_to(columns(x), (len(wi), columns(x).shape[1]))
                            for x in (value, pdf, weight)])


@pytest.mark.parametrize("plugin, name, extra", POINTWISE,
                         ids=[f"{p}-{q}" for p, q, _ in POINTWISE])
def test02_textured_parameter_matches_mitsuba(mi, plugin, name, extra):
    """The parameter alone a checkerboard (4 x 4 squares per unit of uv), at random uv:
    eval, pdf and sample weights agree with Mitsuba's to 1e-4 (3e-4 for the weights of
    samples that leave away from grazing, |cos θ| > 1e-2), but on 0.1 % of the lanes
    (uv on a square's edge rounds either way); and each lane's result is that of the
    BSDF with its square's colour as a constant, both colours on many lanes."""
    c0, c1, checker = _checker(plugin, name)
    d = {"type": plugin, **extra, name: checker}
    ours, theirs = load_plugin(d), mi_load(mi, d)
    rng = np.random.default_rng(7)
    wi, wo, uv = directions(N, 4), directions(N, 5), rng.uniform(-1.0, 2.0, (N, 2))
    value, pdf, ref_value, ref_pdf = eval_pdf_local(mi, ours, theirs, wi, wo, uv)
    s, r = sample_local(mi, ours, theirs, wi, uv)
    # Mitsuba's roughplastic leaves its density unmasked where wi lies in the tangent
    # plane: NaN there, where gptrace's is 0.
    tangent = np.isnan(ref_pdf[:, 0]) & (wi[:, 2] == 0) & (pdf[:, 0] == 0)
    assert_agree(value, ref_value, 1e-4, 1e-6, "eval", DISCRETE)
    assert_agree(pdf[~tangent], ref_pdf[~tangent], 1e-4, 1e-6, "pdf", DISCRETE)
    same = same_sample(s, r, 1e-4, "samples", DISCRETE)
    same &= (np.abs(wi[:, 2]) > 1e-2) & (np.abs(s["wo"][:, 2]) > 1e-2)
    assert same.mean() > 0.2
    assert_agree(s["weight"][same], r["weight"][same], 3e-4, 1e-6, "weight", DISCRETE)

    # Per lane, eval is that of the BSDF with its square's colour as a constant: the
    # square's parity as Mitsuba's checkerboard computes it (the fractional parts of 4 uv
    # against 1/2; a float parameter reads eval_1, where Mitsuba 3.9.1's checkerboard,
    # and so gptrace's, swaps the colours). The densities and weights may also depend on
    # the texture's mean (plastic's lobe weights): they only have to differ from either
    # constant's.
    frac = np.mod(np.float32(uv) * np.float32(4.0), 1.0)
    in_1 = (frac[:, 0] > 0.5) != (frac[:, 1] > 0.5)
    got = _ours(ours, wi, wo, uv)
    constants = [_ours(load_plugin({"type": plugin, **extra, name: c}), wi, wo, uv)
                 for c in (c0, c1)]
    close = [np.isclose(got, c, rtol=1e-5, atol=1e-7) for c in constants]
    wrong = [np.mean(~np.all(np.where(sq[:, None], close[1], close[0])[:, :3], axis=1))
             for sq in (in_1, ~in_1)]
    assert min(wrong) <= DISCRETE, f"{wrong}: lanes not their square's"
    sq = in_1 if wrong[0] <= wrong[1] else ~in_1   # the lanes of color1
    assert np.mean(~np.all(close[0], axis=1)[sq]) > 0.1  # the texture matters
    assert np.mean(~np.all(close[1], axis=1)[~sq]) > 0.1
