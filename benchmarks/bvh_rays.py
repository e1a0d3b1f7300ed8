"""Closest-hit and shadow-ray throughput of gptrace's BVH vs Mitsuba 3 (Embree) on the
same mesh and rays.

Mesh: a cube-sphere with a bumpy radial displacement (~100k triangles; ``--big`` adds
a ~1M-triangle one). Rays: coherent pinhole-camera rays and incoherent rays with
random origins and directions inside the mesh bounds. Shadow rays (any hit:
``BVH.occluded`` against ``Scene.ray_test``) are the same rays, ending at the closest
hit's distance times a uniform factor in [0.5, 1.5], so about half of the hitting ones
are occluded. Compile time is excluded (one warm-up call per query); each time is the
best of ``--repeat`` interleaved runs. Build times: ``bvh_build.py``.

``--sorted [O:D ...]`` also traces the incoherent rays reordered (``accel.ray_order``:
octant, then a Morton code of ``O`` bits per axis of the origin in the mesh's box and
``D`` of ``|d|``; default 9:0), closest hit and shadow rays, and reports the reorder's
own time (keys, permutation, the rays moved), the traversal of the sorted rays, the
scatter of the hits back to the rays' order, their total against the unsorted
traversal and Embree's rate (unsorted and sorted rays, in the same interleaved runs),
and the SIMD efficiency of both orders: node visits (primitive tests) per ray over
their maximum in each packet of the vector width's consecutive lanes. The hits,
un-permuted, must equal the unsorted ones.

    python benchmarks/bvh_rays.py [--rays 1048576] [--big] [--repeat 5] [--sorted [O:D ...]]
        [--threads N] [--cpu-time]
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

import gptrace  # noqa: F401  (sets up the LLVM backend before mitsuba loads)
from gptrace.backend import Array3f, Bool, Float, UInt32, dr, llvm_target
from gptrace.accel import BVH
from gptrace.accel.bvh_traversal import traverse_triangles
from gptrace.accel.ray_order import key_bits, move, ray_keys, sort_rank
from gptrace.accel.ray_order import reorder as reorder_rays

# Builds are measured: the BVH cache (gptrace.accel.bvh_cache) would skip them.
os.environ["GPTRACE_BVH_CACHE"] = "0"


def bumpy_sphere(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Closed cube-sphere with an n x n grid per cube face: 12 n^2 triangles."""
    g = np.linspace(-1.0, 1.0, n + 1)
    a, b = np.meshgrid(g, g, indexing="ij")
    one = np.ones_like(a)
    faces_uv = [(one, a, b), (-one, b, a), (b, one, a), (a, -one, b), (a, b, one), (b, a, -one)]
    pos, idx = [], []
    quad = np.arange((n + 1) * (n + 1)).reshape(n + 1, n + 1)
    q00, q10, q01, q11 = quad[:-1, :-1], quad[1:, :-1], quad[:-1, 1:], quad[1:, 1:]
    tris = np.stack([np.stack([q00, q10, q11], -1), np.stack([q00, q11, q01], -1)], 0).reshape(-1, 3)
    for k, (x, y, z) in enumerate(faces_uv):
        p = np.stack([x, y, z], -1).reshape(-1, 3)
        pos.append(p)
        idx.append(tris + k * len(p))
    pos = np.concatenate(pos)
    idx = np.concatenate(idx)
    # Merge the duplicated cube-edge vertices so the mesh is closed.
    key = np.round(pos * n * 4).astype(np.int64)
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    pos = pos[first]
    idx = inv.reshape(-1)[idx]
    r = pos / np.linalg.norm(pos, axis=1, keepdims=True)
    bump = 1.0 + 0.08 * np.sin(9 * r[:, 0]) * np.sin(11 * r[:, 1]) * np.sin(7 * r[:, 2] + 1.0) \
        + 0.03 * np.sin(37 * r[:, 0] + 23 * r[:, 1])
    return (r * bump[:, None]).astype(np.float32), idx.astype(np.int32)


def camera_rays(n_rays: int) -> tuple[np.ndarray, np.ndarray]:
    """Pinhole camera at distance 3 looking at the origin, 40 degree field of view."""
    side = int(np.sqrt(n_rays))
    h = n_rays // side
    y, x = np.meshgrid(np.linspace(-1, 1, h), np.linspace(-1, 1, side), indexing="ij")
    f = np.tan(np.radians(20.0))
    d = np.stack([x.ravel() * f, y.ravel() * f, -np.ones(side * h)], -1)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    o = np.tile([0.3, 0.2, 3.0], (len(d), 1))
    return o.astype(np.float32), d.astype(np.float32)


def random_rays(n_rays: int, lo, hi, seed: int = 7) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    o = rng.uniform(lo, hi, (n_rays, 3))
    d = rng.normal(size=(n_rays, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return o.astype(np.float32), d.astype(np.float32)


#: The clock of ``best_times``: wall time, or the process's CPU time (``--cpu-time``).
CLOCK = {"clock": time.perf_counter}


def best_times(fns, repeat: int) -> list[float]:
    """Best time of each function (``CLOCK``); runs are interleaved so load changes hit
    all."""
    clock = CLOCK["clock"]
    for fn in fns:
        fn()  # warm-up: compiles (or loads from the kernel cache)
    times = [[] for _ in fns]
    for _ in range(repeat):
        for fn, ts in zip(fns, times):
            t0 = clock()
            fn()
            ts.append(clock() - t0)
    return [min(ts) for ts in times]


def simd_efficiency(bvh, o, d, tmax, any_hit: bool) -> tuple[float, float]:
    """(node visits, primitive tests) per ray over their packet maxima, summed over the
    packets of the vector width's consecutive lanes."""
    n, width = dr.width(tmax), llvm_target()[2]
    counters = []
    res = traverse_triangles(bvh.nodes, bvh.tris, o, d, tmax, Bool(True), any_hit, counters)
    dr.eval(res, counters)
    eff = []
    for c in counters:
        c = np.asarray(c)[: n - n % width].reshape(-1, width)
        eff.append(c.sum() / (width * c.max(axis=1).sum()))
    return eff[0], eff[1]


def sorted_rays(bvh, o, d, queries, lo, hi, spec: str, repeat: int, mi, ray) -> None:
    """The ``--sorted`` report of one key ``spec`` ("O:D") for the closest-hit and
    shadow ``queries``: (name, tmax, trace, Embree query, its rays' maxt, unsorted
    results)."""
    ob, db = (int(x) for x in spec.split(":"))
    bits, n = key_bits(ob, db), dr.width(o)
    print(f"  incoherent, sorted by octant + Morton code ({ob} bits per axis of the origin, "
          f"{db} of |d|: {bits}-bit keys)")
    for name, tmax, trace, embree, maxt, ref in queries:
        st = {}

        def reorder():
            rank = sort_rank(ray_keys(o, d, lo, hi, ob, db), bits)
            st["rays"] = reorder_rays(o, d, tmax, rank)
            dr.eval(st["rays"])
            dr.sync_thread()

        def traced():
            st["hits"] = trace(*st["rays"][:3])
            dr.eval(st["hits"])
            dr.sync_thread()

        def unpermute():
            st["back"] = move(st["rays"][3], st["hits"])
            dr.eval(st["back"])
            dr.sync_thread()

        def total():
            reorder()
            traced()
            unpermute()

        def unsorted():
            dr.eval(trace(o, d, tmax))
            dr.sync_thread()

        def theirs():
            dr.eval(embree(ray))
            dr.sync_thread()

        total()
        index = np.asarray(st["rays"][3])  # sorted ray j is ray index[j]
        s_ray = mi.Ray3f(mi.Point3f(*(mi.Float(np.asarray(c)) for c in st["rays"][0])),
                         mi.Vector3f(*(mi.Float(np.asarray(c)) for c in st["rays"][1])))
        s_ray.maxt = mi.Float(maxt[index])
        dr.eval(s_ray)

        def theirs_sorted():
            dr.eval(embree(s_ray))
            dr.sync_thread()

        t_u, t_tot, t_re, t_tr, t_un, t_m, t_ms = best_times(
            [unsorted, total, reorder, traced, unpermute, theirs, theirs_sorted], repeat)
        for a, b in zip(st["back"], ref):
            assert np.array_equal(np.asarray(a), np.asarray(b)), "sorted hits differ"
        eu = simd_efficiency(bvh, o, d, tmax, name == "shadow")
        es = simd_efficiency(bvh, *st["rays"][:3], name == "shadow")
        r = n / 1e6
        print(f"    {name:7s} unsorted {t_u * 1e3:6.1f} ms | sorted: reorder {t_re * 1e3:5.1f} ms, "
              f"trace {t_tr * 1e3:6.1f} ms, unpermute {t_un * 1e3:5.1f} ms, total "
              f"{t_tot * 1e3:6.1f} ms ({t_u / t_tot:.2f}x unsorted; trace alone "
              f"{t_u / t_tr:.2f}x) | total {r / t_tot:5.2f} Mrays/s, Embree {r / t_m:5.2f} "
              f"({t_m / t_tot:.2f}x), Embree on sorted rays {r / t_ms:5.2f} "
              f"({t_ms / t_tot:.2f}x) | SIMD efficiency visits/tests {eu[0]:.2f}/{eu[1]:.2f} "
              f"unsorted, {es[0]:.2f}/{es[1]:.2f} sorted | hits equal")


def run(n_grid: int, n_rays: int, repeat: int, mi, sort_specs=None) -> None:
    pos, faces = bumpy_sphere(n_grid)
    t0 = time.perf_counter()
    bvh = BVH.from_mesh(pos, faces)
    t_build = time.perf_counter() - t0
    print(f"mesh: {len(faces)} triangles; gptrace BVH build {t_build:.2f} s, first of the "
          f"process ({bvh.n_nodes} 4-wide nodes, binary depth {bvh.depth}, SAH cost "
          f"{bvh.sah_cost:.4f})")

    mesh = mi.Mesh("bumpy", len(pos), len(faces), has_vertex_normals=False)
    params = mi.traverse(mesh)
    params["vertex_positions"] = mi.Float(pos.ravel())
    params["faces"] = mi.UInt32(faces.ravel().astype(np.uint32))
    params.update()
    t0 = time.perf_counter()
    scene = mi.load_dict({"type": "scene", "m": mesh})
    dr.eval()
    print(f"Mitsuba scene load (Embree build) {time.perf_counter() - t0:.2f} s")

    for name, (o, d) in (("coherent", camera_rays(n_rays)),
                         ("incoherent", random_rays(n_rays, pos.min(0), pos.max(0)))):
        n = len(o)
        go = Array3f(*(Float(o[:, i]) for i in range(3)))
        gd = Array3f(*(Float(d[:, i]) for i in range(3)))
        gt = Float(np.full(n, np.inf, dtype=np.float32))
        ray = mi.Ray3f(mi.Point3f(*(mi.Float(o[:, i]) for i in range(3))),
                       mi.Vector3f(*(mi.Float(d[:, i]) for i in range(3))))
        dr.eval(go, gd, gt, ray)
        out = {}

        def ours():
            out["g"] = bvh.intersect(go, gd, gt)
            dr.eval(out["g"])
            dr.sync_thread()

        def theirs_si():
            si = scene.ray_intersect(ray)
            dr.eval(si)
            dr.sync_thread()

        def theirs_pi():
            out["m"] = scene.ray_intersect_preliminary(ray)
            dr.eval(out["m"])
            dr.sync_thread()

        t_g, t_si, t_pi = best_times([ours, theirs_si, theirs_pi], repeat)
        hit_g = np.asarray(out["g"][0])
        hit_m = np.asarray(out["m"].is_valid())
        t_gv, t_mv = np.asarray(out["g"][1]), np.asarray(out["m"].t)
        both = hit_g & hit_m
        rel = np.abs(t_gv[both] - t_mv[both]) / np.maximum(t_mv[both], 1e-6)
        agree = (hit_g == hit_m).mean()
        r_g, r_si, r_pi = n / t_g / 1e6, n / t_si / 1e6, n / t_pi / 1e6
        print(f"  {name:10s} {n} rays, {hit_g.mean():6.1%} hit | gptrace {r_g:6.2f} Mrays/s | "
              f"Mitsuba ray_intersect {r_si:6.2f} ({r_g / r_si:.2f}x), "
              f"ray_intersect_preliminary {r_pi:6.2f} ({r_g / r_pi:.2f}x) | "
              f"hit/miss agree {agree:.5%}, t rel. err. p99.9 {np.quantile(rel, 0.999):.1e}")
        assert agree > 0.999, "gptrace and Mitsuba disagree on hit/miss"

        u = np.random.default_rng(3).uniform(0.5, 1.5, n).astype(np.float32)
        s_max = np.where(hit_m, np.asarray(out["m"].t) * u, np.inf).astype(np.float32)
        gs = Float(s_max)
        s_ray = mi.Ray3f(ray.o, ray.d)
        s_ray.maxt = mi.Float(s_max)
        dr.eval(gs, s_ray)

        def ours_shadow():
            out["gs"] = bvh.occluded(go, gd, gs)
            dr.eval(out["gs"])
            dr.sync_thread()

        def theirs_shadow():
            out["ms"] = scene.ray_test(s_ray)
            dr.eval(out["ms"])
            dr.sync_thread()

        t_gs, t_ms = best_times([ours_shadow, theirs_shadow], repeat)
        occ_g, occ_m = np.asarray(out["gs"]), np.asarray(out["ms"])
        r_gs, r_ms = n / t_gs / 1e6, n / t_ms / 1e6
        print(f"  {name:10s} shadow, {occ_m.mean():6.1%} occluded | gptrace {r_gs:6.2f} Mrays/s | "
              f"Mitsuba ray_test {r_ms:6.2f} ({r_gs / r_ms:.2f}x) | "
              f"occluded agree {(occ_g == occ_m).mean():.5%}")
        assert (occ_g == occ_m).mean() > 0.999, "gptrace and Mitsuba disagree on occlusion"

        if sort_specs and name == "incoherent":
            def closest(o_, d_, t_):
                return bvh.intersect(o_, d_, t_)[:3]

            def shadow(o_, d_, t_):
                return (bvh.occluded(o_, d_, t_),)

            queries = (("closest", gt, closest, scene.ray_intersect,
                        np.full(n, np.inf, np.float32), out["g"][:3]),
                       ("shadow", gs, shadow, scene.ray_test, s_max, (out["gs"],)))
            for spec in sort_specs:
                sorted_rays(bvh, go, gd, queries, pos.min(0), pos.max(0), spec, repeat, mi, ray)


def parse_and_set_up(ap: argparse.ArgumentParser):
    """Adds ``--repeat`` and ``--threads``, parses, sets Dr.Jit's thread count and
    Mitsuba's variant: (args, mitsuba)."""
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0, help="Dr.Jit threads (0: its default)")
    args = ap.parse_args()
    if args.threads:
        dr.set_thread_count(args.threads)
    import mitsuba as mi

    mi.set_variant("llvm_ad_rgb")
    from gptrace.backend import describe
    print(describe())
    print(f"threads: {dr.thread_count()}")
    return args, mi


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rays", type=int, default=1 << 20)
    ap.add_argument("--big", action="store_true", help="also run the ~1M-triangle mesh")
    ap.add_argument("--sorted", nargs="*", metavar="O:D",
                    help="also trace the incoherent rays sorted (keys: see above)")
    ap.add_argument("--cpu-time", action="store_true",
                    help="time by the process's CPU time, not wall time (a loaded machine)")
    args, mi = parse_and_set_up(ap)
    if args.cpu_time:
        CLOCK["clock"] = time.process_time
    specs = None if args.sorted is None else (args.sorted or ["9:0"])
    run(91, args.rays, args.repeat, mi, specs)
    if args.big:
        run(289, args.rays, args.repeat, mi, specs)


if __name__ == "__main__":
    main()
