"""Render one scene as K independent passes per renderer.

A *side* is one renderer bound to one loaded scene: :class:`GptraceSide` or
:class:`MitsubaSide` (Mitsuba 3, variant ``llvm_ad_rgb``). :func:`render_passes` renders
K passes of n samples per pixel, pass k with its own seed, and keeps every pass image.
Estimates and their uncertainty come from the spread between passes only: passes are
independent and identically distributed whatever the renderer does inside a pass, so
nothing is assumed about either renderer's estimator (filters, sample weights, ...).

Scenes are given as an XML path, a Mitsuba-style dict, or a name: a built-in scene
(``cornell-box``) or a validation scene (``validation/cbox``). Integrators are given as
``None`` (the scene's own), a plugin type name (``"path"``), a plugin dict
(``{"type": "path", "max_depth": 3}``), or, for gptrace only, an integrator object.

``res`` is the number of pixels on the film's short side; the long side follows the
scene's aspect ratio (:func:`fitted_size`). Each side loads the scene as it is, its own
parameters (``$res`` too) left to the file, and then gives the film that size, so that
both sides render the same one (:meth:`gptrace.scene.Scene.resize_film`,
:func:`resize_mitsuba_film`). ``size`` instead gives the film an exact (W, H), that of a
candidate's image (``candidate``), which must have the scene's aspect ratio.

Renderers are named as ``gptrace validate --reference`` names them (:func:`make_side`):
``gptrace``, ``gptrace:VARIANT`` (``spectral``, ``mono``), ``mitsuba`` (variant
``llvm_ad_rgb``), ``mitsuba:VARIANT`` (any installed
variant; a monochrome one's single channel is repeated in all three, and a spectral
one's film develops linear sRGB) and ``stored:DIR`` (``stored_reference``: passes
rendered once and kept, a *fixed* side that renders nothing more).
"""
from __future__ import annotations

import copy
import math
import re
import time
from dataclasses import dataclass, field

import numpy as np

import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)

MITSUBA_VARIANT = "llvm_ad_rgb"


def resolve_scene(scene):
    """An XML path (str) or a dict for ``scene`` (``gptrace.scenes.resolve``)."""
    from gptrace.scenes import resolve
    return resolve(scene)


def fitted_size(size, res: int) -> tuple[int, int]:
    """(width, height) with the aspect ratio of ``size`` = (W, H) and ``res`` pixels on
    its short side, the long side rounded to the nearest pixel (halves up)."""
    W, H = (int(x) for x in size)
    if res < 1:
        raise ValueError(f"res must be >= 1 (got {res})")
    long_ = max(1, math.floor(res * max(W, H) / min(W, H) + 0.5))
    return (long_, res) if W >= H else (res, long_)


def resize_mitsuba_film(mi, sensor, width: int, height: int) -> None:
    """Give the film of the Mitsuba ``sensor`` ``width`` x ``height`` pixels in place.
    Everything else of the sensor stays (medium, filter, sampler, clip planes); a
    ``perspective`` keeps its horizontal field of view (``x_fov``), so the new aspect
    ratio sets its vertical extent, as ``Scene.resize_film`` does in gptrace."""
    p = mi.traverse(sensor)
    p["film.size"] = p["film.crop_size"] = [int(width), int(height)]
    p["film.crop_offset"] = [0, 0]
    p.update()


def target_size(current, res: int | None = None, size=None):
    """The (W, H) to give a film of size ``current``: ``size`` if given (it must have the
    film's aspect ratio, to the pixel), else :func:`fitted_size` for ``res``; None where
    the film keeps its own size."""
    current = tuple(int(x) for x in current)
    if size is not None:
        size = tuple(int(x) for x in size)
        if size == current:
            return None
        if fitted_size(current, min(size)) != size:
            raise ValueError(f"an image of {size[0]}x{size[1]} pixels does not have the "
                             f"aspect ratio of the scene's {current[0]}x{current[1]} film")
        return size
    if res is None:
        return None
    fitted = fitted_size(current, res)
    return None if fitted == current else fitted


def _integrator_dict(spec) -> dict | None:
    if spec is None:
        return None
    if isinstance(spec, str):
        return {"type": spec}
    if isinstance(spec, dict):
        return dict(spec)
    return None


class GptraceSide:
    """gptrace rendering ``scene``; ``integrator`` replaces the scene's own."""

    name = "gptrace"

    def __init__(self, scene, params: dict | None = None, integrator=None,
                 res: int | None = None, size=None, variant: str = "rgb"):
        from gptrace.loader import load_dict, load_file
        src = resolve_scene(scene)
        if variant != "rgb":
            self.name = f"gptrace-{variant}"
        if isinstance(src, dict):
            self.scene = load_dict(copy.deepcopy(src), variant=variant)
        else:
            self.scene = load_file(src, variant=variant, **(params or {}))
        film = self.scene.film
        # A cropped film renders at its own size: its crop window is in its pixels.
        if film.crop_size == film.size:
            size = target_size(film.size, res, size)
            if size is not None:
                self.scene.resize_film(*size)
        self.source = src if isinstance(src, str) else "<dict>"
        d = _integrator_dict(integrator)
        if d is not None:
            self.scene.integrator = load_dict({"type": "scene", "integrator": d},
                                              variant=variant).integrator
        elif integrator is not None:
            self.scene.integrator = integrator
        self.size = tuple(self.scene.film.crop_size)  # (W, H) of the image
        self.mono = getattr(self.scene.film, "pixel_format", "rgb") in ("y", "luminance",
                                                                         "luminance_alpha")

    def render(self, spp: int, seed: int) -> np.ndarray:
        """One independent pass (H, W, 3), float64."""
        from gptrace.render import render
        if not 0 <= seed < 1 << 16:
            raise ValueError(f"gptrace pass seeds must lie in [0, 65535] (got {seed})")
        return np.asarray(render(self.scene, spp=spp, seed=seed, min_passes=1).image,
                          dtype=np.float64)


def mitsuba(variant: str = MITSUBA_VARIANT):
    """The ``mitsuba`` module, in ``variant`` (``llvm_ad_rgb`` by default); a variant
    this build lacks is a ValueError listing those it has."""
    import mitsuba as mi
    if mi.variant() != variant:
        if variant not in mi.variants():
            raise ValueError(f"Mitsuba has no variant {variant!r} (installed: "
                             f"{', '.join(mi.variants())})")
        try:
            mi.set_variant(variant)
        except Exception as e:  # a CUDA variant without a GPU, say
            raise ValueError(f"Mitsuba's variant {variant} cannot be used here: {e}") \
                from None
    return mi


class MitsubaSide:
    """Mitsuba 3 in ``variant`` (``llvm_ad_rgb``) rendering ``scene``; ``integrator`` (a
    type name or a plugin dict) replaces the scene's own. Each load and render first
    selects the side's variant, so sides of two variants can alternate."""

    name = "mitsuba"

    def __init__(self, scene, params: dict | None = None, integrator=None,
                 res: int | None = None, size=None, variant: str = MITSUBA_VARIANT):
        mi = mitsuba(variant)
        self.mi, self.variant = mi, variant
        if variant != MITSUBA_VARIANT:
            self.name = f"mitsuba-{variant}"
        src = resolve_scene(scene)
        if isinstance(src, dict):
            self.scene = mi.load_dict(copy.deepcopy(src))
        else:
            self.scene = mi.load_file(src, **{k: str(v) if not isinstance(v, str) else v
                                               for k, v in (params or {}).items()})
        self.source = src if isinstance(src, str) else "<dict>"
        d = _integrator_dict(integrator)
        if integrator is not None and d is None:
            raise TypeError("the Mitsuba integrator must be a type name or a plugin dict")
        self.integrator = mi.load_dict(d) if d is not None else None
        self.sensor = self.scene.sensors()[0]
        film = self.sensor.film()
        if tuple(film.crop_size()) == tuple(film.size()):
            size = target_size(film.crop_size(), res, size)
            if size is not None:
                resize_mitsuba_film(mi, self.sensor, *size)
        self.size = tuple(int(s) for s in self.sensor.film().crop_size())
        self.mono = "mono" in variant or "pixel_format = y" in str(self.sensor.film())
        # Mitsuba 3.9.1's timed_sunsky reduces over its lanes (dr::any) inside the
        # emitter call, which a symbolic loop or call refuses: it renders wavefront.
        self.wavefront = any(e.class_name() == "TimedSunskyEmitter"
                             for e in self.scene.emitters())

    def render(self, spp: int, seed: int) -> np.ndarray:
        mitsuba(self.variant)
        import drjit as dr
        flags = (dr.JitFlag.SymbolicLoops, dr.JitFlag.SymbolicCalls)
        saved = [dr.flag(f) for f in flags]
        try:
            for f, v in zip(flags, saved):
                dr.set_flag(f, v and not self.wavefront)
            img = self.mi.render(self.scene, sensor=self.sensor, spp=spp, seed=seed,
                                 integrator=self.integrator)
        finally:
            for f, v in zip(flags, saved):
                dr.set_flag(f, v)
        img = np.asarray(img, dtype=np.float64)
        # A luminance film's (or a monochrome variant's) one colour channel, in all
        # three as gptrace records it.
        return np.repeat(img[..., :1], 3, axis=2) if self.mono else img[..., :3]


SIDES = {"gptrace": GptraceSide, "mitsuba": MitsubaSide}
REFERENCES = "gptrace, mitsuba, mitsuba:VARIANT or stored:DIR"


def check_channels(a, b, reference: str) -> None:
    """A monochrome reference side ``b`` (a ``mono`` variant, a luminance film) needs a
    monochrome side ``a``: a monochrome simulation of a coloured scene is not the
    luminance of an RGB one, so no conversion makes the two comparable."""
    if getattr(b, "mono", False) and not getattr(a, "mono", False):
        raise ValueError(f"the reference {reference} renders monochrome, {a.name} RGB: a "
                         "monochrome render of a coloured scene is not the luminance of "
                         "an RGB one, so the renderer under test must render monochrome "
                         "too (a Y channel, or R = G = B)")


def same_renderer(a: str, b: str) -> bool:
    """Whether renderer or side names ``a`` and ``b`` (``mitsuba:VARIANT``, a side's
    ``mitsuba-VARIANT``) are one renderer, two Mitsuba variants included (they draw the
    same samples from one seed), so that their passes need disjoint seeds."""
    return re.split("[:-]", a)[0] == re.split("[:-]", b)[0]


def make_side(renderer: str, scene, params=None, integrator=None, res=None, size=None):
    """A side by renderer name (module docstring: ``gptrace``, ``mitsuba``,
    ``mitsuba:VARIANT``, ``stored:DIR``); ``res``: pixels on the film's short side, the
    scene's aspect ratio kept (None: the scene's own film), or ``size``: (W, H)."""
    kind, sep, arg = renderer.partition(":")
    if kind == "stored" and sep:
        from .stored_reference import StoredSide
        return StoredSide(arg)
    if kind == "mitsuba" and sep:
        return MitsubaSide(scene, params=params, integrator=integrator, res=res, size=size,
                           variant=arg)
    if kind == "gptrace" and sep:
        return GptraceSide(scene, params=params, integrator=integrator, res=res, size=size,
                           variant=arg)
    try:
        cls = SIDES[renderer]
    except KeyError:
        raise ValueError(f"unknown renderer {renderer!r} (expected {REFERENCES})") from None
    return cls(scene, params=params, integrator=integrator, res=res, size=size)


@dataclass
class Passes:
    """K independent pass images of one side: ``images`` (K, H, W, 3) float64."""

    renderer: str
    images: np.ndarray
    spp: int
    seeds: list = field(default_factory=list)
    seconds: float = 0.0
    pass_seconds: list = field(default_factory=list)   # render time of each pass

    @property
    def count(self) -> int:
        return self.images.shape[0]

    @property
    def mean(self) -> np.ndarray:
        """Per-pixel mean over passes, (H, W, 3)."""
        return self.images.mean(axis=0)

    @property
    def stderr(self) -> np.ndarray:
        """Per-pixel standard error of ``mean``: pass-to-pass sample deviation / sqrt(K)."""
        return self.images.std(axis=0, ddof=1) / np.sqrt(self.count)

    def extended(self, more: "Passes") -> "Passes":
        """These passes followed by ``more`` (the same renderer and spp)."""
        if (more.renderer, more.spp) != (self.renderer, self.spp):
            raise ValueError("passes of different renderers or spp do not mix")
        return Passes(self.renderer, np.concatenate([self.images, more.images]), self.spp,
                      self.seeds + more.seeds, self.seconds + more.seconds,
                      self.pass_seconds + more.pass_seconds)


def render_passes(side, passes: int, spp: int, seed: int = 0, minimum: int = 2) -> Passes:
    """Render ``passes`` passes of ``spp`` samples per pixel with seeds ``seed``,
    ``seed + 1``, ...; distinct seeds give independent passes in both renderers.
    ``minimum``: the fewest passes accepted (2 for a spread; 1 when adding to others)."""
    if passes < minimum:
        raise ValueError(f"at least {minimum} passes are needed (got {passes})")
    if spp < 1:
        raise ValueError(f"spp must be >= 1 (got {spp})")
    W, H = side.size
    images = np.empty((passes, H, W, 3))
    t0 = time.perf_counter()
    seeds = [seed + k for k in range(passes)]
    times = []
    for k, s in enumerate(seeds):
        t1 = time.perf_counter()
        img = side.render(spp, s)
        if img.shape != (H, W, 3):
            raise RuntimeError(f"{side.name}: pass image has shape {img.shape}, "
                               f"expected {(H, W, 3)}")
        images[k] = img
        times.append(time.perf_counter() - t1)
    return Passes(side.name, images, spp, seeds, time.perf_counter() - t0, times)
