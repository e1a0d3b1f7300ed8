"""Mitsuba 3.9.1: ``direct`` adds a delta light once per emitter sample.

A diffuse plane (reflectance 0.5) lit head-on by a directional light of irradiance pi
has radiance 0.5 everywhere; the estimate must not depend on ``emitter_samples``. The
same scene with a point, spot or projector light in the directional light's place
must render the same at every ``emitter_samples`` as at 1.

    python scenes/findings/direct-delta-emitter-samples.py
"""
from pathlib import Path

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
SCENE = Path(__file__).with_suffix(".xml").read_text()
DIRECTIONAL = SCENE[SCENE.index('<emitter type="directional">'):SCENE.index("</scene>")]
#: The other delta lights, 1 above the plane, looking down at it.
LOOK = '<transform name="to_world"><lookat origin="0, 0, 1" target="0, 0, 0" up="0, 1, 0"/></transform>'
OTHERS = {
    "point": '<emitter type="point"><point name="position" x="0" y="0" z="1"/></emitter>',
    "spot": f'<emitter type="spot">{LOOK}</emitter>',
    "projector": f'<emitter type="projector">{LOOK}</emitter>',
}


def image_mean(xml: str, n: int) -> float:
    scene = mi.load_string(xml, emitter_samples=str(n))
    return float(np.asarray(mi.render(scene, seed=0)).mean())


print(f"Mitsuba {mi.__version__}, {mi.variant()}; image means, direct integrator")
print(f"{'light':12s} {'emitter_samples=1':>18s} {2:>10} {4:>10}   expected at every count")
for name, emitter in {"directional": DIRECTIONAL, **OTHERS}.items():
    xml = SCENE.replace(DIRECTIONAL, emitter + "\n")
    means = [image_mean(xml, n) for n in (1, 2, 4)]
    expected = "0.5 (closed form)" if name == "directional" else f"{means[0]:.6g} (as at 1)"
    print(f"{name:12s} {means[0]:18.6g} {means[1]:10.6g} {means[2]:10.6g}   {expected}")
