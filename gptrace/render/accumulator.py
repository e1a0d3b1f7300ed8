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
"""
from __future__ import annotations

import math

import numpy as np

from .checkpoint import CheckpointError
from .passes import BAD_KINDS, PassSums


class Accumulator:
    """The passes merged so far, in pass order: film sums, pass moments, bad samples."""

    def __init__(self, film, buffers: int):
        self.film = film
        W, H = film.crop_size
        self.sums = np.zeros((buffers, H * W * 4), dtype=np.float64)
        # Σ e_k², Σ B_k e_k (e_k = A_k - R B_k about the current ratio R) and Σ B_k²:
        # float32 is enough for a standard error, and these centred sums do not cancel.
        self.resid = np.zeros((H, W, 3), dtype=np.float32)
        self.cross = np.zeros((H, W, 3), dtype=np.float32)
        self.wsq = np.zeros((H, W, 1), dtype=np.float32)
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
        total = 0.0
        W = self.film.crop_size[0]
        for rows, flat in self._blocks():      # O(width) temporaries, not O(pixels)
            total += float(self.film.develop(b[0, flat]).sum())
            before = self.film.develop(self.sums[0, flat])
            # In float64, without a float64 copy of b.
            np.add(self.sums[:, flat], b[:, flat], out=self.sums[:, flat])
            ratio = self.film.develop(self.sums[0, flat])
            ab = b[0, flat].reshape(-1, W, 4)
            a, w = ab[..., :3], ab[..., 3:4].astype(np.float64)
            # Moving R by d changes Σ e_k² by 2 d Σ B_k e_k + d² Σ B_k², and Σ B_k e_k
            # by d Σ B_k²; then the new pass's residual joins.
            d, e = before - ratio, a - ratio * w
            self.resid[rows] += 2.0 * d * self.cross[rows] + d * d * self.wsq[rows] + e * e
            self.cross[rows] += d * self.wsq[rows] + w * e
            self.wsq[rows] += w * w
        if p.bad.any():   # the counts' pages are not touched while there is nothing to count
            self.bad += p.bad
        self.passes.append([s.seed, s.spp, s.offset])
        self.means.append(total / self.resid.size)

    def _blocks(self, rows: int = 64):
        """(rows, film buffer elements) of consecutive blocks of film rows."""
        W, H = self.film.crop_size
        for y in range(0, H, rows):
            yield slice(y, y + rows), slice(y * W * 4, min(y + rows, H) * W * 4)

    def image(self) -> np.ndarray:
        return self.film.develop(self.sums[0])

    def aovs(self, names: list[str]) -> dict:
        W, H = self.film.crop_size
        values = np.concatenate([self.film.develop(b) for b in self.sums[1:]], axis=2) \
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
        weight = np.abs(self.sums[0].reshape(-1, W, 4)[rows, :, 3:4])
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
            value = np.linalg.norm(self.film.develop(self.sums[0, flat]), axis=2)
            err = np.linalg.norm(self._stderr(rows), axis=2)
            rel[rows] = np.divide(err, value, out=np.where(err > 0, np.inf, 0.0),
                                  where=value > 0)
        self._errors = (K, (_ratio(se, abs(mu)), float(np.median(rel))))
        return self._errors[1]

    # -- checkpoints ---------------------------------------------------------------

    def arrays(self) -> dict[str, np.ndarray]:
        return {"sums": self.sums, "resid": self.resid, "cross": self.cross,
                "wsq": self.wsq, "bad": self.bad}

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
