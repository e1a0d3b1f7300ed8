"""Throughput of one render: in this process, with a checkpoint after every pass, and on
a Dask LocalCluster of 1 and of 2 worker processes; one run, the same plan of passes.

Every mode first renders once untimed (scene loading and kernel compilation, in this
process or on every worker), then the best of ``--repeat`` timed renders counts. Each
local worker gets ``cores / workers`` Dr.Jit threads, so every mode uses all the cores.
The images of all modes are compared bit for bit with the plain render's. The film gets
``--res`` pixels on its short side, its aspect ratio kept.

    python benchmarks/cluster.py [--res 128] [--spp 64] [--passes 8] [--repeat 3]
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time


def best_of(repeat, fn):
    best, result = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t)
    return best, result


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=None, help="scene file (default: the built-in Cornell box)")
    ap.add_argument("--res", type=int, default=128, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--passes", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--workers", default="1,2", help="local cluster sizes (default 1,2)")
    args = ap.parse_args(argv)

    import numpy as np

    from gptrace.render import cluster
    from gptrace.backend import dr
    from gptrace.render.checkpoint import Checkpoint, fingerprint
    from gptrace.loader import load_dict
    from gptrace.render import render
    from gptrace.scene_files import read_scene
    from gptrace.scenes import resolve
    from render import resized

    path = resolve(args.scene)
    source = read_scene(path)
    source.scene = resized(source.scene, args.res)   # what the workers are sent too
    scene = load_dict(source.scene, source=path)
    W, H = scene.film.size
    plan = dict(spp=args.spp, max_lanes=W * H * args.spp // args.passes, seed=1)
    samples = W * H * args.spp
    from gptrace.backend import describe
    print(describe())
    print(f"{os.path.basename(path)} {W}x{H}, {args.spp} spp in {args.passes} passes, "
          f"{os.cpu_count()} cores, {dr.thread_count()} Dr.Jit threads here")

    rows = []
    render(scene, **plan)
    t, ref = best_of(args.repeat, lambda: render(scene, **plan))
    rows.append(("plain", t, True))
    with tempfile.TemporaryDirectory() as tmp:
        ck = Checkpoint(os.path.join(tmp, "out.exr.checkpoint"), fingerprint(source))

        def with_checkpoint():
            r = render(scene, checkpoint=ck, **plan)
            ck.remove()
            return r

        t, r = best_of(args.repeat, with_checkpoint)
        rows.append(("plain + checkpoints", t, np.array_equal(r.image, ref.image)))
    for n in (int(x) for x in args.workers.split(",")):
        with cluster.connect(f"local:{n}") as (client, threads):
            pkg = cluster.package(source, threads=threads)

            def on_cluster():
                return render(scene, executor=cluster.ClusterPasses(client, pkg), **plan)

            on_cluster()
            t, r = best_of(args.repeat, on_cluster)
            rows.append((f"local:{n} ({threads} threads each)", t,
                         np.array_equal(r.image, ref.image)
                         and np.array_equal(r.stderr, ref.stderr)))
    plain = rows[0][1]
    print(f"{'mode':28s} {'seconds':>8s} {'Msamples/s':>11s} {'vs plain':>9s} {'identical':>9s}")
    for name, t, same in rows:
        print(f"{name:28s} {t:8.3f} {samples / t / 1e6:11.2f} {plain / t:9.2f} {str(same):>9s}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
