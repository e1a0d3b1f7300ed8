"""What a scene with many BSDF types costs against the same scene with one type.

Ten spheres on a floor under an area light and an environment; in the first scene
every sphere is ``diffuse`` (ten instances, one type: parameters gathered per lane), in
the second each sphere has a BSDF of another type or kernel (diffuse, conductor,
roughconductor beckmann and ggx, dielectric, thindielectric, roughdielectric, plastic,
roughplastic, twosided). Both renderers render both scenes in one process; the ratio
"ten / one" is the price of the types, for gptrace and for Mitsuba (whose extra cost
also includes the longer paths through glass, the same for both).

    python benchmarks/dispatch.py [--res 128] [--spp 64] [--repeat 3]
"""
from __future__ import annotations

import argparse
import time

TYPES = [
    {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.7, 0.3, 0.2]}},
    {"type": "conductor", "material": "Au"},
    {"type": "roughconductor", "material": "Cu", "alpha": 0.2},
    {"type": "roughconductor", "distribution": "ggx", "material": "Al", "alpha": 0.3},
    {"type": "dielectric"},
    {"type": "thindielectric"},
    {"type": "roughdielectric", "distribution": "ggx", "alpha": 0.2},
    {"type": "plastic", "diffuse_reflectance": {"type": "rgb", "value": [0.2, 0.4, 0.7]}},
    {"type": "roughplastic", "alpha": 0.25},
    {"type": "twosided", "bsdf": {"type": "diffuse"}},
]


def scene(bsdfs: list[dict], res: int, spp: int, to_matrix) -> dict:
    from gptrace.core.transform import look_at, rotate, scale, translate
    camera = look_at([0, 3.2, 9], [0, 0.5, 0], [0, 1, 0]).matrix
    floor = (rotate([1, 0, 0], -90) @ scale(6)).matrix
    lamp = (translate([0, 5, 0]) @ rotate([1, 0, 0], 90) @ scale(1.5)).matrix
    d = {"type": "scene",
         "integrator": {"type": "path", "max_depth": 8},
         "sensor": {"type": "perspective", "fov": 45, "to_world": to_matrix(camera),
                    "film": {"type": "hdrfilm", "width": res, "height": res,
                             "rfilter": {"type": "box"}},
                    "sampler": {"type": "independent", "sample_count": spp}},
         "env": {"type": "constant", "radiance": {"type": "rgb", "value": [0.3, 0.3, 0.3]}},
         "floor": {"type": "rectangle", "to_world": to_matrix(floor), "bsdf": {"type": "diffuse"}},
         "lamp": {"type": "rectangle", "to_world": to_matrix(lamp),
                  "emitter": {"type": "area", "radiance": {"type": "rgb", "value": [6, 6, 6]}}}}
    for k, bsdf in enumerate(bsdfs):
        x, z = -4 + 2 * (k % 5), -1.2 + 2.4 * (k // 5)
        d[f"ball{k}"] = {"type": "sphere", "center": [x, 0.8, z], "radius": 0.8, "bsdf": bsdf}
    return d


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128,
                    help="pixels on the film's short side (the film is square)")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)

    import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)
    import mitsuba as mi
    from gptrace.backend import dr
    from gptrace.loader import load_dict
    from gptrace.render import render

    mi.set_variant("llvm_ad_rgb")
    one = [{"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.1 * k, 0.5, 0.9 - 0.08 * k]}}
           for k in range(10)]

    def best(fn):
        fn()
        times = []
        for _ in range(args.repeat):
            t = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t)
        return min(times)

    from gptrace.backend import describe
    print(describe())
    print(f"{args.res}x{args.res}, {args.spp} spp, {dr.thread_count()} threads")
    rows = {}
    for name, bsdfs in (("one type", one), ("ten types", TYPES)):
        ours = load_dict(scene(bsdfs, args.res, args.spp, lambda m: m))
        theirs = mi.load_dict(scene(bsdfs, args.res, args.spp,
                                    lambda m: mi.ScalarTransform4f(m.tolist())))
        g = best(lambda: render(ours, seed=1))
        m = best(lambda: dr.eval(mi.render(theirs, seed=1)))
        rows[name] = (g, m)
        print(f"{name:10s}  gptrace {g:6.2f} s  mitsuba {m:6.2f} s  ratio {g / m:5.2f}x")
    (g1, m1), (g10, m10) = rows["one type"], rows["ten types"]
    print(f"ten / one: gptrace {g10 / g1:.2f}x, mitsuba {m10 / m1:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
