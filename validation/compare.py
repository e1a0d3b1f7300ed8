r"""Do two renderers agree in expectation? A two-sample test on independent passes.

Input: K_a and K_b independent pass images of the same scene (``harness.Passes``).

1. **Blocks.** The image is cut into blocks of ``block`` × ``block`` pixels (the last
   row/column of blocks absorbs the remainder). For every pass, every block and every
   colour channel the pixel mean is taken, giving K replicates per side of each block
   mean. Blocks much larger than the reconstruction filter's footprint (a box filter
   touches one pixel, Mitsuba's default Gaussian 2) share few samples with their
   neighbours, but the test does not need independence between blocks.
2. **Welch's t-test** (Welch 1947) per block and channel: ``t = (m_a - m_b) /
   sqrt(s_a²/K_a + s_b²/K_b)`` with the Welch–Satterthwaite degrees of freedom, and the
   two-sided Student-t p-value. A standard-error floor of 1e-6 of the mean (float32
   rounding) keeps zero-spread blocks (e.g. only a constant background) from being told
   apart by rounding; with zero spread on both sides they are equal (p = 1) or not (p = 0).
3. **Whole-image mean.** The same test on each pass's mean over all pixels and channels.
4. **Family-wise error.** α is split: α/2 for the image-mean test, α/2 for the m block
   tests, controlled by Holm's step-down procedure (Holm 1979), valid under any
   dependence between blocks. The scene fails if any hypothesis is rejected; the
   probability of failing two renderers that agree is at most α (Bonferroni over the two
   halves). The scene's p-value is the smallest α at which it fails:
   ``p = min(1, 2 min(p_image, m · min p_block))``.

Reported with it: the relative difference of the image means (a − b) / b with its 99%
confidence interval (Welch-t quantile; the uncertainty of the denominator is second
order and ignored), whose half-width is the smallest relative bias of the image mean
this run could detect, and the largest |t| with its block.

**Precision** (:func:`precision`): the 99% CI half-widths of the image mean and of the
median block test, relative to the mean of both sides' means. They depend on each side's
spread and on the sum of the two means only, not on their difference, which lets
``sequential`` choose the number of passes from them. The median is taken over the block
tests with any spread; exact blocks (a constant background) are left out.

Welch, B. L. (1947). The generalization of "Student's" problem when several different
population variances are involved. Biometrika 34(1/2), 28–35.
Holm, S. (1979). A simple sequentially rejective multiple test procedure. Scandinavian
Journal of Statistics 6(2), 65–70.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from .stats import holm_reject, t_quantile2, t_sf2, welch_t

DEFAULT_ALPHA = 0.01
DEFAULT_BLOCK = 8
RTOL = 1e-6
CHANNELS = "RGB"


def block_edges(n: int, block: int) -> np.ndarray:
    """Edges of ``max(1, n // block)`` blocks covering ``0..n``; the last one takes
    the remainder."""
    count = max(1, n // block)
    edges = np.arange(count + 1) * block
    edges[-1] = n
    return edges


def block_means(images: np.ndarray, block: int) -> np.ndarray:
    """Per-pass block means: (K, H, W, C) -> (K, By, Bx, C)."""
    K, H, W, C = images.shape
    ey, ex = block_edges(H, block), block_edges(W, block)
    out = np.empty((K, len(ey) - 1, len(ex) - 1, C))
    for i in range(len(ey) - 1):
        rows = images[:, ey[i]:ey[i + 1]]
        for j in range(len(ex) - 1):
            out[:, i, j] = rows[:, :, ex[j]:ex[j + 1]].mean(axis=(1, 2))
    return out


def relative_ci99(a: np.ndarray, b: np.ndarray):
    """99% CI half-widths of the difference of means along axis 0 of replicate arrays
    ``a`` (K_a, ...) and ``b`` (K_b, ...), relative to (|m_a| + |m_b|) / 2, and the mask
    of entries with any spread. Infinite where both means are 0 and there is spread."""
    ka, kb = a.shape[0], b.shape[0]
    ma, mb = a.mean(0), b.mean(0)
    va, vb = a.var(0, ddof=1), b.var(0, ddof=1)
    _, dof = welch_t(ma, va, ka, mb, vb, kb)
    half = np.asarray(t_quantile2(0.01, dof)) * np.sqrt(va / ka + vb / kb)
    level = (np.abs(ma) + np.abs(mb)) / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(level > 0, half / level, np.where(half > 0, np.inf, 0.0))
    return rel, (va + vb) > 0


@dataclass
class Precision:
    """What a comparison can resolve (module docstring, **Precision**)."""

    mean_ci99: float     # image mean: relative 99% CI half-width
    block_ci99: float    # the median block test's, over the tests with any spread

    def met(self, mean_target: float, block_target: float) -> bool:
        return self.mean_ci99 <= mean_target and self.block_ci99 <= block_target


def _precision(image_a, image_b, blocks_a, blocks_b) -> Precision:
    mean_ci = float(relative_ci99(image_a, image_b)[0])
    rel, noisy = relative_ci99(blocks_a, blocks_b)
    block_ci = float(np.median(rel[noisy])) if noisy.any() else 0.0
    return Precision(mean_ci, block_ci)


def precision(a: np.ndarray, b: np.ndarray, block: int = DEFAULT_BLOCK) -> Precision:
    """The :class:`Precision` of pass images ``a`` (K_a, H, W, 3) against ``b``."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return _precision(a.mean(axis=(1, 2, 3)), b.mean(axis=(1, 2, 3)),
                      block_means(a, block), block_means(b, block))


def welch(a: np.ndarray, b: np.ndarray):
    """Welch's test along axis 0 of replicate arrays ``a`` (K_a, ...) and ``b`` (K_b, ...).
    Returns (difference of means, its standard error, t, dof, two-sided p)."""
    ka, kb = a.shape[0], b.shape[0]
    ma, mb = a.mean(0), b.mean(0)
    va, vb = a.var(0, ddof=1), b.var(0, ddof=1)
    # Float32 rounding: a standard-error floor of RTOL relative to the mean, so that
    # exact (zero-spread) values equal to float32 precision are not told apart.
    floor = (RTOL * np.maximum(np.abs(ma), np.abs(mb))) ** 2
    va, vb = va + ka * floor / 2, vb + kb * floor / 2
    t, dof = welch_t(ma, va, ka, mb, vb, kb)
    t, dof = np.atleast_1d(np.asarray(t, float)), np.atleast_1d(np.asarray(dof, float))
    se = np.sqrt(va / ka + vb / kb)
    diff = ma - mb
    p = np.asarray(t_sf2(t, dof), np.float64).reshape(t.shape)
    # Zero spread on both sides: the means are exact.
    exact = np.atleast_1d(se == 0)
    if np.any(exact):
        d = np.atleast_1d(diff)
        p = np.where(exact, np.where(d == 0, 1.0, 0.0), p)
        t = np.where(exact, np.where(d == 0, 0.0, np.copysign(np.inf, d)), t)
    shape = np.shape(diff)
    return diff, se, t.reshape(shape), dof.reshape(shape), p.reshape(shape)


@dataclass
class Comparison:
    """Every figure of one comparison (see the module docstring)."""

    alpha: float
    block: int
    passes_a: int
    passes_b: int
    spp: tuple
    mean_a: float                    # whole-image mean over pixels and channels
    mean_b: float
    rel_diff: float                  # (mean_a - mean_b) / mean_b
    rel_ci99: float                  # 99% CI half-width of rel_diff
    mean_ci99: float                 # Precision: image mean (relative to both means)
    block_ci99: float                # Precision: the median block test
    rel_diff_rgb: list               # per channel
    rel_ci99_rgb: list
    t_image: float
    dof_image: float
    p_image: float
    blocks: tuple                    # (By, Bx)
    tests: int                       # block tests m = By * Bx * 3
    rejected_blocks: int             # Holm at alpha / 2
    max_abs_t: float
    max_t_where: dict                # block row/col, pixel box, channel
    min_p_block: float
    p_value: float                   # the scene's p-value
    passed: bool
    t_map: np.ndarray = field(repr=False, default=None)        # (By, Bx, 3)
    p_map: np.ndarray = field(repr=False, default=None)
    reject_map: np.ndarray = field(repr=False, default=None)

    def summary(self) -> dict:
        """The scalar figures, JSON-ready."""
        d = asdict(self)
        for k in ("t_map", "p_map", "reject_map"):
            d.pop(k)
        return _jsonable(d)

    def maps(self) -> dict:
        return {"t": _jsonable(self.t_map), "p": _jsonable(self.p_map),
                "rejected": self.reject_map.tolist()}


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (np.floating, float)):
        f = float(x)
        return f if math.isfinite(f) else (None if math.isnan(f) else
                                           ("inf" if f > 0 else "-inf"))
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def two_sample(a: np.ndarray, b: np.ndarray, block: int = DEFAULT_BLOCK,
            alpha: float = DEFAULT_ALPHA, spp=(None, None)) -> Comparison:
    """Test whether pass images ``a`` (K_a, H, W, 3) and ``b`` (K_b, H, W, 3) have the
    same expectation; ``b`` is the reference for relative figures."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if a.shape[1:] != b.shape[1:]:
        raise ValueError(f"image shapes differ: {a.shape[1:]} vs {b.shape[1:]}")
    if min(a.shape[0], b.shape[0]) < 2:
        raise ValueError("each side needs at least 2 passes")
    H, W, C = a.shape[1:]

    # Whole-image mean (all pixels and channels), and per channel.
    ia, ib = a.mean(axis=(1, 2, 3)), b.mean(axis=(1, 2, 3))
    diff, se, t_img, dof_img, p_img = (float(np.ravel(v)[0]) for v in welch(ia, ib))
    mb = float(ib.mean())
    q = t_quantile2(0.01, dof_img) if math.isfinite(dof_img) and dof_img > 0 else math.inf
    rel = diff / mb if mb != 0 else (0.0 if diff == 0 else math.inf)
    rel_ci = q * se / abs(mb) if mb != 0 else math.inf
    ca, cb = a.mean(axis=(1, 2)), b.mean(axis=(1, 2))
    dc, sc, _, dofc, _ = welch(ca, cb)
    mbc = cb.mean(0)
    rel_rgb, ci_rgb = [], []
    for c in range(C):
        qc = t_quantile2(0.01, float(dofc[c])) if dofc[c] > 0 else math.inf
        rel_rgb.append(float(dc[c] / mbc[c]) if mbc[c] != 0 else (0.0 if dc[c] == 0 else math.inf))
        ci_rgb.append(float(qc * sc[c] / abs(mbc[c])) if mbc[c] != 0 else math.inf)

    # Blocks.
    ba, bb = block_means(a, block), block_means(b, block)
    _, _, t_map, _, p_map = welch(ba, bb)
    m = p_map.size
    reject = holm_reject(p_map, alpha / 2)
    abs_t = np.where(np.isnan(t_map), 0.0, np.abs(t_map))
    idx = np.unravel_index(int(np.argmax(abs_t)), abs_t.shape)
    ey, ex = block_edges(H, block), block_edges(W, block)
    where = {"block_row": int(idx[0]), "block_col": int(idx[1]), "channel": CHANNELS[idx[2]],
             "pixels_y": [int(ey[idx[0]]), int(ey[idx[0] + 1])],
             "pixels_x": [int(ex[idx[1]]), int(ex[idx[1] + 1])]}
    prec = _precision(ia, ib, ba, bb)
    min_p = float(p_map.min())
    p_scene = min(1.0, 2.0 * min(p_img, m * min_p))
    passed = not (p_img <= alpha / 2 or bool(reject.any()))
    return Comparison(
        alpha=alpha, block=block, passes_a=a.shape[0], passes_b=b.shape[0], spp=tuple(spp),
        mean_a=float(ia.mean()), mean_b=mb, rel_diff=rel, rel_ci99=rel_ci,
        mean_ci99=prec.mean_ci99, block_ci99=prec.block_ci99,
        rel_diff_rgb=rel_rgb, rel_ci99_rgb=ci_rgb, t_image=t_img, dof_image=dof_img,
        p_image=p_img, blocks=tuple(p_map.shape[:2]), tests=int(m),
        rejected_blocks=int(reject.any(axis=-1).sum()), max_abs_t=float(abs_t[idx]),
        max_t_where=where, min_p_block=min_p, p_value=p_scene, passed=passed,
        t_map=t_map, p_map=p_map, reject_map=reject)


def one_sample(images: np.ndarray, expected: np.ndarray, alpha: float = DEFAULT_ALPHA,
               block: int = 4, rtol: float = 1e-3):
    """Test pass images (K, H, W, 3) against known per-pixel expectations (H, W, 3).

    Per block of ``block`` × ``block`` pixels and channel, a one-sample t-test of the
    per-pass block means (K − 1 dof) with Holm at ``alpha`` over all blocks and channels.
    Deviations up to ``rtol`` of the expectation are tolerated (the statistic is
    ``max(|m − e| − rtol |e|, 0) / se``): both renderers carry float32-level systematic
    errors of that order (Mitsuba 3 is 0.05% high on the closed furnace with
    max_depth 2). Returns (passed, rejected tests, largest |t|, relative error of the
    image mean)."""
    images = np.asarray(images, np.float64)
    K = images.shape[0]
    expected = np.broadcast_to(np.asarray(expected, np.float64), images.shape[1:])
    bm = block_means(images, block)
    e = block_means(expected[None], block)[0]
    m = bm.mean(0)
    se = bm.std(0, ddof=1) / math.sqrt(K)
    excess = np.maximum(np.abs(m - e) - rtol * np.abs(e), 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(excess == 0, 0.0, excess / se)
    p = np.asarray(t_sf2(t, K - 1), np.float64).reshape(t.shape)
    reject = holm_reject(p, alpha)
    rel = float(m.mean() / e.mean() - 1.0) if e.mean() != 0 else float(m.mean())
    return (not reject.any()), int(reject.sum()), float(np.max(np.abs(t))), rel
