"""Passes replayed instead of traced: :func:`drjit.freeze` over the device side of a pass.

Tracing a pass in Python (sampler, camera, integrator, film) costs tens of milliseconds,
the whole render time of a small image. A frozen function records the kernels of one
call and replays them for a later call with compatible inputs, without running the
Python code again. A pass is recorded once per (scene state, pass size); the seed and
the sample offset are inputs, so the later passes of a render, and the renders of the
same scene with other seeds, replay the recording.

Dr.Jit must see every array a recording reads among its inputs. They are found by
walking the scene: its plugins' state (:meth:`~gptrace.plugin.Plugin.state`: the
parameters they declare, their tables among them, and their static attributes; no
plugin keeps device data in a module, :mod:`gptrace.param`) and the tables the loader
builds (attributes, lists, tuples and dicts; Dr.Jit textures count as arrays). A
Dr.Jit struct's array fields (``DRJIT_STRUCT``: a sampler's per-path state) are set by
the pass, not scene data, and are left out. Everything else the walk sees (the types
and identities of objects, plain values) is the scene's *signature*, which keys the
recordings: a scene changed between passes (a plugin replaced, a setting changed) is
traced again.

Safeguards: the first pass of a scene is traced as usual, so that what its plugins
build on first use (tables copied from the host, which a recording cannot hold) exists
before anything is recorded; a scene whose tracing changes its own signature (Python
state advanced per call) or that Dr.Jit fails to record twice is traced every pass; a
pass that another thread's pass would wait for is traced.
"""
from __future__ import annotations

import contextlib
import gc
import itertools
import threading
import weakref

import numpy as np

from ..backend import dr
from ..plugin import Plugin

_PLAIN = frozenset({bool, int, float, str, bytes, type(None)})
_tokens = itertools.count()


def walk(root) -> tuple[list, tuple]:
    """The Dr.Jit arrays reachable from ``root`` and the signature of the rest."""
    arrays, signature, seen, stack = [], [], set(), [root]
    pop, push, note = stack.pop, stack.extend, signature.append
    while stack:
        o = pop()
        t = type(o)
        if t in _PLAIN:
            note(o)
            continue
        if id(o) in seen:
            note(id(o))
            continue
        seen.add(id(o))
        if t is list or t is tuple:
            note((t, len(o)))
            push(o)
        elif t is dict:
            note(tuple(o))
            push(o.values())
        elif isinstance(o, (np.ndarray, type)):
            note((t, id(o)))
        elif dr.is_array_v(o) or t.__name__.startswith("Texture") \
                and t.__module__.startswith("drjit"):
            note((t, id(o)))
            arrays.append(o)
        else:
            note((t, id(o)))
            d = o.state() if isinstance(o, Plugin) else getattr(o, "__dict__", None)
            if d is None:
                continue
            state = getattr(t, "DRJIT_STRUCT", None)
            if state:
                d = {k: v for k, v in d.items() if not (k in state and state[k] is not object)}
            note(tuple(d))
            push(d.values())
    return arrays, tuple(signature)


def scene_inputs(scene) -> tuple[list, tuple]:
    """The arrays a pass of ``scene`` may read (evaluated), and the scene's signature."""
    arrays, signature = walk(scene)
    dr.eval(arrays)   # a pending expression's own inputs would be hidden from dr.freeze
    return arrays, signature


@contextlib.contextmanager
def _no_collection():
    """Python's cyclic garbage collector paused: a collection inside a recording that
    frees garbage holding host-backed Dr.Jit arrays (an earlier scene's buffers) makes
    Dr.Jit enqueue their release, which a recording cannot hold, and it terminates the
    process ("enqueue_host_func(): this function cannot be recorded"). The garbage is
    collected after the pass instead."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


class _Scene:
    """The recordings of one scene."""

    def __init__(self, trace, scene):
        ref = weakref.ref(scene)   # the recordings must not keep the scene alive
        self.fn = dr.freeze(lambda seed, spp, offset, arrays, token:
                            trace(ref(), seed, spp, offset), limit=4, warn_after=1000)
        self.failures = 0
        self.tokens: dict[tuple, int] = {}   # recent signatures -> recording key
        self.inputs = None                   # (arrays, signature) while a render runs

    def token(self, signature: tuple) -> int:
        if signature not in self.tokens:
            if len(self.tokens) >= 4:
                del self.tokens[next(iter(self.tokens))]
            self.tokens[signature] = next(_tokens)
        return self.tokens[signature]


class FrozenPasses:
    """``trace(scene, seed, spp, offset)`` (Dr.Jit outputs only), frozen per scene."""

    def __init__(self, trace):
        self.trace = trace
        self._scenes: dict[int, _Scene] = {}
        self._rendering: set[int] = set()
        self._lock = threading.Lock()

    def __call__(self, scene, seed, spp: int, offset):
        # One thread at a time records or replays; a pass traced meanwhile on another
        # thread (a cluster worker with several) is traced as usual.
        if not self._lock.acquire(blocking=False):
            return self.trace(scene, seed, spp, offset)
        try:
            return self._call(scene, seed, spp, offset)
        finally:
            self._lock.release()

    def _call(self, scene, seed, spp: int, offset):
        key = id(scene)
        s = self._scenes.get(key)
        if s is None:   # the first pass of a scene: traced as usual
            self._scenes[key] = _Scene(self.trace, scene)
            weakref.finalize(scene, self._scenes.pop, key, None)
            return self.trace(scene, seed, spp, offset)
        if s.failures >= 2:
            return self.trace(scene, seed, spp, offset)
        arrays, signature = inputs = s.inputs or scene_inputs(scene)
        s.inputs = inputs if key in self._rendering else None
        before = s.fn.n_recordings
        try:
            with _no_collection():
                out = s.fn(seed, spp, offset, arrays, s.token(signature))
        except RuntimeError:   # Dr.Jit could not record it: traced as usual
            s.failures, s.inputs = s.failures + 1, None
            return self.trace(scene, seed, spp, offset)
        if s.fn.n_recordings != before:   # traced now: did tracing change the scene?
            now = scene_inputs(scene)
            if now[1] != signature:
                s.failures = 2
            s.inputs = now if key in self._rendering else None
        return out

    @contextlib.contextmanager
    def rendering(self, scene):
        """The scene does not change while the block runs (a render) but by tracing it:
        it is walked after the passes that trace it, not before every pass."""
        key = id(scene)
        self._rendering.add(key)
        try:
            yield
        finally:
            self._rendering.discard(key)
            if key in self._scenes:
                self._scenes[key].inputs = None
