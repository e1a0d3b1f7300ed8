"""Mitsuba 3.9.1: ``roughplastic`` reports a nonzero density for directions below the
surface, where its value is 0 and its sampler returns no sample.

At an incident direction 30 degrees from the normal: pdf and eval_pdf at directions
below the surface (they must be 0, as every other one-sided BSDF of Mitsuba's
reports, roughconductor here), the density's integral over each
hemisphere (midpoint rule) and the share of ``sample`` calls that succeed, which
the density's integral over the directions it can return must equal.

    python scenes/findings/roughplastic-pdf-below-surface.py
"""
try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import drjit as dr
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
WI = [float(np.sin(np.radians(30))), 0.0, float(np.cos(np.radians(30)))]
ctx = mi.BSDFContext()


def interactions(n):
    si = dr.zeros(mi.SurfaceInteraction3f, n)
    si.wi, si.sh_frame = mi.Vector3f(*WI), mi.Frame3f(mi.Vector3f(0, 0, 1))
    return si


# Midpoint cells over (cos theta, phi), 1000 x 1000 on each hemisphere.
mu, phi = [(np.arange(1000) + 0.5) / 1000 * r for r in (1.0, 2 * np.pi)]
print(f"Mitsuba {mi.__version__}, {mi.variant()}; wi 30 deg from the normal, alpha 0.3")
for name in ("roughplastic", "roughconductor"):
    bsdf = mi.load_dict({"type": name, "alpha": 0.3})
    row = []
    for side in (1, -1):
        M, P = np.meshgrid(side * mu, phi, indexing="ij")
        d = np.stack([np.sqrt(1 - M ** 2) * np.cos(P), np.sqrt(1 - M ** 2) * np.sin(P), M])
        wo = mi.Vector3f(d.reshape(3, -1).astype(np.float32))
        pdf = np.asarray(bsdf.pdf(ctx, interactions(M.size), wo)).astype(np.float64)
        value, pdf2 = bsdf.eval_pdf(ctx, interactions(M.size), wo)
        row.append((pdf.sum() * (1 / 1000) * (2 * np.pi / 1000), pdf.max(),
                    np.asarray(pdf2).max(), np.asarray(value).max()))
    n = 1_000_000
    rng = np.random.default_rng(3)
    _, weight = bsdf.sample(ctx, interactions(n), mi.Float(rng.random(n, np.float32)),
                            mi.Point2f(rng.random((2, n), np.float32)))
    ok = np.mean(np.asarray(weight).max(axis=0) > 0)
    print(f"{name:15s} above: integral of pdf {row[0][0]:.4f}; below: integral {row[1][0]:.4f}, "
          f"max pdf {row[1][1]:.4f}, max eval_pdf pdf {row[1][2]:.4f}, max eval {row[1][3]:.1g}; "
          f"samples that succeed {ok:.4f}")
