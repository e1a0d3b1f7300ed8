"""The BSDF interface, and the per-lane dispatch over a scene's BSDFs.

Conventions (stated once, for every BSDF): directions are local to the shading frame
(normal = +z) and point away from the surface: ``si.wi`` towards where the light goes
(the camera side), ``wo`` towards where it comes from. As in Mitsuba, ``eval`` returns
the BSDF times the foreshortening, ``f(wi, wo) |cos θo|``, and ``sample`` returns ``wo``
with the weight ``f |cos θo| / pdf``.

Transport mode (Mitsuba's ``TransportMode``): BSDFs evaluate for *radiance* (camera
paths), or, inside :func:`importance_transport`, for *importance* (light paths,
``ptracer``). The two differ only where light refracts: radiance is compressed with the
solid angle across the interface, by η_ti² = (η_i / η_t)² (Veach 1997, §5.2), importance
is not; the BSDFs that refract take that factor from :func:`radiance_scale`. The mode is
read while a kernel is traced, as a constant of the kernel. The shading-normal correction
of the adjoint BSDF (Veach 1997, §5.3) is the light tracer's, as in Mitsuba.

A shape binds a *front* BSDF and a *back* BSDF (none: one-sided). Hits on the back side
(``wi.z < 0``) of a shape with a back BSDF are evaluated with it after mirroring both
directions through the tangent plane (``twosided``, :meth:`BSDF.sides`).
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass, field, replace

import numpy as np

from gptrace.backend import Array2f, Array3f, Bool, Float, Int32, UInt32, device_array, dr
from gptrace.core import variant
from gptrace.plugin import Plugin, PluginTable


@dataclass
class BSDFSample:
    wo: Array3f = field(default_factory=Array3f)  # sampled direction (local)
    pdf: Float = field(default_factory=Float)     # its density (solid angle); of a delta lobe, its selection probability
    delta: Bool = field(default_factory=Bool)     # from a delta lobe (no NEE, no MIS at the next emitter hit)
    eta: Float = field(default_factory=Float)     # relative IOR along wo (1 for reflection)
    null: Bool = field(default_factory=Bool)      # passed straight through (null lobe: wo = -wi)
    DRJIT_STRUCT = {"wo": Array3f, "pdf": Float, "delta": Bool, "eta": Float, "null": Bool}


_importance = False   # the transport mode of the kernels being traced (module docstring)


@contextmanager
def importance_transport():
    """BSDFs traced within evaluate for importance (Mitsuba's ``TransportMode::
    Importance``), as a light tracer needs them."""
    global _importance
    before, _importance = _importance, True
    try:
        yield
    finally:
        _importance = before


def transports_importance() -> bool:
    return _importance


def radiance_scale(eta_ti):
    """The factor of light refracted into a medium of relative index 1 / ``eta_ti``:
    ``eta_ti²`` for radiance, 1 for importance (module docstring)."""
    return 1.0 if _importance else dr.square(eta_ti)


def mirror(w: Array3f, sign) -> Array3f:
    """``w`` mirrored through the tangent plane where ``sign`` is -1 (kept where +1):
    how a back-side BSDF sees directions (``twosided``)."""
    return Array3f(w.x, w.y, w.z * sign)


class BSDF(Plugin):
    """A BSDF plugin. Subclasses implement :meth:`eval_pdf` and :meth:`sample`."""

    kind = "bsdf"
    variants = ("rgb",)   # each plugin lists those it renders in
    #: Whether the BSDF has a non-delta lobe, where emitter sampling is worthwhile.
    smooth = True

    def eval_pdf(self, si, wo: Array3f, active=True) -> tuple[Array3f, Float]:
        """(``f(si.wi, wo) |cos θo|``, the density with which :meth:`sample` draws ``wo``)."""
        raise NotImplementedError

    def sample(self, si, u1: Float, u2: Array2f, active=True) -> tuple[BSDFSample, Array3f]:
        """(a direction ``wo`` drawn from ``si.wi``, its weight ``f |cos θo| / pdf``)."""
        raise NotImplementedError

    def eval(self, si, wo: Array3f, active=True) -> Array3f:
        return self.eval_pdf(si, wo, active)[0]

    def eval_null_transmission(self, si, active=True) -> Array3f:
        """The weight of the light that passes straight through along ``-si.wi`` (the
        null lobe's); 0 for a BSDF without one. ``volpath``'s shadow rays carry it."""
        return variant.spectrum_type()(0.0)

    def pdf(self, si, wo: Array3f, active=True) -> Float:
        return self.eval_pdf(si, wo, active)[1]

    def sides(self) -> tuple["BSDF", "BSDF | None"]:
        """(front, back) as bound to a shape: a plain BSDF is one-sided."""
        return self, None


class BSDFTable:
    """The BSDFs of a scene and which of them each shape uses on each side."""

    def __init__(self, bsdfs: list[BSDF], shape_bsdf: list[BSDF]):
        leaves, front, back = [], [], []

        def index(b: BSDF | None) -> int:
            if b is None:
                return -1
            for k, other in enumerate(leaves):
                if other is b:
                    return k
            leaves.append(b)
            return len(leaves) - 1

        for b in bsdfs:
            for side in b.sides():
                index(side)
        for b in shape_bsdf:
            f, bk = b.sides()
            front.append(index(f))
            back.append(index(bk))
        self.bsdfs = leaves
        self.table = PluginTable(leaves)
        self.front = device_array(Int32, np.asarray(front or [0], np.int32))
        self.back = device_array(Int32, np.asarray(back or [-1], np.int32))
        self.any_back = any(b >= 0 for b in back)

    def _side(self, si, active):
        """(BSDF index, z sign) for the side of the hit shape that ``si.wi`` sees."""
        front = dr.gather(Int32, self.front, si.shape, active)
        if not self.any_back:
            return UInt32(front), Float(1.0)
        back = dr.gather(Int32, self.back, si.shape, active)
        use_back = (si.wi.z < 0) & (back >= 0)
        return UInt32(dr.select(use_back, back, front)), dr.select(use_back, -1.0, 1.0)

    def eval_pdf(self, si, wo: Array3f, active=True):
        """(f |cos θo|, pdf) of the BSDF on the side of the hit shape ``si.wi`` sees."""
        active = Bool(active) & si.valid
        index, sign = self._side(si, active)
        si_side = replace(si, wi=mirror(si.wi, sign))
        wo_side = mirror(wo, sign)
        return self.table.dispatch(index, active,
                                   lambda b, here: b.eval_pdf(si_side, wo_side, here),
                                   (variant.spectrum_type()(0.0), Float(0.0)))

    def sample(self, si, u1: Float, u2: Array2f, active=True):
        """(BSDFSample, weight) of the BSDF on the side of the hit shape ``si.wi`` sees."""
        active = Bool(active) & si.valid
        index, sign = self._side(si, active)
        si_side = replace(si, wi=mirror(si.wi, sign))
        bs, weight = self.table.dispatch(index, active,
                                         lambda b, here: b.sample(si_side, u1, u2, here),
                                         (dr.zeros(BSDFSample), variant.spectrum_type()(0.0)))
        bs.wo = mirror(bs.wo, sign)
        return bs, weight

    def eval_null_transmission(self, si, active=True) -> Array3f:
        """The null-lobe weight of the BSDF on the side of the hit shape ``si.wi`` sees."""
        active = Bool(active) & si.valid
        index, sign = self._side(si, active)
        si_side = replace(si, wi=mirror(si.wi, sign))
        return self.table.dispatch(index, active,
                                   lambda b, here: b.eval_null_transmission(si_side, here),
                                   variant.spectrum_type()(0.0))

    def has_smooth(self, si, active=True) -> Bool:
        """Whether the BSDF seen at ``si`` has a non-delta lobe (then the integrator
        samples emitters there)."""
        active = Bool(active) & si.valid
        index, _ = self._side(si, active)
        return self.table.dispatch(index, active, lambda b, here: Bool(b.smooth), Bool(False))
