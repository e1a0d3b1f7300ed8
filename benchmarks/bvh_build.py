"""BVH build time of gptrace against Mitsuba 3 (Embree) on the same meshes, and the SAH
cost of gptrace's trees.

Meshes: ``bvh_rays.bumpy_sphere`` with ~100k and ~1M triangles. gptrace's time is the
whole ``BVH.from_mesh`` (binary build, 4-wide layout, device buffers), Mitsuba's the
scene load of the same mesh (its Embree build); each is the best of ``--repeat`` runs,
interleaved. The first build of a process also imports numba and loads the compiled
build kernels from numba's disk cache; that cost is measured apart, in fresh processes.

The SAH cost of the binary tree (``BVH.sah_cost``) and of the 4-wide tree
(``wide_sah_cost``), with the build's cost constants, is printed next to the cost of the
builder it replaced (the same binned SAH, single-threaded top, in-place partitions),
recorded from that builder on the same meshes.

    python benchmarks/bvh_build.py [--repeat 5] [--only 100k|1M]
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys

import numpy as np

import gptrace  # noqa: F401  (sets up the LLVM backend before mitsuba loads)
from gptrace.accel import BVH
from gptrace.backend import dr

from bvh_rays import best_times, bumpy_sphere, parse_and_set_up

# Builds are measured: the BVH cache (gptrace.accel.bvh_cache) would skip them.
os.environ["GPTRACE_BVH_CACHE"] = "0"

#: (binary SAH cost, 4-wide SAH cost, 4-wide nodes) of the previous builder (commit
#: e1cdbf8) on ``bumpy_sphere(n)``, keyed by n.
PREVIOUS = {91: (42.93188777877082, 24.77217911246145, 25749),
            289: (51.8629288766716, 29.362399456184882, 274986)}
#: ``--only`` choices: the ``bumpy_sphere`` grid of each mesh.
MESHES = {"100k": 91, "1M": 289}

_FIRST_BUILD = """
import time
import numpy as np
import gptrace
from gptrace.accel import BVH
tri = np.random.default_rng(1).random((200, 3, 3)).astype(np.float32)
t0 = time.perf_counter()
BVH(tri)
t1 = time.perf_counter()
BVH(tri)
print(t1 - t0, time.perf_counter() - t1)
"""


def wide_sah_cost(nodes: np.ndarray, cost_trav: float = 1.0, cost_isect: float = 1.0) -> float:
    """SAH cost of a 4-wide tree (``bvh_layout`` nodes, (M, 32)).

    ``cost_trav`` per 4-wide node visited and ``cost_isect`` per triangle of a leaf
    slot, each weighted by its box's area over the root's (MacDonald & Booth 1990).
    """
    n = nodes.reshape(-1, 8, 4)
    lo, hi = n[:, 0:3].astype(np.float64), n[:, 3:6].astype(np.float64)
    refs = np.ascontiguousarray(n[:, 6]).view(np.uint32)
    used = ~np.isnan(lo[:, 0])
    e = np.where(used[:, None], hi - lo, 0.0)
    area = e[:, 0] * e[:, 1] + e[:, 1] * e[:, 2] + e[:, 2] * e[:, 0]
    leaf = (refs & 0x80000000) != 0
    tris = (refs >> 27) & 0xF
    r = np.nanmax(hi[0], axis=1) - np.nanmin(lo[0], axis=1)
    root = r[0] * r[1] + r[1] * r[2] + r[2] * r[0]
    inner = cost_trav * (root + (area * (used & ~leaf)).sum())
    return float((inner + cost_isect * (area * tris * (used & leaf)).sum()) / root)


def first_build(runs: int = 3) -> tuple[float, float]:
    """Best (first, second) time of a 200-triangle ``BVH`` in fresh processes."""
    out = [subprocess.run([sys.executable, "-c", _FIRST_BUILD], check=True, capture_output=True,
                          text=True).stdout.split() for _ in range(runs)]
    return min(float(o[0]) for o in out), min(float(o[1]) for o in out)


def run(n_grid: int, repeat: int, mi) -> None:
    pos, faces = bumpy_sphere(n_grid)
    mesh = mi.Mesh("bumpy", len(pos), len(faces), has_vertex_normals=False)
    params = mi.traverse(mesh)
    params["vertex_positions"] = mi.Float(pos.ravel())
    params["faces"] = mi.UInt32(faces.ravel().astype(np.uint32))
    params.update()
    out = {}

    def ours():
        out["bvh"] = BVH.from_mesh(pos, faces)
        dr.eval(out["bvh"].nodes, out["bvh"].tris, out["bvh"].perm)
        dr.sync_thread()

    def embree():
        scene = mi.load_dict({"type": "scene", "m": mesh})
        dr.eval()
        dr.sync_thread()
        del scene

    t_g, t_e = best_times([ours, embree], repeat)
    bvh = out["bvh"]
    print(f"mesh: {len(faces)} triangles | gptrace BVH {t_g:.3f} s, Mitsuba (Embree) {t_e:.3f} s: "
          f"{t_g / t_e:.2f}x")
    wide = wide_sah_cost(np.asarray(bvh.nodes).reshape(-1, 32))
    line = (f"  SAH cost: binary {bvh.sah_cost:.4f}, 4-wide {wide:.4f} "
            f"({bvh.n_nodes} 4-wide nodes, binary depth {bvh.depth})")
    if n_grid in PREVIOUS:
        b, w, n = PREVIOUS[n_grid]
        line += (f" | previous builder: binary {b:.4f}, 4-wide {w:.4f} ({n} nodes): "
                 f"{bvh.sah_cost / b:.4f}x, {wide / w:.4f}x")
    print(line)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=sorted(MESHES), help="only this mesh (triangles)")
    args, mi = parse_and_set_up(ap)
    first, second = first_build()
    from gptrace.backend import describe
    print(describe())
    print(f"first BVH of a process (200 triangles): {first:.3f} s, the next {second * 1e3:.1f} ms "
          f"(numba import and kernel cache load: {first - second:.3f} s)")
    for n_grid in [MESHES[args.only]] if args.only else MESHES.values():
        run(n_grid, args.repeat, mi)


if __name__ == "__main__":
    main()
