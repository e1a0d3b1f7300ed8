"""Ray reordering: a sort key per ray and the stable permutation that sorts rays by it,
so that the lanes of one packet traverse similar parts of the tree.

The key (Aila and Karras 2010, "Fast ray sorting and breadth-first packet traversal
for GPU ray tracing"; Garanzha and Loop 2010) is the direction's octant in its top 3
bits, then a Morton code that interleaves, most significant bit first, the origin's
position in a box (``origin_bits`` per axis) and, optionally, ``|d|`` quantised per
component (``dir_bits`` per axis). The permutation is a least-significant-digit radix
sort whose passes are Dr.Jit's stable counting sort (``dr.detail.block_mkperm``, the
primitive of ``dr.argsort``), with as few passes as the key's bits need: one up to
:data:`MAX_PASS_BITS`.

Rays move by their rank (the inverse permutation) as one 8-float record each, a
packet scatter, and come back the same way: on the CPU a random gather waits for
every load (a float gathered through a random permutation of 2^20 costs about what
the packet scatter of all 8 does).
"""
from __future__ import annotations

from ..backend import Array3f, ArrayXf, Bool, Float, UInt32, dr

#: Most bits one counting-sort pass buckets (2^16 buckets of 4 bytes per thread).
MAX_PASS_BITS = 16


def key_bits(origin_bits: int, dir_bits: int = 0) -> int:
    """Bits of a :func:`ray_keys` key."""
    return 3 + 3 * (origin_bits + dir_bits)


def _quantise(x: Float, bits: int) -> UInt32:
    """``x`` in [0, 1] to an integer in [0, 2^bits)."""
    scale = float(1 << bits)
    return UInt32(dr.clip(x * scale, 0.0, scale - 1.0))


def ray_keys(o: Array3f, d: Array3f, lo, hi, origin_bits: int = 9, dir_bits: int = 0) -> UInt32:
    """Sort keys of rays with origins ``o`` (in the box ``[lo, hi]``) and directions ``d``."""
    if key_bits(origin_bits, dir_bits) > 32:
        raise ValueError("a key has more than 32 bits")
    extent = [max(float(hi[i]) - float(lo[i]), 1e-30) for i in range(3)]
    dims = [(_quantise((o[i] - float(lo[i])) / extent[i], origin_bits), origin_bits)
            for i in range(3)]
    dims += [(_quantise(dr.abs(d[i]), dir_bits), dir_bits) for i in range(3) if dir_bits]
    key = (UInt32(d.x < 0) << 2) | (UInt32(d.y < 0) << 1) | UInt32(d.z < 0)
    for level in reversed(range(max(origin_bits, dir_bits))):
        for q, bits in dims:
            if level < bits:
                key = (key << 1) | ((q >> level) & 1)
    return key


def sort_permutation(keys: UInt32, bits: int) -> UInt32:
    """``perm`` with ``keys[perm]`` ascending, stable; ``keys`` < 2^``bits``."""
    n = dr.width(keys)
    perm = dr.arange(UInt32, n)
    passes = max(1, -(-bits // MAX_PASS_BITS))
    step = -(-bits // passes)
    for shift in range(0, bits, step):
        width = min(step, bits - shift)
        digit = (keys >> shift) & ((1 << width) - 1)
        dr.eval(digit)
        p = dr.detail.block_mkperm(digit, n, 1 << width)
        perm = dr.gather(UInt32, perm, p)
        if shift + width < bits:
            keys = dr.gather(UInt32, keys, p)
            dr.eval(keys, perm)
    return perm


def sort_rank(keys: UInt32, bits: int) -> UInt32:
    """``rank[i]``: where ray ``i`` goes in the stable order of ``keys`` (< 2^``bits``)."""
    n = dr.width(keys)
    rank = dr.empty(UInt32, n)
    dr.scatter(rank, dr.arange(UInt32, n), sort_permutation(keys, bits))
    return rank


def _pack(values) -> ArrayXf:
    """32-bit arrays (Float, UInt32, Bool as 0/1) as the rows of an 8-float record."""
    rows = [v if isinstance(v, Float) else dr.reinterpret_array(
        Float, dr.select(v, UInt32(1), UInt32(0)) if isinstance(v, Bool) else v)
        for v in values]
    if len(rows) > 8:
        raise ValueError("more than 8 values a record")
    return ArrayXf(*(rows + [Float(0.0)] * (8 - len(rows))))


def _unpack(rec: ArrayXf, like) -> list:
    return [rec[i] if isinstance(v, Float) else (
        dr.reinterpret_array(UInt32, rec[i]) != 0 if isinstance(v, Bool)
        else dr.reinterpret_array(type(v), rec[i])) for i, v in enumerate(like)]


def move(index: UInt32, values) -> list:
    """``out[index[i]] = values[i]`` for each of up to 8 arrays of 32-bit lanes (Float,
    UInt32, Bool), as one packet scatter of 8-float records."""
    n = dr.width(index)
    buf = dr.empty(Float, 8 * n)
    dr.scatter(buf, _pack(values), index)
    return _unpack(dr.gather(ArrayXf, buf, dr.arange(UInt32, n), shape=(8, n)), values)


def reorder(o: Array3f, d: Array3f, tmax: Float, rank: UInt32):
    """The rays in the order of ``rank``: ``(o, d, tmax, index)``, ``index`` the
    original position of each (``move(index, hits)`` takes their hits back)."""
    n = dr.width(rank)
    ox, oy, oz, dx, dy, dz, t, index = move(rank, [*o, *d, Float(tmax) + dr.zeros(Float, n),
                                                   dr.arange(UInt32, n)])
    return Array3f(ox, oy, oz), Array3f(dx, dy, dz), t, index
