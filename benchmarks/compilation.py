"""What the first render of a new scene costs in kernel compilation, gptrace against Mitsuba.

Each renderer renders each scene in a process of its own whose Dr.Jit kernel cache is a
fresh, empty folder (as ``benchmarks/render.py --cold``), so that every kernel the
render launches is compiled. Dr.Jit's kernel history gives, for that first render, the
kernels launched, how many were compiled (not found in a cache), and the seconds spent
generating their LLVM IR (``codegen``) and compiling it (``backend``); "first" is the
render's wall time, compilation included, and "warm" the best of ``--repeat`` further
renders in the same process. Every film gets ``--res`` pixels on its short side, its
aspect ratio kept.

    python benchmarks/compilation.py [--res 64] [--spp 16] [--repeat 2] [--spheres 100]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "scenes"


def scene_list(res: int, spheres: int, folder: Path):
    """(name, path, parameters) of the scenes measured."""
    from gptrace.scenes import default_scene_path
    from many_shapes import write_spheres_scene
    from render import fitted_params

    for name, path, *size in (
            ("built-in cornell-box", default_scene_path()),
            ("mi-cbox", SHARED / "mi-cbox/scenes/cbox/cbox.xml"),
            ("mi-matpreview", SHARED / "mi-matpreview/scenes/matpreview/matpreview.xml",
             "width", "height"),
            (f"{spheres} spheres",
             write_spheres_scene(folder / f"spheres-{spheres}.xml", spheres))):
        yield name, path, fitted_params(path, res, *size)


def measure(renderer: str, path: str, params: dict, spp: int, repeat: int) -> dict:
    """First and warm render of one scene by one renderer, in a cold process (run by
    :func:`run_cold`)."""
    import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)
    from gptrace.backend import dr

    if renderer == "gptrace":
        from gptrace.loader import load_file
        from gptrace.render import render

        scene = load_file(path, **params)

        def go(seed):
            render(scene, spp=spp, seed=seed)
    else:
        import mitsuba as mi
        import numpy as np

        mi.set_variant("llvm_ad_rgb")
        scene = mi.load_file(str(path), **params)

        def go(seed):
            np.asarray(mi.render(scene, spp=spp, seed=seed))

    dr.set_flag(dr.JitFlag.KernelHistory, True)
    dr.kernel_history()
    t = time.perf_counter()
    go(0)
    first = time.perf_counter() - t
    jit = [k for k in dr.kernel_history() if k["type"] == dr.KernelType.JIT]
    dr.set_flag(dr.JitFlag.KernelHistory, False)
    warm = []
    for k in range(repeat):
        t = time.perf_counter()
        go(k + 1)
        warm.append(time.perf_counter() - t)
    compiled = [k for k in jit if not k["cache_hit"]]
    return {"first": first, "warm": min(warm) if warm else float("nan"),
            "kernels": len(jit), "compiled": len(compiled),
            "codegen": sum(k["codegen_time"] for k in jit) / 1e3,
            "backend": sum(k["backend_time"] for k in compiled) / 1e3}


def run_cold(renderer: str, path, params: dict, spp: int, repeat: int) -> dict:
    """:func:`measure` in a new process with an empty kernel cache."""
    with tempfile.TemporaryDirectory(prefix="drjit-cache-") as cache:
        env = dict(os.environ, DRJIT_CACHE_DIR=cache)
        out = subprocess.run(
            [sys.executable, __file__, "--worker", renderer, str(path), json.dumps(params),
             str(spp), str(repeat)], env=env, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        raise RuntimeError(f"{renderer} on {path} failed:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=64, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--spheres", type=int, default=100)
    ap.add_argument("--worker", nargs=5, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        renderer, path, params, spp, repeat = args.worker
        print(json.dumps(measure(renderer, path, json.loads(params), int(spp), int(repeat))))
        return 0

    import gptrace  # noqa: F401
    from gptrace.backend import dr

    from gptrace.backend import describe
    print(describe())
    print(f"short side {args.res} px, {args.spp} spp, {dr.thread_count()} threads, "
          "empty kernel caches")
    print(f"{'scene':22s} {'renderer':8s} {'kernels':>7s} {'compiled':>8s} {'codegen':>8s} "
          f"{'backend':>8s} {'first':>7s} {'warm':>7s}")
    with tempfile.TemporaryDirectory() as folder:
        for name, path, params in scene_list(args.res, args.spheres, Path(folder)):
            rows = {r: run_cold(r, path, params, args.spp, args.repeat)
                    for r in ("gptrace", "mitsuba")}
            for r, m in rows.items():
                print(f"{name:22s} {r:8s} {m['kernels']:7d} {m['compiled']:8d} "
                      f"{m['codegen']:7.2f}s {m['backend']:7.2f}s {m['first']:6.2f}s "
                      f"{m['warm']:6.2f}s")
            g, m = rows["gptrace"], rows["mitsuba"]
            print(f"{'':22s} {'ratio':8s} {g['kernels'] / m['kernels']:6.2f}x "
                  f"{g['compiled'] / max(m['compiled'], 1):7.2f}x "
                  f"{g['codegen'] / m['codegen']:7.2f}x {g['backend'] / m['backend']:7.2f}x "
                  f"{g['first'] / m['first']:6.2f}x {g['warm'] / m['warm']:6.2f}x")
    print("codegen: IR generation of all launched kernels; backend: LLVM compilation of "
          "the compiled ones; ratio = gptrace / Mitsuba")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    sys.exit(main())
