"""The phase-function interface.

Conventions (Mitsuba's, ``include/mitsuba/render/phase.h``): directions are in world
space; ``wi`` points back along the ray that reached the scattering point (``-ray.d``),
``wo`` along the ray that leaves it, so forward scattering is ``wo = -wi`` and
``cos θ = dot(wi, wo) = -1``. A phase function ``p(wi, wo)`` is a density over the sphere
of ``wo`` (∫ p dωo = 1); ``eval_pdf`` returns (p, the density of :meth:`sample`), and
``sample`` returns (wo, weight ``p / pdf``, pdf). The local frame of a sample has ``wi``
as its +z axis (:meth:`gptrace.core.frame.Frame.from_normal`, as Mitsuba's ``Frame3f(wi)``).
"""
from __future__ import annotations

from gptrace.backend import Array2f, Array3f, Float
from gptrace.plugin import Plugin


class PhaseFunction(Plugin):
    """A phase-function plugin. Subclasses implement :meth:`eval_pdf` and :meth:`sample`."""

    kind = "phase"

    def eval_pdf(self, wi: Array3f, wo: Array3f, active=True) -> tuple[Float, Float]:
        """(p(wi, wo), the density with which :meth:`sample` draws ``wo``)."""
        raise NotImplementedError

    def sample(self, wi: Array3f, u1: Float, u2: Array2f,
               active=True) -> tuple[Array3f, Float, Float]:
        """(wo drawn from ``wi``, its weight p / pdf, its pdf)."""
        raise NotImplementedError
