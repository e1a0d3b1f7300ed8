"""One loaded scene whose integrator and sampler are swapped per combination, and the
clock its renders are timed with.

Seconds are elapsed (``wall``), CPU seconds of the process (``cpu``), or those of any
callable returning seconds: a test injects one that advances only as work is done, so
that the equal-time search is deterministic.
"""
from __future__ import annotations

import copy
import time

import numpy as np

from .specs import is_spec, spec_dict

#: ``wall``: elapsed seconds; ``cpu``: CPU seconds of the process, all its threads, which
#: other jobs on a shared machine do not inflate (on an idle one, wall ~ cpu / threads).
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}
#: Seed of the untimed renders that compile kernels: far from those of the compared
#: renders (``seed + repeat``).
WARM_SEED = 39999


def clock_of(clock):
    """(callable, name) of a clock: a name of :data:`CLOCKS` or a callable."""
    if callable(clock):
        return clock, getattr(clock, "__name__", type(clock).__name__)
    if clock not in CLOCKS:
        raise ValueError(f"clock {clock!r} is not one of {', '.join(CLOCKS)}")
    return CLOCKS[clock], clock


def _kind(d) -> str | None:
    from gptrace import registry
    return registry.kind_of(d.get("type")) if isinstance(d, dict) else None


def _child(d: dict, kind: str):
    """(key, value) of the first plugin of ``kind`` among ``d``'s entries, or None."""
    for k, v in d.items():
        if _kind(v) == kind:
            return k, v
    return None


class Bench:
    """One loaded scene whose integrator and sampler are swapped per combination."""

    def __init__(self, scene, params: dict | None = None, res: int | None = None,
                 clock="wall"):
        from gptrace.scenes import resolve

        from gptrace.loader import load_dict
        from gptrace.readers.xml import load_xml

        src = resolve(scene)
        self.source = src if isinstance(src, str) else "<dict>"
        d = copy.deepcopy(src) if isinstance(src, dict) else load_xml(src, **(params or {}))
        sensor = _child(d, "sensor")
        if sensor is None:
            d["sensor"] = sensor_d = {"type": "perspective"}
        else:
            sensor_d = sensor[1]
        film = _child(sensor_d, "film")
        film_d = film[1] if film else sensor_d.setdefault("film", {"type": "hdrfilm"})
        if res is not None:
            # ``res`` pixels on the short side, the film's aspect ratio kept (Mitsuba's
            # defaults 768 x 576 where the file gives none).
            from ..harness import fitted_size
            film_d["width"], film_d["height"] = fitted_size(
                (film_d.get("width", 768), film_d.get("height", 576)), res)
        sampler = _child(sensor_d, "sampler")
        self.scene_sampler = {k: v for k, v in (sampler[1] if sampler else
                                                {"type": "independent"}).items()
                              if not k.startswith("__") and k != "sample_count"}
        integ = _child(d, "integrator")
        self.scene_integrator = ({k: v for k, v in integ[1].items() if not k.startswith("__")}
                                 if integ else {"type": "path"})
        self.scene = load_dict(d, source=self.source)
        self.size = tuple(self.scene.film.size)  # (W, H)
        self.params = dict(params or {})
        self.res = res
        self.clock, self.clock_name = clock_of(clock)

    def use(self, integrator, sampler, spp: int) -> None:
        """Render next with ``integrator`` (a spec or a plugin object) and ``sampler`` (a
        spec) of ``sample_count`` spp."""
        from gptrace.loader import load_plugin
        self.scene.integrator = (load_plugin(spec_dict(integrator), "integrator")
                                 if is_spec(integrator) else integrator)
        s = spec_dict(sampler)
        s.setdefault("sample_count", int(spp))
        self.scene.sampler = load_plugin(s, "sampler")
        self.scene.sampler.set_film_size(*self.size)

    def render(self, spp: int, seed: int):
        """(image, seconds on the bench's clock) of one :func:`gptrace.render.render`."""
        from gptrace.render import render
        t = self.clock()
        r = render(self.scene, spp=spp, seed=seed, min_passes=1)
        return np.asarray(r.image, np.float64), self.clock() - t

    def warm(self, spp: int) -> None:
        """Compile the kernels of a render of ``spp`` with the current combination (not
        timed): one of two spp, or of one, since a render of one spp per pixel compiles
        other kernels than one of more."""
        self.render(min(spp, 2), WARM_SEED)

    def trace(self, spp: int, seed: int) -> float:
        """Seconds on the bench's clock of ``spp`` samples per pixel with ``seed`` in
        :func:`gptrace.render.plan_passes`'s passes, without a result's extras (standard
        errors, the device's memory released): what the equal-time search measures."""
        from gptrace.render import Accumulator, PassSpec, plan_passes, trace_pass
        t = self.clock()
        names = list(getattr(self.scene.integrator, "aov_names", list)())
        acc = Accumulator(self.scene.film, 1 + (len(names) + 2) // 3)
        for n in plan_passes(*self.size, spp, min_passes=1):
            acc.add(trace_pass(self.scene, PassSpec(len(acc.passes), seed, n, acc.spp)))
        return self.clock() - t
