"""Mitsuba 3.9.1: the ``checkerboard`` texture's ``eval_1`` swaps its two colours against
``eval``.

A checkerboard of color0 = 0.2 and color1 = 0.8, at the centres of the four squares of
one period: ``eval`` and ``eval_1`` must give the same value (the colours are grey).
Float parameters read ``eval_1``, so a ``blendbsdf`` whose weight is this checkerboard,
blending black and white diffuse, must have the albedo of a ``diffuse`` whose
reflectance is the same checkerboard; it has the other square's.

    python scenes/findings/checkerboard-eval-1-swapped.py
"""
try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import drjit as dr
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
CHECKER = {"type": "checkerboard", "color0": {"type": "rgb", "value": 0.2},
           "color1": {"type": "rgb", "value": 0.8}}
texture = mi.load_dict(CHECKER)
si = dr.zeros(mi.SurfaceInteraction3f, 4)
si.uv = mi.Point2f([0.25, 0.75, 0.25, 0.75], [0.25, 0.25, 0.75, 0.75])
si.wi, si.sh_frame = mi.Vector3f(0, 0, 1), mi.Frame3f(mi.Vector3f(0, 0, 1))
print(f"Mitsuba {mi.__version__}, {mi.variant()}; uv = (0.25, 0.25), (0.75, 0.25), "
      f"(0.25, 0.75), (0.75, 0.75)")
print(f"eval   {np.round(np.asarray(texture.eval(si))[0], 4)}")
print(f"eval_1 {np.round(np.asarray(texture.eval_1(si)), 4)}")

black, white = ({"type": "diffuse", "reflectance": {"type": "rgb", "value": v}} for v in (0, 1))
blend = mi.load_dict({"type": "blendbsdf", "weight": CHECKER, "a": black, "b": white})
diffuse = mi.load_dict({"type": "diffuse", "reflectance": CHECKER})
ctx, wo = mi.BSDFContext(), mi.Vector3f(0, 0, 1)
for name, bsdf in (("diffuse, reflectance = checkerboard", diffuse),
                   ("blendbsdf(black, white), weight = checkerboard", blend)):
    albedo = np.asarray(bsdf.eval(ctx, si, wo))[0] * np.pi   # f cos / (cos / pi) at wo = n
    print(f"{name:48s} albedo {np.round(albedo, 4)}")
