"""The render loop: passes traced, then merged in pass order, until the budget is spent.

:func:`render` submits passes (:mod:`gptrace.render.passes`) to an executor
(:class:`LocalPasses` here, or :class:`gptrace.render.cluster.ClusterPasses`), merges
the traced ones in pass order (:mod:`gptrace.render.accumulator`), writes checkpoints
as :class:`gptrace.render.checkpoint.Schedule` says, and asks the budget
(:mod:`gptrace.render.budget`) when to stop and how large the next pass is.
:func:`trace_pass` traces one pass, or replays its recording
(:mod:`gptrace.render.frozen_pass`).

Lane ``i`` of a pass traces sample ``offset + i % spp_pass`` of pixel ``i // spp_pass``, in
row-major order (x = pixel % W, y = pixel // W, origin at the top-left), where ``offset``
counts the samples per pixel of the earlier passes; its film position is ``(x, y) + u``
with ``u`` the first 2D sample of the path. The sampler is addressed by (seed, pixel,
sample index), so the samples do not depend on how the render is split into passes.

Bad samples: a radiance sample with a NaN, an infinite or a negative component never
reaches the film. The whole sample is zeroed (it keeps its filter weight, as a sample of
radiance 0) and counted per pixel, by kind in :data:`BAD_KINDS` order (a sample counts
once, under the first kind it has).
"""
from __future__ import annotations

import contextlib
import functools
import math
import signal
import time
from collections import deque
from dataclasses import dataclass, field, replace

import numpy as np

from ..backend import Array3f, Array3u, Float, UInt32, dr
from ..core import variant
from ..core.wavelengths import sample_wavelengths, spectrum_to_srgb
from ..films.hdrfilm import ALPHA
from .accumulator import Accumulator
from .budget import Budget, BudgetState
from .checkpoint import Checkpoint, CheckpointError, Schedule
from .frozen_pass import FrozenPasses
from .passes import BAD_KINDS, DEFAULT_MAX_LANES, PassSpec, PassSums, plan_passes


@dataclass
class RenderResult:
    image: np.ndarray        # (H, W, 3) linear RGB
    stderr: np.ndarray       # (H, W, 3) standard error of each pixel (NaN with < 2 passes)
    spp: int                 # samples per pixel actually rendered
    passes: int
    seconds: float           # including the earlier runs of a resumed render
    interrupted: bool = False
    pass_spp: list = field(default_factory=list)
    aovs: dict = field(default_factory=dict)   # channel name -> (H, W), for ``aov_names``
    bad_samples: np.ndarray | None = None      # (3, H, W) counts, kinds as BAD_KINDS
    error_mean: float = math.nan    # relative standard error of the image mean
    error_median: float = math.nan  # the median pixel's relative standard error
    stop_reason: str = ""
    history: list = field(default_factory=list)  # per pass: [spp, seconds, errors...]
    resumed_passes: int = 0         # passes read from a checkpoint
    checkpoint: Checkpoint | None = None   # the one written: the render's fingerprint

    @property
    def bad_count(self) -> int:
        return 0 if self.bad_samples is None else int(self.bad_samples.sum())

    def bad_pixels(self, limit: int | None = None) -> list[tuple[int, int, int]]:
        """(x, y, count) of the pixels with bad samples, most first."""
        if self.bad_samples is None:
            return []
        per_pixel = self.bad_samples.sum(axis=0)
        ys, xs = np.nonzero(per_pixel)
        order = np.lexsort((xs, ys, -per_pixel[ys, xs]))[:limit]
        return [(int(xs[k]), int(ys[k]), int(per_pixel[ys[k], xs[k]])) for k in order]


def _scrub(L):
    """``L`` (a spectrum of the variant's) with bad samples zeroed, and the NaN, Inf and
    negative masks. A spectral sample is checked before it becomes sRGB, which may be
    negative where the spectrum is not (the sRGB matching functions are)."""
    nan = dr.any(dr.isnan(L))
    inf = ~nan & dr.any(dr.isinf(L))
    neg = ~nan & ~inf & dr.any(L < 0)
    return dr.select(nan | inf | neg, 0.0, L), (nan, inf, neg)


def _trace_splats(scene, seed: UInt32, spp: int, offset: UInt32):
    """The device side of a light-tracing pass (an integrator with ``splats``): lane ``i``
    traces light path ``offset + i % spp`` of "pixel" ``i // spp`` (only the sampler's
    address: its splats land anywhere), into the film's :class:`SplatBlock`, whose
    integer sums do not depend on the order of the splats. The film buffer is
    (Σ splats, spp) per pixel; its bad samples are not counted (zeros)."""
    film, sampler = scene.film, scene.sampler
    W, H = film.crop_size
    n = dr.opaque(UInt32, spp)
    idx = dr.arange(UInt32, W * H * spp)
    sampler.start(seed, idx // n, idx % n + offset)
    block = film.splat_block()
    scene.integrator.sample_splats(scene, sampler, block)
    buffers = [block.film_sums(spp)]
    counts = dr.zeros(UInt32, W * H * len(BAD_KINDS))
    dr.eval(buffers, counts)
    return buffers, counts


def in_scene_variant(fn):
    """Run ``fn(scene, ...)`` in the variant ``scene`` was loaded in: kernels traced for
    it carry its spectra."""
    @functools.wraps(fn)
    def run(scene, *args, **kwargs):
        with variant.using(getattr(scene, "variant", "rgb")):
            return fn(scene, *args, **kwargs)
    return run


def film_rgb(L, wavelengths) -> Array3f:
    """The linear sRGB a film receives for a sample's spectrum ``L`` (already weighted
    by its wavelengths' density), as Mitsuba's ``render_sample``: a spectral sample
    through ``spectrum_to_srgb``, a mono one as the grey ``(L, L, L)``."""
    if variant.is_spectral():
        return spectrum_to_srgb(L, wavelengths)
    if variant.is_mono():
        return Array3f(L.x, L.x, L.x)
    return Array3f(L)


def _trace(scene, seed: UInt32, spp: int, offset: UInt32):
    """The device side of a pass (two kernels: the paths, then the film's sums with the
    bad-sample counts): its film buffers and its per-pixel counts of bad samples."""
    if getattr(scene.integrator, "splats", False):
        return _trace_splats(scene, seed, spp, offset)
    film, camera, sampler = scene.film, scene.camera, scene.sampler
    W, H = film.crop_size
    GW, GH = film.sample_grid   # the image's pixels and, with sample_border, its border
    n = dr.opaque(UInt32, spp)
    idx = dr.arange(UInt32, GW * GH * spp)
    pixel = idx // n
    sampler.start(seed, pixel, idx % n + offset)
    pos = film.sample_position(pixel, sampler.next_2d())
    # The aperture sample is the path's second 2D sample, drawn only for sensors that
    # read one (gptrace/sensors/sensor.py), as in Mitsuba.
    aperture = sampler.next_2d() if camera.needs_aperture_sample else None
    time = camera.draw_time(sampler)   # the ray's time, Mitsuba's third draw
    # The spectral variant's wavelengths: one more 1D sample (Mitsuba's render_sample).
    wavelength_u = sampler.next_1d() if variant.is_spectral() else None
    ray, weight = camera.sample(film.film_uv(pos), aperture)
    ray.time = time
    if wavelength_u is not None:
        ray.wavelengths, wavelength_weight = sample_wavelengths(wavelength_u)
        weight = wavelength_weight if weight is None else wavelength_weight * weight
    if hasattr(scene.integrator, "sample_aovs"):
        L, valid, aovs = scene.integrator.sample_aovs(scene, sampler, ray)
    else:
        (L, valid), aovs = scene.integrator.sample(scene, sampler, ray), []
    if weight is not None:   # a meter's factor (the radiance, not the AOVs, as Mitsuba)
        L = L * weight
    L, masks = _scrub(variant.spectrum_type()(L))
    L = film_rgb(L, ray.wavelengths)
    # Mitsuba's alpha: valid as 1 or 0, filtered like the radiance.
    aovs = list(aovs) + ([dr.select(valid, 1.0, 0.0)] if film.alpha else [])
    aovs = aovs + [Float(0.0)] * (-len(aovs) % 3)
    values = [L] + [Array3f(*aovs[k:k + 3]) for k in range(0, len(aovs), 3)]
    # One kernel traces the paths: the film gathers from its outputs, which would
    # otherwise each trace the whole path again.
    dr.eval(pos, values, masks)
    buffers = film.accumulate(pos, values, spp)
    # The counts: one lane per pixel looping over its samples, like the film's sums,
    # so both are one kernel whatever the pass size (spp is opaque).
    # (Bad samples of the border reach the image only through the filter: not counted.)
    first = film.grid_pixel(dr.arange(UInt32, W * H)) * n

    def count(s, counts):
        return s + 1, tuple(c + dr.select(dr.gather(type(m), m, first + s), 1, 0)
                            for c, m in zip(counts, masks))

    _, bad = dr.while_loop((dr.zeros(UInt32, W * H), tuple(dr.zeros(UInt32, W * H)
                                                           for _ in masks)),
                           lambda s, counts: s < n, count)
    counts = dr.empty(UInt32, W * H * len(masks))   # (pixel, kind), one packet scatter
    dr.scatter(counts, Array3u(*bad), dr.arange(UInt32, W * H))
    dr.eval(buffers, counts)
    return buffers, counts


_frozen = FrozenPasses(_trace)


@in_scene_variant
def trace_pass(scene, spec: PassSpec, freeze: bool = True) -> PassSums:
    """Trace the pass ``spec``: the film sums of the image, then one buffer for every three
    AOV channels of an integrator that has them (``sample_aovs``), filtered alike.
    With ``freeze``, a pass of the same size as an earlier one of the scene replays its
    kernels instead of tracing them again (:mod:`gptrace.render.frozen_pass`)."""
    t0 = time.perf_counter()
    # The seed and the offset are inputs of a recording, not constants in it.
    args = (scene, dr.opaque(UInt32, spec.seed & 0xFFFFFFFF), spec.spp,
            dr.opaque(UInt32, spec.offset))
    buffers, bad = _frozen(*args) if freeze else _trace(*args)
    # Views of Dr.Jit's host memory where one array suffices, not copies.
    sums = np.asarray(buffers[0])[None] if len(buffers) == 1 else \
        np.stack([np.asarray(b) for b in buffers])
    return PassSums(spec, sums, np.asarray(bad).reshape(-1, len(BAD_KINDS)).T,
                    time.perf_counter() - t0, device=list(buffers))


class LocalPasses:
    """Passes traced in this process, one at a time, in the order submitted."""

    window = 1   # passes in flight at once

    def __init__(self, scene):
        self.scene = scene
        self.queue: deque[PassSpec] = deque()

    def submit(self, spec: PassSpec) -> None:
        self.queue.append(spec)

    def next_done(self) -> PassSums:
        return trace_pass(self.scene, self.queue.popleft())

    def cancel(self) -> None:
        self.queue.clear()


class _StopAfterPass:
    """SIGINT handler: the first Ctrl-C asks to stop after the current pass, a second
    one interrupts at once."""

    def __init__(self):
        self.requested = False
        self._old = None

    def __enter__(self):
        try:
            self._old = signal.signal(signal.SIGINT, self._handler)
        except ValueError:  # not the main thread: no handler, Ctrl-C acts as usual
            self._old = None
        return self

    def _handler(self, signum, frame):
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    def __exit__(self, *exc):
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)
        return False


@contextlib.contextmanager
def _flushing(schedule):
    """Write the merged passes the checkpoint schedule skipped when the loop ends, also
    by an error or a second Ctrl-C."""
    try:
        yield
    finally:
        if schedule is not None:
            schedule.flush()


@contextlib.contextmanager
def _cancelling(executor):
    """Cancel the executor's outstanding passes when the render loop ends, however."""
    try:
        yield
    finally:
        executor.cancel()


@in_scene_variant
def render(scene, spp: int | None = None, seed: int = 0, max_lanes: int = DEFAULT_MAX_LANES,
           progress=None, min_passes: int = 4, *, budget: Budget | None = None,
           checkpoint: Checkpoint | None = None, resume: bool = False, executor=None,
           clock=time.perf_counter, budget_progress=None,
           sensor: int | None = None) -> RenderResult:
    """Render ``scene`` progressively; with ``sensor``, its sensor of that number
    (``Scene.for_sensor``, as ``mi.render(scene, sensor=N)``) instead of sensor 0.

    ``spp`` defaults to the scene sampler's ``sample_count``; every pass uses ``seed``,
    and distinct ``seed`` values give independent images. ``progress(done_spp,
    total_spp, elapsed)`` is called after every pass (with a time or error budget,
    ``total_spp`` is the budget's projection), and ``budget_progress(state)`` before it
    with what the budget saw (:class:`gptrace.render.budget.BudgetState`). Ctrl-C stops
    after the current pass; what was accumulated is returned.

    ``budget`` (:class:`gptrace.render.budget.Budget`) adds a time or error budget;
    ``spp``, if given, then caps it. The render writes checkpoints (after its first
    merged pass, then as :class:`gptrace.render.checkpoint.Schedule` says, and when it
    ends) at the path of ``checkpoint`` (:class:`gptrace.render.checkpoint.Checkpoint`)
    whose fingerprint adds the render's parameters to ``checkpoint``'s: the result's
    ``checkpoint``. With ``resume`` the render continues from it (it must exist and
    match), else it must not exist; the caller removes it once the result is saved. The
    caller's ``budget`` and ``checkpoint`` are not changed. ``executor`` traces the passes
    (default :class:`LocalPasses`; see :class:`gptrace.render.cluster.ClusterPasses`).
    ``clock`` gives the seconds budgets see. The result's ``history`` has the relative
    errors after every pass if there is a target error."""
    if sensor is not None:
        if executor is not None and sensor != 0:
            # An executor traces the scene it was given (a cluster's workers load theirs).
            raise ValueError("render(sensor=...) cannot be combined with an executor, "
                             "which traces the scene it holds")
        scene = scene.for_sensor(sensor)
    film = scene.film
    W, H = film.crop_size
    lanes_per_spp = math.prod(film.sample_grid)
    if budget is None:
        budget = Budget(spp=int(spp if spp is not None else scene.sampler.sample_count))
    elif spp is not None:
        budget = replace(budget, spp=int(spp))
    plan = None if budget.adaptive else plan_passes(lanes_per_spp, 1, budget.spp, max_lanes,
                                                    min_passes)
    run = budget.start(plan, max_lanes // lanes_per_spp, min_passes)
    names = list(getattr(scene.integrator, "aov_names", list)()) + \
        ([ALPHA] if film.alpha else [])
    acc = Accumulator(film, 1 + (len(names) + 2) // 3)
    executor = executor if executor is not None else LocalPasses(scene)

    earlier = 0.0
    written = None if checkpoint is None else checkpoint.extended({
        "film": [W, H], "seed": seed, "budget": budget.settings(), "max_lanes": max_lanes,
        "min_passes": min_passes})
    if written is not None:
        if resume:
            arrays, state = written.read()
            acc.load(arrays, state)
            earlier = float(state["seconds"])
        elif written.exists():
            raise CheckpointError(f"{written.path} exists: an unfinished render; resume "
                                  "it, or delete the file to start over")
    resumed = len(acc.passes)

    start = clock()
    merged_here = []           # (time, spp) of each pass merged in this run
    in_flight: dict[int, PassSpec] = {}    # submitted, not merged yet
    ready: dict[int, PassSums] = {}        # traced, waiting for the passes before them

    def status() -> BudgetState:
        elapsed = earlier + clock() - start
        if len(merged_here) >= 2:    # after the first pass, which holds compilation
            (t0, _), (t1, _) = merged_here[0], merged_here[-1]
            rate = sum(n for _, n in merged_here[1:]) / max(t1 - t0, 1e-9)
        elif merged_here:
            rate = merged_here[0][1] / max(merged_here[0][0] - start, 1e-9)
        else:
            rate = 0.0
        # O(pixels) per merged pass: only a target error needs them as the render goes.
        e_mean, e_median = acc.errors() if budget.target_error else (math.nan, math.nan)
        return BudgetState(acc.spp, len(acc.passes), elapsed, rate, e_mean, e_median,
                           sum(p.spp for p in in_flight.values()), len(in_flight))

    reason = run.stop_reason(status())
    interrupted = False
    next_index, next_offset = len(acc.passes), acc.spp
    schedule = None if written is None else Schedule(written, clock)
    with _StopAfterPass() as stop, _cancelling(executor), _frozen.rendering(scene), \
            _flushing(schedule):
        while reason is None:
            while not stop.requested and len(in_flight) < executor.window:
                n = run.next_pass(status())
                if n <= 0:
                    break
                spec = PassSpec(next_index, seed, n, next_offset)
                next_index, next_offset = next_index + 1, next_offset + n
                in_flight[spec.index] = spec
                executor.submit(spec)
            if not in_flight:
                if stop.requested:
                    interrupted = True
                else:   # the budget is spent by now (time passes between the checks)
                    reason = run.stop_reason(status()) or "nothing left to render"
                break
            done = executor.next_done()
            ready[done.spec.index], done = done, None   # freed once merged
            while reason is None and len(acc.passes) in ready:
                del in_flight[len(acc.passes)]
                acc.add(ready.pop(len(acc.passes)))
                merged_here.append((clock(), acc.passes[-1][1]))
                s = status()
                acc.history.append([acc.spp, s.elapsed, s.error_mean, s.error_median])
                if schedule is not None:
                    schedule.merged(lambda s=s: (acc.arrays(), {**acc.state(), "plan": plan,
                                                                "seconds": s.elapsed}))
                if budget_progress is not None:
                    budget_progress(s)
                if progress is not None:
                    progress(acc.spp, run.projected_spp(s), s.elapsed)
                reason = run.stop_reason(s)
            if reason is None and stop.requested:
                interrupted = True
                break
    # The passes' device memory, which Dr.Jit keeps for reuse, is not needed for the
    # result: returned before the result's arrays are made.
    dr.flush_malloc_cache()
    e_mean, e_median = acc.errors()
    result = RenderResult(image=acc.image(), stderr=acc.stderr(), spp=acc.spp,
                          passes=len(acc.passes), seconds=earlier + clock() - start,
                          interrupted=interrupted, pass_spp=[p[1] for p in acc.passes],
                          aovs=acc.aovs(names),
                          bad_samples=acc.bad.reshape(len(BAD_KINDS), H, W),
                          error_mean=e_mean, error_median=e_median,
                          stop_reason=reason or "interrupted", history=acc.history,
                          resumed_passes=resumed, checkpoint=written)
    # And the accumulator's, once the result holds its copies.
    acc.release()
    dr.flush_malloc_cache()
    return result
