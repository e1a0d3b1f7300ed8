"""Mitsuba 3.9.1: ``ldsampler`` correlates the dimensions of a pixel, and its renders
disagree with ``independent``'s.

1. The sampler: with 16 samples a pixel, each 1D draw puts one sample in each 1/16
   stratum; whether a sample lies in the lower half of its stratum in two draws at
   once has chance 1/4 for any sampler whose dimensions are independent (the integral
   of that indicator over the unit square). Mitsuba's draws give 1/2.
2. A render: ``ldsampler-correlated-dimensions.xml`` with each sampler, 32 passes of
   64 spp; Welch's t of 8 x 8 blocks of 4 x 4 pixels between the two (|t| > 4 has
   chance 2e-4 a block if both have the same expectation). An argument sets the
   scene's ``max_depth`` (3, one indirect bounce, by default).

    python scenes/findings/ldsampler-correlated-dimensions.py [max_depth]
"""
import sys
from pathlib import Path

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
print(f"Mitsuba {mi.__version__}, {mi.variant()}")
N, PIXELS = 16, 4096
for name in ("ldsampler", "independent"):
    sampler = mi.load_dict({"type": name, "sample_count": N})
    sampler.set_samples_per_wavefront(N)
    sampler.seed(0, PIXELS * N)
    u = [np.asarray(sampler.next_1d()) for _ in range(3)]
    low = [np.mod(N * x, 1) < 0.5 for x in u]
    same = np.mean(np.mod(N * u[0], 1) == np.mod(N * u[2], 1))
    print(f"{name:11s} 1D draws 1 and 3 both in the lower half of their strata: "
          f"{np.mean(low[0] & low[2]):.4f} (expected 0.25 +- {np.sqrt(0.25 * 0.75 / PIXELS):.4f}); "
          f"the same position in their strata: {same:.4f} (expected 0)")

PASSES = 32
means = {}
for name in ("independent", "ldsampler"):
    scene = mi.load_file(str(Path(__file__).with_suffix(".xml")), sampler=name,
                         max_depth=sys.argv[1] if len(sys.argv) > 1 else "3")
    images = np.stack([np.asarray(mi.render(scene, seed=k)).mean(axis=2) for k in range(PASSES)])
    means[name] = images.reshape(PASSES, 8, 4, 8, 4).mean(axis=(2, 4))
a, b = means["independent"], means["ldsampler"]
diff = b.mean(0) - a.mean(0)
t = diff / np.sqrt((a.var(0, ddof=1) + b.var(0, ddof=1)) / PASSES)
worst = tuple(int(i) for i in np.unravel_index(np.abs(t).argmax(), t.shape))
print(f"render, max_depth {sys.argv[1] if len(sys.argv) > 1 else 3}, {PASSES} passes of 64 spp each: {np.count_nonzero(np.abs(t) > 4)} of 64 blocks "
      f"with |t| > 4, largest |t| {np.abs(t).max():.1f} (block {worst}, row and column: ldsampler "
      f"{diff[worst] / a.mean(0)[worst]:+.1%} against independent); image means "
      f"{b.mean():.4f} and {a.mean():.4f}")
print("t of each block (rows top to bottom):")
print(np.array2string(t, precision=1, floatmode="fixed", suppress_small=True))
