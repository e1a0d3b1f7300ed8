"""The phase-function interface.

Conventions (Mitsuba's, ``include/mitsuba/render/phase.h``): directions are in world
space; a phase function is queried at a medium interaction ``mei``
(:class:`gptrace.media.medium.MediumInteraction`) and reads its ``wi``, which points back
along the ray that reached the scattering point (``-ray.d``), and, where its parameters
vary in space, its point ``p``. ``wo`` points along the ray that leaves it, so forward
scattering is ``wo = -wi`` and ``cos θ = dot(wi, wo) = -1``. A phase function
``p(wi, wo)`` is a density over the sphere of ``wo`` (∫ p dωo = 1); ``eval_pdf`` returns
(p, the density of :meth:`sample`), and ``sample`` returns (wo, weight ``p / pdf``, pdf).
The local frame of a sample has ``wi`` as its +z axis
(:meth:`gptrace.core.frame.Frame.from_normal`, as Mitsuba's ``Frame3f(wi)``).

A *microflake* phase function (Jakob et al., "A radiative transfer framework for
rendering materials with anisotropic structure", SIGGRAPH 2010) also has a projected
area ``σ(wi)`` of its flakes, by which Mitsuba's media scale their extinction
(:meth:`projected_area`; 1 for the others).
"""
from __future__ import annotations

from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.plugin import Plugin


class PhaseFunction(Plugin):
    """A phase-function plugin. Subclasses implement :meth:`eval_pdf` and :meth:`sample`."""

    kind = "phase"
    #: Mitsuba's ``PhaseFunctionFlags::Microflake``: media scale σt by
    #: :meth:`projected_area`.
    microflake = False

    def eval_pdf(self, mei, wo: Array3f, active=True) -> tuple[Float, Float]:
        """(p(mei.wi, wo), the density with which :meth:`sample` draws ``wo``)."""
        raise NotImplementedError

    def sample(self, mei, u1: Float, u2: Array2f,
               active=True) -> tuple[Array3f, Float, Float]:
        """(wo drawn from ``mei.wi``, its weight p / pdf, its pdf)."""
        raise NotImplementedError

    def projected_area(self, mei, active=True) -> Float:
        """The flakes' projected area towards ``mei.wi`` at ``mei.p`` (Mitsuba's
        ``PhaseFunction::projected_area``: 1 unless a subclass says otherwise)."""
        return dr.full(Float, 1.0, dr.width(mei.wi))

    def max_projected_area(self) -> float:
        """The largest :meth:`projected_area` anywhere (Mitsuba's: 1 unless a subclass
        says otherwise)."""
        return 1.0
