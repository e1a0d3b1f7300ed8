"""``rawconstant``: one value everywhere, taken as given (Mitsuba's
``src/textures/rawconstant.cpp``).

``value`` is a float or a 3-vector, used without any colour conversion or bound check
(a reflectance of 1.5 or -2 is accepted, as Mitsuba accepts it); an ``rgb`` or a
``spectrum`` is refused, as by Mitsuba. A float is that value in R, G and B, and its
``eval_1``; a 3-vector is that RGB, and has no single value: its ``eval_1`` (a roughness,
say) is an error, as Mitsuba's is. In the spectral and mono variants a float is that
value at every wavelength (a ``uniform`` spectrum); a 3-vector can only be read as
three numbers there, and its ``eval`` is an error, as in Mitsuba ("eval() is not defined
for 3 channels").
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.core import variant
from gptrace.core.spectral_value import uniform_record
from gptrace.registry import register

from .texture import Texture


@register("texture", "rawconstant")
class RawConstant(Texture):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        super().__init__(props)
        if not props.has("value"):
            raise props.error("missing required parameter 'value' (a float or a 3-vector)")
        v = props.raw("value")
        ok = not isinstance(v, (dict, str, bool))
        a = np.asarray(v, np.float64).reshape(-1) if ok else np.zeros(0)
        if a.size not in (1, 3) or not np.all(np.isfinite(a)):
            raise props.error(f"parameter 'value' must be a finite float or 3-vector "
                              f"(got {v!r})")
        self.value = np.broadcast_to(a, (3,)).copy()
        self.scalar = a.size == 1
        # A 3-vector has no eval_1, so it is not packed with constants (whose single
        # value is their mean): it runs on its own lanes and refuses eval_1 there.
        self.constant = self.value if self.scalar else None
        #: A float's uniform spectrum, packed with a group's constants in spectral.
        self.spectral = uniform_record(a[0]) if self.scalar else None
        self.d65 = None

    def eval(self, si, active=True):
        if self.scalar:
            return variant.spectrum_type()(float(np.float32(self.value[0])))
        if variant.variant() != "rgb":
            raise ValueError(f"{self.where}: texture 'rawconstant' has a 3-vector value "
                             f"{self.value.tolist()}, which is no spectrum in the "
                             f"{variant.variant()} variant (Mitsuba: eval() is not defined "
                             "for 3 channels)")
        return Array3f(*[float(np.float32(c)) for c in self.value])

    def eval_1(self, si, active=True) -> Float:
        if not self.scalar:
            raise ValueError(f"{self.where}: texture 'rawconstant' has a 3-vector value "
                             f"{self.value.tolist()}, which has no single value (Mitsuba: "
                             "eval_1() is not defined for 3D-valued textures)")
        return Float(float(np.float32(self.value[0])))

    def eval_1_grad(self, si, active=True):
        """(``eval_1``, 0): constant everywhere (Mitsuba defines no gradient for it)."""
        return self.eval_1(si, active), dr.zeros(Array2f, dr.width(si.uv))

    def mean(self) -> np.ndarray:
        return self.value
