"""Mitsuba 3.9.1: ``hair`` samples its p = 3 lobe in the fibre's cross section.

A clear fibre (sigma_a = 0), wi oblique; the fibre runs along the shading frame's t
(y here), so sin(theta_o) = wo.y. Mitsuba's own density has no mass on the plane
wo.y = 0, so about N * 2 eps * (the integral of its pdf along that plane) samples
may lie within eps of it; Mitsuba puts about the p = 3 lobe's share of its samples
exactly on it.

    python scenes/findings/hair-p3-cross-section.py
"""
try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import drjit as dr
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
N, EPS = 1_000_000, 1e-4
WI = np.array([0.3, 0.4, 0.8]) / np.linalg.norm([0.3, 0.4, 0.8])
bsdf = mi.load_dict({"type": "hair", "sigma_a": 0.0})
ctx = mi.BSDFContext()


def interactions(n):
    si = dr.zeros(mi.SurfaceInteraction3f, n)
    si.wi, si.sh_frame = mi.Vector3f(*map(float, WI)), mi.Frame3f(mi.Normal3f(0, 0, 1))
    return si


rng = np.random.default_rng(7)
bs, weight = bsdf.sample(ctx, interactions(N), mi.Float(rng.random(N, np.float32)),
                         mi.Point2f(rng.random((2, N), np.float32)))
wo, ok = np.asarray(bs.wo), np.asarray(weight).max(axis=0) > 0

# The density along the cross section: wo = (cos phi, 0, sin phi), d omega = d(wo.y) d phi.
phi = (np.arange(4096) + 0.5) / 4096 * 2 * np.pi
plane = np.stack([np.cos(phi), np.zeros_like(phi), np.sin(phi)]).astype(np.float32)
_, pdf = bsdf.eval_pdf(ctx, interactions(phi.size), mi.Vector3f(plane))
band = 2 * EPS * np.asarray(pdf).astype(np.float64).sum() * (2 * np.pi / phi.size)
print(f"Mitsuba {mi.__version__}, {mi.variant()}; hair, sigma_a 0, wi {np.round(WI, 3)}, {N} samples")
print(f"samples with |wo.y| < {EPS:g}: {np.count_nonzero(ok & (np.abs(wo[1]) < EPS))}, "
      f"exactly 0: {np.count_nonzero(ok & (wo[1] == 0))}; "
      f"expected from Mitsuba's pdf: {N * band:.1f}")
