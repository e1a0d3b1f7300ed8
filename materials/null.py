"""``null``: a surface that does not interact with light (Mitsuba's ``src/bsdfs/null.cpp``).

Its one lobe passes light straight through: ``sample`` gives ``wo = -wi`` with pdf 1 and
weight 1, a delta lobe flagged ``null``; ``eval`` and ``pdf`` are 0 everywhere. The path
integrator then continues the path (a vertex of its depth), a camera ray seen only
through null surfaces stays invalid (alpha 0, Mitsuba's ``valid_ray``), and shadow rays
are blocked by it, as in Mitsuba's ``path``. It is the boundary of a medium in
``volpath``.
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, dr
from gptrace.core import variant
from gptrace.registry import register

from .bsdf import BSDF, BSDFSample


@register("bsdf", "null")
class Null(BSDF):
    variants = ("rgb", "spectral", "mono")
    smooth = False  # a delta lobe only: no emitter sampling at it

    def __init__(self, props):
        pass

    def eval_pdf(self, si, wo, active=True):
        return variant.spectrum_type()(0.0), Float(0.0)

    def eval_null_transmission(self, si, active=True):
        return dr.select(Bool(active), variant.spectrum_type()(1.0), 0.0)

    def sample(self, si, u1, u2, active=True):
        active = Bool(active)
        bs = BSDFSample(wo=-si.wi, pdf=dr.select(active, 1.0, 0.0), delta=Bool(True),
                        eta=Float(1.0), null=Bool(True))
        return bs, dr.select(active, variant.spectrum_type()(1.0), 0.0)
