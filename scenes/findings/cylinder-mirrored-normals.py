"""Mitsuba 3.9.1: a ``cylinder`` placed by a mirroring ``to_world`` samples positions
with normals opposite to those its ray hits report.

1. Pointwise: 1000 positions sampled on the cylinder, each hit again by a ray from
   outside; the sampled normal against the hit's normal (they must be equal).
2. ``cylinder-mirrored-normals.xml``: a floor lit by an emitting cylinder, direct
   light by emitter sampling only and by BSDF sampling only (8 passes of 256 spp),
   which must agree; with and without the mirroring.

    python scenes/findings/cylinder-mirrored-normals.py
"""
from pathlib import Path

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
print(f"Mitsuba {mi.__version__}, {mi.variant()}")
rng = np.random.default_rng(0)
for mirror in (1, -1):
    scene = mi.load_dict({"type": "scene", "tube": {
        "type": "cylinder", "to_world": mi.ScalarTransform4f().scale([mirror, 1, 1])}})
    ps = scene.shapes()[0].sample_position(0.0, mi.Point2f(rng.random((2, 1000), np.float32)))
    p, n = np.asarray(ps.p), np.asarray(ps.n)
    out = p * [[1], [1], [0]] / np.linalg.norm(p[:2], axis=0)   # the radial direction
    si = scene.ray_intersect(mi.Ray3f(mi.Point3f((p + 2 * out).astype(np.float32)),
                                      mi.Vector3f((-out).astype(np.float32))))
    cos, out_hit = np.sum(n * np.asarray(si.n), axis=0), np.sum(out * np.asarray(si.n), axis=0)
    print(f"scale x {mirror:+d}: sampled normal . hit normal from {cos.min():+.3f} to {cos.max():+.3f}"
          f", hit normal . outward from {out_hit.min():+.3f} to {out_hit.max():+.3f}"
          f" (hit within {np.abs(np.asarray(si.p) - p).max():.1e} of the sample)")

for mirror in (1, -1):
    means = []
    for emitter, bsdf in ((1, 0), (0, 1)):
        scene = mi.load_file(str(Path(__file__).with_suffix(".xml")), mirror=str(mirror),
                             emitter_samples=str(emitter), bsdf_samples=str(bsdf))
        passes = [np.asarray(mi.render(scene, seed=k)).mean() for k in range(8)]
        means.append(f"{np.mean(passes):.4f} +- {np.std(passes, ddof=1) / np.sqrt(8):.4f}")
    print(f"scale x {mirror:+d}: image mean by emitter sampling {means[0]}, "
          f"by BSDF sampling {means[1]}")
