"""Scene load, gptrace against Mitsuba 3: whole-process time, import time, load time and
peak memory, with nothing rendered.

The scenes and the dict both renderers get are those of ``render.py`` (its
:func:`~render.scenes`, own materials, ``--res`` pixels on the film's short side). Each
load runs in a fresh interpreter, gptrace and Mitsuba alternating, ``--repeat`` times;
the best time of each column is shown. "process" is the subprocess end to end,
"import" the renderer's import (``import gptrace`` with its loader, or ``import
mitsuba`` and ``set_variant``), "load" ``load_dict`` (for gptrace with its BVH build,
for Mitsuba with Embree's), "RSS" the subprocess's peak resident memory
(``os.wait4``); "modules" the heavy optional packages the gptrace load imported.

    python benchmarks/scene_load.py [--res 128] [--repeat 3] [--only NAME ...]
        [--mesh N] [--baseline DIR]

``--mesh N`` adds the scene of ``scaling.py`` with its bumpy sphere of 12 N^2 triangles
as a PLY file (N = 289: 1M triangles; vertex normals recomputed at load), named
``ply-<triangles>``.

``--baseline DIR``: also load with the gptrace of another checkout (e.g. ``git archive
COMMIT | tar -x -C DIR``), just before this one on each scene, so old and new are
measured in one run.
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

# Builds are measured: the BVH cache (gptrace.accel.bvh_cache) would skip them.
os.environ["GPTRACE_BVH_CACHE"] = "0"

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("colour", "scipy", "matplotlib", "numba", "PIL", "OpenEXR")


def child(renderer: str, file: str) -> None:
    """Import ``renderer``, load the JSON scene ``file``, print the times."""
    t0 = time.perf_counter()
    import numpy as np
    from render import _from_json, use_checkout
    if renderer == "gptrace":
        import gptrace
        root = Path(gptrace.__file__).resolve().parents[1]
        if root != ROOT:
            use_checkout(root)
        from gptrace.core.transform import Transform
        from gptrace.loader import load_dict
        t1 = time.perf_counter()
        d = json.loads(Path(file).read_text())
        load_dict(_from_json(d, lambda m: Transform(np.array(m)), True))
    else:
        import mitsuba as mi
        mi.set_variant("llvm_ad_rgb")
        t1 = time.perf_counter()
        d = json.loads(Path(file).read_text())
        mi.load_dict(_from_json(d, lambda m: mi.ScalarTransform4f(m), False))
    t2 = time.perf_counter()
    print(json.dumps({"import": t1 - t0, "load": t2 - t1,
                      "modules": [m for m in HEAVY if m in sys.modules]}))


def run_child(renderer: str, file: str, env: dict, root: Path = ROOT) -> dict:
    """:func:`child` in a fresh interpreter: its figures, process wall time and peak RSS
    (MB). ``root``: the checkout whose gptrace runs."""
    cmd = [sys.executable, str(ROOT / "benchmarks" / "scene_load.py"), "--child", renderer,
           file]
    paths = [str(ROOT / "benchmarks")] + ([str(root)] if root != ROOT else [])
    env = {**env, "PYTHONPATH": os.pathsep.join(paths + [env.get("PYTHONPATH", "")])}
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    out, err = p.stdout.read(), p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{renderer} on {file} failed:\n{err.decode()[-3000:]}")
    lines = [ln for ln in out.decode().splitlines() if ln.startswith("{")]
    return {**json.loads(lines[-1]), "process": wall, "rss": usage.ru_maxrss / 1024}


def best(runs: list[dict]) -> dict:
    return {**runs[0], **{k: min(r[k] for r in runs)
                          for k in ("process", "import", "load", "rss")}}


def scene_files(args, tmp: Path):
    """(name, JSON scene file) of each scene to load."""
    from render import scene_json, scenes
    for name, path, params in scenes():
        if args.only and name not in args.only:
            continue
        if not Path(path).is_file():
            print(f"{name:26s} (scene file not found: {path})")
            continue
        file = tmp / f"{name}.json"
        file.write_text(json.dumps(scene_json(path, params, args.res, "own")))
        yield name, file
    if args.mesh:
        import mitsuba as mi
        import numpy as np
        from bvh_rays import bumpy_sphere
        from scaling import scene
        mi.set_variant("llvm_ad_rgb")
        pos, faces = bumpy_sphere(args.mesh)
        ply = tmp / f"sphere-{args.mesh}.ply"
        mesh = mi.Mesh("sphere", len(pos), len(faces))
        params = mi.traverse(mesh)
        params["vertex_positions"] = mi.Float(pos.ravel())
        params["faces"] = mi.UInt32(faces.astype(np.uint32).ravel())
        params.update()
        mesh.write_ply(str(ply))
        file = tmp / "mesh.json"
        transform = lambda m: {"__transform__": np.asarray(m, float).tolist()}  # noqa: E731
        file.write_text(json.dumps(scene(str(ply), args.res, 4, transform)))
        yield f"ply-{len(faces)}", file


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128, help="pixels on the film's short side")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", nargs="*", default=None, help="scene names (default: all)")
    ap.add_argument("--mesh", type=int, default=0,
                    help="add scaling.py's scene with 12 N^2 triangles (289: 1M)")
    ap.add_argument("--baseline", type=Path, default=None,
                    help="another checkout of gptrace, loaded before this one: a row of its own")
    ap.add_argument("--child", nargs=2, metavar=("RENDERER", "FILE"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        child(*args.child)
        return 0

    sys.path.insert(0, str(ROOT))
    import gptrace  # noqa: F401  (sets DRJIT_LIBLLVM_PATH, which the children inherit)
    env = dict(os.environ)
    from gptrace.backend import describe
    print(describe())
    print(f"scene load only, short side {args.res} px, best of {args.repeat}, "
          f"{os.cpu_count()} CPUs")
    print(f"{'scene':26s} | {'gptrace process':>15s} {'import':>6s} {'load':>6s} {'RSS':>6s} | "
          f"{'Mitsuba process':>15s} {'import':>6s} {'load':>6s} {'RSS':>6s} | "
          f"{'ratio process':>13s} {'load':>5s} {'RSS':>5s} | modules")
    tmp = Path(tempfile.mkdtemp(prefix="gptrace-load-"))
    for name, file in scene_files(args, tmp):
        rows = ([("baseline ", args.baseline)] if args.baseline else []) + [("", ROOT)]
        runs = {label: [] for label, _ in rows}
        theirs = []
        for _ in range(args.repeat):
            for label, root in rows:
                runs[label].append(run_child("gptrace", str(file), env, root))
            theirs.append(run_child("mitsuba", str(file), env))
        m = best(theirs)
        for label, _ in rows:
            g = best(runs[label])
            print(f"{label + name:26s} | {g['process']:14.2f}s {g['import']:5.2f}s "
                  f"{g['load']:5.2f}s {g['rss']:5.0f}M | {m['process']:14.2f}s "
                  f"{m['import']:5.2f}s {m['load']:5.2f}s {m['rss']:5.0f}M | "
                  f"{g['process'] / m['process']:12.2f}x {g['load'] / m['load']:4.2f}x "
                  f"{g['rss'] / m['rss']:4.2f}x | {' '.join(g['modules'])}", flush=True)
    print("ratio = gptrace / Mitsuba (lower is better for gptrace)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
