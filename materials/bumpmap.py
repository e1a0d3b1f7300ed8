"""``bumpmap``: a nested BSDF in the shading frame of a height field (Mitsuba 3.9.1's
``src/bsdfs/bumpmap.cpp``; Blinn, "Simulation of Wrinkled Surfaces", SIGGRAPH 1978).

The height ``h`` is a float texture (nested under any name; its channel average) times
``scale`` (default 1). The surface displaced by ``h`` along the shading normal ``n`` has,
neglecting the derivatives of ``n`` itself (so a constant offset of ``h`` changes
nothing), the tangents (``dp_du``, ``dp_dv`` first made tangent to ``n``)::

    ∂p'/∂u = dp_du - n (n·dp_du) + n ∂h/∂u,    ∂p'/∂v = dp_dv - n (n·dp_dv) + n ∂h/∂v

and the normal ``∂p'/∂u × ∂p'/∂v``, turned to the side of the geometric normal. The
gradient is the texture's ``eval_1_grad``. The frame built on that normal, the side
checks, ``flip_invalid_normals`` and ``use_shadowing_function`` are those of
:class:`~.composite.PerturbedBSDF`, except for the frame's tangent: Mitsuba 3.9.1 makes
the world-space ``dp_du`` orthogonal to the normal expressed in the shading frame,
``s = normalize(dp_du - n' (n'·dp_du))``, mixing the two frames; gptrace does the same,
so that anisotropic nested BSDFs are oriented alike (isotropic ones do not see ``s``).

The spectral and mono variants take the same gradient (the texture's, as Mitsuba's
``llvm_ad_spectral`` and ``llvm_ad_mono`` do): a bitmap's luminance, or a grey one's
value; in spectral a colour image must be ``raw`` (Mitsuba's ``eval_1_grad`` refuses the
sRGB model's texels, and so does :class:`~gptrace.textures.bitmap.Bitmap`).
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import dr
from gptrace.registry import register

from .composite import PerturbedBSDF, read_nested


@register("bsdf", "bumpmap")
class BumpMap(PerturbedBSDF):
    variants = ("rgb", "spectral", "mono")
    height = param.texture()
    scale = param.float("scale", 1.0)

    def __init__(self, props):
        super().__init__(props)
        (bsdf,), (self.height,) = read_nested(props, 1, 1)
        self.read_common(props, bsdf)

    def perturbation(self, si, active):
        _, grad = self.height.eval_1_grad(si, active)
        grad = grad * self.scale
        n = si.sh_frame.n
        dp_du = dr.fma(n, grad.x - dr.dot(n, si.dp_du), si.dp_du)
        dp_dv = dr.fma(n, grad.y - dr.dot(n, si.dp_dv), si.dp_dv)
        normal = dr.cross(dp_du, dp_dv)
        normal = dr.select(dr.dot(si.n, normal) < 0, -normal, normal)
        return si.to_local(normal)

    def tangent(self, si, n):
        # Mitsuba 3.9.1's: dp_du in world space against n in the shading frame.
        return dr.normalize(si.dp_du - n * dr.dot(n, si.dp_du))
