"""Mitsuba 3.9.1: ``roughdielectric``'s sample weight without visible-normal sampling
is not its own eval / pdf.

With ``sample_visible`` false, at an incident direction 80 degrees from the normal:
each sample's weight against the BSDF's eval / pdf at the sampled direction (they
must be equal), and the mean weight (an estimate of the albedo) against the mean of
eval / pdf over the same samples, the mean weight of visible-normal sampling and the
albedo by quadrature of eval over the sphere, all four the same albedo.

    python scenes/findings/roughdielectric-sample-weight.py [ggx|beckmann]
"""
import sys

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import drjit as dr
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
N = 2_000_000
DISTRIBUTION = sys.argv[1] if len(sys.argv) > 1 else "ggx"
THETA_I = np.radians(80)
rng = np.random.default_rng(1)
si = dr.zeros(mi.SurfaceInteraction3f, N)
si.wi = mi.Vector3f(float(np.sin(THETA_I)), 0.0, float(np.cos(THETA_I)))
si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
ctx = mi.BSDFContext()
u1, u2 = mi.Float(rng.random(N, np.float32)), mi.Point2f(rng.random((2, N), np.float32))


def mean(x):
    return f"{x.mean():.4f} +- {x.std() / np.sqrt(x.size):.4f}"


print(f"Mitsuba {mi.__version__}, {mi.variant()}; {DISTRIBUTION}, alpha 0.3, bk7 in air, "
      f"theta_i = 80 deg, {N} samples (+- 1 s.e.)")
for visible in (False, True):
    bsdf = mi.load_dict({"type": "roughdielectric", "distribution": DISTRIBUTION,
                         "alpha": 0.3, "sample_visible": visible})
    bs, weight = bsdf.sample(ctx, si, u1, u2)
    value, pdf = bsdf.eval_pdf(ctx, si, bs.wo)
    w, v, p = np.asarray(weight)[0], np.asarray(value)[0], np.asarray(pdf)
    ok = w > 0   # the samples that did not fail
    ratio = w[ok] / (v[ok] / p[ok])
    print(f"sample_visible={visible!s:5s} weight / (eval / pdf): median {np.median(ratio):.4f}, "
          f"5%-95% [{np.quantile(ratio, 0.05):.4f}, {np.quantile(ratio, 0.95):.4f}], "
          f"{np.mean(np.abs(ratio - 1) > 1e-3):.1%} off by more than 0.1%")
    print(f"{'':20s} mean weight {mean(w)}; mean eval / pdf {mean(np.where(ok, v / np.where(ok, p, 1), 0))}")
print("(failed samples count 0 in both means)")

# The albedo by the midpoint rule over (cos theta, phi), 2000 x 2000 cells.
mu, phi = [(np.arange(2000) + 0.5) / 2000 * r for r in (2.0, 2 * np.pi)]
M, P = np.meshgrid(mu - 1, phi, indexing="ij")
d = np.stack([np.sqrt(1 - M ** 2) * np.cos(P), np.sqrt(1 - M ** 2) * np.sin(P), M])
quad = dr.zeros(mi.SurfaceInteraction3f, M.size)
quad.wi, quad.sh_frame = si.wi, si.sh_frame
value = bsdf.eval(ctx, quad, mi.Vector3f(d.reshape(3, -1).astype(np.float32)))
print(f"albedo by quadrature of eval: {np.asarray(value)[0].astype(np.float64).sum() * (2 / 2000) * (2 * np.pi / 2000):.4f}")
