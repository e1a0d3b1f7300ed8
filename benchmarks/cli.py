"""Whole-process renders from the command line: ``gptrace render`` against ``mitsuba``.

Each command renders the scene file as a user would: interpreter start, imports, scene
load, BVH or Embree build, every pass, the output written (gptrace writes its EXR with
standard errors, its PNG preview and its checkpoint, as it does by default; Mitsuba its
EXR). The film gets ``--res`` pixels on its short side through the scene's own ``$``
parameters, its aspect ratio kept, and both get the same ``spp``. The two commands
alternate, ``--repeat`` times per scene; each figure is the median. "RSS" is the peak
resident memory of the process (``os.wait4``). The Dr.Jit kernel cache is the user's
(kernels compiled by an earlier run are loaded, not compiled), unless ``--cold``.

    python benchmarks/cli.py [--res 128] [--spp 64] [--repeat 3] [--cold] [--only NAME ...]
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "scenes"


def scenes():
    """(name, scene file, film-size ``$`` names (width, height), other ``$`` parameters):
    the shared scenes whose film size is a ``$`` parameter."""
    yield "mi-cbox", SHARED / "mi-cbox/scenes/cbox/cbox.xml", ("res", "res"), {}
    yield ("bitterli-cornell-box", SHARED / "bitterli-cornell-box/scenes/cornell-box/scene.xml",
           ("resx", "resy"), {"integrator": "path"})
    yield "mi-tut-teapot", SHARED / "mi-tut-teapot/scenes/simple.xml", ("res", "res"), {}
    yield ("lajolla-blender-test", SHARED / "lajolla-blender-test/scenes/test/untitled.xml",
           ("resx", "resy"), {})


def timed(cmd: list[str], env: dict) -> tuple[float, float]:
    """(wall seconds, peak RSS in MB) of ``cmd``; raises with its stderr if it fails."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{err.decode()[-3000:]}")
    return wall, usage.ru_maxrss / 1024


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cold", action="store_true",
                    help="an empty Dr.Jit kernel cache for every run (compilation included)")
    ap.add_argument("--only", nargs="*", default=None, help="scene names (default: all)")
    args = ap.parse_args(argv)

    sys.path.insert(0, str(ROOT / "benchmarks"))
    import gptrace  # noqa: F401  (sets DRJIT_LIBLLVM_PATH, which both commands inherit)
    from gptrace.backend import describe
    from render import compile_bytecode, fitted_params

    compile_bytecode()
    bindir = Path(sys.executable).parent
    env = dict(os.environ)
    tmp = Path(tempfile.mkdtemp(prefix="gptrace-cli-bench-"))
    print(describe())
    print(f"short side {args.res} px, {args.spp} spp, median of {args.repeat} alternating "
          f"runs, {os.cpu_count()} CPUs{', empty kernel cache' if args.cold else ''}")
    print(f"{'scene':22s} {'size':>9s} | {'gptrace':>8s} {'RSS':>6s} | {'Mitsuba':>8s} "
          f"{'RSS':>6s} | ratio   time    RSS")
    for name, path, (wname, hname), params in scenes():
        if args.only and name not in args.only:
            continue
        if not path.is_file():
            print(f"{name:22s} (scene file not found: {path})")
            continue
        p = fitted_params(path, args.res, wname, hname, params)
        p["spp"] = str(args.spp)
        defines = [x for k, v in p.items() for x in ("-D", f"{k}={v}")]
        ours = [str(bindir / "gptrace"), "render", str(path), *defines, "-q",
                "-o", str(tmp / "gptrace.exr")]
        theirs = [str(bindir / "mitsuba"), "-m", "llvm_ad_rgb", str(path), *defines,
                  "-o", str(tmp / "mitsuba.exr")]
        runs = {"g": [], "m": []}
        for _ in range(args.repeat):
            for key, cmd in (("g", ours), ("m", theirs)):
                e = env
                if args.cold:
                    cache = tempfile.mkdtemp(prefix="drjit-cache-")
                    e = {**env, "DRJIT_CACHE_DIR": cache}
                runs[key].append(timed(cmd, e))
                if args.cold:
                    shutil.rmtree(cache, ignore_errors=True)
        g = [statistics.median(x) for x in zip(*runs["g"])]
        m = [statistics.median(x) for x in zip(*runs["m"])]
        size = f"{p[wname]}x{p[hname]}"
        print(f"{name:22s} {size:>9s} | {g[0]:7.2f}s {g[1]:5.0f}M | {m[0]:7.2f}s {m[1]:5.0f}M | "
              f"{g[0] / m[0]:10.2f}x {g[1] / m[1]:5.2f}x", flush=True)
    shutil.rmtree(tmp, ignore_errors=True)
    print("ratio = gptrace / Mitsuba (lower is better for gptrace)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
