"""The validation suite: small scenes that each exercise one thing gptrace supports, plus
real scenes by other authors, each with quick (CI) and full settings.

Scene paths are relative to ``scenes/validation/`` unless they start with ``../``, in
which case they are relative to the repository root (the real scenes live outside the
repository, in ``../shared/scenes/``; entries whose file is missing are skipped).
``covers`` lists the plugins an entry is there to test; :func:`plugins_in` reads what a
scene really contains, and the tests check that the claims hold and that every plugin in
the plugin registry is covered.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from gptrace.scenes import HERE as _BUILTIN

from .compare import DEFAULT_ALPHA, DEFAULT_BLOCK

REPO = Path(__file__).resolve().parents[1]
SCENES = _BUILTIN / "validation"  # package data of gptrace.scenes

#: ``res``: pixels on the film's short side, the scene's aspect ratio kept (harness).
QUICK = {"res": 32, "spp": 32, "passes": 16}
FULL = {"res": 64, "spp": 64, "passes": 32}


#: Entries that cannot be validated in a variant, because Mitsuba 3.9.1 cannot render
#: them there (gptrace refuses the first too).
NOT_IN_VARIANTS = {
    "textures-raw": dict.fromkeys(("spectral", "mono"), (
        "its reflectance is a rawconstant 3-vector, which Mitsuba 3.9.1's spectral and mono "
        "variants cannot evaluate either ('eval() is not defined for 3 channels')")),
    **dict.fromkeys(("bitmap-raw-nearest-mirror", "textured-params"), {"spectral": (
        "a raw three-channel bitmap is evaluated as a colour, which Mitsuba 3.9.1's "
        "llvm_ad_spectral refuses at render time (a raw bitmap has no spectrum)")}),
    "ptracer-envmap-path": {"spectral": (
        "with darea = 0 its directionalarea emits rgb 0, and Mitsuba 3.9.1's "
        "llvm_ad_spectral refuses to load the scene (the emission spectrum to sample "
        "wavelengths from has 'no probability mass'); ptracer-envmap keeps the lamp")},
}


@dataclass
class Entry:
    name: str
    scene: str                      # file, see the module docstring
    covers: list
    params: dict = field(default_factory=dict)
    quick: dict = field(default_factory=dict)   # overrides of QUICK
    full: dict = field(default_factory=dict)    # overrides of FULL
    integrator: object = None       # both sides; None: the scene's own
    ref_integrator: object = "same"  # Mitsuba's, where it differs (None: the scene's own)
    block: int = DEFAULT_BLOCK
    known_issue: str | None = None  # a renderer disagreement found and not yet fixed
    full_only: str | None = None    # why the quick suite (CI) leaves it out, unless named
    ref_params: dict = field(default_factory=dict)  # $name overrides for the reference only
    # The variants it cannot be validated in, and why (a variant run skips it): by
    # default its entry in NOT_IN_VARIANTS.
    not_in_variants: dict = field(default_factory=dict)

    def __post_init__(self):
        self.not_in_variants = self.not_in_variants or NOT_IN_VARIANTS.get(self.name, {})

    @property
    def path(self) -> Path:
        if self.scene.startswith("builtin:"):
            from gptrace import scenes
            return scenes.path(self.scene[len("builtin:"):])
        if self.scene.startswith("../"):
            return (REPO / self.scene).resolve()
        return SCENES / self.scene

    @property
    def available(self) -> bool:
        return self.path.is_file()

    def settings(self, mode: str) -> dict:
        """res, spp, passes and the ``$name`` parameters for ``mode`` ('quick'/'full')."""
        base = dict(QUICK if mode == "quick" else FULL)
        base.update(self.quick if mode == "quick" else self.full)
        params = dict(self.params)
        params.update(base.pop("params", {}))
        base["params"] = params
        return base


_CORE = ["path", "perspective", "hdrfilm", "independent", "diffuse"]
_VOLPATH = ["volpath"] + _CORE[1:]
#: What the sensor scenes share (sensors-stage.xml), their sensor aside.
_STAGE = ["path", "hdrfilm", "independent", "diffuse", "box", "rectangle", "cube", "sphere",
          "area", "constant"]

#: Mitsuba 3.9.1's ``direct`` gives each of its n emitter samples of a delta light (the
#: scene's point light) weight 1 instead of 1/n, so with n > 1 it adds that light n
#: times; gptrace averages the samples (integrators/direct.py, docs/validation.md).
_DIRECT_DELTA = ("Mitsuba's direct adds a delta light once per emitter sample (weight 1, "
                 "not 1/n): its image is too bright by (n - 1) times the point light's part")

SUITE: list[Entry] = [
    Entry("cbox", "cbox.xml", _CORE + ["rectangle", "cube", "area", "box"]),
    Entry("builtin-cornell-box", "builtin:cornell-box", _CORE + ["rectangle", "cube", "area", "gaussian"]),
    Entry("sphere-light", "sphere-light.xml", _CORE + ["sphere", "disk", "area", "rectangle", "box"]),
    Entry("point-light", "point-light.xml", _CORE + ["point", "sphere", "cube"]),
    Entry("constant-env", "constant-env.xml", _CORE + ["constant", "sphere", "disk", "area"]),
    Entry("hide-emitters", "constant-env.xml", _CORE + ["constant", "area"],
          params={"hide_emitters": "true"}),
    Entry("twosided", "twosided.xml", _CORE + ["twosided", "rectangle", "area"]),
    Entry("mesh-attribute", "mesh-attribute.xml",
          _CORE + ["mesh_attribute", "ply", "twosided", "rectangle", "area"]),
    Entry("textures-raw", "textures-raw.xml",
          _CORE + ["volume", "rawconstant", "gridvolume", "constvolume", "roughconductor",
                   "rectangle", "sphere", "cube", "area"]),
    Entry("checkerboard", "checkerboard.xml",
          _CORE + ["checkerboard", "rectangle", "sphere", "cube", "disk", "area", "constant",
                   "box"]),
    Entry("mesh-obj", "mesh-obj.xml", _CORE + ["obj"]),
    Entry("mesh-ply", "mesh-ply.xml", _CORE + ["ply"]),
    Entry("mesh-serialized", "mesh-serialized.xml", _CORE + ["serialized"]),
    Entry("cylinder", "cylinder.xml", _CORE + ["cylinder", "rectangle", "area", "twosided", "box"]),
    Entry("merge", "merge.xml", _CORE + ["merge", "obj", "cube", "sphere", "rectangle", "area",
                                         "box"]),
    Entry("ellipsoids", "ellipsoids.xml", _CORE + ["ellipsoids", "rectangle", "area", "box"]),
    Entry("sdfgrid", "sdfgrid.xml",
          _CORE + ["sdfgrid", "roughplastic", "rectangle", "area", "box"]),
    Entry("sdfgrid-medium", "sdfgrid-medium.xml",
          _VOLPATH + ["sdfgrid", "homogeneous", "hg", "dielectric", "spot", "constant",
                      "rectangle", "box"]),
    Entry("linearcurve", "linearcurve.xml",
          _CORE + ["linearcurve", "roughplastic", "rectangle", "area", "box"]),
    Entry("bsplinecurve", "bsplinecurve.xml",
          _CORE + ["bsplinecurve", "roughplastic", "rectangle", "area", "box"]),
    Entry("ellipsoidsmesh", "ellipsoidsmesh.xml",
          _CORE + ["ellipsoidsmesh", "rectangle", "area", "box"]),
    Entry("instances-few", "instances-few.xml",
          _CORE + ["instance", "shapegroup", "obj", "cube", "cylinder", "rectangle", "area",
                   "box"]),
    # Mitsuba 3.9.1 interpolates a vertex attribute on an instance right only where the
    # instance is placed by the identity: its reference moves the coloured instance's
    # turn into the group (the same surface).
    Entry("instances-attributes", "instances-attributes.xml",
          _CORE + ["instance", "shapegroup", "mesh_attribute", "ply", "twosided", "rectangle",
                   "area", "box"],
          ref_params={"turn": "0", "place": "0, 0, 0", "gturn": "40",
                      "gplace": "-0.6, 0.45, 0.3"}),
    # Mitsuba 3.9.1 takes about 20 s per render of 1000 instances on 2 cores, whatever
    # the film and spp: fewer, longer passes.
    Entry("instances", "instances.xml",
          _CORE + ["instance", "shapegroup", "obj", "cube", "rectangle", "area", "box"],
          quick={"spp": 128, "passes": 4}, full={"spp": 256, "passes": 8},
          full_only="its quick run takes 6 minutes, nearly all of them Mitsuba's; "
                    "instances-few covers the same plugins"),
    *[Entry(glass, f"{glass}.xml", _CORE + [glass, "checkerboard", "sphere", "rectangle",
                                            "area", "constant", "box"])
      for glass in ("dielectric", "thindielectric")],
    *[Entry(f"roughdielectric-{d}", "roughdielectric.xml",
            _CORE + ["roughdielectric", "checkerboard", "sphere", "rectangle", "area",
                     "constant", "box"], params={"distribution": d})
      for d in ("beckmann", "ggx")],
] + [
    Entry(f"max-depth-{d if d > 0 else 'unbounded'}", "rect-light.xml",
          _CORE + ["rectangle", "cube", "area"], params={"max_depth": d})
    for d in (1, 2, 3, -1)
] + [
    Entry(f"filter-{f}", "filters.xml", _CORE + [f, "sphere", "rectangle", "area"],
          params={"filter": f})
    for f in ("box", "tent", "gaussian", "mitchell", "catmullrom", "lanczos")
] + [
    # A cropped film renders at its own size (the harness does not refit it).
    Entry("film-crop", "crop.xml", _CORE + ["gaussian", "sphere", "rectangle", "area"]),
] + [
    # fov.xml's 48 x 32 film at full settings too, the size their full results are from.
    Entry(f"fov-{a}", "fov.xml", _CORE + ["cube", "sphere"], params={"fov_axis": a},
          full={"res": 32})
    for a in ("x", "y", "diagonal", "smaller", "larger")
] + [
    # Mitsuba's thinlens does not follow a film resized after loading (its
    # parameters_changed is a TODO in 3.9.1): full settings keep the scene's 48 x 32.
    Entry("thinlens", "thinlens.xml", _STAGE + ["thinlens"], full={"res": 32}),
    Entry("orthographic", "orthographic.xml", _STAGE + ["orthographic"]),
    # One pixel per meter: many samples per pass instead of many pixels.
    Entry("meters", "meters.xml", _STAGE + ["batch", "radiancemeter", "irradiancemeter"],
          quick={"res": 1, "spp": 1024}, full={"res": 1, "spp": 4096}),
    Entry("distant", "distant.xml", _STAGE + ["distant"],
          quick={"res": 1, "spp": 1024}, full={"res": 1, "spp": 4096}),
    # Most of its light is the small lamp's, seen through half a shadow: noisy.
    Entry("irradiancemeter", "irradiancemeter.xml", _STAGE + ["irradiancemeter"],
          quick={"res": 1, "spp": 16384}, full={"res": 1, "spp": 65536}),
] + [
    Entry("emitter-default-bsdf", "emitter-default-bsdf.xml",
          _CORE + ["sphere", "rectangle", "cube", "area", "constant"]),
    Entry("conductor", "conductor.xml",
          _CORE + ["conductor", "checkerboard", "sphere", "rectangle", "area", "constant"]),
] + [
    Entry(f"roughconductor-{d}{'' if vis else '-all-normals'}", "roughconductor.xml",
          _CORE + ["roughconductor", "checkerboard", "sphere", "rectangle", "area", "constant"],
          params={"distribution": d, "sample_visible": "true" if vis else "false"})
    for d, vis in (("beckmann", True), ("ggx", True), ("ggx", False))
] + [
    Entry("spot", "spot.xml", _CORE + ["spot", "checkerboard", "rectangle", "sphere", "cube"]),
    Entry("directional", "directional.xml",
          _CORE + ["directional", "constant", "area", "disk", "sphere", "cube", "rectangle"]),
    # Projected images and colours (delta lights), with path and with volpath's
    # emitter sampling; directional area lights, which no camera-side estimator sees.
    *[Entry(name, "projector.xml", [integrator, "perspective", "hdrfilm", "independent",
                                    "diffuse", "projector", "bitmap", "constant", "rectangle",
                                    "sphere", "cube", "box"], params={"integrator": integrator})
      for name, integrator in (("projector", "path"), ("projector-volpath", "volpath"))],
    *[Entry(name, "directionalarea.xml",
            _CORE + ["directionalarea", "area", "point", "rectangle", "sphere", "box"],
            params=params)
      for name, params in (("directionalarea", {}),
                           ("directionalarea-hide-emitters", {"hide_emitters": "true"}))],
    *[Entry(name, "directional.xml",
            ["volpath", "perspective", "hdrfilm", "independent", "diffuse", "directional",
             "constant", "area", "disk", "sphere", "cube", "rectangle"],
            params={"integrator": "volpath", **params})
      for name, params in (("volpath", {"rr_depth": 1}),
                           ("volpath-hide-emitters", {"hide_emitters": "true"}))],
    *[Entry(name, "direct.xml",
            ["direct", "perspective", "hdrfilm", "independent", "diffuse", "constant",
             "point", "area", "rectangle", "sphere", "cube"],
            params=params, integrator=integrator, known_issue=issue)
      for name, params, integrator, issue in (
          ("direct", {}, None, None),
          ("direct-emitter-4-bsdf-1", {"emitter_samples": 4}, None, _DIRECT_DELTA),
          ("direct-emitter-1-bsdf-4", {"bsdf_samples": 4}, None, None),
          ("direct-bsdf-only", {"emitter_samples": 0}, None, None),
          ("direct-emitter-only", {"bsdf_samples": 0}, None, None),
          ("direct-hide-emitters", {"hide_emitters": "true"}, None, None),
          ("direct-shading-samples-3", {}, {"type": "direct", "shading_samples": 3},
           _DIRECT_DELTA))],
    Entry("plastic", "plastic.xml", ["path", "perspective", "hdrfilm", "independent", "plastic",
                                     "checkerboard", "rectangle", "sphere", "area", "constant",
                                     "box"]),
    *[Entry(f"roughplastic-{d}{'-nonlinear' if nl else ''}", "roughplastic.xml",
            _CORE + ["roughplastic", "rectangle", "sphere", "area", "constant", "box"],
            params={"distribution": d, "nonlinear": "true" if nl else "false"})
      for d, nl in (("beckmann", False), ("ggx", False), ("ggx", True))],
    *[Entry(name, f"{name}.xml", _CORE + [name, "checkerboard", "sphere", "rectangle", "area",
                                          "constant", "box"])
      for name in ("principled", "principledthin")],
    *[Entry(name, "bitmap.xml",
            _CORE + ["bitmap", "rectangle", "sphere", "cube", "area", "constant", "box"],
            params=params)
      for name, params in (("bitmap", {}),
                           ("bitmap-raw-nearest-mirror",
                            {"raw": "true", "filter": "nearest", "wrap": "mirror"}))],
    *[Entry(name, "envmap.xml", _CORE + ["envmap", "disk", "sphere", "box"], params=params)
      for name, params in (("envmap-exr", {}),
                           ("envmap-hdr", {"envmap": "images/sky.hdr"}),
                           ("envmap-mis-compensation", {"mis_compensation": "true"}))],
    # The Hosek-Wilkie sky and sun of a date and place: a uniform sun disk, and the
    # limb-darkened one widened to 3 degrees in a hazier sky.
    *[Entry(name, "sunsky.xml", _CORE + ["sunsky", "roughconductor", "disk", "sphere", "cube",
                                        "box"], params=params)
      for name, params in (("sunsky", {}),
                           ("sunsky-complex", {"complex_sun": "true", "sun_aperture": 3,
                                               "turbidity": 7.5}))],
    # The same sky over ten days of May, each path at its own time of the sensor's
    # open shutter (timed_sunsky).
    Entry("timed_sunsky", "timed_sunsky.xml", _CORE + ["timed_sunsky", "roughconductor",
                                                       "disk", "sphere", "cube", "box"]),
    *[Entry(name, "null.xml", _CORE + ["null", "sphere", "cube", "rectangle", "area",
                                       "constant", "box"], params=params)
      for name, params in (("null", {}), ("null-hide-emitters", {"hide_emitters": "true"}))],
    Entry("null-emitter-no-env", "null-emitter.xml", _CORE + ["null", "sphere", "rectangle",
                                                              "area", "box"]),
    Entry("mask", "mask.xml", _CORE + ["mask", "twosided", "checkerboard", "roughconductor",
                                       "rectangle", "sphere", "cube", "area", "constant", "box"]),
    Entry("hair", "hair.xml", _CORE + ["hair", "cylinder", "rectangle", "area", "constant",
                                       "box"]),
    Entry("measured", "measured.xml", _CORE + ["measured", "twosided", "sphere", "rectangle",
                                               "area", "constant", "box"],
          quick={"passes": 4}),
    # Issue 20: the parameters Mitsuba reads as textures, textured together.
    Entry("textured-params", "textured-params.xml",
          _CORE + ["roughconductor", "roughdielectric", "roughplastic", "principled",
                   "principledthin", "blendbsdf", "mask", "checkerboard", "bitmap",
                   "rectangle", "sphere", "area", "constant", "box"]),
    Entry("blendbsdf", "blendbsdf.xml",
          _CORE + ["blendbsdf", "checkerboard", "roughconductor", "roughplastic", "rectangle",
                   "sphere", "area", "constant", "box"]),
    Entry("blendbsdf-delta", "blendbsdf-delta.xml",
          _CORE + ["blendbsdf", "conductor", "plastic", "roughconductor", "checkerboard",
                   "rectangle", "sphere", "cube", "area", "constant", "box"],
          known_issue="Mitsuba's blendbsdf gives a delta-lobe sample the other BSDF's density "
                      "and value at that direction too, which biases delta lobes (white "
                      "furnace: mirror/diffuse blend 0.688 for the exact 0.75); gptrace "
                      "weighs it unbiased (materials/blendbsdf.py)"),
    *[Entry(name, f"{name}.xml", _CORE + [name, "bitmap", "roughconductor", "rectangle",
                                          "sphere", "area", "constant", "box"])
      for name in ("normalmap", "bumpmap")],
    # gptrace with the scene's $sampler against Mitsuba's independent sampler, with
    # sample_count equal to the samples per pass (orthogonal: p^2 of them).
    *[Entry(f"sampler-{s}", "samplers.xml",
            ["path", "perspective", "hdrfilm", s, "diffuse", "roughconductor", "checkerboard",
             "rectangle", "sphere", "area", "box"],
            params={"sampler": s}, ref_params={"sampler": "independent"},
            quick={"spp": q, "params": {"spp": q}}, full={"spp": f, "params": {"spp": f}})
      for s, q, f in (("stratified", 32, 64), ("multijitter", 32, 64), ("orthogonal", 25, 49),
                      ("ldsampler", 32, 64), ("sobol", 32, 64), ("zsobol", 32, 64),
                      ("halton", 32, 64))],
    # The teaching ladder of integrators, each against the Mitsuba integrator with the
    # same expectation on the scene (integrators/randomwalk.py, path_bsdf.py, ...).
    *[Entry(name, scene, _CORE[1:] + [integrator["type"]] + plugins, integrator=integrator,
            ref_integrator=ref)
      for name, scene, plugins, integrator, ref in (
          ("randomwalk", "constant-env.xml", ["constant", "sphere", "disk", "area"],
           {"type": "randomwalk"}, {"type": "path"}),
          ("randomwalk-cosine", "constant-env.xml", ["constant", "sphere", "disk", "area"],
           {"type": "randomwalk", "sampling": "cosine"}, {"type": "path"}),
          ("path-bsdf", "rect-light.xml", ["rectangle", "cube", "area"],
           {"type": "path_bsdf"}, {"type": "path"}),
          # Light tracing splatted to the film: against Mitsuba's ptracer, and against
          # path, which has the same expectation (the statistical check of the splats).
          ("ptracer", "rect-light.xml", ["rectangle", "cube", "area", "box"],
           {"type": "ptracer"}, "same"),
          ("ptracer-path", "rect-light.xml", ["rectangle", "cube", "area", "box"],
           {"type": "ptracer", "max_depth": 4}, {"type": "path", "max_depth": 4}),
          ("ptracer-point", "point-light.xml", ["point", "sphere", "cube", "rectangle"],
           {"type": "ptracer"}, "same"),
          ("path-bsdf-dielectric", "dielectric.xml",
           ["dielectric", "checkerboard", "sphere", "rectangle", "area", "constant"],
           {"type": "path_bsdf", "max_depth": 10}, {"type": "path", "max_depth": 10}),
          ("path-nee", "direct.xml", ["constant", "point", "area", "rectangle", "sphere",
                                      "cube"],
           {"type": "path_nee"}, {"type": "path"}),
          ("path-nee-dielectric", "dielectric.xml",
           ["dielectric", "checkerboard", "sphere", "rectangle", "area", "constant"],
           {"type": "path_nee", "max_depth": 10}, {"type": "path", "max_depth": 10}),
          ("direct-ris", "direct.xml", ["constant", "point", "area", "rectangle", "sphere",
                                        "cube"],
           {"type": "direct_ris"}, {"type": "direct", "emitter_samples": 1,
                                    "bsdf_samples": 0}),
          ("direct-ris-hide-emitters", "direct.xml", ["constant", "point", "area", "sphere"],
           {"type": "direct_ris", "M": 3, "hide_emitters": True},
           {"type": "direct", "emitter_samples": 1, "bsdf_samples": 0,
            "hide_emitters": True}),
          ("ao", "ao.xml", ["twosided", "constant", "rectangle", "cube", "sphere", "obj"],
           {"type": "ao", "shading_samples": 2}, None),
          ("depth", "sphere-light.xml", ["sphere", "cube", "disk", "rectangle"],
           {"type": "depth"}, "same"),
          ("aov", "point-light.xml", ["point", "sphere", "cube", "rectangle"],
           {"type": "aov", "aovs": "dd:depth,nn:sh_normal", "image": {"type": "path"}},
           "same"))],
    # Light tracing with every emitter that has sample_ray, BSDFs in importance mode and
    # the thin lens: against Mitsuba's ptracer, and against path where no delta light
    # makes a caustic that only light paths find (integrators/ptracer.py).
    *[Entry(name, f"{scene}.xml", ["ptracer", "hdrfilm", "independent", "diffuse", "box"]
            + plugins, integrator={"type": "ptracer"}, ref_integrator=ref, params=params)
      for name, scene, plugins, ref, params in (
          ("ptracer-lights", "ptracer-lights",
           ["perspective", "spot", "directional", "projector", "bitmap", "roughconductor",
            "dielectric", "plastic", "sphere", "cube", "rectangle"], "same", {}),
          ("ptracer-projector", "ptracer-projector",
           ["perspective", "projector", "bitmap", "roughconductor", "sphere", "rectangle"],
           "same", {}),
          ("ptracer-projector-nearest", "ptracer-projector", ["projector", "bitmap"],
           "same", {"filter": "nearest"}),
          ("ptracer-projector-path", "ptracer-projector", ["projector", "bitmap"],
           {"type": "path"}, {}),
          ("ptracer-glass", "ptracer-glass",
           ["thinlens", "area", "constant", "dielectric", "roughdielectric",
            "roughconductor", "sphere", "cube", "rectangle"], "same", {}),
          ("ptracer-glass-path", "ptracer-glass",
           ["thinlens", "area", "constant", "roughdielectric", "roughconductor"],
           {"type": "path"}, {"glass": "rough"}),
          ("ptracer-envmap", "ptracer-envmap",
           ["perspective", "envmap", "directionalarea", "disk", "roughplastic", "principled",
            "sphere", "rectangle"], "same", {}),
          ("ptracer-envmap-path", "ptracer-envmap",
           ["perspective", "envmap", "principled", "roughplastic"], {"type": "path"},
           {"darea": 0}),
          # The shading-normal correction, and the light leaks it drops (not path's).
          ("ptracer-normalmap", "normalmap",
           ["perspective", "normalmap", "bitmap", "roughconductor", "rectangle", "sphere",
            "area", "constant"], "same", {}))],
    # A batch's light paths connect to one of its sensors (reservoir sampling, Mitsuba's);
    # the film keeps its size (Mitsuba's batch does not resize its sensors' films).
    Entry("ptracer-batch", "ptracer-batch.xml",
          ["ptracer", "batch", "perspective", "thinlens", "hdrfilm", "independent", "diffuse",
           "box", "rectangle", "cube", "area"], integrator={"type": "ptracer"},
          quick={"params": {"res": 32, "width": 64}},
          full={"params": {"res": 64, "width": 128}}),
    # moment's image is its first nested integrator's radiance (path, not direct).
    Entry("moment", "moment.xml", _CORE + ["moment", "direct", "constant", "sphere", "disk",
                                           "area", "box"]),
    # Participating media with volpath (gptrace/media, gptrace/phase, gptrace/volumes).
    *[Entry(name, f"{scene}.xml", _VOLPATH + plugins, params=params)
      for name, scene, plugins, params in (
          ("medium-homogeneous", "medium-homogeneous",
           ["homogeneous", "hg", "rayleigh", "null", "sphere", "cube", "rectangle", "area",
            "constant"], {}),
          ("medium-homogeneous-hide-emitters", "medium-homogeneous",
           ["homogeneous", "null", "area", "constant"], {"hide_emitters": "true"}),
          ("medium-homogeneous-max-depth-3", "medium-homogeneous",
           ["homogeneous", "null", "area", "constant"], {"max_depth": 3}),
          ("medium-chromatic", "medium-chromatic",
           ["homogeneous", "isotropic", "thindielectric", "mask", "point", "constant", "cube",
            "sphere", "rectangle"], {}),
          ("medium-grid", "medium-grid",
           ["heterogeneous", "gridvolume", "constvolume", "hg", "null", "cube", "rectangle",
            "area", "constant"], {}),
          ("medium-grid-nearest", "medium-grid", ["heterogeneous", "gridvolume"],
           {"filter_type": "nearest"}),
          ("medium-dielectric", "medium-dielectric",
           ["homogeneous", "hg", "dielectric", "spot", "constant", "sphere", "rectangle"], {}),
          ("medium-dielectric-no-nee", "medium-dielectric", ["homogeneous", "dielectric"],
           {"sample_emitters": "false"}),
          ("medium-sensor", "medium-sensor",
           ["homogeneous", "null", "sphere", "rectangle", "area", "constant"], {}),
          ("medium-tabphase", "medium-tabphase",
           ["homogeneous", "tabphase", "null", "sphere", "cube", "rectangle", "area",
            "constant"], {}),
          ("medium-blendphase", "medium-blendphase",
           ["homogeneous", "blendphase", "gridvolume", "hg", "tabphase", "isotropic", "null",
            "area", "constant"], {}),
          ("medium-blendphase-no-nee", "medium-blendphase", ["homogeneous", "blendphase"],
           {"sample_emitters": "false"}),
          # Single scattering seen along -z: Mitsuba samples SGGX normals right there.
          ("medium-sggx-single", "medium-sggx",
           ["heterogeneous", "sggx", "gridvolume", "null", "cube", "rectangle", "area",
            "constant", "orthographic"], {"max_depth": 2}))],
    Entry("medium-sggx", "medium-sggx.xml", ["volpath", "heterogeneous", "sggx", "gridvolume"],
          full_only="a known issue of Mitsuba's whose quick run takes 10 s; sggx is "
                    "validated in the quick suite by medium-sggx-single",
          known_issue="Mitsuba 3.9.1's sggx samples normals from R S R^T, not R^T S R (R: the "
                      "frame of wi), so its samples follow its density only for wi = +-z "
                      "(white furnace: Mitsuba 0.971 for the exact 1, gptrace 1.0002); "
                      "gptrace samples as Heitz et al. 2015 (gptrace/phase/sggx.py)"),
    # volpathmis (spectral MIS) on the same media, against Mitsuba's volpathmis.
    *[Entry(name, f"{scene}.xml", ["volpathmis"] + plugins,
            integrator={"type": "volpathmis", **options})
      for name, scene, plugins, options in (
          ("volpathmis-chromatic", "medium-chromatic",
           ["homogeneous", "isotropic", "thindielectric", "mask", "point", "constant"], {}),
          ("volpathmis-homogeneous-hide-emitters", "medium-homogeneous",
           ["homogeneous", "hg", "null", "area", "constant"], {"hide_emitters": True}),
          ("volpathmis-grid", "medium-grid",
           ["heterogeneous", "gridvolume", "constvolume", "hg", "null", "area"], {}),
          ("volpathmis-sensor", "medium-sensor", ["homogeneous", "null", "area"], {}))],
    # Real scenes: films of 683 x 512 (mi-matpreview), 960 x 540 (lajolla), 768 x 512
    # (veach-mis), 960 x 720 (normalmap), the others square; res pixels on the short side.
    Entry("mi-cbox", "../shared/scenes/mi-cbox/scenes/cbox/cbox.xml",
          _CORE + ["obj", "area", "gaussian"]),
    Entry("mi-matpreview", "../shared/scenes/mi-matpreview/scenes/matpreview/matpreview.xml",
          _CORE + ["serialized", "envmap", "plastic", "checkerboard"]),
    Entry("lajolla-blender-test", "../shared/scenes/lajolla-blender-test/scenes/test/untitled.xml",
          ["path", "perspective", "hdrfilm", "independent", "principled", "twosided", "null",
           "ply", "rectangle", "area", "envmap"]),
    Entry("bitterli-cornell-box", "../shared/scenes/bitterli-cornell-box/scenes/cornell-box/scene.xml",
          _CORE + ["twosided", "rectangle", "cube", "area", "tent"],
          params={"integrator": "path"}),
    Entry("mi-docs-veach-mis", "../shared/scenes/mi-docs-veach-mis/docs/scenes/integrator_direct_both.xml",
          ["direct", "perspective", "hdrfilm", "independent", "gaussian", "sphere", "obj",
           "area", "diffuse", "roughplastic"]),
    Entry("mi-tut-teapot", "../shared/scenes/mi-tut-teapot/scenes/simple.xml",
          ["direct", "perspective", "hdrfilm", "independent", "box", "ply", "point",
           "diffuse"]),
    Entry("mi-docs-normalmap", "../shared/scenes/mi-docs-normalmap/docs/scenes/bsdf_normalmap_with.xml",
          _CORE + ["gaussian", "serialized", "normalmap", "bitmap", "roughplastic", "envmap",
                   "checkerboard"]),
    # Mitsuba's own render tests of media (tests/scenes/participating_media), each
    # integrator inside moment as its test harness runs them; the image compared is
    # the radiance, moment's first moment. Its harness renders the volpath scenes with
    # volpathmis too ($integrator; test_renders.py INTEGRATOR_MAPPING).
    *[Entry(f"mi-tests-media-{scene}{suffix}",
            f"../shared/scenes/mi-tests-media/tests/scenes/participating_media/test_{scene}.xml",
            ["moment", integrator, "perspective", "hdrfilm", "independent", "box", "obj",
             "envmap", "isotropic"] + plugins,
            params={"integrator": integrator} if suffix else {},
            full_only=("volpathmis on the grid of the volpath entry before it, 13 s a quick "
                       "run; volpathmis-grid validates it in the quick suite")
            if scene.startswith("hetero") and suffix else None)
      for scene, suffix, integrator, plugins in (
          ("homo_dielectric_envmap_volpath", "", "volpath", ["homogeneous", "dielectric"]),
          ("homo_dielectric_envmap_volpath", "-volpathmis", "volpathmis",
           ["homogeneous", "dielectric"]),
          ("hetero_sigmat_volpath", "", "volpath",
           ["heterogeneous", "gridvolume", "null", "diffuse", "checkerboard"]),
          ("hetero_sigmat_volpath", "-volpathmis", "volpathmis",
           ["heterogeneous", "gridvolume", "null", "diffuse", "checkerboard"]),
          ("homo_spectral_sigmat_volpathmis", "", "volpathmis",
           ["homogeneous", "null", "diffuse", "checkerboard"]))],
]
BY_NAME = {e.name: e for e in SUITE}


def plugins_in(entry: Entry, mode: str = "quick") -> set[str]:
    """The plugin types the scene of ``entry`` uses (parsed by gptrace's XML reader),
    with the defaults the loader fills in (path, perspective, hdrfilm, independent,
    gaussian, diffuse)."""
    from gptrace import registry
    from gptrace.readers.xml import load_xml

    d = load_xml(str(entry.path), **entry.settings(mode)["params"])
    found = set()

    def visit(x):
        if isinstance(x, dict):
            t = x.get("type")
            if isinstance(t, str) and registry.kind_of(t) is not None:
                found.add(t)
            for k, v in x.items():
                if not k.startswith("__"):
                    visit(v)

    visit(d)
    if isinstance(entry.integrator, (str, dict)):  # replaces the scene's own in gptrace
        found.add(entry.integrator if isinstance(entry.integrator, str)
                  else entry.integrator["type"])
    sensors = [v for v in d.values() if isinstance(v, dict) and v.get("type") == "perspective"]
    found |= {"perspective", "independent", "hdrfilm"}
    if not any(isinstance(v, dict) and registry.kind_of(v.get("type")) == "integrator"
               for v in d.values()):
        found.add("path")
    if sensors and "rfilter" not in sensors[0].get("film", {}):
        found.add("gaussian")
    return found


def selected(names=None, mode: str = "full") -> list[Entry]:
    """Entries by name; with no ``names``, all of them, less the ``full_only`` ones in
    quick mode. Unknown names raise KeyError."""
    if not names:
        return [e for e in SUITE if mode == "full" or not e.full_only]
    missing = [n for n in names if n not in BY_NAME]
    if missing:
        raise KeyError(f"unknown suite scene(s) {', '.join(missing)}; "
                       f"known: {', '.join(BY_NAME)}")
    return [BY_NAME[n] for n in names]


def run_entry(entry: Entry, mode: str = "quick", alpha: float = DEFAULT_ALPHA, seed: int = 0,
              integrator=None, ref_integrator="same", renderer: str = "gptrace",
              reference: str = "mitsuba", candidate=None, timeout=None, **overrides):
    """Validate one entry (``renderer``, gptrace by default, or a ``candidate``: a
    command template or a callable, ``validate.validate_renderer``, against
    ``reference``); ``overrides`` replace settings (res, spp, passes, block). A candidate
    renders the entry's scene file with its integrator, so an entry that sets another
    is a ValueError."""
    from .validate import validate, validate_renderer
    s = entry.settings(mode)
    s.update({k: v for k, v in overrides.items() if v is not None})
    tested = integrator if integrator is not None else entry.integrator
    if integrator is None and ref_integrator == "same":
        ref_integrator = entry.ref_integrator
        both = (renderer, reference)
        if all(r.startswith("mitsuba") for r in both) and ref_integrator != "same":
            # Mitsuba against Mitsuba: both sides get the entry's Mitsuba integrator
            # (None: the scene's own).
            tested = ref_integrator
    ref_params = {**s["params"], **entry.ref_params} if entry.ref_params else None
    kw = dict(ref_params=ref_params, res=s["res"], spp=s["spp"], passes=s["passes"],
              block=s.get("block", entry.block), alpha=alpha, seed=seed, name=entry.name,
              reference=reference)
    if candidate is not None:
        if not_for_candidates(entry):
            raise ValueError(f"{entry.name}: {not_for_candidates(entry)}")
        return validate_renderer(str(entry.path), candidate, params=s["params"],
                                 ref_integrator=None if ref_integrator == "same"
                                 else ref_integrator, sequential=False, timeout=timeout,
                                 **kw)
    return validate(str(entry.path), integrator=tested, ref_integrator=ref_integrator,
                    params=s["params"], renderer=renderer, **kw)


def not_for_candidates(entry: Entry) -> str | None:
    """Why a candidate renderer cannot be validated on ``entry`` (None: it can)."""
    if entry.integrator is not None:
        return (f"sets its integrator ({entry.integrator}), which a candidate command "
                "cannot be given")
    return None


def suite_passed(records: list[dict]) -> bool:
    """Whether every validated entry without a known issue passed (an entry a
    candidate could not render, with an ``error``, did not)."""
    return all((r.get("passed", True) and "error" not in r) or r.get("known_issue")
               for r in records)


def run_suite(mode: str = "quick", names=None, outdir=None, alpha: float = DEFAULT_ALPHA,
              seed: int = 0, log=None, **overrides) -> list[dict]:
    """Validate every selected entry; returns their records (skipped entries included,
    with a ``skipped`` reason). With ``outdir``, writes each scene's report and the
    suite's ``summary.json`` / ``index.html``."""
    from gptrace.errors import SceneError, VariantError

    from . import report
    records = []
    t0 = time.perf_counter()

    def skip(e, why):
        records.append({"name": e.name, "skipped": why})
        if log:
            log(f"{e.name:24s} skipped ({why})")

    renderer = overrides.get("renderer", "gptrace")
    tested_variant = renderer.split(":", 1)[1] if renderer.startswith("gptrace:") else "rgb"
    for e in selected(names, mode):
        why = (f"scene file not found: {e.scene}" if not e.available else
               e.not_in_variants.get(tested_variant) or
               (not_for_candidates(e) if overrides.get("candidate") is not None else None))
        if why:
            skip(e, why)
            continue
        try:
            v = run_entry(e, mode, alpha, seed, **overrides)
        except VariantError as x:
            # A plugin gptrace does not render in the variant under test yet (its
            # ``variants``): not a disagreement, so the entry is skipped, by the
            # loader's words.
            skip(e, f"not in the variant: {x}")
            continue
        except (RuntimeError, SceneError, ValueError) as x:
            # A candidate or another renderer that cannot render one scene (a plugin
            # it lacks) fails that scene only; gptrace's errors still end the run.
            if overrides.get("candidate") is None and \
                    overrides.get("renderer", "gptrace") == "gptrace":
                raise
            records.append({"name": e.name, "error": str(x)})
            if log:
                log(f"{e.name:24s} error: {x}")
            continue
        rec = report.write_scene(v, outdir) if outdir else v.record()
        if e.known_issue:
            rec["known_issue"] = e.known_issue
        records.append(rec)
        if log:
            verdict = "pass" if v.passed else ("FAIL (known issue)" if e.known_issue else "FAIL")
            log(f"{e.name:24s} {verdict}  p={rec['p_value']:.3g}  "
                f"rel.diff {rec['rel_diff']:+.3%} ± {rec['rel_ci99']:.3%}  "
                f"max|t| {rec['max_abs_t']:.2f}  rejected {rec['rejected_blocks']}  "
                f"{v.seconds:.1f} s")
    if outdir:
        report.write_index(records, outdir, {"mode": mode, "alpha": alpha, "seed": seed,
                                             "seconds": time.perf_counter() - t0})
    return records
