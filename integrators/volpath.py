r"""``volpath``: Mitsuba's volumetric path tracer, on scenes without participating media.

Without media, Mitsuba's ``src/integrators/volpath.cpp`` computes on surfaces what
``path`` computes (:mod:`gptrace.integrators.path`): the same estimator, emitter
sampling with the power heuristic against BSDF sampling, the same ``max_depth`` and
``hide_emitters``. So it is that integrator, with one difference in its schedule:

- Russian roulette. ``volpath`` tests it at the top of its loop, before the vertex it
  leads to is counted (``depth > rr_depth``), where ``path`` tests it after counting
  the vertex it leaves (``depth >= rr_depth``): roulette begins one vertex later. The
  estimate has the same expectation; only its variance differs.

Parameters (Mitsuba's): ``max_depth`` (default -1, unbounded), ``rr_depth`` (default 5),
``hide_emitters`` (default false).

Not supported yet, and refused rather than rendered differently:
- participating media: a scene that declares a medium is an error of the loader, which
  names every plugin gptrace does not implement;
- null interfaces (the ``null``, ``mask`` and ``thindielectric`` BSDFs): ``volpath``
  lets shadow rays through them and does not count them as path vertices, where
  ``path`` does neither.
"""
from __future__ import annotations

from gptrace.errors import SceneError
from gptrace.registry import register

from .path import PathIntegrator

#: Mitsuba BSDFs with a null (pass-through) lobe, which volpath treats as interfaces.
NULL_INTERFACES = ("null", "mask", "thindielectric")


def null_interfaces(bsdfs) -> list[str]:
    """The names of the BSDFs among ``bsdfs``, or nested in them (a blend's, a twosided's
    sides), that have a null lobe."""
    found, seen, todo = set(), set(), list(bsdfs)
    while todo:
        b = todo.pop()
        if id(b) in seen:
            continue
        seen.add(id(b))
        if b.name in NULL_INTERFACES:
            found.add(b.name)
        todo += [v for v in vars(b).values() if getattr(v, "kind", None) == "bsdf"]
    return sorted(found)


@register("integrator", "volpath")
class VolpathIntegrator(PathIntegrator):
    def __init__(self, props):
        if props.has("mis"):
            raise props.error("'mis' is a parameter of 'path' only")
        super().__init__(props)
        # PathIntegrator applies roulette from vertex rr_depth on; volpath one later
        # (module docstring), so this holds Mitsuba's rr_depth + 1.
        self.rr_depth += 1

    def sample(self, scene, sampler, ray, active=True):
        """Radiance arriving along ``ray``; returns (L, valid)."""
        found = null_interfaces(scene.bsdfs.bsdfs)
        if found:
            raise SceneError(f"{scene.source}: volpath does not support null interfaces "
                             f"yet (BSDF {', '.join(found)}); use the path integrator")
        return super().sample(scene, sampler, ray, active)
