"""Pointwise agreement of every BSDF, texture and emitter with Mitsuba's own plugin.

``python -m tests.pointwise`` (from the repository root) prints one Markdown table row
per plugin: the
largest relative and absolute differences between gptrace and Mitsuba 3 (``llvm_ad_rgb``)
of ``eval``, ``pdf`` and the ``sample`` outputs (direction, weight, density), over the
cases and random inputs of that plugin's tests (``tests/materials``, ``tests/lights``;
the same case lists, direction, uv, geometry and uniform-number generators, seeds and
helpers). ``--summary`` adds each plugin's suite result from a ``gptrace validate``
``summary.json``.

Definitions (per output, over all cases and lanes):

* *rel* = max |a - b| / |b| over the entries with |b| >= ``REL_FLOOR``, and *abs* =
  max |a - b| over all entries (a: gptrace, b: Mitsuba); non-finite Mitsuba values
  (its roughplastic's density for wi in the tangent plane) are left out and counted;
* BSDF ``eval``/``pdf`` at random wo and at Mitsuba's sampled wo (where lobes have
  their mass); samples are compared on the lanes where both carry light with the same
  lobe (delta and null flags, side of the surface) and the directions agree to 1e-5
  (*wo* is the largest direction difference over all lanes with the same lobe); *differ*
  is the fraction of lanes whose outcome (failed or not, lobe, direction beyond 1e-5)
  differs;
* emitters: ``sample_direction`` with the same u from the tests' reference points
  (direction, density, weight), ``pdf_direction`` of Mitsuba's sampled directions, and
  the radiance ``eval`` of rays that reach the emitter (area lights, environments).
"""
from __future__ import annotations

import argparse
import json
import sys
import warnings
from dataclasses import dataclass, field

import numpy as np

from gptrace.validation.harness import mitsuba

#: Entries smaller than this are compared absolutely only.
REL_FLOOR = 1e-3
#: Sampled directions closer than this are the same sample.
SAME_WO = 1e-5


@dataclass
class Err:
    """The largest relative and absolute differences seen so far, and the count of
    non-finite reference entries left out."""

    rel: float = 0.0
    abs: float = 0.0
    n: int = 0
    nonfinite: int = 0

    def add(self, a, b) -> None:
        a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
        a, b = np.broadcast_arrays(a, b)
        fin = np.isfinite(b)
        self.nonfinite += int((~fin).sum())
        a, b = a[fin], b[fin]
        if a.size == 0:
            return
        d = np.abs(a - b)
        self.n += a.size
        self.abs = max(self.abs, float(d.max()))
        big = np.abs(b) >= REL_FLOOR
        if big.any():
            self.rel = max(self.rel, float((d[big] / np.abs(b[big])).max()))

    def text(self) -> str:
        return "—" if self.n == 0 else f"{self.rel:.1e} / {self.abs:.1e}"


@dataclass
class Row:
    """One plugin's figures over its cases."""

    plugin: str
    kind: str
    cases: int = 0
    lanes: int = 0
    errs: dict = field(default_factory=lambda: {k: Err() for k in
                                                ("eval", "pdf", "wo", "weight", "sample_pdf")})
    differ: float = 0.0
    note: str = ""

    def cells(self) -> list[str]:
        e = self.errs
        wo = "—" if e["wo"].n == 0 else f"{e['wo'].abs:.1e}"
        return [self.plugin, str(self.cases), f"{self.lanes:,}", e["eval"].text(),
                e["pdf"].text(), wo, e["weight"].text(), e["sample_pdf"].text(),
                "—" if e["wo"].n == 0 and not self.differ else f"{self.differ:.2%}"]


# --- BSDFs -------------------------------------------------------------------------------

def bsdf_case(mi, row: Row, ours, theirs, wi, wo, wi_sample, uv=None, geo=None,
              smooth_only=False, weight_from_eval=False, pdf_above=False) -> None:
    """Compare one BSDF pair with the helpers of ``tests/materials/pairs.py``
    (full surface interactions; ``geo`` None: the flat frame). The intentional
    differences (docs/validation.md): ``smooth_only`` leaves delta-lobe samples out,
    ``weight_from_eval`` compares sample weights with Mitsuba's eval / pdf,
    ``pdf_above`` compares densities where wi and wo both lie above the surface."""
    from tests.materials.pairs import eval_pdf_both, interactions, sample_both
    s, r = sample_both(mi, ours, theirs, interactions(mi, wi_sample, uv, geo))
    for wi_, wo_ in ((wi, wo), (wi_sample, r["wo"])):
        value, pdf, ref_value, ref_pdf = eval_pdf_both(mi, ours, theirs,
                                                       interactions(mi, wi_, uv, geo), wo_)
        row.errs["eval"].add(value, ref_value)
        up = (wi_[:, 2] > 0) & (wo_[:, 2] > 0) if pdf_above else slice(None)
        row.errs["pdf"].add(pdf[up], ref_pdf[up])
    same = (s["ok"] & r["ok"] & (s["delta"] == r["delta"]) & (s["null"] == r["null"])
            & (np.sign(s["wo"][:, 2]) == np.sign(r["wo"][:, 2])))
    either = s["ok"] | r["ok"]
    if smooth_only:  # the delta lobes' intentional difference (docs/validation.md)
        same &= ~s["delta"]
        either &= ~(s["delta"] | r["delta"])
    close = same & (np.max(np.abs(s["wo"] - r["wo"]), axis=1) <= SAME_WO)
    row.differ = max(row.differ, float(np.mean(either & ~close)))
    row.errs["wo"].add(s["wo"][same], r["wo"][same])
    ref_weight = r["weight"]
    if weight_from_eval:  # Mitsuba's own f |cos θo| / pdf at its sampled direction
        ref_weight = ref_value / np.where(ref_pdf > 0, ref_pdf, 1.0)[:, None]
    row.errs["weight"].add(s["weight"][close], ref_weight[close])
    row.errs["sample_pdf"].add(s["pdf"][close], r["pdf"][close])
    row.cases += 1
    row.lanes += len(wi)


def bsdf_rows(mi) -> list[Row]:
    from gptrace.loader import load_plugin
    from tests.adapters import random_directions
    from tests.materials import pairs
    from tests.materials import (glass, test_blendbsdf, test_bumpmap, test_conductor,
                                 test_diffuse, test_dielectric, test_hair, test_mask,
                                 test_normalmap,
                                 test_plastic, test_principled, test_principledthin,
                                 test_roughconductor, test_roughdielectric,
                                 test_roughplastic, test_thindielectric, test_twosided)
    N = pairs.N
    d_metal, uv_metal = pairs.directions, pairs.uv_points

    def pair(d):
        return load_plugin(d), pairs.mi_load(mi, d)

    rows = []

    def row(name, note=""):
        rows.append(Row(name, "bsdf", note=note))
        return rows[-1]

    r = row("diffuse")
    rho = {"type": "diffuse", "reflectance": {"type": "rgb", "value": test_diffuse.RHO}}
    bsdf_case(mi, r, *pair(rho), random_directions(5000, 3), random_directions(5000, 4),
              random_directions(5000, 5))
    r = row("twosided")
    for make in (test_twosided.one_nested, test_twosided.front_back):
        # gptrace resolves the two sides in the shape's BSDF table.
        bsdf_case(mi, r, test_twosided.table(make()), pairs.mi_load(mi, make()),
                  random_directions(5000, 3), random_directions(5000, 4),
                  random_directions(5000, 5))

    def metal_family(name, cases, seeds, **kw):
        """``seeds``: those of the tests' wi, wo, sampled wi and uv."""
        r = row(name)
        for d in cases:
            bsdf_case(mi, r, *pair(d), d_metal(N, seeds[0]), d_metal(N, seeds[1]),
                      d_metal(N, seeds[2]), uv_metal(N, seeds[3]), **kw)
        return r

    metal_family("conductor", test_conductor.CASES.values(), (1, 2, 3, 4))
    metal_family("roughconductor", [{"type": "roughconductor", **c}
                                    for c in test_roughconductor.CASES.values()], (1, 2, 3, 6))
    metal_family("plastic", test_plastic.CASES, (0, 1, 0, 2))
    metal_family("roughplastic", test_roughplastic.CASES, (0, 1, 0, 2),
                 pdf_above=True).note = ("pdf where wi and wo lie above the surface: below, "
                                         "Mitsuba leaves its density formula unmasked "
                                         "(its value is 0 there in both)")
    metal_family("mask", [{"type": "mask", **c} for c in test_mask.CASES.values()], (1, 2, 4, 3))
    metal_family("blendbsdf", [test_blendbsdf.blend(*c) for c in test_blendbsdf.CASES.values()],
                 (1, 2, 4, 5), smooth_only=True).note = (
        "delta-lobe samples left out: Mitsuba adds the other BSDF's density and value to "
        "them (see Disagreements found)")
    metal_family("null", [{"type": "null"}], (1, 2, 1, 3))
    metal_family("hair", [{"type": "hair", **c} for c in test_hair.CASES.values()],
                 (1, 2, 3, 6)).note = ("Mitsuba's samples of its p = 3 lobe, all in the "
                                       "fibre's cross section, differ (see Disagreements "
                                       "found)")
    from tests.materials.bsdf_files import make_bsdfs
    metal_family("measured", [{"type": "measured", "filename": str(make_bsdfs.OUT / f)}
                              for f in ("ggx-iso.bsdf", "ggx-aniso.bsdf")],
                 (1, 2, 3, 6)).note = ("make_bsdfs.py's files; at wi = n Mitsuba turns the "
                                       "isotropic file's samples by π (its reduction unset)")

    def glass_family(name, cases: dict, offset=0, keep=lambda d: True, **kw):
        """The glass tests' inputs: seed = the length of the case's name (+ offset)."""
        r = row(name)
        for case, d in cases.items():
            if not keep(d):
                continue
            k = len(case) + offset
            uv = glass.uniforms(N, k)[2]
            bsdf_case(mi, r, *pair(d), glass.directions(N, 3 + k), glass.directions(N, 11 + k),
                      glass.directions(N, 3 + k), uv, **kw)
        return r

    def visible(d):
        return d.get("sample_visible", True)

    glass_family("dielectric", test_dielectric.CASES)
    glass_family("thindielectric", test_thindielectric.CASES, 100)
    rough = test_roughdielectric.CASES
    glass_family("roughdielectric", rough, keep=visible)
    glass_family("roughdielectric (sample_visible=false)", rough,
                 keep=lambda d: not visible(d),
                 weight_from_eval=True).note = (
        "sample weight against Mitsuba's eval / pdf: Mitsuba's own weight leaves out D/D' "
        "(see Disagreements found)")
    glass_family("principled", test_principled.CASES)
    glass_family("principledthin", test_principledthin.CASES)

    r = row("normalmap")
    for k, c in enumerate(test_normalmap.CASES.values()):
        geo = pairs.geometry(N, 10 + k)
        bsdf_case(mi, r, *pair({"type": "normalmap", **c}), d_metal(N, 1), d_metal(N, 2),
                  d_metal(N, 3), uv_metal(N, 4), geo)
    r = row("bumpmap")
    # The tests' linear height field with its exact gradient, against Mitsuba's bilinear
    # bitmap of it (registered for the while, as the tests' fixture does).
    from gptrace import registry
    registry.supported()
    saved = {k: dict(v) for k, v in registry._plugins.items()}
    registry.register("texture", "exact_ramp_for_test")(test_bumpmap.ExactRamp)
    try:
        for c in test_bumpmap.CASES.values():
            ours = test_bumpmap.bumpmap(**c)
            theirs = mi.load_dict({"type": "bumpmap", "height": test_bumpmap.mi_ramp(mi), **c})
            bsdf_case(mi, r, ours, theirs, d_metal(N, 7), d_metal(N, 8), d_metal(N, 9),
                      test_bumpmap.interior_uv(N, 5), pairs.geometry(N, 6))
    finally:
        registry._plugins = saved
    return rows


# --- Textures ----------------------------------------------------------------------------

def texture_case(mi, row: Row, ours, theirs, uv) -> None:
    """eval (3 channels) and eval_1 at the points ``uv`` (2, N) of both textures."""
    from tests.textures.test_bitmap import interactions
    si, si_mi = interactions(mi, uv)
    row.errs["eval"].add(np.array(ours.eval(si)), np.array(theirs.eval(si_mi)))
    row.errs["eval"].add(np.array(ours.eval_1(si)), np.array(theirs.eval_1(si_mi)))
    row.cases += 1
    row.lanes += uv.shape[1]


def texture_rows(mi, tmp) -> list[Row]:
    from gptrace.loader import load_plugin
    from tests.textures import test_bitmap, test_checkerboard
    r = Row("checkerboard", "texture")
    for k, d in enumerate(test_checkerboard.CASES):
        texture_case(mi, r, load_plugin(d, "texture"), test_bitmap.both(mi, d)[1],
                     test_checkerboard._uv(4096, k))
    b = Row("bitmap", "texture")
    files = test_bitmap.make_files(tmp)
    uv = test_bitmap.RNG.uniform(-1.5, 2.5, (2, 10_000))  # the tests' first draw after it
    for name in test_bitmap.FILES:
        for raw in (False, True):
            for filt in ("bilinear", "nearest"):
                for wrap in ("repeat", "mirror", "clamp"):
                    d = {"type": "bitmap", "filename": files[name], "filter_type": filt,
                         "wrap_mode": wrap, "raw": raw, "to_uv": test_bitmap.TO_UV}
                    texture_case(mi, b, *test_bitmap.both(mi, d), uv)
    return [r, b] + point_texture_rows(mi, tmp)


def point_texture_rows(mi, tmp) -> list[Row]:
    """``rawconstant`` at random uv, ``volume`` at random points, ``mesh_attribute`` at
    the points random rays hit: the cases of their tests."""
    from gptrace.backend import dr
    from gptrace.loader import load_plugin
    from tests.textures import attribute_meshes, test_mesh_attribute, test_rawconstant, test_volume
    from tests.textures.test_bitmap import interactions
    raw = Row("rawconstant", "texture")
    si, si_mi = interactions(mi, np.random.default_rng(0).random((2, 64)))
    for value in test_rawconstant.VALUES:
        d = {"type": "rawconstant", "value": value}
        ours, theirs = load_plugin(d, "texture"), mi.load_dict(d)
        raw.errs["eval"].add(np.array(ours.eval(si)), np.array(theirs.eval(si_mi)))
        if np.ndim(value) == 0:   # a 3-vector has no eval_1 in either
            raw.errs["eval"].add(np.array(ours.eval_1(si)), np.array(theirs.eval_1(si_mi)))
        raw.cases, raw.lanes = raw.cases + 1, raw.lanes + 64
    vol = Row("volume", "texture")
    si, si_mi = test_volume.points(mi)
    for ours_d, theirs_d in test_volume._cases(mi, tmp):
        ours, theirs = load_plugin(ours_d, "texture"), mi.load_dict(theirs_d)
        vol.errs["eval"].add(np.array(ours.eval(si)), np.array(theirs.eval(si_mi)))
        vol.errs["eval"].add(np.array(ours.eval_1(si)), np.array(theirs.eval_1(si_mi)))
        vol.cases, vol.lanes = vol.cases + 1, vol.lanes + dr.width(si.p)
    attr = Row("mesh_attribute", "texture")
    path = attribute_meshes.grid_mesh(tmp)
    for name in test_mesh_attribute.NAMES + ["vertex_flow"]:
        texture = {"type": "mesh_attribute", "name": name, "scale": 2.0}
        (a, a1), (b, b1), same = test_mesh_attribute.ray_values(mi, path, texture)
        attr.errs["eval"].add(a[:, same], b[:, same])
        attr.errs["eval"].add(a1[same], b1[same])
        attr.cases, attr.lanes = attr.cases + 1, attr.lanes + int(same.sum())
    return [raw, vol, attr]


# --- Emitters ----------------------------------------------------------------------------

def emitter_case(mi, row: Row, ours, theirs, ref_p, samples: bool = True) -> None:
    """``sample_direction`` from the points ``ref_p`` (N, 3) with the same u in the two
    one-emitter scenes; for emitters that rays can reach, gptrace's ``pdf_direction``
    and radiance along Mitsuba's sampled directions against Mitsuba's own. ``samples``
    False: the two draw different points from the same u (a rectangle: two triangles
    here, analytic there), so only densities and radiance are compared."""
    from tests.adapters import (columns, emitter_samples_both, interaction_at,
                                intersect_both, mi_interaction, numpy3, ours_pdf_towards)
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    n = len(ref_p)
    row.cases += 1
    row.lanes += n
    if samples:
        _emitter_samples(row, ds, weight, ds_ref, weight_ref, n)
    if np.all(np.asarray(ds_ref.delta)):
        return  # a delta light: no ray finds it, its pdf and radiance are 0 (tests)
    emitter = theirs.environment() or theirs.emitters()[0]
    d_ref = np.broadcast_to(columns(ds_ref.d), (n, 3))
    pdf_ref = np.broadcast_to(np.asarray(emitter.pdf_direction(mi_interaction(mi, ref_p),
                                                               ds_ref), np.float64), (n,))
    si, si_ref = intersect_both(mi, ours, theirs, ref_p, d_ref)
    if theirs.environment() is not None:
        reach = ~np.asarray(si.valid) & ~np.asarray(si_ref.is_valid())
        pdf = np.asarray(ours.emitters.pdf_direction(interaction_at(ref_p), si))
    else:
        got = ours_pdf_towards(ours, ours.emitters.pdf_direction, ref_p, columns(ds_ref.p))
        reach, pdf = got.found & np.asarray(si_ref.is_valid()), got.pdf
    row.errs["pdf"].add(pdf[reach], pdf_ref[reach])
    Le, Le_ref = numpy3(ours.eval_emitter(si)), columns(emitter.eval(si_ref))
    row.errs["eval"].add(Le[reach], np.broadcast_to(Le_ref, Le.shape)[reach])


def dark_emitter_case(mi, row: Row, ours, theirs, ref_p) -> None:
    """An emitter no camera-side strategy reaches (``directionalarea``): its samples from
    ``ref_p`` (N, 3) with the same u, and the density and radiance of random rays that
    hit its shape, against Mitsuba's."""
    from tests.adapters import (columns, emitter_samples_both, interaction_at,
                                intersect_both, mi_interaction, numpy3, random_rays)
    ds, weight, ds_ref, weight_ref = emitter_samples_both(mi, ours, theirs, ref_p)
    n = len(ref_p)
    row.cases += 1
    row.lanes += n
    _emitter_samples(row, ds, weight, ds_ref, weight_ref, n)
    o, d = random_rays(n, *ours.shapes.bbox())
    si, si_ref = intersect_both(mi, ours, theirs, o, d)
    hit = np.asarray(si.valid) & np.asarray(si_ref.is_valid())
    emitter, it = theirs.emitters()[0], mi_interaction(mi, o)
    pdf_ref = np.asarray(emitter.pdf_direction(it, mi.DirectionSample3f(theirs, si_ref, it)))
    pdf = np.asarray(ours.emitters.pdf_direction(interaction_at(o), si))
    row.errs["pdf"].add(np.broadcast_to(pdf, (n,))[hit], np.broadcast_to(pdf_ref, (n,))[hit])
    Le, Le_ref = numpy3(ours.eval_emitter(si)), columns(emitter.eval(si_ref, si_ref.is_valid()))
    row.errs["eval"].add(Le[hit], np.broadcast_to(Le_ref, Le.shape)[hit])


def _emitter_samples(row: Row, ds, weight, ds_ref, weight_ref, n: int) -> None:
    """Direction, density and weight of the samples drawn with the same u."""
    from tests.adapters import columns, numpy3
    w, w_ref = numpy3(weight), np.broadcast_to(columns(weight_ref), (n, 3))
    lit, lit_ref = np.any(w > 0, axis=1), np.any(w_ref > 0, axis=1)
    d_ref = np.broadcast_to(columns(ds_ref.d), (n, 3))
    row.errs["wo"].add(numpy3(ds.d), d_ref)
    row.errs["sample_pdf"].add(np.asarray(ds.pdf), np.asarray(ds_ref.pdf))
    row.errs["weight"].add(w, w_ref)
    row.differ = max(row.differ, float(np.mean(lit != lit_ref)))


def emitter_rows(mi, tmp) -> list[Row]:
    from gptrace.core.transform import translate
    from tests.adapters import load_both, random_directions
    from tests.lights import (test_area, test_constant, test_directional,
                              test_directionalarea, test_envmap, test_point, test_projector,
                              test_spot, test_sunsky, test_timed_sunsky)
    rows = []
    r = Row("point", "emitter")
    for placement in ({"position": test_point.POSITION.tolist()},
                      {"to_world": translate(test_point.POSITION)}):
        ours, theirs = load_both(mi, {"light": test_point.point(**placement),
                                      "ball": {"type": "sphere", "radius": 0.2}})
        ref_p = random_directions(3000, 1) * np.random.default_rng(2).uniform(0.3, 3, (3000, 1))
        emitter_case(mi, r, ours, theirs, ref_p)
    rows.append(r)
    r = Row("spot", "emitter")
    for cutoff, beam in test_spot.CONES:
        ours, theirs = test_spot.load_pair(mi, test_spot.spot(cutoff, beam))
        emitter_case(mi, r, ours, theirs, test_spot.reference_points(20_000, 5, spread=0.5))
    ours, theirs = test_spot.load_pair(mi, test_spot.spot(35.0, 10.0, texture=dict(test_spot.CHECKER)),
                                       np.diag([6.0, 6.0, 1.0, 1.0]))
    emitter_case(mi, r, ours, theirs, test_spot.reference_points(20_000, 6, spread=2.0))
    rows.append(r)
    r = Row("projector", "emitter")
    slide = test_projector.write_image(tmp)
    for case in test_projector.CASES:
        ours, theirs = load_both(mi, {"light": test_projector.projector(case, slide),
                                      "ball": test_projector.BALL})
        emitter_case(mi, r, ours, theirs, test_projector.reference_points(20_000, 5))
    rows.append(r)
    r = Row("directionalarea", "emitter", note="its samples (all fail), and the radiance "
            "and density of random rays that hit its shape: 0 in both")
    for shape in test_directionalarea.SHAPES:
        ours, theirs = load_both(mi, {"light": test_directionalarea.on(shape)})
        ref_p = np.random.default_rng(1).uniform(-3, 3, (4000, 3))
        dark_emitter_case(mi, r, ours, theirs, ref_p)
    rows.append(r)
    r = Row("directional", "emitter")
    for params, _ in test_directional.PLACEMENTS.values():
        ours, theirs = load_both(mi, {"light": test_directional.light(**params),
                                      "ball": test_directional.BALL, "box": test_directional.BOX})
        rng = np.random.default_rng(3)
        ref_p = (test_directional.BALL["center"]
                 + random_directions(4000, 2) * rng.uniform(0, 6, (4000, 1)))
        emitter_case(mi, r, ours, theirs, ref_p)
    rows.append(r)
    r = Row("area", "emitter")
    for kind, shape in test_area.SHAPES.items():
        ours, theirs = load_both(mi, {"light": test_area.light(shape)})
        emitter_case(mi, r, ours, theirs, test_area.front_points(kind, 3000),
                     samples=kind != "rectangle")
    rows.append(r)
    r = Row("constant", "emitter")
    ours, theirs = load_both(mi, {"env": test_constant.ENV, "ball": test_constant.BALL})
    rng = np.random.default_rng(5)
    emitter_case(mi, r, ours, theirs,
                 [1.0, 0.0, 0.0] + random_directions(3000, 4) * rng.uniform(0, 4, (3000, 1)))
    rows.append(r)
    r = Row("envmap", "emitter")
    maps = test_envmap.make_maps(tmp)
    for name, kw in test_envmap.CASES:
        ours, theirs = load_both(mi, {"env": test_envmap.envmap(maps[name], **kw),
                                      "ball": test_envmap.BALL})
        emitter_case(mi, r, ours, theirs, test_envmap.RNG.uniform(-1.5, 1.5, (20_000, 3)))
    rows.append(r)
    r = Row("sunsky", "emitter", note="eval includes the sun's rim, where a float32 ulp of "
            "the sun's direction moves a ray in or out of the disk (test_sunsky leaves it out)")
    for k, case in enumerate(test_sunsky.CASES):
        ours, theirs = load_both(mi, {"env": test_sunsky.sunsky(**case),
                                      "ball": test_envmap.BALL})
        rng = np.random.default_rng(10 + k)
        emitter_case(mi, r, ours, theirs, rng.uniform(-1.5, 1.5, (20_000, 3)))
    rows.append(r)
    r = Row("timed_sunsky", "emitter", note="each case at one time: the shutter moved so "
            "that time 0, the interactions', falls 10%, 40% and 70% into the period; eval "
            "includes the sun's rim, as sunsky's")
    for k, case in enumerate(test_timed_sunsky.CASES):
        span = case.get("shutter_close", 1.0) - case.get("shutter_open", 0.0)
        for s in (0.1, 0.4, 0.7):
            shutter = {"shutter_open": -s * span, "shutter_close": (1 - s) * span}
            ours, theirs = load_both(mi, {"env": test_timed_sunsky.timed(**{**case, **shutter}),
                                          "ball": test_envmap.BALL})
            rng = np.random.default_rng(20 + k)
            emitter_case(mi, r, ours, theirs, rng.uniform(-1.5, 1.5, (20_000, 3)))
    rows.append(r)
    return rows


# --- The table ---------------------------------------------------------------------------

#: Suite entries that validate a plugin besides those named after it.
SCENES = {"diffuse": ["cbox"], "point": ["point-light"], "area": ["sphere-light", "cbox"],
          "constant": ["constant-env"]}
HEADER = ["plugin", "cases", "lanes", "eval rel / abs", "pdf rel / abs", "sample wo",
          "sample weight rel / abs", "sample pdf rel / abs", "differ"]


def suite_cell(plugin: str, records: dict) -> str:
    """The suite results of the entries that validate ``plugin``, from ``records`` (name
    -> a record of ``summary.json``)."""
    base = plugin.split(" ")[0]
    names = [n for n in records if n == base or n.startswith(base + "-")] + \
        [n for n in SCENES.get(base, []) if n in records]
    out = []
    for n in dict.fromkeys(names):
        rec = records[n]
        if "p_value" not in rec:
            continue
        verdict = "pass" if rec.get("passed") else ("known issue" if rec.get("known_issue")
                                                     else "FAIL")
        out.append(f"{n} {verdict} (p = {rec['p_value']:.2g})")
    return "; ".join(out) or "—"


def table(rows: list[Row], records: dict | None = None, mode: str = "full") -> str:
    """The Markdown table; with ``records``, a column of suite results at ``mode``."""
    header = HEADER + ([f"suite ({mode})"] if records is not None else [])
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        cells = r.cells() + ([suite_cell(r.plugin, records)] if records is not None else [])
        lines.append("| " + " | ".join(cells) + " |")
    notes = [f"* {r.plugin}: {r.note}" for r in rows if r.note]
    return "\n".join(lines + ([""] + notes if notes else []))


def measure(kinds=("bsdf", "texture", "emitter")) -> list[Row]:
    import tempfile
    from pathlib import Path
    mi = mitsuba()
    mi.set_log_level(mi.LogLevel.Error)  # the HDR test images' range warnings
    rows = []
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # HDR test images exceed [0, 1], as the tests say
        if "bsdf" in kinds:
            rows += bsdf_rows(mi)
        if "texture" in kinds:
            rows += texture_rows(mi, Path(tmp))
        if "emitter" in kinds:
            rows += emitter_rows(mi, Path(tmp))
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tests.pointwise",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--kinds", nargs="+", default=["bsdf", "texture", "emitter"],
                    choices=["bsdf", "texture", "emitter"])
    ap.add_argument("--summary", default=None,
                    help="a gptrace validate summary.json (or several, comma-separated) "
                         "for the suite column")
    args = ap.parse_args(argv)
    records, modes = None, []
    if args.summary:
        records = {}
        for path in args.summary.split(","):
            with open(path) as f:
                summary = json.load(f)
            records.update({r["name"]: r for r in summary["scenes"]})
            modes.append(summary.get("meta", {}).get("mode", "full"))
    print(table(measure(args.kinds), records, "/".join(dict.fromkeys(modes)) or "full"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
