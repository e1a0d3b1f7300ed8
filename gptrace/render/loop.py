"""Progressive rendering: the samples per pixel in passes, the pass as the unit of work.

A pass (:class:`PassSpec`) traces ``spp`` samples of every pixel with its own seed,
starting at sample index ``offset``; at most ``max_lanes`` paths at a time, so memory is
O(pixels) whatever the spp. :func:`trace_pass` returns its filtered film sums on the host
(:class:`PassSums`), and :class:`Accumulator` adds the passes in pass order, in float64.
The final image is the ratio of the accumulated sums, the same estimator as one big
render. Each pass's own developed image also updates a per-pixel running mean and sum
of squared deviations (weighted by the pass's spp; West 1979), from which the standard
error of every pixel is estimated. Because the passes are merged in order whatever order they finish in, the
same passes give a bit-identical image whether they run here, one after the other, or
on a cluster (:mod:`gptrace.render.cluster`), and whether the render ran at once or was stopped
and resumed from a checkpoint (:mod:`gptrace.render.checkpoint`). How many passes and of what
size is the budget's decision (:mod:`gptrace.render.budget`).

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
import math
import signal
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from ..backend import Array2f, Array3f, Array3u, Float, UInt32, dr
from .budget import Budget, BudgetState
from .checkpoint import Checkpoint, CheckpointError, halt, halt_point
from .frozen_pass import FrozenPasses

# 4M lanes: at 1920 x 1080, 2M (1 spp a pass) peaks 62 MB lower but merges twice as many
# passes on the host, O(pixels) each (docs/benchmarks.md, "Memory").
DEFAULT_MAX_LANES = 1 << 22
BAD_KINDS = ("NaN", "Inf", "negative")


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


@dataclass(frozen=True)
class PassSpec:
    """One pass: samples ``offset`` to ``offset + spp - 1`` of every pixel, with ``seed``."""

    index: int
    seed: int
    spp: int
    offset: int


@dataclass
class PassSums:
    """A traced pass on the host: what :class:`Accumulator` merges."""

    spec: PassSpec
    buffers: np.ndarray      # (B, H*W*4) float32: the image's and the AOVs' filtered sums
    bad: np.ndarray          # (3, H*W) bad samples per kind and pixel
    seconds: float = 0.0     # tracing time


def plan_passes(width: int, height: int, spp: int, max_lanes: int = DEFAULT_MAX_LANES,
                min_passes: int = 4) -> list[int]:
    """Samples per pixel of each pass: as few passes as the lane budget allows, but at
    least ``min_passes`` (when spp permits) so that a standard error can be estimated."""
    if spp < 1:
        raise ValueError(f"spp must be >= 1 (got {spp})")
    per_pass = max(1, min(spp, max_lanes // max(width * height, 1)))
    passes = max(math.ceil(spp / per_pass), min(min_passes, spp))
    base, extra = divmod(spp, passes)
    return [base + (1 if k < extra else 0) for k in range(passes)]


def _scrub(L: Array3f):
    """``L`` with bad samples zeroed, and the NaN, Inf and negative masks."""
    nan = dr.isnan(L.x) | dr.isnan(L.y) | dr.isnan(L.z)
    inf = ~nan & (dr.isinf(L.x) | dr.isinf(L.y) | dr.isinf(L.z))
    neg = ~nan & ~inf & ((L.x < 0) | (L.y < 0) | (L.z < 0))
    return dr.select(nan | inf | neg, Array3f(0.0), L), (nan, inf, neg)


def _trace(scene, seed: UInt32, spp: int, offset: UInt32):
    """The device side of a pass (two kernels: the paths, then the film's sums with the
    bad-sample counts): its film buffers and its per-pixel counts of bad samples."""
    film, camera, sampler = scene.film, scene.camera, scene.sampler
    W, H = film.width, film.height
    n = dr.opaque(UInt32, spp)
    idx = dr.arange(UInt32, W * H * spp)
    pixel = idx // n
    sampler.start(seed, pixel, idx % n + offset)
    x, y = pixel % W, pixel // W
    pos = Array2f(x, y) + sampler.next_2d()
    ray = camera.sample_ray(Array2f(pos.x / W, pos.y / H))
    if hasattr(scene.integrator, "sample_aovs"):
        L, _, aovs = scene.integrator.sample_aovs(scene, sampler, ray)
    else:
        (L, _), aovs = scene.integrator.sample(scene, sampler, ray), []
    L, masks = _scrub(Array3f(L))
    aovs = list(aovs) + [Float(0.0)] * (-len(aovs) % 3)
    values = [L] + [Array3f(*aovs[k:k + 3]) for k in range(0, len(aovs), 3)]
    # One kernel traces the paths: the film gathers from its outputs, which would
    # otherwise each trace the whole path again.
    dr.eval(pos, values, masks)
    buffers = film.accumulate(pos, values, spp)
    # The counts: one lane per pixel looping over its samples, like the film's sums,
    # so both are one kernel whatever the pass size (spp is opaque).
    first = dr.arange(UInt32, W * H) * n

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


def trace_pass(scene, spec: PassSpec, freeze: bool = True) -> PassSums:
    """Trace the pass ``spec``: the film sums of the image, then one buffer for every three
    AOV channels of an integrator that has them (``sample_aovs``), filtered alike.
    With ``freeze``, a pass of the same size as an earlier one of the scene
    replays its kernels instead of tracing them again (:mod:`gptrace.render.frozen_pass`)."""
    t0 = time.perf_counter()
    # The seed and the offset are inputs of a recording, not constants in it.
    args = (scene, dr.opaque(UInt32, spec.seed & 0xFFFFFFFF), spec.spp,
            dr.opaque(UInt32, spec.offset))
    buffers, bad = _frozen(*args) if freeze else _trace(*args)
    # Views of Dr.Jit's host memory where one array suffices, not copies.
    sums = np.asarray(buffers[0])[None] if len(buffers) == 1 else \
        np.stack([np.asarray(b) for b in buffers])
    return PassSums(spec, sums, np.asarray(bad).reshape(-1, len(BAD_KINDS)).T,
                    time.perf_counter() - t0)


class Accumulator:
    """The passes merged so far, in pass order: film sums, pass moments, bad samples."""

    def __init__(self, film, buffers: int):
        self.film = film
        W, H = film.width, film.height
        self.sums = np.zeros((buffers, H * W * 4), dtype=np.float64)
        # The pass images' spp-weighted mean and sum of squared deviations from it,
        # updated as in West (1979): float32 is enough for a standard error, and unlike
        # raw moments the deviations do not cancel.
        self.mean = np.zeros((H, W, 3), dtype=np.float32)
        self.m2 = np.zeros((H, W, 3), dtype=np.float32)
        self.bad = np.zeros((len(BAD_KINDS), H * W), dtype=np.uint32)
        self.passes: list[list[int]] = []     # [seed, spp, offset] per merged pass
        self.means: list[float] = []          # each pass image's mean
        self.history: list[list[float]] = []  # [spp, seconds, error_mean, error_median]
        self._errors = (-1, (math.nan, math.nan))  # (passes, errors) of the last errors()

    @property
    def spp(self) -> int:
        return sum(p[1] for p in self.passes)

    def add(self, p: PassSums) -> None:
        s = p.spec
        if s.index != len(self.passes) or s.offset != self.spp:
            raise RuntimeError(f"pass {s.index} (offset {s.offset}) merged out of order: "
                               f"{len(self.passes)} passes, {self.spp} spp merged")
        b = p.buffers
        if b.shape != self.sums.shape:
            raise RuntimeError(f"pass {s.index} has film sums of shape {b.shape}, "
                               f"expected {self.sums.shape}")
        np.add(self.sums, b, out=self.sums)   # in float64, without a float64 copy of b
        total = 0.0
        share = s.spp / (self.spp + s.spp)
        for rows, flat in self._blocks():      # O(width) temporaries, not O(pixels)
            img = self.film.develop(b[0, flat])
            total += float(img.sum())
            delta = img - self.mean[rows]
            self.mean[rows] += share * delta
            self.m2[rows] += s.spp * delta * (img - self.mean[rows])
        if p.bad.any():   # the counts' pages are not touched while there is nothing to count
            self.bad += p.bad
        self.passes.append([s.seed, s.spp, s.offset])
        self.means.append(total / self.mean.size)

    def _blocks(self, rows: int = 64):
        """(rows, film buffer elements) of consecutive blocks of film rows."""
        W, H = self.film.width, self.film.height
        for y in range(0, H, rows):
            yield slice(y, y + rows), slice(y * W * 4, min(y + rows, H) * W * 4)

    def image(self) -> np.ndarray:
        return self.film.develop(self.sums[0])

    def aovs(self, names: list[str]) -> dict:
        W, H = self.film.width, self.film.height
        values = np.concatenate([self.film.develop(b) for b in self.sums[1:]], axis=2) \
            if names else np.zeros((H, W, 0))
        return {n: values[..., k] for k, n in enumerate(names)}

    def stderr(self) -> np.ndarray:
        """Per-pixel standard error from the spread of the pass images, weighted by spp."""
        out = np.full((self.film.height, self.film.width, 3), np.nan)
        if len(self.passes) >= 2:
            for rows, _ in self._blocks():
                out[rows] = self._stderr(rows)
        return out

    def _stderr(self, rows: slice) -> np.ndarray:
        K, N = len(self.passes), self.spp
        # Rounding can leave a sum of squares a few ulps below 0.
        var = np.maximum(self.m2[rows].astype(np.float64), 0.0) / (K - 1)  # per sample
        return np.sqrt(var / N)

    def errors(self) -> tuple[float, float]:
        """Relative standard errors of the image mean (over pixels and channels) and of
        the median pixel (RGB norms of a pixel's standard error and value; a pixel with
        value 0 counts 0 when its error is 0 too); NaN with fewer than 2 passes."""
        K, N = len(self.passes), self.spp
        if self._errors[0] == K:
            return self._errors[1]
        if K < 2:
            return math.nan, math.nan
        n = np.array([p[1] for p in self.passes], dtype=np.float64)
        mu_k = np.array(self.means)
        mu = float(np.dot(n, mu_k) / N)
        se = math.sqrt(float(np.dot(n, (mu_k - mu) ** 2)) / (K - 1) / N)
        rel = np.empty((self.film.height, self.film.width))
        for rows, _ in self._blocks():
            value = np.linalg.norm(self.mean[rows], axis=2)
            err = np.linalg.norm(self._stderr(rows), axis=2)
            rel[rows] = np.divide(err, value, out=np.where(err > 0, np.inf, 0.0),
                                  where=value > 0)
        self._errors = (K, (_ratio(se, abs(mu)), float(np.median(rel))))
        return self._errors[1]

    # -- checkpoints ---------------------------------------------------------------

    def arrays(self) -> dict[str, np.ndarray]:
        return {"sums": self.sums, "mean": self.mean, "m2": self.m2, "bad": self.bad}

    def state(self) -> dict:
        return {"passes": self.passes, "means": self.means, "history": self.history}

    def load(self, arrays: dict, state: dict) -> None:
        for k, v in arrays.items():
            if v.shape != getattr(self, k).shape:
                raise CheckpointError(f"checkpoint array {k!r} has shape {v.shape}, "
                                      f"expected {getattr(self, k).shape}")
            setattr(self, k, np.array(v, dtype=getattr(self, k).dtype))
        self.passes = [list(p) for p in state["passes"]]
        self.means = list(state["means"])
        self.history = [list(h) for h in state["history"]]
        self._errors = (-1, (math.nan, math.nan))


def _ratio(a: float, b: float) -> float:
    return a / b if b > 0 else (0.0 if a == 0 else math.inf)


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
def _cancelling(executor):
    """Cancel the executor's outstanding passes when the render loop ends, however."""
    try:
        yield
    finally:
        executor.cancel()


def render(scene, spp: int | None = None, seed: int = 0, max_lanes: int = DEFAULT_MAX_LANES,
           progress=None, min_passes: int = 4, *, budget: Budget | None = None,
           checkpoint: Checkpoint | None = None, resume: bool = False, executor=None,
           clock=time.perf_counter) -> RenderResult:
    """Render ``scene`` progressively.

    ``spp`` defaults to the scene sampler's ``sample_count``; every pass uses ``seed``,
    and distinct ``seed`` values give independent images. ``progress(done_spp,
    total_spp, elapsed)`` is called after every pass (with a time or error budget,
    ``total_spp`` is the budget's projection). Ctrl-C stops after the current pass; what
    was accumulated is returned.

    ``budget`` (:class:`gptrace.render.budget.Budget`) adds a time or error budget; ``spp``, if
    given, then caps it. ``checkpoint`` (:class:`gptrace.render.checkpoint.Checkpoint`) is
    written after every merged pass; with ``resume`` the render continues from it (it
    must exist and match), else it must not exist. The caller removes it once the result
    is saved. ``executor`` traces the passes (default :class:`LocalPasses`; see
    :class:`gptrace.render.cluster.ClusterPasses`). ``clock`` gives the seconds budgets see. The result's
    ``history`` has the relative errors after every pass if there is a target error."""
    film = scene.film
    W, H = film.width, film.height
    if budget is None:
        budget = Budget(spp=int(spp if spp is not None else scene.sampler.sample_count))
    elif spp is not None:
        budget.spp = int(spp)
    plan = None if budget.adaptive else plan_passes(W, H, budget.spp, max_lanes, min_passes)
    budget.start(plan, max_lanes // max(W * H, 1), min_passes)
    names = list(getattr(scene.integrator, "aov_names", list)())
    acc = Accumulator(film, 1 + (len(names) + 2) // 3)
    executor = executor if executor is not None else LocalPasses(scene)

    earlier = 0.0
    if checkpoint is not None:
        checkpoint = Checkpoint(checkpoint.path, {
            **checkpoint.fingerprint, "film": [W, H], "seed": seed, "budget":
            budget.settings(), "max_lanes": max_lanes, "min_passes": min_passes})
        if resume:
            arrays, state = checkpoint.read()
            acc.load(arrays, state)
            earlier = float(state["seconds"])
        elif checkpoint.exists():
            raise CheckpointError(f"{checkpoint.path} exists: an unfinished render; resume "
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

    reason = budget.stop_reason(status())
    interrupted = False
    next_index, next_offset = len(acc.passes), acc.spp
    with _StopAfterPass() as stop, _cancelling(executor), _frozen.rendering(scene):
        while reason is None:
            while not stop.requested and len(in_flight) < executor.window:
                n = budget.next_pass(status())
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
                    reason = budget.stop_reason(status()) or "nothing left to render"
                break
            done = executor.next_done()
            if halt_point("pass"):
                halt()
            ready[done.spec.index], done = done, None   # freed once merged
            while reason is None and len(acc.passes) in ready:
                del in_flight[len(acc.passes)]
                acc.add(ready.pop(len(acc.passes)))
                merged_here.append((clock(), acc.passes[-1][1]))
                s = status()
                acc.history.append([acc.spp, s.elapsed, s.error_mean, s.error_median])
                if checkpoint is not None:
                    checkpoint.write(acc.arrays(), {**acc.state(), "plan": plan,
                                                    "seconds": s.elapsed})
                if progress is not None:
                    progress(acc.spp, budget.projected_spp(s), s.elapsed)
                reason = budget.stop_reason(s)
            if reason is None and stop.requested:
                interrupted = True
                break
    # The passes' device memory, which Dr.Jit keeps for reuse, is not needed for the
    # result: returned before the result's arrays are made.
    dr.flush_malloc_cache()
    e_mean, e_median = acc.errors()
    return RenderResult(image=acc.image(), stderr=acc.stderr(), spp=acc.spp,
                        passes=len(acc.passes), seconds=earlier + clock() - start,
                        interrupted=interrupted, pass_spp=[p[1] for p in acc.passes],
                        aovs=acc.aovs(names),
                        bad_samples=acc.bad.reshape(len(BAD_KINDS), H, W),
                        error_mean=e_mean, error_median=e_median,
                        stop_reason=reason or "interrupted", history=acc.history,
                        resumed_passes=resumed)
