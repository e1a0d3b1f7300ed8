"""Samplers that compute every number from its address (seed, pixel, sample index,
dimension), the base of the stratified and low-discrepancy samplers.

Per lane they carry a 32-bit key (a hash of the seed and, for per-pixel sequences, the
pixel), the sample index and the dimension counter, all ``UInt32`` loop state; a number
is a pure function of the four, so a render does not depend on its pass plan.
Dr.Jit rebuilds loop state from a bare instance and copies only what ``DRJIT_STRUCT``
names, so the plain settings a subclass reads while drawing (its ``CONFIG``) and its
declared tables (:func:`gptrace.param.table`) are listed there too; Dr.Jit copies such
non-array values as they are (a table is an object that holds its arrays).

Seeds: the pass seed plus the plugin's ``seed`` is hashed into every key, and every
randomisation (permutation, scramble, jitter) is drawn from a hash of the key, so each
seed is an independent randomisation of the same point sets.
"""
from __future__ import annotations

import warnings

from gptrace.backend import Array2f, Float, UInt32, dr

from .hashing import hash_words, unit_float
from .owen import RANDOMIZATIONS
from .sampler import Sampler


class SequenceSampler(Sampler):
    #: Per-lane loop state (Dr.Jit arrays).
    STATE = {"key": UInt32, "index": UInt32, "dim": UInt32}
    #: Plain attributes read by sample_1d / sample_2d (copied into Dr.Jit's copies).
    CONFIG: tuple = ()

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        declared = [name for name, p in cls.PARAMS.items() if p.packed]   # its tables
        cls.DRJIT_STRUCT = {**cls.STATE, **{name: object for name in (*cls.CONFIG, *declared)}}

    def __init__(self, props=None):
        super().__init__(props)
        if props is not None:  # None: a bare instance, as Dr.Jit makes when it copies
            self.configure(props)

    def configure(self, props) -> None:
        """Read the subclass's own parameters (after sample_count and seed)."""

    def start(self, seed, pixel: UInt32, sample_index: UInt32, dimension: int = 0) -> None:
        s = self.seed_word(seed)
        n = dr.width(pixel)
        pixel = UInt32(pixel)
        self.index = UInt32(sample_index) + dr.zeros(UInt32, n)
        self.key = self.make_key(s, pixel)
        self.dim = dr.full(UInt32, dimension, n)
        self.begin(pixel)

    def set_film_size(self, width, height) -> None:
        """The film's size in pixels, for samplers whose sequences span the image
        (pbrt-v4 gives its samplers the full resolution); per-pixel ones ignore it."""

    def make_key(self, seed: UInt32, pixel: UInt32) -> UInt32:
        """The per-lane key: one randomisation per (seed, pixel)."""
        return hash_words(seed, pixel)

    def begin(self, pixel: UInt32) -> None:
        """Per-lane set-up of a subclass's own state (after key and index are set)."""

    def next_1d(self) -> Float:
        d = self.dim
        self.dim = d + 1
        return self.sample_1d(d)

    def next_2d(self) -> Array2f:
        d = self.dim
        self.dim = d + 2
        return self.sample_2d(d)

    def sample_1d(self, d: UInt32) -> Float:
        raise NotImplementedError

    def sample_2d(self, d: UInt32) -> Array2f:
        raise NotImplementedError

    # ------------------------------------------------------------------ helpers
    def dimension_seed(self, d: UInt32, *words) -> UInt32:
        """A random word for dimension ``d`` of this lane's sequence (and ``words``)."""
        return hash_words(self.key, d, *words)

    def jitter(self, d: UInt32, salt: int) -> Float:
        """A uniform number for (sample, dimension ``d``, ``salt``)."""
        return unit_float(hash_words(self.key, self.index, d, salt))


def round_sample_count(sampler: Sampler, props, rounded: int, message: str) -> None:
    """Round ``sampler.sample_count`` to ``rounded``, warning as Mitsuba does when that
    changes it (``message`` ends in the new count)."""
    if rounded != sampler.sample_count:
        warnings.warn(f"{props.where}: sampler '{props.type}': {message} {rounded}",
                      stacklevel=3)
    sampler.sample_count = rounded


def read_randomization(props, default: str, allowed=RANDOMIZATIONS) -> str:
    """pbrt-v4's ``randomization`` string parameter."""
    value = props.string("randomization", default).lower()
    if value not in allowed:
        raise props.error(f"randomization '{value}' is not one of {', '.join(allowed)}")
    return value
