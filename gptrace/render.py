"""Progressive rendering: the requested samples per pixel in passes of bounded size.

Each pass traces at most ``max_lanes`` paths (so memory is O(pixels), whatever the spp),
with its own seed, and its filtered sums are added on the host. The final image is the
ratio of the accumulated sums, the same estimator as one big render. Each pass's own
developed image is also kept as a per-pixel running sum and sum of squares (weighted by
the pass's spp), from which the standard error of every pixel is estimated.

Lane ``i`` of a pass traces sample ``offset + i % spp_pass`` of pixel ``i // spp_pass``, in
row-major order (x = pixel % W, y = pixel // W, origin at the top-left), where ``offset``
counts the samples per pixel of the earlier passes; its film position is ``(x, y) + u``
with ``u`` the first 2D sample of the path. The sampler is addressed by (seed, pixel,
sample index), so the samples do not depend on how the render is split into passes.
"""
from __future__ import annotations

import math
import signal
import time
from dataclasses import dataclass, field

import numpy as np

from .backend import Array2f, Array3f, Float, UInt32, dr

DEFAULT_MAX_LANES = 1 << 22


@dataclass
class RenderResult:
    image: np.ndarray        # (H, W, 3) linear RGB
    stderr: np.ndarray       # (H, W, 3) standard error of each pixel (NaN with < 2 passes)
    spp: int                 # samples per pixel actually rendered
    passes: int
    seconds: float
    interrupted: bool = False
    pass_spp: list = field(default_factory=list)
    aovs: dict = field(default_factory=dict)   # channel name -> (H, W), for ``aov_names``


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


def render_pass(scene, seed: int, spp: int, sample_offset: int = 0):
    """Trace samples ``sample_offset`` to ``sample_offset + spp - 1`` of every pixel with
    ``seed``; returns the film buffers (device): the image's, then one for every three
    AOV channels of an integrator that has them (``sample_aovs``), filtered alike."""
    film, camera, sampler = scene.film, scene.camera, scene.sampler
    W, H = film.width, film.height
    n = W * H * spp
    idx = dr.arange(UInt32, n)
    pixel = idx // dr.opaque(UInt32, spp)
    sampler.start(seed, pixel, idx % dr.opaque(UInt32, spp) + dr.opaque(UInt32, sample_offset))
    x, y = pixel % W, pixel // W
    pos = Array2f(x, y) + sampler.next_2d()
    ray = camera.sample_ray(Array2f(pos.x / W, pos.y / H))
    if hasattr(scene.integrator, "sample_aovs"):
        L, _, aovs = scene.integrator.sample_aovs(scene, sampler, ray)
    else:
        (L, _), aovs = scene.integrator.sample(scene, sampler, ray), []
    aovs = list(aovs) + [Float(0.0)] * (-len(aovs) % 3)
    values = [L] + [Array3f(*aovs[k:k + 3]) for k in range(0, len(aovs), 3)]
    buffers = [film.accumulate(pos, v, spp) for v in values]
    dr.eval(buffers)
    return buffers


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


def render(scene, spp: int | None = None, seed: int = 0, max_lanes: int = DEFAULT_MAX_LANES,
           progress=None, min_passes: int = 4) -> RenderResult:
    """Render ``scene`` progressively.

    ``spp`` defaults to the scene sampler's ``sample_count``; every pass uses ``seed``,
    and distinct ``seed`` values give independent images. ``progress(done_spp,
    total_spp, elapsed)`` is called after every pass. Ctrl-C stops after the current
    pass; what was accumulated is returned."""
    spp = int(spp if spp is not None else scene.sampler.sample_count)
    film = scene.film
    W, H = film.width, film.height
    plan = plan_passes(W, H, spp, max_lanes, min_passes)
    names = list(getattr(scene.integrator, "aov_names", list)())
    total = np.zeros((1 + (len(names) + 2) // 3, H * W * 4), dtype=np.float64)
    m1 = np.zeros((H, W, 3))
    m2 = np.zeros((H, W, 3))
    done, done_passes = 0, []
    start = time.perf_counter()
    interrupted = False
    with _StopAfterPass() as stop:
        for k, n in enumerate(plan):
            buffers = np.array([np.asarray(b, dtype=np.float64)
                                for b in render_pass(scene, seed, n, done)])
            total += buffers
            img = film.develop(buffers[0])
            m1 += n * img
            m2 += n * img * img
            done += n
            done_passes.append(n)
            if progress is not None:
                progress(done, spp, time.perf_counter() - start)
            if stop.requested and k + 1 < len(plan):
                interrupted = True
                break
    image = film.develop(total[0])
    aov_values = np.concatenate([film.develop(b) for b in total[1:]], axis=2) \
        if names else np.zeros((H, W, 0))
    K = len(done_passes)
    if K >= 2:
        mean = m1 / done
        var = np.maximum(m2 - done * mean * mean, 0.0) / (K - 1)  # per-sample variance
        stderr = np.sqrt(var / done)
    else:
        stderr = np.full_like(image, np.nan)
    return RenderResult(image=image, stderr=stderr, spp=done, passes=K,
                        seconds=time.perf_counter() - start, interrupted=interrupted,
                        pass_spp=done_passes,
                        aovs={n: aov_values[..., k] for k, n in enumerate(names)})
