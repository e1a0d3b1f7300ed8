"""Mitsuba 3.9.1: ``blendbsdf`` biases the samples of a delta lobe.

Renders ``blendbsdf-delta-lobe.xml`` (exact answer 0.75 in every pixel), then asks the
BSDF for the sample that picks the mirror at normal incidence: the mirror is chosen
with probability 0.5 and carries half of the blend, so its sample must have weight 1
(pdf 0.5, or Mitsuba's delta convention's 1 times the choice); Mitsuba adds the diffuse
lobe's value and density at the mirror direction to it, as if the delta lobe had a
density there.

    python scenes/findings/blendbsdf-delta-lobe.py
"""
from pathlib import Path

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
scene = mi.load_file(str(Path(__file__).with_suffix(".xml")))
pixels = np.asarray(mi.render(scene, seed=0)).mean(axis=2).ravel()
print(f"Mitsuba {mi.__version__}, {mi.variant()}; path, max_depth 2, 1024 spp, 64 pixels")
print(f"image mean {pixels.mean():.4f} +- {pixels.std(ddof=1) / np.sqrt(pixels.size):.4f}"
      f" (1 s.e.); exact 0.75")

bsdf = scene.shapes()[0].bsdf()
si = mi.SurfaceInteraction3f()
si.wi, si.sh_frame = mi.Vector3f(0, 0, 1), mi.Frame3f(mi.Vector3f(0, 0, 1))
ctx = mi.BSDFContext()
bs, weight = bsdf.sample(ctx, si, 0.75, mi.Point2f(0.3, 0.3))   # u > weight: the mirror
delta = mi.has_flag(bs.sampled_type, mi.BSDFFlags.DeltaReflection)
diffuse_pdf = 1 / np.pi   # cosine-weighted density at wo = n
print(f"mirror sample at wi = n: delta {bool(delta[0])}, wo {np.asarray(bs.wo).ravel()}, "
      f"pdf {bs.pdf[0]:.6f}, weight {np.asarray(weight)[0, 0]:.6f}")
print(f"  expected pdf 0.5 (the choice) and weight 1; Mitsuba's pdf is 0.5 + 0.5 / pi = "
      f"{0.5 + 0.5 * diffuse_pdf:.6f}, its weight (0.5 + 0.5 * 0.5 / pi) / that = "
      f"{(0.5 + 0.25 * diffuse_pdf) / (0.5 + 0.5 * diffuse_pdf):.6f}")
