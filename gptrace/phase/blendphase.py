r"""``blendphase``: a linear blend of two phase functions (Mitsuba's
``src/phase/blendphase.cpp``).

``weight`` (required, as Mitsuba 3.9.1 requires it: a float, an ``rgb`` or a volume of
one or three channels, looked up at the scattering point ``mei.p`` with
:meth:`gptrace.volumes.volume.Volume.eval_1` and clamped to [0, 1]) and two nested phase
functions ``p₀``, ``p₁`` in the order given::

    p = (1 - w) p₀ + w p₁

``sample`` picks ``p₁`` where ``u1 <= w`` (reusing ``u1 / w``), else ``p₀`` (with
``(u1 - w) / (1 - w)``), as Mitsuba does, so both draw the same directions. It reports
the density with which the blend drew the direction, the mixture ``(1 - w) pdf₀ +
w pdf₁`` at it (the other phase function evaluated there), and the weight ``p / pdf``:
the one-sample balance heuristic over the two (Veach 1997, §9.2.4), so that ``sample``
and ``eval_pdf`` agree, as Mitsuba 3.9.1 reports them (the source of older versions
returned the chosen phase function's own pdf). A texture as ``weight``, which Mitsuba
wraps in a constant volume, is refused. A blend of a microflake phase function is one
too, with a projected area of 1, as in Mitsuba (which does not blend the areas).
"""
from __future__ import annotations

from gptrace import registry
from gptrace.backend import Bool, dr
from gptrace.registry import register
from gptrace.volumes.volume import read_volume

from .phase import PhaseFunction


@register("phase", "blendphase")
class BlendPhaseFunction(PhaseFunction):
    def __init__(self, props):
        phases = []
        for key, child in props.children():
            if key == "weight":
                continue
            if registry.kind_of(child.get("type")) not in ("phase", None):
                raise props.error(f"'{key}': a blendphase nests phase functions only (got "
                                  f"'{child.get('type')}')")
            if len(phases) == 2:
                raise props.error("cannot have more than two nested phase functions")
            phases.append(props.ctx.build(child, "phase", key))
        self.weight = read_volume(props, "weight", None)
        if len(phases) != 2:
            raise props.error(f"needs two nested phase functions (got {len(phases)})")
        self.phase_0, self.phase_1 = phases
        self.microflake = self.phase_0.microflake or self.phase_1.microflake

    def static_key(self):
        return (id(self),)   # its nested phase functions and volume are compiled in

    def _weight(self, mei, active):
        return dr.clip(self.weight.eval_1(mei.p, active), 0.0, 1.0)

    def _mixture(self, mei, wo, w, active):
        value_0, pdf_0 = self.phase_0.eval_pdf(mei, wo, active)
        value_1, pdf_1 = self.phase_1.eval_pdf(mei, wo, active)
        return dr.lerp(value_0, value_1, w), dr.lerp(pdf_0, pdf_1, w)

    def eval_pdf(self, mei, wo, active=True):
        active = Bool(active)
        return self._mixture(mei, wo, self._weight(mei, active), active)

    def sample(self, mei, u1, u2, active=True):
        active = Bool(active)
        w = self._weight(mei, active)
        first = active & (u1 <= w)   # p₁, Mitsuba's choice
        zeroth = active & ~first
        wo_0, _, pdf_0 = self.phase_0.sample(
            mei, dr.select(w < 1, (u1 - w) / (1.0 - w), 0.0), u2, zeroth)
        wo_1, _, pdf_1 = self.phase_1.sample(mei, dr.select(w > 0, u1 / w, 0.0), u2, first)
        wo = dr.select(first, wo_1, wo_0)
        drawn = active & (dr.select(first, pdf_1, pdf_0) > 0)
        value, pdf = self._mixture(mei, wo, w, drawn)
        ok = drawn & (pdf > 0)
        return wo, dr.select(ok, value / pdf, 0.0), dr.select(ok, pdf, 0.0)
