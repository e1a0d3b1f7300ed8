"""Instancing against Mitsuba 3: render time and peak memory for 1, 100 and 10,000
instances of one 60,000-triangle mesh.

The mesh is a torus of 200 x 150 quads (60,000 triangles, 30,000 vertices), written as a
binary PLY to a temporary folder; a ``shapegroup`` holds it and ``instance`` shapes place
it, each turned at random (seeded) and scaled to its cell of a cubic grid over
[-1, 1]³, under a constant environment, with a diffuse BSDF and ``path`` (``max_depth``
4). Both renderers load the same scene dict (written as JSON, as ``render.py`` writes
its scenes) and run in processes of their own through ``render.py``'s child, so the
figures mean what they mean there: "process" the whole subprocess, "load" the scene
load (gptrace's with its BVH builds; its BVH cache is off, as Mitsuba builds Embree's
every time), "first" the first render, "warm" the best of ``--repeat`` further renders,
"RSS" the subprocess's peak resident memory (``os.wait4``). gptrace and Mitsuba
alternate, count by count; the ratio is gptrace / Mitsuba from the same run. A process
that runs past ``--timeout`` seconds or ``--max-rss`` GB (the machine's memory is
shared) is stopped, and its time and peak RSS then are shown as lower bounds. Kernels
come from Dr.Jit's cache where earlier runs compiled them.

    python benchmarks/instancing.py [--res 128] [--spp 16] [--repeat 1]
        [--counts 1 100 10000] [--timeout 1200] [--max-rss 12]
"""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def torus(nu: int = 200, nv: int = 150, R: float = 1.0, r: float = 0.35):
    """(positions (nu nv, 3) float32, faces (2 nu nv, 3) int32) of a torus about the z
    axis, counter-clockwise seen from outside."""
    u = 2 * np.pi * np.arange(nu) / nu
    v = 2 * np.pi * np.arange(nv) / nv
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ring = R + r * np.cos(vv)
    p = np.stack([ring * np.cos(uu), ring * np.sin(uu), r * np.sin(vv)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                            np.stack([a, c, d], -1).reshape(-1, 3)])
    return p.astype(np.float32), faces.astype(np.int32)


def write_ply(path: Path, positions: np.ndarray, faces: np.ndarray) -> None:
    """A binary little-endian PLY of the triangle mesh."""
    header = ("ply\nformat binary_little_endian 1.0\n"
              f"element vertex {len(positions)}\nproperty float x\nproperty float y\n"
              f"property float z\nelement face {len(faces)}\n"
              "property list uchar int vertex_indices\nend_header\n")
    rows = np.zeros(len(faces), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    rows["n"], rows["i"] = 3, faces
    path.write_bytes(header.encode() + positions.astype("<f4").tobytes() + rows.tobytes())


def rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """The 3x3 rotation by ``angle`` radians about the unit ``axis`` (Rodrigues)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def placements(n: int, seed: int = 0) -> list:
    """``n`` 4x4 instance transforms: the first ``n`` cells of a cubic grid over
    [-1, 1]³ (side ceil(n^(1/3))), the torus turned at random and scaled into its cell."""
    rng = np.random.default_rng(seed)
    side = math.ceil(round(n ** (1 / 3), 9))
    cell = 2.0 / side
    out = []
    for k in range(n):
        x, y, z = k % side, (k // side) % side, k // side ** 2
        axis = rng.normal(size=3)
        m = np.eye(4)
        m[:3, :3] = rotation(axis / np.linalg.norm(axis), rng.uniform(0, np.pi)) * (
            0.45 * cell / 1.35)
        m[:3, 3] = -1 + cell * (np.array([x, y, z]) + 0.5)
        out.append({"__transform__": m.tolist()})
    return out


def scene_json(n: int, ply: Path, res: int) -> dict:
    """The scene dict of ``n`` instances, in ``render.py``'s JSON form."""
    look = np.eye(4)
    eye, target, up = np.array([2.2, 1.6, 3.4]), np.zeros(3), np.array([0.0, 1.0, 0.0])
    f = (target - eye) / np.linalg.norm(target - eye)
    left = np.cross(up, f)
    left /= np.linalg.norm(left)
    look[:3, :3] = np.stack([left, np.cross(f, left), f], 1)
    look[:3, 3] = eye
    d = {"type": "scene",
         "integrator": {"type": "path", "max_depth": 4},
         "sensor": {"type": "perspective", "fov": 45,
                    "to_world": {"__transform__": look.tolist()},
                    "film": {"type": "hdrfilm", "width": res, "height": res,
                             "rfilter": {"type": "box"}},
                    "sampler": {"type": "independent"}},
         "env": {"type": "constant", "radiance": {"type": "rgb", "value": [1.0, 1.0, 1.0]}},
         "g": {"type": "shapegroup", "id": "g",
               "torus": {"type": "ply", "filename": str(ply),
                         "bsdf": {"type": "diffuse",
                                  "reflectance": {"type": "rgb", "value": [0.6, 0.5, 0.4]}}}}}
    for k, m in enumerate(placements(n)):
        d[f"i{k}"] = {"type": "instance", "g": {"type": "ref", "id": "g"}, "to_world": m}
    return d


def run_child(renderer: str, file: str, args, env) -> dict:
    """``render.py``'s child on the scene ``file`` in a fresh interpreter: its figures,
    process wall time and peak RSS (MB, ``os.wait4``); or, where it runs past
    ``--timeout`` seconds or ``--max-rss`` GB, ``stopped`` (why) with its time and RSS."""
    cmd = [sys.executable, str(ROOT / "benchmarks" / "render.py"), "--child", renderer, file,
           "--spp", str(args.spp), "--repeat", str(args.repeat), "--max-lanes", "0"]
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=err, env=env)
        stopped = None
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if stopped is None and _rss_mb(p.pid) > args.max_rss * 1024:
                stopped = f"over {args.max_rss} GB"
            elif stopped is None and time.perf_counter() - t > args.timeout:
                stopped = f"over {args.timeout:.0f} s"
            if stopped:
                os.kill(p.pid, 9)
            time.sleep(0.2)
        wall = time.perf_counter() - t
        p.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0), err.seek(0)
        text, error = out.read().decode(), err.read().decode()
    rss = usage.ru_maxrss / 1024
    if stopped:
        return {"stopped": stopped, "process": wall, "rss": rss}
    if p.returncode != 0:
        raise RuntimeError(f"{renderer} on {file} failed:\n{error[-3000:]}")
    lines = [ln for ln in text.splitlines() if ln.startswith("{")]
    return {**json.loads(lines[-1]), "process": wall, "rss": rss}


def _rss_mb(pid: int) -> float:
    """The resident memory of process ``pid`` now (MB; 0 once it has gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            return next(int(ln.split()[1]) / 1024 for ln in f if ln.startswith("VmRSS"))
    except (OSError, StopIteration):
        return 0.0


def _row(n: int, who: str, r: dict) -> str:
    if "stopped" in r:
        return (f"{n:9d} {who:8s} | stopped {r['stopped']}: {r['process']:.0f} s, "
                f"{r['rss']:.0f}M RSS")
    return (f"{n:9d} {who:8s} | {r['process']:7.2f}s {r['load']:6.2f}s {r['first']:6.2f}s "
            f"{r['warm']:6.2f}s {r['rss']:6.0f}M | mean {r['mean']:.4f}")


def _load_average() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128, help="film width and height")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--counts", type=int, nargs="*", default=[1, 100, 10000])
    ap.add_argument("--timeout", type=float, default=1200.0,
                    help="seconds a renderer's process may run before it is stopped")
    ap.add_argument("--max-rss", type=float, default=12.0,
                    help="GB of resident memory at which a renderer's process is stopped")
    args = ap.parse_args(argv)

    import gptrace  # noqa: F401  (sets DRJIT_LIBLLVM_PATH, which the children inherit)
    from gptrace.backend import describe

    env = {**os.environ, "GPTRACE_BVH_CACHE": "0"}
    tmp = Path(tempfile.mkdtemp(prefix="gptrace-instancing-"))
    positions, faces = torus()
    write_ply(tmp / "torus.ply", positions, faces)
    print(describe())
    print(f"{args.res} x {args.res} px, {args.spp} spp, warm = best of {args.repeat}, "
          f"{os.cpu_count()} CPUs; mesh {len(faces)} triangles; load average "
          f"{_load_average()}")
    print(f"{'instances':>9s} {'':8s} | {'process':>8s} {'load':>7s} {'first':>7s} "
          f"{'warm':>7s} {'RSS':>7s}")
    for n in args.counts:
        file = tmp / f"instances-{n}.json"
        file.write_text(json.dumps(scene_json(n, tmp / "torus.ply", args.res)))
        g = run_child("gptrace", str(file), args, env)
        print(_row(n, "gptrace", g), flush=True)
        m = run_child("mitsuba", str(file), args, env)
        print(_row(n, "Mitsuba", m), flush=True)
        keys = ("process", "rss") if "stopped" in g or "stopped" in m else (
            "process", "load", "first", "warm", "rss")
        print(f"{n:9d} {'ratio':8s} | " + " ".join(f"{k} {g[k] / m[k]:.2f}x" for k in keys)
              + ("  (Mitsuba stopped: its figures are lower bounds)" if "stopped" in m else ""),
              flush=True)
    print(f"load average {_load_average()}; ratio = gptrace / Mitsuba (lower is better "
          "for gptrace)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
