"""Mitsuba 3.9.1: a ``distant`` sensor inside a ``batch`` gets no scene bounds.

Renders ``distant-in-batch.xml`` (the distant sensor in a batch) and the same scene
with the same distant sensor on its own; the sensor looks down at the top of a
diffuse sphere (reflectance 0.5) under a uniform environment of radiance 1, so the
one pixel is exactly 0.5 in both.

    python scenes/findings/distant-in-batch.py
"""
from pathlib import Path

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
batched = mi.load_file(str(Path(__file__).with_suffix(".xml")))
film = {"type": "hdrfilm", "width": 1, "height": 1, "rfilter": {"type": "box"}}
alone = mi.load_dict({
    "type": "scene",
    "integrator": {"type": "path", "max_depth": 2},
    "sensor": {"type": "distant", "direction": [0, 0, -1], "target": [0, 0, 1], "film": film,
               "sampler": {"type": "independent", "sample_count": 1024}},
    "ball": {"type": "sphere", "center": [0, 0, 1], "radius": 0.3,
             "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": 0.5}}},
    "sky": {"type": "constant", "radiance": {"type": "rgb", "value": 1.0}},
})
print(f"Mitsuba {mi.__version__}, {mi.variant()}; path, max_depth 2, 16 passes of 1024 spp; "
      f"exact 0.5")
for name, scene in (("in a batch", batched), ("alone", alone)):
    passes = [np.asarray(mi.render(scene, seed=k)).mean() for k in range(16)]
    print(f"distant sensor {name:10s}: {np.mean(passes):.4f} +- "
          f"{np.std(passes, ddof=1) / 4:.4f} (1 s.e.)")
