"""``normalmap``: a nested BSDF in the shading frame a normal map gives (Mitsuba 3.9.1's
``src/bsdfs/normalmap.cpp``).

The ``normalmap`` texture (RGB, required) encodes the perturbed normal in the shading
frame of the interaction (``s`` along ``dp_du``, the shading normal ``n``):
``n' = 2 rgb - 1``, so ``(0.5, 0.5, 1)`` leaves the surface as it is. The frame built on
``n'``, the side checks, ``flip_invalid_normals`` and ``use_shadowing_function`` are
those of :class:`~.composite.PerturbedBSDF`.
"""
from __future__ import annotations

from gptrace import param
from gptrace.registry import register

from .composite import PerturbedBSDF, read_nested


@register("bsdf", "normalmap")
class NormalMap(PerturbedBSDF):
    normalmap = param.texture()

    def __init__(self, props):
        super().__init__(props)
        if not props.has("normalmap"):
            raise props.error("missing required parameter 'normalmap' (an RGB texture)")
        # Its channels are coordinates, not reflectances: a bitmap read raw may hold any
        # value, and Mitsuba checks none.
        self.normalmap = props.texture("normalmap", None, "unbounded")
        (bsdf,), _ = read_nested(props, 1, skip=("normalmap",))
        self.read_common(props, bsdf)

    def perturbation(self, si, active):
        return self.normalmap.eval(si, active) * 2.0 - 1.0
