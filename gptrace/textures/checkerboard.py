"""``checkerboard``: two textures in alternating squares of the uv plane.

Mitsuba's ``src/textures/checkerboard.cpp``: with ``(u, v) = to_uv (uv)`` (a 2D affine
map; of a 4x4 ``to_uv``, rows and columns 0, 1 and 3, so a ``<translate>`` moves the
pattern), the texture is ``color0`` where ``frac(u) > 0.5`` and ``frac(v) > 0.5`` agree,
else ``color1`` (defaults 0.4 and 0.2).

The single-channel value (``eval_1``, for parameters such as a roughness) swaps the two,
as Mitsuba 3.9.1's ``Checkerboard::eval_1`` does (it tests the opposite condition to
``eval``); gptrace keeps that so that scenes render alike in both.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Bool, dr
from gptrace.registry import register

from .texture import Texture


@register("texture", "checkerboard")
class Checkerboard(Texture):
    variants = ("rgb", "spectral", "mono")
    color0 = param.texture("color0", 0.4, "reflectance")
    color1 = param.texture("color1", 0.2, "reflectance")

    def __init__(self, props):
        super().__init__(props)
        self.to_uv = np.asarray(props.transform("to_uv"), np.float64)[np.ix_([0, 1, 3], [0, 1, 3])]

    def _first(self, si) -> Bool:
        """Where ``color0`` applies."""
        m = [[float(np.float32(x)) for x in row] for row in self.to_uv]
        uv = Array2f(m[0][0] * si.uv.x + m[0][1] * si.uv.y + m[0][2],
                     m[1][0] * si.uv.x + m[1][1] * si.uv.y + m[1][2])
        upper = (uv - dr.floor(uv)) > 0.5
        return upper.x == upper.y

    def eval(self, si, active=True):
        active = Bool(active)
        first = self._first(si)
        return dr.select(first, self.color0.eval(si, active & first),
                         self.color1.eval(si, active & ~first))

    def eval_1(self, si, active=True):
        active = Bool(active)
        first = ~self._first(si)  # Mitsuba's eval_1 (see the module docstring)
        return dr.select(first, self.color0.eval_1(si, active & first),
                         self.color1.eval_1(si, active & ~first))

    def mean(self):
        return 0.5 * (self.color0.mean() + self.color1.mean())
