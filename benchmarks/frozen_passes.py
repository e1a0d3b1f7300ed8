"""Passes replayed from a recording (``dr.freeze``) against passes traced in Python.

One process renders each scene alternately with frozen passes (the default) and with
every pass traced (``trace_pass(..., freeze=False)``), ``--repeat`` times each after one
render of each to warm up, every render with the same seed, and prints the best times,
their ratio and whether the images are bit-identical. Scenes as in ``render.py`` (own
materials, ``--res`` pixels on the short side).

    python benchmarks/frozen_passes.py [--res 128] [--spp 32] [--repeat 4] [--only NAME ...]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=32)
    ap.add_argument("--repeat", type=int, default=4)
    ap.add_argument("--only", nargs="*", default=["mi-tut-teapot", "bitterli-cornell-box"])
    args = ap.parse_args(argv)

    import numpy as np
    import render as bench
    from gptrace.render import loop as R
    from gptrace.core.transform import Transform
    from gptrace.loader import load_dict

    frozen = R.trace_pass
    trace = {"frozen": frozen, "traced": lambda scene, spec: frozen(scene, spec, freeze=False)}
    from gptrace.backend import describe
    print(describe())
    print(f"short side {args.res} px, {args.spp} spp, best of {args.repeat}")
    print(f"{'scene':22s} {'frozen':>8s} {'traced':>8s} {'ratio':>6s}  identical")
    for name, path, params in bench.scenes():
        if name not in args.only or not Path(path).is_file():
            continue
        d = bench.scene_json(path, params, args.res, "own")
        scene = load_dict(bench._from_json(d, lambda m: Transform(np.array(m)), True))
        times, images = {"frozen": [], "traced": []}, {}
        for k in range(1 + args.repeat):
            for mode in times:
                R.trace_pass = trace[mode]   # what the render loop's LocalPasses calls
                t = time.perf_counter()
                images[mode] = R.render(scene, spp=args.spp, seed=0).image
                if k:
                    times[mode].append(time.perf_counter() - t)
        R.trace_pass = trace["frozen"]
        f, t = min(times["frozen"]), min(times["traced"])
        same = np.array_equal(images["frozen"], images["traced"])
        print(f"{name:22s} {f:7.3f}s {t:7.3f}s {f / t:5.2f}x  {same}", flush=True)
    print("ratio = frozen / traced; both in this process, interleaved")
    return 0


if __name__ == "__main__":
    import gptrace  # noqa: F401  (sets up libLLVM)
    sys.exit(main())
