"""Render the same scenes with gptrace and Mitsuba 3 and print wall times and their ratio.

Same resolution, spp, max_depth and reconstruction filter on both sides (both read the
same scene file with the same parameter overrides), in one process, one after the other.
"First" is the first render of the scene in this process (kernel compilation included,
unless Dr.Jit's on-disk kernel cache already holds the kernels; ``--cold`` points that
cache at a fresh folder first), "warm" the best of ``--repeat`` further renders.

    python benchmarks/render.py [--res 128] [--spp 64] [--repeat 3] [--cold]
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "scenes"


def scenes():
    from gptrace.scenes import default_scene_path
    yield "built-in cornell-box", default_scene_path(), {"res": "{res}"}
    yield "mi-cbox", SHARED / "mi-cbox/scenes/cbox/cbox.xml", {"res": "{res}"}
    yield ("bitterli-cornell-box", SHARED / "bitterli-cornell-box/scenes/cornell-box/scene.xml",
           {"integrator": "path", "resx": "{res}", "resy": "{res}"})


def timed(fn):
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cold", action="store_true",
                    help="use an empty Dr.Jit kernel cache, so first runs include compilation")
    args = ap.parse_args(argv)
    if args.cold:
        os.environ["DRJIT_CACHE_DIR"] = tempfile.mkdtemp(prefix="drjit-cache-")

    import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)
    import mitsuba as mi
    import numpy as np
    from gptrace.backend import dr
    from gptrace.loader import load_file
    from gptrace.render import render

    mi.set_variant("llvm_ad_rgb")
    print(f"{args.res}x{args.res}, {args.spp} spp, {dr.thread_count()} threads")
    header = (f"{'scene':24s} {'gptrace first':>13s} {'warm':>7s} {'mitsuba first':>13s} "
              f"{'warm':>7s} {'ratio first':>11s} {'ratio warm':>10s} "
              f"{'gptrace Msps':>12s} {'mitsuba Msps':>12s}")
    print(header)
    for name, path, params in scenes():
        if not Path(path).is_file():
            print(f"{name:24s} (scene file not found: {path})")
            continue
        params = {k: v.format(res=args.res) for k, v in params.items()}
        ours = load_file(path, **params)
        theirs = mi.load_file(str(path), **params)
        g_first = timed(lambda: render(ours, spp=args.spp, seed=0))
        g_warm = min(timed(lambda: render(ours, spp=args.spp, seed=k + 1))
                     for k in range(args.repeat))

        def mitsuba_render(seed):
            np.asarray(mi.render(theirs, spp=args.spp, seed=seed))

        m_first = timed(lambda: mitsuba_render(0))
        m_warm = min(timed(lambda: mitsuba_render(k + 1)) for k in range(args.repeat))
        samples = args.res * args.res * args.spp / 1e6
        print(f"{name:24s} {g_first:12.2f}s {g_warm:6.2f}s {m_first:12.2f}s {m_warm:6.2f}s "
              f"{g_first / m_first:10.2f}x {g_warm / m_warm:9.2f}x "
              f"{samples / g_warm:12.2f} {samples / m_warm:12.2f}")
    print("ratio = gptrace time / Mitsuba time (lower is better for gptrace)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
