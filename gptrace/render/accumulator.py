"""The passes of a render merged in pass order: the image and its standard errors.

:class:`Accumulator` adds each pass's filtered film sums in float64; the image is the
ratio of the sums, ``R = ΣA / ΣB`` per pixel (``A_k`` = Σ w L, ``B_k`` = Σ w of pass
``k``), the same estimator as one big render. Its standard error is the ratio
estimator's (the delta method): the passes are independent, so with the residuals
``e_k = A_k - R B_k``, ``Var(R) ≈ Var(Σ e_k) / (ΣB)²``, and ``Σ_k e_k²`` estimates
``Var(Σ e_k)`` up to the factor ``N / (N - Σ n_k² / N)`` (``n_k`` the passes' spp,
``N = Σ n_k``). It uses the passes' sums, never their ratios: a pass's ``B_k`` may come
near 0 where a filter has negative lobes, and a pass image ``A_k / B_k`` would then carry
a spread that the whole render's ratio does not have. ``Σ e_k²`` is kept about the
current ``R`` and updated as each pass arrives (with ``Σ B_k e_k`` and ``Σ B_k²``, the
terms that move it when ``R`` moves), so no raw moments cancel. With the box filter
(``B_k = n_k``) it is the spp-weighted spread of the pass images. Because the passes are
merged in order whatever order they finish in, the same passes give a bit-identical
image however they ran (here, on a cluster, stopped and resumed).

The sums live in Dr.Jit arrays and a pass is merged by one kernel of one lane per
pixel (:func:`_merge`): in numpy a 1920 x 1080 merge took 0.25 s, which passes of one
sample per pixel (the smallest, and the least memory) would pay hundreds of times. The
rest (image, standard errors, checkpoints) reads numpy views of the same memory.
"""
from __future__ import annotations

import math

import numpy as np

from ..backend import Float, Float64, UInt32, dr
from .checkpoint import CheckpointError
from .passes import BAD_KINDS, PassSums


class Accumulator:
    """The passes merged so far, in pass order: film sums, pass moments, bad samples."""

    def __init__(self, film, buffers: int):
        self.film = film
        W, H = film.crop_size
        self._shape = (buffers, H, W)
        self._alloc()
        self.bad = np.zeros((len(BAD_KINDS), H * W), dtype=np.uint32)
        self.passes: list[list[int]] = []     # [seed, spp, offset] per merged pass
        self.means: list[float] = []          # each pass image's mean
        self.history: list[list[float]] = []  # [spp, seconds, error_mean, error_median]
        self._errors = (-1, (math.nan, math.nan))  # (passes, errors) of the last errors()

    def _alloc(self, arrays: dict | None = None) -> None:
        """The device state: zero, or ``arrays`` (as :meth:`arrays` gives them)."""
        buffers, H, W = self._shape
        n = H * W
        a = arrays or {}
        # Σ A_k, Σ B_k per buffer (float64); Σ e_k², Σ B_k e_k (e_k = A_k - R B_k about
        # the current ratio R) and Σ B_k²: float32 is enough for a standard error, and
        # these centred sums do not cancel.
        self._sums = [Float64(a["sums"][k]) if a else dr.zeros(Float64, n * 4)
                      for k in range(buffers)]
        self._resid = Float(a["resid"].ravel()) if a else dr.zeros(Float, n * 3)
        self._cross = Float(a["cross"].ravel()) if a else dr.zeros(Float, n * 3)
        self._wsq = Float(a["wsq"].ravel()) if a else dr.zeros(Float, n)
        # In memory from the start (not zero literals), so every merge runs the same
        # kernels, compiled once.
        dr.make_opaque(self._sums, self._resid, self._cross, self._wsq)

    @property
    def sums(self) -> np.ndarray:
        """(buffers, H*W*4) float64: the film sums, a view where there is one buffer."""
        views = [self._view(k) for k in range(len(self._sums))]
        return views[0][None] if len(views) == 1 else np.stack(views)

    def _view(self, k: int) -> np.ndarray:
        """The (H*W*4,) float64 film sums of buffer ``k``: a view of the device array."""
        return np.asarray(self._sums[k])

    @property
    def resid(self) -> np.ndarray:
        return np.asarray(self._resid).reshape(self._shape[1:] + (3,))

    @property
    def cross(self) -> np.ndarray:
        return np.asarray(self._cross).reshape(self._shape[1:] + (3,))

    @property
    def wsq(self) -> np.ndarray:
        return np.asarray(self._wsq).reshape(self._shape[1:] + (1,))

    @property
    def spp(self) -> int:
        return sum(p[1] for p in self.passes)

    def add(self, p: PassSums) -> None:
        s = p.spec
        if s.index != len(self.passes) or s.offset != self.spp:
            raise RuntimeError(f"pass {s.index} (offset {s.offset}) merged out of order: "
                               f"{len(self.passes)} passes, {self.spp} spp merged")
        b = p.buffers
        buffers, H, W = self._shape
        if b.shape != (buffers, H * W * 4):
            raise RuntimeError(f"pass {s.index} has film sums of shape {b.shape}, "
                               f"expected {(buffers, H * W * 4)}")
        # The pass's own device arrays where it was traced here, else its host sums.
        dev = p.device if p.device is not None else [Float(x) for x in b]
        total = _merge(self._sums[0], self._resid, self._cross, self._wsq, dev[0], W)
        for k in range(1, buffers):   # the AOVs: only their sums
            _add(self._sums[k], Float64(dev[k]), dr.arange(UInt32, H * W * 4))
        dr.eval(self._sums)
        if p.bad.any():   # the counts' pages are not touched while there is nothing to count
            self.bad += p.bad
        self.passes.append([s.seed, s.spp, s.offset])
        self.means.append(total / (H * W * 3))

    def _blocks(self, rows: int = 64):
        """(rows, film buffer elements) of consecutive blocks of film rows."""
        W, H = self.film.crop_size
        for y in range(0, H, rows):
            yield slice(y, y + rows), slice(y * W * 4, min(y + rows, H) * W * 4)

    def image(self) -> np.ndarray:
        return self.film.develop(self._view(0))

    def aovs(self, names: list[str]) -> dict:
        W, H = self.film.crop_size
        values = np.concatenate([self.film.develop(self._view(k))
                                 for k in range(1, len(self._sums))], axis=2) \
            if names else np.zeros((H, W, 0))
        return {n: values[..., k] for k, n in enumerate(names)}

    def stderr(self) -> np.ndarray:
        """Per-pixel standard error from the spread of the pass images, weighted by spp."""
        W, H = self.film.crop_size
        out = np.full((H, W, 3), np.nan)
        if len(self.passes) >= 2:
            for rows, _ in self._blocks():
                out[rows] = self._stderr(rows)
        return out

    def _stderr(self, rows: slice) -> np.ndarray:
        N = self.spp
        n2 = sum(p[1] * p[1] for p in self.passes)
        # Rounding can leave a sum of squares a few ulps below 0.
        var = np.maximum(self.resid[rows].astype(np.float64), 0.0) * (N / (N - n2 / N))
        W = self.film.crop_size[0]
        weight = np.abs(self._view(0).reshape(-1, W, 4)[rows, :, 3:4])
        return np.divide(np.sqrt(var), weight, out=np.zeros(var.shape), where=weight > 0)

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
        W, H = self.film.crop_size
        rel = np.empty((H, W))
        for rows, flat in self._blocks():
            value = np.linalg.norm(self.film.develop(self._view(0)[flat]), axis=2)
            err = np.linalg.norm(self._stderr(rows), axis=2)
            rel[rows] = np.divide(err, value, out=np.where(err > 0, np.inf, 0.0),
                                  where=value > 0)
        self._errors = (K, (_ratio(se, abs(mu)), float(np.median(rel))))
        return self._errors[1]

    def release(self) -> None:
        """Free the device arrays (the accumulator is done with)."""
        self._sums = self._resid = self._cross = self._wsq = None

    # -- checkpoints ---------------------------------------------------------------

    def arrays(self) -> dict[str, np.ndarray]:
        return {"sums": self.sums, "resid": self.resid, "cross": self.cross,
                "wsq": self.wsq, "bad": self.bad}

    def state(self) -> dict:
        return {"passes": self.passes, "means": self.means, "history": self.history}

    def load(self, arrays: dict, state: dict) -> None:
        expected = {**{k: v.shape for k, v in self.arrays().items()}}
        for k, v in arrays.items():
            if v.shape != expected[k]:
                raise CheckpointError(f"checkpoint array {k!r} has shape {v.shape}, "
                                      f"expected {expected[k]}")
        self._alloc(arrays)
        self.bad = np.array(arrays["bad"], dtype=np.uint32)
        self.passes = [list(p) for p in state["passes"]]
        self.means = list(state["means"])
        self.history = [list(h) for h in state["history"]]
        self._errors = (-1, (math.nan, math.nan))


def _merge(sums: Float64, resid: Float, cross: Float, wsq: Float, b: Float, W: int) -> float:
    """Merge one pass's film sums ``b`` (Σ w L, Σ w per pixel, interleaved) into ``sums``
    and the residual sums, in place; returns the sum over pixels and channels of the
    pass image ``A / B`` (0 where B = 0).

    Moving the ratio R by d changes Σ e_k² by 2 d Σ B_k e_k + d² Σ B_k², and Σ B_k e_k
    by d Σ B_k²; then the new pass's residual e joins. Each update is computed in float64
    and added (``scatter_reduce``, in place: a gather and a scatter of one array in one
    kernel would copy it) in three kernels of one lane per pixel, ordered so that none
    reads an array it writes: the residuals (from the old cross terms, weights and
    sums), then the cross terms (from the old weights and sums), then the weights and
    sums with the pass image's pixel values (float32, summed over channels). The pass
    image's sum is numpy's of those, so it does not depend on Dr.Jit's thread count.
    """
    n = dr.width(wsq)
    i = dr.arange(UInt32, n)
    _add_residuals(sums, resid, cross, wsq, b, i)
    _add_cross(sums, cross, wsq, b, i)
    a = [dr.gather(Float, b, 4 * i + c) for c in range(4)]
    _add(wsq, a[3] * a[3], i)
    for c in range(4):
        _add(sums, Float64(a[c]), 4 * i + c)
    pixels = sum(dr.select(a[3] != 0, a[c] / a[3], 0.0) for c in range(3))
    dr.eval(sums, wsq, pixels)
    return float(np.asarray(pixels, np.float64).sum())


def _add(target, value, index) -> None:
    """``target[index] += value`` in place; every lane has an index of its own, so the
    adds need no atomics."""
    dr.scatter_reduce(dr.ReduceOp.Add, target, value, index, mode=dr.ReduceMode.NoConflicts)


def _moves(sums, wsq, b, i):
    """Per pixel: the pass's weight w and the old Σ B_k² (float64), and per channel the
    move d of the ratio and the pass's residual e about the new ratio."""
    old = [dr.gather(Float64, sums, 4 * i + c) for c in range(4)]
    a = [Float64(dr.gather(Float, b, 4 * i + c)) for c in range(4)]
    w, w_new = a[3], old[3] + a[3]
    d, e = [], []
    for c in range(3):
        before = dr.select(old[3] != 0, old[c] / old[3], 0.0)
        ratio = dr.select(w_new != 0, (old[c] + a[c]) / w_new, 0.0)
        d.append(before - ratio)
        e.append(a[c] - ratio * w)
    return w, Float64(dr.gather(Float, wsq, i)), d, e


def _add_residuals(sums, resid, cross, wsq, b, i) -> None:
    """Σ e_k² += 2 d Σ B_k e_k + d² Σ B_k² + e², from the old cross terms and weights.
    (A function of its own: the gathers it makes are gone when the caller scatters into
    the arrays they read, which would otherwise be copied first.)"""
    _, w_sq, d, e = _moves(sums, wsq, b, i)
    for c in range(3):
        x = Float64(dr.gather(Float, cross, 3 * i + c))
        _add(resid, Float(2.0 * d[c] * x + d[c] * d[c] * w_sq + e[c] * e[c]), 3 * i + c)
    dr.eval(resid)


def _add_cross(sums, cross, wsq, b, i) -> None:
    """Σ B_k e_k += d Σ B_k² + w e, from the old weights."""
    w, w_sq, d, e = _moves(sums, wsq, b, i)
    for c in range(3):
        _add(cross, Float(d[c] * w_sq + w * e[c]), 3 * i + c)
    dr.eval(cross)


def _ratio(a: float, b: float) -> float:
    return a / b if b > 0 else (0.0 if a == 0 else math.inf)
