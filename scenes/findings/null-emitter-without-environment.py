"""Mitsuba 3.9.1: a camera ray that meets only a ``null`` surface's emitter is black
unless the scene has an environment emitter.

Renders ``null-emitter-without-environment.xml`` (an area light with a null BSDF
filling the view; every pixel must be its radiance, 1) as it is, and with a black
``constant`` environment added, which adds no light and must change nothing; with
``path`` and ``volpath``.

    python scenes/findings/null-emitter-without-environment.py
"""
from pathlib import Path

try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
XML = Path(__file__).with_suffix(".xml").read_text()
BLACK_SKY = '<emitter type="constant"><rgb name="radiance" value="0"/></emitter>\n</scene>'
print(f"Mitsuba {mi.__version__}, {mi.variant()}; image means, exact 1")
for integrator in ("path", "volpath"):
    xml = XML.replace('<integrator type="path"/>', f'<integrator type="{integrator}"/>')
    plain = np.asarray(mi.render(mi.load_string(xml))).mean()
    sky = np.asarray(mi.render(mi.load_string(xml.replace("</scene>", BLACK_SKY)))).mean()
    print(f"{integrator:8s} without an environment {plain:.4f}; with a black constant one {sky:.4f}")
