"""``validate``: render a scene in two renderers and test that they agree in expectation.

By default gptrace is tested against Mitsuba 3 (``llvm_ad_rgb``); either side may be
either renderer, which the calibration uses (Mitsuba against Mitsuba, gptrace against
gptrace, with disjoint seeds). :func:`validate_renderer` tests any renderer, a command
or a Python callable (``candidate``), against any reference (``harness.make_side``).
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path

from . import compare as cmp
from .harness import Passes, check_channels, make_side, render_passes, same_renderer
from .sequential import FIRST_PASSES, MAX_PASSES, SPP, TIME
from .stored_reference import stored_about


@dataclass
class Validation:
    """One validated scene: its settings, the comparison and both sides' passes;
    ``outcome`` (``sequential.Outcome``) when the passes followed the precision."""

    name: str
    settings: dict
    comparison: cmp.Comparison
    a: Passes          # the renderer under test
    b: Passes          # the reference
    seconds: float
    outcome: object = None

    @property
    def verdict(self) -> str:
        """PASS or FAIL; a sequential run may also be INCONCLUSIVE."""
        if self.outcome is not None:
            return self.outcome.verdict
        return "PASS" if self.comparison.passed else "FAIL"

    @property
    def passed(self) -> bool:
        return self.verdict == "PASS"

    def record(self) -> dict:
        """Every figure, JSON-ready (without the per-pass images)."""
        c = self.comparison
        rec = {"name": self.name, "settings": cmp._jsonable(self.settings),
               **c.summary(), "passed": self.passed, "verdict": self.verdict,
               "detectable": {"image_mean": c.mean_ci99, "median_block": c.block_ci99},
               "seconds": {"total": self.seconds, self.a.renderer + "_a": self.a.seconds,
                           self.b.renderer + "_b": self.b.seconds},
               "maps": c.maps()}
        if self.outcome is not None:
            rec["sequential"] = self.outcome.record()
        return cmp._jsonable(rec)


def validate(scene, *, integrator=None, ref_integrator="same", ref_scene=None,
             params: dict | None = None, ref_params: dict | None = None,
             res: int | None = None, spp: int = 16, passes: int = 16,
             ref_spp: int | None = None, ref_passes: int | None = None,
             block: int = cmp.DEFAULT_BLOCK, alpha: float = cmp.DEFAULT_ALPHA,
             seed: int = 0, ref_seed: int | None = None, renderer: str = "gptrace",
             reference: str = "mitsuba", name: str | None = None, sides=None) -> Validation:
    """Render ``scene`` ``passes`` times at ``spp`` in ``renderer`` and in ``reference``
    and compare them with :func:`gptrace.validation.compare.two_sample`.

    ``scene``: XML path, built-in name or dict; ``ref_scene`` (default: the same) is the
    reference side's scene. ``integrator``: ``None`` for the scene's own, a type name or a
    plugin dict (or a gptrace integrator object); ``ref_integrator`` defaults to the same
    spec when that is a name or dict, else to the scene's own. ``params`` are ``$name``
    overrides for both sides (``ref_params`` replaces them for the reference); ``res`` is
    the number of pixels on the film's short side, the scene's aspect ratio kept
    (``harness.fitted_size``; None: the scene's own film). ``renderer`` and
    ``reference`` are named as ``harness.make_side`` names them (``gptrace``,
    ``mitsuba``, ``mitsuba:VARIANT``; ``stored:DIR`` for the reference, whose passes are
    read, not rendered). Seeds: ``seed, seed+1, ...``; the reference uses ``ref_seed``
    (default: ``seed``, or ``seed + passes`` when both sides are the same renderer, two
    Mitsuba variants included, so their passes are disjoint). ``sides`` may pass two
    already loaded sides to skip loading."""
    t0 = time.perf_counter()
    if ref_integrator == "same":
        ref_integrator = integrator if isinstance(integrator, (str, dict)) else None
    ref_passes = ref_passes or passes
    ref_spp = ref_spp or spp
    if ref_seed is None:
        ref_seed = seed + passes if same_renderer(renderer, reference) else seed
    if sides is None:
        sides = make_sides(scene, ref_scene, renderer, reference, params, ref_params,
                           integrator, ref_integrator, res)
    side_a, side_b = sides
    if side_a.size != side_b.size:
        raise ValueError(f"film sizes differ: {renderer} {side_a.size}, "
                         f"{reference} {side_b.size}")
    about = stored_about(side_b, scene)
    a = render_passes(side_a, passes, spp, seed)
    if getattr(side_b, "fixed", False):      # a stored reference: its passes as kept
        b = side_b.passes
        ref_passes, ref_spp = b.count, b.spp
    else:
        b = render_passes(side_b, ref_passes, ref_spp, ref_seed)
    c = cmp.two_sample(a.images, b.images, block=block, alpha=alpha, spp=(spp, ref_spp))
    settings = describe(scene, ref_scene, renderer, reference, integrator, ref_integrator,
                        params, ref_params, res=res, size=list(side_a.size), spp=spp,
                        passes=passes, ref_spp=ref_spp, ref_passes=ref_passes, block=block,
                        alpha=alpha, seed=seed, ref_seed=ref_seed, **about)
    return Validation(scene_name(scene, name), settings, c, a, b, time.perf_counter() - t0)


def make_sides(scene, ref_scene, renderer, reference, params, ref_params, integrator,
               ref_integrator, res=None):
    """The two sides of a validation (arguments as :func:`validate`); their film sizes
    must agree. A stored reference is read first: the other side renders its size."""
    ref_args = (scene if ref_scene is None else ref_scene,
                params if ref_params is None else ref_params, ref_integrator)
    if reference.startswith("stored:"):
        b = make_side(reference, *ref_args)
        a = make_side(renderer, scene, params, integrator, size=b.size)
    else:
        a = make_side(renderer, scene, params, integrator, res)
        b = make_side(reference, *ref_args, res)
    if a.size != b.size:
        raise ValueError(f"film sizes differ: {renderer} {a.size}, {reference} {b.size}")
    check_channels(a, b, reference)
    return a, b


def describe(scene, ref_scene, renderer, reference, integrator, ref_integrator, params,
             ref_params, **more) -> dict:
    """The settings record of a validation: what was compared, plus ``more``."""
    return {"scene": scene if isinstance(scene, str) else "<dict>",
            "ref_scene": ref_scene if ref_scene is None or isinstance(ref_scene, str)
            else "<dict>",
            "renderer": renderer, "reference": reference,
            "integrator": integrator if isinstance(integrator, (str, dict, type(None)))
            else type(integrator).__name__,
            "ref_integrator": ref_integrator, "params": params or {},
            "ref_params": ref_params, **more}


def scene_name(scene, name: str | None = None) -> str:
    """``name``, else the file name of ``scene`` without its suffix ("dict" for dicts)."""
    if name is not None:
        return name
    return Path(os.fspath(scene)).stem if isinstance(scene, (str, os.PathLike)) else "dict"


def validate_renderer(scene, candidate, *, reference: str = "mitsuba",
                      params: dict | None = None, res: int | None = None, spp: int = SPP,
                      passes: int = FIRST_PASSES, sequential: bool = True,
                      time_budget: float = TIME,
                      ref_scene=None, ref_params: dict | None = None, ref_integrator=None,
                      block: int = cmp.DEFAULT_BLOCK, alpha: float = cmp.DEFAULT_ALPHA,
                      seed: int = 0, name: str | None = None, timeout: float | None = None,
                      log=None) -> Validation:
    """Test the renderer ``candidate`` against ``reference`` on the scene file ``scene``.

    ``candidate`` is a command template (``candidate.CommandCandidate``: ``{scene}``,
    ``{seed}``, ``{spp}``, ``{out}``, ``{res}``, ``{params}``) or a callable
    ``(scene_path, seed, spp, params) -> image`` (an (H, W, 3) array, or an
    (image, variance) pair, the variance of each pixel value: reported against the
    spread between passes as ``settings["candidate_variance_ratio"]``, never used in
    the verdict). It renders the scene as it is, with the ``-D`` parameters
    ``params``; ``res``, where given, is passed to it as ``{res}`` and, where the scene
    file declares ``$res``, as the parameter ``res`` (a callable finds it in ``params``
    either way). The reference renders the film size of the candidate's first
    image, which must have the scene's aspect ratio. ``reference``: ``mitsuba``
    (``llvm_ad_rgb``), ``mitsuba:VARIANT``, ``gptrace`` or ``stored:DIR``; a monochrome
    reference (``llvm_ad_mono``) needs a monochrome candidate, one channel or R = G = B,
    since an RGB render's luminance is not a monochrome render of a coloured scene.
    ``ref_scene``, ``ref_params``, ``ref_integrator`` change the reference's scene,
    parameters (default: ``params``) and integrator (default: the scene's own).

    ``sequential`` (default): passes of ``spp`` samples are added in rounds, the first
    of ``passes``, until the precision targets or ``time_budget`` seconds
    (``sequential.validate_to_precision``: PASS, FAIL or INCONCLUSIVE); else exactly
    ``passes`` passes per side (PASS or FAIL). The reference's seeds are disjoint from the
    candidate's (``seed + 4096, ...``), as it may be the same renderer. ``timeout``:
    seconds per candidate pass. Returns the :class:`Validation`; bad input or a failing
    candidate raises ``candidate.CandidateError`` or ValueError with a message that
    names the cause."""
    from .candidate import make_candidate, stated_variance_ratio, with_res
    from .sequential import validate_to_precision
    from gptrace.scenes import resolve
    if isinstance(resolve(scene), (str, os.PathLike)):
        params = with_res(resolve(scene), params, res)
    side_a = make_candidate(candidate, scene, params, res, timeout=timeout)
    side_a.probe(spp, seed)
    side_b = make_side(reference, side_a.scene if ref_scene is None else ref_scene,
                       params if ref_params is None else ref_params, ref_integrator,
                       size=side_a.size)
    check_channels(side_a, side_b, reference)
    if side_a.size != side_b.size:
        raise ValueError(f"film sizes differ: the candidate's image is "
                         f"{side_a.size[0]}x{side_a.size[1]}, the reference {reference} "
                         f"{side_b.size[0]}x{side_b.size[1]}")
    kw = dict(ref_scene=ref_scene, params=params, ref_params=ref_params,
              ref_integrator=ref_integrator, res=res, spp=spp, block=block, alpha=alpha,
              seed=seed, ref_seed=seed + MAX_PASSES, renderer=side_a.name,
              reference=reference, name=name, sides=(side_a, side_b))
    if sequential:
        v = validate_to_precision(scene, first_passes=passes, time_budget=time_budget,
                                  log=log, **kw)
    else:
        v = validate(scene, passes=passes, **kw)
    v.settings["candidate"] = (candidate if isinstance(candidate, str) else
                               getattr(candidate, "__qualname__", type(candidate).__name__))
    v.settings["candidate_variance_ratio"] = stated_variance_ratio(side_a, v.a)
    return v
