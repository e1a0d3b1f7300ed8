"""Mitsuba 3.9.1: Beckmann visible-normal sampling weighs its samples with an
approximate shadowing term, so their mean weight is not the albedo at grazing angles.

``roughconductor`` (Beckmann, alpha 0.3, the default sample_visible) at incident
directions 70, 80 and 88 degrees from the normal: the mean sample weight (an estimate
of the albedo, since every weight is eval / pdf) against the albedo by quadrature of
eval over the sphere, and their ratio against the ratio of the exact Smith G1 of the
incident direction, 1 / (1 + Lambda), to Walter et al.'s rational approximation that
Mitsuba evaluates. The sampler inverts the exact distribution of visible normals,
D G1_exact |wi.m| / cos(theta_i); the pdf and weights use G1_approx instead.

    python scenes/findings/beckmann-visible-g1.py
"""
import math

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import drjit as dr
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
N = 2_000_000
ALPHA = 0.3


def g1_exact(a: float) -> float:
    """Smith's G1 of the Beckmann distribution (Walter et al. 2007, eq. 25)."""
    return 2 / (1 + math.erf(a) + math.exp(-a * a) / (a * math.sqrt(math.pi)))


def g1_approx(a: float) -> float:
    """Walter et al. 2007, eq. 27, as Mitsuba evaluates it."""
    return 1.0 if a >= 1.6 else (3.535 * a + 2.181 * a * a) / (1 + 2.276 * a + 2.577 * a * a)


print(f"Mitsuba {mi.__version__}, {mi.variant()}; roughconductor beckmann, alpha {ALPHA}, "
      f"{N} samples (+- 1 s.e.)")
bsdf = mi.load_dict({"type": "roughconductor", "distribution": "beckmann", "alpha": ALPHA})
ctx = mi.BSDFContext()
for degrees in (70, 80, 88):
    theta = np.radians(degrees)
    rng = np.random.default_rng(1)
    si = dr.zeros(mi.SurfaceInteraction3f, N)
    si.wi = mi.Vector3f(float(np.sin(theta)), 0.0, float(np.cos(theta)))
    si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
    u1, u2 = mi.Float(rng.random(N, np.float32)), mi.Point2f(rng.random((2, N), np.float32))
    _, weight = bsdf.sample(ctx, si, u1, u2)
    w = np.asarray(weight)[0].astype(np.float64)
    # The albedo by the midpoint rule over (cos theta, phi), 2000 x 2000 cells.
    mu, phi = [(np.arange(2000) + 0.5) / 2000 * r for r in (2.0, 2 * np.pi)]
    M, P = np.meshgrid(mu - 1, phi, indexing="ij")
    d = np.stack([np.sqrt(1 - M ** 2) * np.cos(P), np.sqrt(1 - M ** 2) * np.sin(P), M])
    quad = dr.zeros(mi.SurfaceInteraction3f, M.size)
    quad.wi, quad.sh_frame = si.wi, si.sh_frame
    value = bsdf.eval(ctx, quad, mi.Vector3f(d.reshape(3, -1).astype(np.float32)))
    albedo = np.asarray(value)[0].astype(np.float64).sum() * (2 / 2000) * (2 * np.pi / 2000)
    a = 1 / (ALPHA * math.tan(theta))
    print(f"theta_i {degrees}: mean weight {w.mean():.4f} +- {w.std() / np.sqrt(N):.4f}, "
          f"albedo by quadrature {albedo:.4f}, ratio {w.mean() / albedo:.5f}; "
          f"G1_exact / G1_approx of wi {g1_exact(a) / g1_approx(a):.5f}")
