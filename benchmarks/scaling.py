"""How render time grows with the triangle count, gptrace against Mitsuba 3.

One mesh family, the bumpy cube-sphere of ``bvh_rays.py`` tessellated finer (12 n^2
triangles, from about 1k to 1M), diffuse, on a diffuse floor under a rectangle lamp
and a dim constant environment, rendered with ``path`` (max_depth 4) by both renderers
in one process from the same PLY file. For each size: the scene load (for gptrace with
its BVH build, for Mitsuba with Embree's), the best of ``--repeat`` warm renders, and
their ratio; at the end the slope of log(warm time) against log(triangles) for each
renderer, fitted by least squares. The issue's goal: gptrace's slope no steeper than
Mitsuba's.

    python benchmarks/scaling.py [--res 64] [--spp 16] [--repeat 3] [--sizes 9,18,37,73,146,289]
"""
from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

import gptrace  # noqa: F401  (sets Dr.Jit's libLLVM before Mitsuba loads it)
from bvh_rays import bumpy_sphere


def scene(ply: str, res: int, spp: int, matrix) -> dict:
    from gptrace.core.transform import look_at, rotate, scale, translate
    return {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 4},
        "sensor": {"type": "perspective", "fov": 40,
                   "to_world": matrix(look_at([0, 1.0, 4.0], [0, 0.1, 0], [0, 1, 0]).matrix),
                   "sampler": {"type": "independent", "sample_count": spp},
                   "film": {"type": "hdrfilm", "width": res, "height": res,
                            "rfilter": {"type": "box"}}},
        "env": {"type": "constant", "radiance": {"type": "rgb", "value": [0.1, 0.1, 0.1]}},
        "lamp": {"type": "rectangle",
                 "to_world": matrix((translate([0, 3, 0]) @ rotate([1, 0, 0], 90)
                                     @ scale(1.0)).matrix),
                 "emitter": {"type": "area", "radiance": {"type": "rgb", "value": [8, 8, 8]}}},
        "floor": {"type": "rectangle",
                  "to_world": matrix((translate([0, -1.1, 0]) @ rotate([1, 0, 0], -90)
                                      @ scale(4.0)).matrix),
                  "bsdf": {"type": "diffuse"}},
        "mesh": {"type": "ply", "filename": ply,
                 "bsdf": {"type": "diffuse",
                          "reflectance": {"type": "rgb", "value": [0.7, 0.5, 0.3]}}},
    }


def best(fn, repeat: int) -> float:
    fn()  # compiles, or loads the kernels from the cache
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def slope(x, y) -> float:
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--res", type=int, default=64,
                    help="pixels on the film's short side (the film is square)")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--sizes", default="9,18,37,73,146,289",
                    help="grid sizes n per cube face (12 n^2 triangles)")
    args = ap.parse_args()

    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")
    from gptrace.loader import load_dict
    from gptrace.render import render

    rows = []
    from gptrace.backend import describe
    print(describe())
    print(f"{args.res}x{args.res}, {args.spp} spp, path max_depth 4, best of {args.repeat}")
    print(f"{'triangles':>10s} | {'gptrace load':>12s} {'warm':>8s} | {'Mitsuba load':>12s} "
          f"{'warm':>8s} | {'ratio warm':>10s}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in (int(s) for s in args.sizes.split(",")):
            pos, faces = bumpy_sphere(n)
            ply = os.path.join(tmp, f"sphere-{n}.ply")
            mesh = mi.Mesh("sphere", len(pos), len(faces))
            params = mi.traverse(mesh)
            params["vertex_positions"] = mi.Float(pos.ravel())
            params["faces"] = mi.UInt32(faces.astype(np.uint32).ravel())
            params.update()
            mesh.write_ply(ply)

            t0 = time.perf_counter()
            gp_scene = load_dict(scene(ply, args.res, args.spp, lambda m: np.asarray(m)))
            gp_load = time.perf_counter() - t0
            gp_warm = best(lambda: render(gp_scene, spp=args.spp, seed=1), args.repeat)

            t0 = time.perf_counter()
            mi_scene = mi.load_dict(scene(ply, args.res, args.spp,
                                          lambda m: mi.ScalarTransform4f(np.asarray(m))))
            mi_load = time.perf_counter() - t0

            def mi_render():
                img = mi.render(mi_scene, spp=args.spp, seed=1)
                np.asarray(img)
            mi_warm = best(mi_render, args.repeat)
            rows.append((len(faces), gp_warm, mi_warm))
            print(f"{len(faces):10d} | {gp_load:11.2f}s {gp_warm:7.3f}s | {mi_load:11.2f}s "
                  f"{mi_warm:7.3f}s | {gp_warm / mi_warm:9.2f}x", flush=True)
            del gp_scene, mi_scene
    tris, gp, mt = (np.array(c, float) for c in zip(*rows))
    print(f"slope of log(warm time) against log(triangles): gptrace {slope(tris, gp):+.3f}, "
          f"Mitsuba {slope(tris, mt):+.3f}")


if __name__ == "__main__":
    main()
