"""Sobol' generator matrices from Joe and Kuo's direction numbers.

Dimension j of the Sobol' sequence is ``x_j(a) = C_j a`` over GF(2): the XOR of the
columns ``C_j[k]`` (32-bit fixed-point numbers) for the bits k set in the index ``a``
(Sobol' 1967). Dimension 0 is the identity (``x_0`` is the bit-reversed index, van der
Corput's sequence); dimension j >= 1 comes from a primitive polynomial of degree s with
inner coefficients a and initial odd integers m_1..m_s (S. Joe and F. Y. Kuo,
"Constructing Sobol sequences with better two-dimensional projections", SIAM J. Sci.
Comput. 30, 2008; table ``new-joe-kuo-6.21201``): the direction numbers
``V_k = m_k 2^(32-k)`` for k <= s and, after them, Bratley and Fox's recurrence
``V_k = a_1 V_(k-1) ^ ... ^ a_(s-1) V_(k-s+1) ^ V_(k-s) ^ (V_(k-s) >> s)``.

Every dimension pair of pbrt-v4's padded and Morton-ordered Sobol' samplers draws from
dimensions 0 and 1, the (0, 2)-sequence; ``sobol``'s ``dimensions`` option draws the
first dimensions of a path from dimensions 0 to 7 at once, so the table holds Joe and
Kuo's first seven lines.
"""
from __future__ import annotations

import numpy as np

from gptrace import param
from gptrace.backend import UInt32, dr

#: (s, a, (m_1, ..., m_s)) of dimensions 1, 2, ... (Joe and Kuo's lines d = 2, 3, ...).
JOE_KUO = [(1, 0, (1,)), (2, 1, (1, 3)), (3, 1, (1, 3, 1)), (3, 2, (1, 1, 1)),
           (4, 1, (1, 1, 3, 3)), (4, 4, (1, 3, 5, 13)), (5, 2, (1, 1, 5, 5, 17))]

BITS = 32


def generator_matrix(s: int, a: int, m: tuple) -> np.ndarray:
    """The 32 columns C[k] = V_(k+1) (uint32) of one dimension."""
    v = [int(mk) << (BITS - k) for k, mk in enumerate(m, start=1)]
    for k in range(s + 1, BITS + 1):
        x = v[k - s - 1]
        x ^= x >> s
        for i in range(1, s):
            if (a >> (s - 1 - i)) & 1:
                x ^= v[k - i - 1]
        v.append(x)
    return np.array(v[:BITS], dtype=np.uint32)


def matrices() -> np.ndarray:
    """(1 + len(JOE_KUO), 32) uint32: dimension 0 (the identity) and Joe–Kuo's."""
    identity = np.array([1 << (BITS - 1 - k) for k in range(BITS)], dtype=np.uint32)
    return np.stack([identity] + [generator_matrix(*line) for line in JOE_KUO])


MATRICES = matrices()


def sobol_bits(a: UInt32, dim: int) -> UInt32:
    """Dimension ``dim`` (a trace-time int) of Sobol' point ``a``, as 32-bit fixed point;
    the matrix columns are literals of the kernel."""
    a = UInt32(a)
    if dim == 0:
        return dr.brev(a)
    v = dr.zeros(UInt32, dr.width(a))
    for k, column in enumerate(MATRICES[dim].tolist()):
        v ^= dr.select(((a >> k) & 1) != 0, UInt32(column), UInt32(0))
    return v


def byte_tables() -> np.ndarray:
    """(dimensions, 4, 256) uint32: entry [j, b, v] is dimension j of the index v << 8b,
    so that ``x_j(a)`` is the xor of one entry per byte of ``a``."""
    v = np.arange(256, dtype=np.uint32)
    out = np.zeros((MATRICES.shape[0], 4, 256), dtype=np.uint32)
    for j, columns in enumerate(MATRICES):
        for b in range(4):
            for k in range(8):
                out[j, b] ^= np.where((v >> k) & 1, columns[8 * b + k], 0).astype(np.uint32)
    return out


def byte_table() -> param.Table:
    """:func:`byte_tables` on the device, for :func:`sobol_bits_lanes`."""
    return param.Table(bits=(UInt32, byte_tables()))


def sobol_bits_lanes(table: param.Table, a: UInt32, dim: UInt32) -> UInt32:
    """Dimension ``dim`` (per lane, < ``MATRICES.shape[0]``) of Sobol' point ``a``, by
    four gathers from ``table`` (:func:`byte_table`; a matrix of literals per dimension
    would compute every dimension a lane may ask for)."""
    a = UInt32(a)
    row = UInt32(dim) * 1024
    v = table.gather("bits", row + (a & 0xFF))
    for b in range(1, 4):
        v ^= table.gather("bits", row + (b << 8) + ((a >> (8 * b)) & 0xFF))
    return v
