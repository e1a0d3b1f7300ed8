"""``mask``: an opacity mask over a nested BSDF (Mitsuba's ``src/bsdfs/mask.cpp``).

With ``a = clamp(opacity, 0, 1)`` (``opacity``: a float texture, default 0.5, its
channel average)::

    f_mask = a f_nested + (1 - a) δ(wo + wi)

``eval`` and ``pdf`` are the nested BSDF's times ``a``. ``sample`` picks the nested BSDF
where ``u1 < a`` and samples it with ``u1 / a``: its pdf times ``a``, its own weight (the
two ``a`` cancel); otherwise the null lobe: ``wo = -wi``, pdf ``1 - a``, weight 1, a delta
lobe flagged ``null``, as in Mitsuba 3.9.1 (which scales the nested pdf by ``a``; older
Mitsuba versions did not).
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.core import variant
from gptrace.registry import register

from .bsdf import BSDFSample
from .composite import Composite, fraction, read_nested


@register("bsdf", "mask")
class Mask(Composite):
    variants = ("rgb", "spectral", "mono")
    opacity = param.texture("opacity", 0.5, "unbounded")  # clamped where used
    nested = param.plugin()

    def __init__(self, props):
        super().__init__(props)
        (self.nested,), _ = read_nested(props, 1, skip=("opacity",))
        self.smooth = self.nested.smooth

    def eval_pdf(self, si, wo, active=True):
        a = fraction(self.opacity, si, active)
        value, pdf = self.nested.eval_pdf(si, wo, active)
        return value * a, pdf * a

    def eval_null_transmission(self, si, active=True):
        return variant.spectrum_type()(1.0 - fraction(self.opacity, si, active))

    def sample(self, si, u1, u2, active=True):
        active = Bool(active)
        a = fraction(self.opacity, si, active)
        opaque = active & (u1 < a)
        bs_n, weight_n = self.nested.sample(si, dr.select(a > 0, u1 / a, 0.0), u2, opaque)
        bs = BSDFSample(wo=-si.wi, pdf=dr.select(active, 1.0 - a, 0.0), delta=Bool(True),
                        eta=Float(1.0), null=Bool(True))
        bs_n.pdf = bs_n.pdf * a
        return (dr.select(opaque, bs_n, bs),
                dr.select(opaque, weight_n, dr.select(active, variant.spectrum_type()(1.0), 0.0)))
