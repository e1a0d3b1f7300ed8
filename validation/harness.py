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
"""
from __future__ import annotations

import copy
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)

MITSUBA_VARIANT = "llvm_ad_rgb"
#: Parameter names that set the film size, in the order they are tried by ``res=``.
RES_PARAMS = ("res", "resx", "resy", "width", "height")


def resolve_scene(scene):
    """An XML path (str) or a dict for ``scene`` (``gptrace.scenes.resolve``)."""
    from gptrace.scenes import resolve
    return resolve(scene)


def declared_params(path: str) -> set[str]:
    """Names of the ``<default>`` parameters declared in the scene file ``path``."""
    text = Path(path).read_text(encoding="utf-8", errors="replace")
    return set(re.findall(r"<default\s+name\s*=\s*[\"']([^\"']+)[\"']", text))


def scene_params(scene, params: dict | None = None, res: int | None = None) -> dict:
    """The ``$name`` parameters for loading ``scene`` (a path): ``params``, plus ``res``
    written into every film-size parameter the file declares (res, resx, resy, width,
    height) that ``params`` does not set already."""
    out = dict(params or {})
    if res is not None and isinstance(scene, str):
        names = [n for n in RES_PARAMS if n in declared_params(scene)]
        if not names:
            raise ValueError(f"{scene}: declares none of {', '.join(RES_PARAMS)}; "
                             "cannot override the resolution")
        for n in names:
            out.setdefault(n, res)
    return out


def _dict_with_res(scene: dict, res: int | None) -> dict:
    scene = copy.deepcopy(scene)
    if res is None:
        return scene
    for v in scene.values():
        if isinstance(v, dict) and v.get("type") in ("perspective",):
            film = v.setdefault("film", {"type": "hdrfilm"})
            film["width"] = film["height"] = int(res)
    return scene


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
                 res: int | None = None):
        from gptrace.loader import load_dict, load_file
        src = resolve_scene(scene)
        if isinstance(src, dict):
            self.scene = load_dict(_dict_with_res(src, res))
        else:
            self.scene = load_file(src, **scene_params(src, params, res))
        self.source = src if isinstance(src, str) else "<dict>"
        d = _integrator_dict(integrator)
        if d is not None:
            self.scene.integrator = load_dict({"type": "scene", "integrator": d}).integrator
        elif integrator is not None:
            self.scene.integrator = integrator
        self.size = tuple(self.scene.film.size)  # (W, H)

    def render(self, spp: int, seed: int) -> np.ndarray:
        """One independent pass (H, W, 3), float64."""
        from gptrace.render import render
        if not 0 <= seed < 1 << 16:
            raise ValueError(f"gptrace pass seeds must lie in [0, 65535] (got {seed})")
        return np.asarray(render(self.scene, spp=spp, seed=seed, min_passes=1).image,
                          dtype=np.float64)


def mitsuba():
    """The ``mitsuba`` module, in the ``llvm_ad_rgb`` variant."""
    import mitsuba as mi
    if mi.variant() != MITSUBA_VARIANT:
        mi.set_variant(MITSUBA_VARIANT)
    return mi


class MitsubaSide:
    """Mitsuba 3 (``llvm_ad_rgb``) rendering ``scene``; ``integrator`` (a type name or a
    plugin dict) replaces the scene's own."""

    name = "mitsuba"

    def __init__(self, scene, params: dict | None = None, integrator=None,
                 res: int | None = None):
        mi = mitsuba()
        self.mi = mi
        src = resolve_scene(scene)
        if isinstance(src, dict):
            self.scene = mi.load_dict(_dict_with_res(src, res))
        else:
            self.scene = mi.load_file(src, **{k: str(v) if not isinstance(v, str) else v
                                               for k, v in scene_params(src, params, res).items()})
        self.source = src if isinstance(src, str) else "<dict>"
        d = _integrator_dict(integrator)
        if integrator is not None and d is None:
            raise TypeError("the Mitsuba integrator must be a type name or a plugin dict")
        self.integrator = mi.load_dict(d) if d is not None else None
        self.size = tuple(int(s) for s in self.scene.sensors()[0].film().crop_size())

    def render(self, spp: int, seed: int) -> np.ndarray:
        img = self.mi.render(self.scene, spp=spp, seed=seed, integrator=self.integrator)
        return np.asarray(img, dtype=np.float64)[..., :3]


SIDES = {"gptrace": GptraceSide, "mitsuba": MitsubaSide}


def make_side(renderer: str, scene, params=None, integrator=None, res=None):
    """A side by renderer name, ``"gptrace"`` or ``"mitsuba"``."""
    try:
        cls = SIDES[renderer]
    except KeyError:
        raise ValueError(f"unknown renderer {renderer!r} (expected one of {', '.join(SIDES)})")
    return cls(scene, params=params, integrator=integrator, res=res)


@dataclass
class Passes:
    """K independent pass images of one side: ``images`` (K, H, W, 3) float64."""

    renderer: str
    images: np.ndarray
    spp: int
    seeds: list = field(default_factory=list)
    seconds: float = 0.0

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


def render_passes(side, passes: int, spp: int, seed: int = 0) -> Passes:
    """Render ``passes`` passes of ``spp`` samples per pixel with seeds ``seed``,
    ``seed + 1``, ...; distinct seeds give independent passes in both renderers."""
    if passes < 2:
        raise ValueError(f"at least 2 passes are needed for a spread (got {passes})")
    if spp < 1:
        raise ValueError(f"spp must be >= 1 (got {spp})")
    W, H = side.size
    images = np.empty((passes, H, W, 3))
    t0 = time.perf_counter()
    seeds = [seed + k for k in range(passes)]
    for k, s in enumerate(seeds):
        img = side.render(spp, s)
        if img.shape != (H, W, 3):
            raise RuntimeError(f"{side.name}: pass image has shape {img.shape}, "
                               f"expected {(H, W, 3)}")
        images[k] = img
    return Passes(side.name, images, spp, seeds, time.perf_counter() - t0)
