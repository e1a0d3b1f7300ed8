"""Closest- and any-hit traversal of the 4-wide BVH (``bvh_layout``) in Dr.Jit.

Hits count for ``0 < t < tmax``. :func:`traverse` walks the tree with any primitive test
(the leaves index primitives in BVH order); :func:`traverse_triangles` is it with the
stored triangles and ``triangle.intersect_triangle`` (Moller-Trumbore with the stored
normal, edges widened by ``BARY_EPS`` so closed meshes do not leak).
"""
from __future__ import annotations

from ..backend import Array3f, Array4f, ArrayXf, Bool, Float, UInt32, dr
from .bvh_layout import _COUNT_SHIFT, _FIRST_MASK, _LEAF_BIT
from .triangle import intersect_triangle

#: Traversal stack entries per ray; the build keeps the tree depth below this
#: (``bvh_build._MAX_DEPTH``).
STACK_SIZE = 64
#: |d| below this is replaced by +-this in the slab test's reciprocal (no 0 * inf = NaN).
_DIR_EPS = 1e-20


def _safe_rcp(d: Array3f) -> Array3f:
    return Array3f([dr.rcp(dr.select(dr.abs(c) < _DIR_EPS, dr.copysign(_DIR_EPS, c), c)) for c in d])


def _min(a: Float, b: Float) -> Float:
    """``a < b ? a : b``: one ``vminps``, where ``dr.minimum`` (NaN-propagating
    ``llvm.minimum``) lowers to several instructions on x86. NaN in ``b`` wins."""
    return dr.select(a < b, a, b)


def _max(a: Float, b: Float) -> Float:
    """``a > b ? a : b``: one ``vmaxps``. NaN in ``b`` wins."""
    return dr.select(a > b, a, b)


def _slab(lo: Array3f, hi: Array3f, o: Array3f, inv_d: Array3f, t_max: Float):
    """(hit, t_near) of a box.

    With the clamped reciprocal every term is finite for a finite ray and box. An
    unused slot's NaN box makes all six terms NaN, and NaN stays the second operand
    of every ``_min``/``_max`` on its way to the comparison, so the slot is a miss.
    """
    t0x = (lo.x - o.x) * inv_d.x
    t1x = (hi.x - o.x) * inv_d.x
    t0y = (lo.y - o.y) * inv_d.y
    t1y = (hi.y - o.y) * inv_d.y
    t0z = (lo.z - o.z) * inv_d.z
    t1z = (hi.z - o.z) * inv_d.z
    t_near = _max(0.0, _max(_min(t0x, t1x), _max(_min(t0y, t1y), _min(t0z, t1z))))
    t_far = _min(t_max, _min(_max(t0x, t1x), _min(_max(t0y, t1y), _max(t0z, t1z))))
    # Widen the far end by a few ulps (Ize 2013) so rounding never culls a grazing hit.
    return t_near <= t_far * (1.0 + 4.0 * 2.0 ** -24), t_near


def _triangle(tris: Float, idx: UInt32, o: Array3f, d: Array3f, t_max: Float, active: Bool):
    """The stored triangle ``idx`` against the ray: (hit, t, u, v)."""
    a = dr.gather(Array4f, tris, idx * 3, active)
    b = dr.gather(Array4f, tris, idx * 3 + 1, active)
    c = dr.gather(Array4f, tris, idx * 3 + 2, active)
    return intersect_triangle(Array3f(a.x, a.y, a.z), Array3f(b.x, b.y, b.z),
                              Array3f(c.x, c.y, c.z), Array3f(a.w, b.w, c.w), o, d, t_max,
                              active)


def _width(*args) -> int:
    return max(dr.width(a) for a in args)


def _sort2(ka, ra, kb, rb):
    """Compare-exchange of (key, ref) pairs: the smaller key first."""
    swap = kb < ka
    return (dr.select(swap, kb, ka), dr.select(swap, rb, ra),
            dr.select(swap, ka, kb), dr.select(swap, ra, rb))


def _next_leaf(j, end, pending, refs):
    """Where ``[j, end)`` is used up, move on to the lowest pending leaf slot."""
    nxt = (j >= end) & (pending != 0)
    s = dr.tzcnt(pending)
    ref = dr.select(s == 0, refs[0], dr.select(s == 1, refs[1], dr.select(s == 2, refs[2], refs[3])))
    first = ref & _FIRST_MASK
    j = dr.select(nxt, first, j)
    end = dr.select(nxt, first + ((ref >> _COUNT_SHIFT) & 0xF), end)
    pending = dr.select(nxt, pending & (pending - 1), pending)
    return j, end, pending


def _push(stack, stack_t, keys, refs, sp):
    """Push children 3, 2, 1 (the hit ones, farthest first), with their entry distances
    unless ``stack_t`` is None (any hit); returns the new ``sp``.

    A plain function: inside the ``@dr.syntax`` conditional, the Python loop counter
    would count as conditional state and be rejected for changing value.
    """
    for slot in (3, 2, 1):
        push = keys[slot] < dr.inf
        stack.write(refs[slot], sp, push)
        if stack_t is not None:
            stack_t.write(keys[slot], sp, push)
        sp = dr.select(push, sp + 1, sp)
    return sp


@dr.syntax
def traverse(nodes: Float, o: Array3f, d: Array3f, tmax: Float, active: Bool,
             any_hit: bool, leaf_test, payload: tuple, counters=None):
    """Near-first stack traversal; returns (found, t, payload).

    ``leaf_test(j, t_max, active) -> (hit, t, values)`` tests primitive ``j`` (BVH
    order) for a hit closer than ``t_max``; ``payload`` holds the zeros of what a hit
    keeps (a tuple of arrays), replaced by its ``values`` where a closer hit is found.

    Each iteration visits one 4-wide node: all four child boxes are tested, the
    primitives of leaf children that were hit are tested at once, and the inner
    children that were hit are sorted by entry distance: the nearest is visited
    next, the others are pushed (farthest first) with their entry distance. Pops
    skip entries that start beyond the closest hit found since they were pushed;
    ``any_hit`` stops a ray at its first hit.

    ``counters``, for benchmarks: None, or a list to which the node visits and the
    primitive tests of each ray (UInt32) are appended; without it the kernel has no
    counts.
    """
    n = _width(o, d, tmax, active)
    inv_d = _safe_rcp(d)
    stop_on_hit = Bool(any_hit)
    # Every loop variable starts at the full width (a width-1 literal next to local
    # memory breaks kernel assembly).
    stack = dr.alloc_local(UInt32, STACK_SIZE)
    # Any hit keeps t_best = tmax until the ray stops, so it never skips an entry and
    # needs no entry distances.
    stack_t = None if any_hit else dr.alloc_local(Float, STACK_SIZE)
    cur = dr.zeros(UInt32, n)
    sp = dr.zeros(UInt32, n)
    t_best = dr.zeros(Float, n) + tmax
    payload = tuple(dr.zeros(type(v), n) + v for v in payload)
    found = dr.zeros(Bool, n)
    alive = (dr.zeros(Bool, n) | active) & (t_best > 0.0)
    visits, tests = _counts(counters, n), _counts(counters, n)
    while alive:
        visits = _inc(visits)
        # A node as four 8-float packet gathers: half the loads and transposes of
        # eight 4-float ones.
        k = cur * 4
        lo_xy = dr.gather(ArrayXf, nodes, k, shape=(8, n))
        lo_z_hi_x = dr.gather(ArrayXf, nodes, k + 1, shape=(8, n))
        hi_yz = dr.gather(ArrayXf, nodes, k + 2, shape=(8, n))
        refs_f = dr.gather(ArrayXf, nodes, k + 3, shape=(8, n))
        keys = []
        refs = []
        pending = dr.zeros(UInt32, n)  # bit s: leaf child s was hit
        for slot in range(4):
            hit_s, tn_s = _slab(Array3f(lo_xy[slot], lo_xy[4 + slot], lo_z_hi_x[slot]),
                                Array3f(lo_z_hi_x[4 + slot], hi_yz[slot], hi_yz[4 + slot]),
                                o, inv_d, t_best)
            ref_s = dr.reinterpret_array(UInt32, refs_f[slot])
            leaf_s = (ref_s & _LEAF_BIT) != 0
            pending |= dr.select(hit_s & leaf_s, 1 << slot, 0)
            keys.append(dr.select(hit_s & ~leaf_s, tn_s, dr.inf))
            refs.append(ref_s)
        # Primitives of all hit leaf children in one loop, one primitive per lane and
        # step, so lanes hitting different leaves do not wait for each other.
        j = dr.zeros(UInt32, n)
        end = dr.zeros(UInt32, n)
        while ((j < end) | (pending != 0)) & ~(found & stop_on_hit):
            j, end, pending = _next_leaf(j, end, pending, refs)
            h, tt, values = leaf_test(j, t_best, j < end)
            tests = _inc(tests, j < end)
            t_best = dr.select(h, tt, t_best)
            payload = _keep(h, values, payload)
            found |= h
            j += 1
        # Sorting network: keys ascending, misses (inf) last.
        keys[0], refs[0], keys[1], refs[1] = _sort2(keys[0], refs[0], keys[1], refs[1])
        keys[2], refs[2], keys[3], refs[3] = _sort2(keys[2], refs[2], keys[3], refs[3])
        keys[0], refs[0], keys[2], refs[2] = _sort2(keys[0], refs[0], keys[2], refs[2])
        keys[1], refs[1], keys[3], refs[3] = _sort2(keys[1], refs[1], keys[3], refs[3])
        keys[1], refs[1], keys[2], refs[2] = _sort2(keys[1], refs[1], keys[2], refs[2])
        # Pushes sit behind a branch: most visits descend into a single child.
        push_any = keys[1] < dr.inf
        if push_any:
            sp = _push(stack, stack_t, keys, refs, sp)
        alive &= ~(found & stop_on_hit)
        descend = keys[0] < dr.inf
        cur = dr.select(descend, refs[0], cur)
        pop = alive & ~descend
        sp, cur, alive = _pop(stack, stack_t, sp, cur, alive, pop, t_best)
    if counters is not None:
        counters.extend((visits, tests))
    return found, t_best, payload


def _pop(stack, stack_t, sp, cur, alive, pop, t_best):
    """Where ``pop``, the next node from the stack (a ray with an empty stack is done):
    ``(sp, cur, alive)``. Closest hit skips entries that start beyond ``t_best``; any
    hit (``stack_t`` None) pops once, with no inner loop."""
    if stack_t is not None:
        return _pop_closest(stack, stack_t, sp, cur, alive, pop, t_best)
    empty = sp == 0
    alive &= ~(pop & empty)
    pop &= ~empty
    sp = dr.select(pop, sp - 1, sp)
    cur = dr.select(pop, stack.read(sp, pop), cur)
    return sp, cur, alive


@dr.syntax
def _pop_closest(stack, stack_t, sp, cur, alive, pop, t_best):
    while pop:
        empty = sp == 0
        alive &= ~empty
        pop &= ~empty
        sp = dr.select(pop, sp - 1, sp)
        cur = dr.select(pop, stack.read(sp, pop), cur)
        pop &= stack_t.read(sp, pop) > t_best
    return sp, cur, alive


def _counts(counters, n: int):
    """A lane's count, zero, where ``counters`` are kept; else None (no loop state)."""
    return None if counters is None else dr.zeros(UInt32, n)


def _inc(count, mask: Bool = True):
    """``count + 1`` where ``mask`` (None stays None)."""
    return None if count is None else count + dr.select(mask, 1, 0)


def _keep(hit, values, payload) -> tuple:
    """``values`` where ``hit``, else ``payload`` (a plain function: a generator inside
    the ``@dr.syntax`` loop would be rewritten as loop code)."""
    return tuple(dr.select(hit, v, p) for v, p in zip(values, payload))


def traverse_triangles(nodes: Float, tris: Float, o: Array3f, d: Array3f, tmax: Float,
                       active: Bool, any_hit: bool, counters=None):
    """:func:`traverse` over the stored triangles; returns (found, t, BVH triangle
    index, u, v)."""
    def leaf_test(j, t_max, here):
        h, t, u, v = _triangle(tris, j, o, d, t_max, here)
        return h, t, (j, u, v)

    found, t, (tri, u, v) = traverse(nodes, o, d, tmax, active, any_hit, leaf_test,
                                     (UInt32(0), Float(0.0), Float(0.0)), counters)
    return found, t, tri, u, v
