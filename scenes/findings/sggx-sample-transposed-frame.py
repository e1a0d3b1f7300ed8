"""Mitsuba 3.9.1: the ``sggx`` phase function's samples do not follow its own density
unless wi = +-z.

Mitsuba's own test matrix S (``src/phase/tests/test_sggx.py``), 10^6 samples at each wi:
chi-square of the sampled directions in 16 x 32 cells of (cos theta, phi) against the
counts that ``eval_pdf``'s density gives (midpoint rule, 8 x 8 points a cell), and the
mean sampled direction against the density's. The weight is 1, so the samples must
follow the density. Then the same uniform numbers through Heitz et al. 2015's
Appendix B in numpy, with S in the frame (s, t, n) = columns of R taken as R^T S R
(the paper's S_kji) and as R S R^T: which one Mitsuba computes, and whether the
paper's follows the density.

    python scenes/findings/sggx-sample-transposed-frame.py
"""
try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import drjit as dr
import mitsuba as mi
import numpy as np
from scipy import stats

mi.set_variant("llvm_ad_rgb")
S = [1.0, 0.35, 0.32, 0.52, 0.44, 0.2]   # S_xx, S_yy, S_zz, S_xy, S_xz, S_yz
MATRIX = np.array([[S[0], S[3], S[4]], [S[3], S[1], S[5]], [S[4], S[5], S[2]]])
phase = mi.load_dict({"type": "sggx", "S": {
    "type": "gridvolume", "data": mi.TensorXf(np.tile(np.float32(S), (2, 2, 2, 1)))}})
ctx = mi.PhaseFunctionContext(None)
N, CELLS, SUB = 1_000_000, (16, 32), 8


def interactions(wi, n):
    mei = dr.zeros(mi.MediumInteraction3f, n)
    mei.wi, mei.p = mi.Vector3f(*wi), mi.Point3f(0.5, 0.5, 0.5)
    mei.sh_frame = mi.Frame3f(mei.wi)   # as Mitsuba's media set it
    return mei


def cell_of(d):
    mu = np.clip(((d[2] + 1) / 2 * CELLS[0]).astype(int), 0, CELLS[0] - 1)
    phi = np.clip((np.mod(np.arctan2(d[1], d[0]), 2 * np.pi) / (2 * np.pi) * CELLS[1]).astype(int), 0, CELLS[1] - 1)
    return mu * CELLS[1] + phi


def chi2(d, expected):
    counts = np.bincount(cell_of(d), minlength=expected.size)
    keep = expected * N > 5
    return stats.chisquare(counts[keep], expected[keep] / expected[keep].sum() * counts[keep].sum())


def heitz(wi, u2, s_kji, frame):
    """Appendix B of Heitz et al. 2015: a visible normal for S_kji, reflected about."""
    k, j, i = 0, 1, 2
    inv, tmp = 1 / np.sqrt(s_kji[i, i]), np.sqrt(s_kji[j, j] * s_kji[i, i] - s_kji[j, i] ** 2)
    m_k = [np.sqrt(abs(np.linalg.det(s_kji))) / tmp, 0, 0]
    m_j = [-inv * (s_kji[k, i] * s_kji[j, i] - s_kji[k, j] * s_kji[i, i]) / tmp, inv * tmp, 0]
    m_i = inv * s_kji[[k, j, i], i]
    uvw = np.asarray(mi.warp.square_to_cosine_hemisphere(mi.Point2f(u2)))   # Mitsuba's warp
    m = np.outer(m_k, uvw[0]) + np.outer(m_j, uvw[1]) + np.outer(m_i, uvw[2])
    m = frame @ (m / np.linalg.norm(m, axis=0))
    return -np.asarray(wi)[:, None] + 2 * (np.asarray(wi) @ m) * m


# Midpoints of SUB x SUB sub-cells of every cell.
mu = (np.arange(CELLS[0] * SUB) + 0.5) / (CELLS[0] * SUB) * 2 - 1
phi = (np.arange(CELLS[1] * SUB) + 0.5) / (CELLS[1] * SUB) * 2 * np.pi
M, P = np.meshgrid(mu, phi, indexing="ij")
grid = np.stack([np.sqrt(1 - M ** 2) * np.cos(P), np.sqrt(1 - M ** 2) * np.sin(P), M]).reshape(3, -1)
area = (2 / mu.size) * (2 * np.pi / phi.size)

print(f"Mitsuba {mi.__version__}, {mi.variant()}; sggx, S = {S}, {N} samples")
rng = np.random.default_rng(0)
for wi in ([0.0, 0.0, 1.0], [0.48, 0.6, 0.64]):
    _, pdf = phase.eval_pdf(ctx, interactions(wi, grid.shape[1]), mi.Vector3f(grid.astype(np.float32)))
    density = np.asarray(pdf).astype(np.float64) * area
    expected = np.bincount(cell_of(grid), density, CELLS[0] * CELLS[1])
    u2 = rng.random((2, N), np.float32)
    wo, weight, _ = phase.sample(ctx, interactions(wi, N), mi.Float(rng.random(N, np.float32)),
                                 mi.Point2f(u2))
    wo = np.asarray(wo)
    x2, p = chi2(wo, expected)
    print(f"wi = {wi}: chi-square {x2:.0f} on {np.count_nonzero(expected * N > 5) - 1} d.o.f., "
          f"p = {p:.2g}; weights {np.asarray(weight).min():.3f} to {np.asarray(weight).max():.3f}; "
          f"integral of the pdf {density.sum():.4f}")
    print(f"    mean sampled direction {np.round(wo.mean(axis=1), 4)} "
          f"(+- {wo.std(axis=1).max() / np.sqrt(N):.4f}); the density's "
          f"{np.round(grid @ density / density.sum(), 4)}")
    f = mi.Frame3f(mi.Vector3f(*wi))
    frame = np.stack([np.asarray(v).ravel() for v in (f.s, f.t, f.n)], axis=1)   # columns s, t, n
    for name, s_kji in (("R^T S R (paper)", frame.T @ MATRIX @ frame),
                        ("R S R^T", frame @ MATRIX @ frame.T)):
        d = heitz(wi, u2, s_kji, frame)
        print(f"    numpy, S_kji = {name:15s}: largest |wo - Mitsuba's wo| "
              f"{np.abs(d - wo).max():.1e}; chi-square p = {chi2(d, expected)[1]:.2g}")
