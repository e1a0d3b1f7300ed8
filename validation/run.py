"""``validate``: render a scene in two renderers and test that they agree in expectation.

By default gptrace is tested against Mitsuba 3 (``llvm_ad_rgb``); either side may be
either renderer, which the calibration uses (Mitsuba against Mitsuba, gptrace against
gptrace, with disjoint seeds).
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass

from pathlib import Path

from . import compare as cmp
from .harness import Passes, make_side, render_passes


@dataclass
class Validation:
    """One validated scene: its settings, the comparison and both sides' passes."""

    name: str
    settings: dict
    comparison: cmp.Comparison
    a: Passes          # the renderer under test
    b: Passes          # the reference
    seconds: float

    @property
    def passed(self) -> bool:
        return self.comparison.passed

    def record(self) -> dict:
        """Every figure, JSON-ready (without the per-pass images)."""
        return {"name": self.name, "settings": cmp._jsonable(self.settings),
                "passed": self.passed, **self.comparison.summary(),
                "seconds": {"total": self.seconds, self.a.renderer + "_a": self.a.seconds,
                            self.b.renderer + "_b": self.b.seconds},
                "maps": self.comparison.maps()}


def validate(scene, *, integrator=None, ref_integrator="same", ref_scene=None,
             params: dict | None = None, ref_params: dict | None = None,
             res: int | None = None, spp: int = 16, passes: int = 16,
             ref_spp: int | None = None, ref_passes: int | None = None,
             block: int = cmp.DEFAULT_BLOCK, alpha: float = cmp.DEFAULT_ALPHA,
             seed: int = 0, ref_seed: int | None = None, renderer: str = "gptrace",
             reference: str = "mitsuba", name: str | None = None, sides=None) -> Validation:
    """Render ``scene`` ``passes`` times at ``spp`` in ``renderer`` and in ``reference``
    and compare them with :func:`gptrace.validation.compare.compare`.

    ``scene``: XML path, built-in name or dict; ``ref_scene`` (default: the same) is the
    reference side's scene. ``integrator``: ``None`` for the scene's own, a type name or a
    plugin dict (or a gptrace integrator object); ``ref_integrator`` defaults to the same
    spec when that is a name or dict, else to the scene's own. ``params`` are ``$name``
    overrides for both sides (``ref_params`` replaces them for the reference), ``res``
    sets every film-size parameter the file declares. Seeds: ``seed, seed+1, ...``; the
    reference uses ``ref_seed`` (default: ``seed``, or ``seed + passes`` when both sides
    are the same renderer, so their passes are disjoint). ``sides`` may pass two already
    loaded sides to skip loading."""
    t0 = time.perf_counter()
    if ref_integrator == "same":
        ref_integrator = integrator if isinstance(integrator, (str, dict)) else None
    ref_passes = ref_passes or passes
    ref_spp = ref_spp or spp
    if ref_seed is None:
        ref_seed = seed + passes if renderer == reference else seed
    if sides is None:
        side_a = make_side(renderer, scene, params, integrator, res)
        side_b = make_side(reference, scene if ref_scene is None else ref_scene,
                           params if ref_params is None else ref_params, ref_integrator, res)
    else:
        side_a, side_b = sides
    if side_a.size != side_b.size:
        raise ValueError(f"film sizes differ: {renderer} {side_a.size}, "
                         f"{reference} {side_b.size}")
    a = render_passes(side_a, passes, spp, seed)
    b = render_passes(side_b, ref_passes, ref_spp, ref_seed)
    c = cmp.compare(a.images, b.images, block=block, alpha=alpha, spp=(spp, ref_spp))
    settings = {"scene": scene if isinstance(scene, str) else "<dict>",
                "ref_scene": ref_scene if ref_scene is None or isinstance(ref_scene, str)
                else "<dict>",
                "renderer": renderer, "reference": reference,
                "integrator": integrator if isinstance(integrator, (str, dict, type(None)))
                else type(integrator).__name__,
                "ref_integrator": ref_integrator, "params": params or {},
                "ref_params": ref_params, "res": res, "size": list(side_a.size),
                "spp": spp, "passes": passes, "ref_spp": ref_spp, "ref_passes": ref_passes,
                "block": block, "alpha": alpha, "seed": seed, "ref_seed": ref_seed}
    if name is None:
        name = Path(os.fspath(scene)).stem if isinstance(scene, (str, os.PathLike)) else "dict"
    return Validation(name, settings, c,
                      a, b, time.perf_counter() - t0)
