"""Where the path kernel's time goes: its size, compile time and run time, by phase.

The scene's integrator is replaced by stubs that each do one phase more of a path
tracer's work (the last is the scene's own integrator), and each stub renders the scene
in one process whose Dr.Jit kernel cache is an empty folder. For the path kernel (the
kernel of the render's longest launch; one launch a pass) Dr.Jit's kernel history gives
its operation count, the seconds its LLVM compilation took (``backend``, first render)
and its execution time summed over the passes of a warm render ("run"; the render of
``--repeat`` with the least wall time, "render"), and the same for the other kernels.
The phases:

- ``trace``: camera rays and the triangle each hits (the meshes' acceleration structure
  alone; mesh scenes only);
- ``hit``: camera rays and their surface interactions;
- ``+emission``: the emitter seen at the hit, with its MIS density;
- ``+bsdf``: BSDF sampling and a bounce loop of at most 6 segments, no Russian roulette
  (a path tracer without emitter sampling);
- ``+emitter``: emitter sampling and BSDF evaluation, no shadow ray;
- ``+shadow``: ``+emitter`` with its shadow ray;
- ``own``: the scene's own integrator (for ``path``: ``+shadow`` with Russian roulette
  from depth 5 instead of at most 6 segments).

Mitsuba's own render of the same scene gives the reference row (its one launch). Every
film gets ``--res`` pixels on its short side, its aspect ratio kept.

``--baseline DIR`` measures another checkout's gptrace (``git archive COMMIT | tar -x
-C DIR``) just before this one, row by row, so old and new are measured in one run.
``--bvh`` adds rows rendered with a BVH where a mesh set is small enough for
:mod:`gptrace.accel.unrolled`, to see whether the unrolled tests still pay.

    python benchmarks/path_kernel.py [--res 128] [--spp 32] [--repeat 3] [--only NAME ...]
        [--phases PHASE ...] [--bvh] [--baseline DIR] [--no-mitsuba]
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
# The checkout whose gptrace a child process measures (``--baseline``: another one). An
# editable install maps gptrace.integrators and gptrace.materials to this checkout's
# folders: they are pointed at the other checkout's.
CHECKOUT = os.environ.get("PATH_KERNEL_CHECKOUT", str(ROOT))
sys.path.insert(0, CHECKOUT)
for _m in list(sys.modules.values()):
    if getattr(_m, "__name__", "").startswith("__editable__") and hasattr(_m, "MAPPING"):
        _m.MAPPING.update({k: v.replace(str(ROOT), CHECKOUT) for k, v in _m.MAPPING.items()})

import gptrace  # noqa: E402,F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)
from gptrace.backend import Array3f, Bool, Float, UInt32, dr  # noqa: E402
from gptrace.core.interaction import Interaction  # noqa: E402
from integrators.common import mis_weight  # noqa: E402

SHARED = ROOT.parent / "shared" / "scenes"

SCENES = {
    "built-in cornell-box": ROOT / "scenes" / "cornell-box.xml",
    "mi-cbox": SHARED / "mi-cbox/scenes/cbox/cbox.xml",
    "mi-matpreview": SHARED / "mi-matpreview/scenes/matpreview/matpreview.xml",
    "mi-tut-teapot": SHARED / "mi-tut-teapot/scenes/simple.xml",
    "lajolla-blender-test": SHARED / "lajolla-blender-test/scenes/test/untitled.xml",
}
#: The ``$`` parameters of the non-square films' width and height (the others: ``$res``).
FILM_PARAMS = {"mi-matpreview": ("width", "height"), "lajolla-blender-test": ("resx", "resy")}
PHASES = ["trace", "hit", "+emission", "+bsdf", "+emitter", "+shadow", "own"]


class Stub:
    """An integrator doing the work of ``phase`` (see the module docstring)."""

    def __init__(self, phase: str):
        self.phase = phase

    @dr.syntax
    def sample(self, scene, sampler, ray, active=True):
        phase = self.phase
        n = dr.width(ray.o)
        if dr.hint(phase == "trace", mode="scalar"):
            hit, t, prim, b1, b2, shape = scene.shapes.meshes.intersect(
                ray, dr.full(Bool, True, n))
            return Array3f(t, b1, b2) + Array3f(prim + shape), hit
        if dr.hint(phase == "hit", mode="scalar"):
            si = scene.ray_intersect(ray, dr.full(Bool, True, n))
            return Array3f(si.uv.x, si.wi.z, si.t) + si.to_world(si.n), si.valid
        throughput = dr.full(Array3f, 1.0, n)
        result = dr.zeros(Array3f, n)
        depth = dr.zeros(UInt32, n)
        prev_si = dr.zeros(Interaction, n)
        prev_pdf = dr.full(Float, 1.0, n)
        prev_delta = dr.full(Bool, True, n)
        active = dr.full(Bool, True, n)
        if dr.hint(phase == "+emission", mode="scalar"):
            si = scene.ray_intersect(ray, active)
            em_pdf = scene.pdf_emitter_direction(prev_si, si, active & ~prev_delta)
            Le = scene.eval_emitter(si, active)
            return Le * mis_weight(prev_pdf, em_pdf), si.valid
        valid = dr.zeros(Bool, n)
        while dr.hint(active, label="path"):
            si = scene.ray_intersect(ray, active)  # one call site, as in ``path``
            valid |= si.valid | (depth > 0)
            em_pdf = scene.pdf_emitter_direction(prev_si, si, active & ~prev_delta)
            em_pdf = dr.select(prev_delta, 0.0, em_pdf)
            Le = scene.eval_emitter(si, active & (prev_pdf > 0))
            result = dr.fma(throughput, Le * mis_weight(prev_pdf, em_pdf), result)
            active_next = active & (depth + 1 < 6) & si.valid
            if dr.hint(phase in ("+emitter", "+shadow"), mode="scalar"):
                active_em = active_next & scene.bsdfs.has_smooth(si, active_next)
                ds, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(),
                                                               phase == "+shadow", active_em)
                active_em &= ds.pdf != 0
                val, pdf = scene.bsdfs.eval_pdf(si, si.to_local(ds.d), active_em)
                mis_em = dr.select(ds.delta, 1.0, mis_weight(ds.pdf, pdf))
                result = dr.select(active_em, dr.fma(throughput, val * em_weight * mis_em,
                                                     result), result)
            u1 = sampler.next_1d()
            u2 = sampler.next_2d()
            bs, weight = scene.bsdfs.sample(si, u1, u2, active_next)
            ray = si.spawn_ray(si.to_world(bs.wo))
            throughput *= weight
            prev_si = Interaction(si.p, si.n)
            prev_pdf, prev_delta = bs.pdf, bs.delta
            depth = dr.select(si.valid, depth + 1, depth)
            active = active_next & (dr.max(throughput) != 0)
        return result, valid


def path_kernels(history, renderer: str) -> tuple[list, list]:
    """(the path kernel's launches, the other kernels' launches) of a render: the path
    kernel is the kernel of the longest launch (once per pass)."""
    jit = [k for k in history if k["type"] == dr.KernelType.JIT]
    ops = max(jit, key=lambda k: k["execution_time"])["operation_count"]
    return ([k for k in jit if k["operation_count"] == ops],
            [k for k in jit if k["operation_count"] != ops])


def child(renderer: str, name: str, phase: str, params: dict, spp: int, repeat: int,
          bvh: bool = False) -> None:
    """Render scene ``name`` with the stub ``phase`` and the ``$`` parameters ``params``;
    print the path kernel's figures. ``bvh``: every mesh set gets a BVH, however few its
    triangles."""
    if renderer == "gptrace":
        from gptrace.loader import load_file
        from gptrace.render import render
        if bvh:
            import gptrace.shapes.mesh
            gptrace.shapes.mesh.MAX_TRIANGLES = 0
        scene = load_file(str(SCENES[name]), **params)
        if phase != "own":
            scene.integrator = Stub(phase)

        def go(seed):
            render(scene, spp=spp, seed=seed)
    else:
        import mitsuba as mi
        import numpy as np
        mi.set_variant("llvm_ad_rgb")
        scene = mi.load_file(str(SCENES[name]), **params)

        def go(seed):
            np.asarray(mi.render(scene, spp=spp, seed=seed))

    dr.set_flag(dr.JitFlag.KernelHistory, True)
    dr.kernel_history()
    go(0)
    path, other = path_kernels(dr.kernel_history(), renderer)
    out = {"ops": path[0]["operation_count"], "codegen": path[0]["codegen_time"] / 1e3,
           "backend": path[0]["backend_time"] / 1e3, "launches": len(path),
           "other_backend": sum(k["backend_time"] for k in other) / 1e3}
    best = None
    for k in range(repeat):
        t = time.perf_counter()
        go(k + 1)
        wall = time.perf_counter() - t
        path, other = path_kernels(dr.kernel_history(), renderer)
        r = {"wall": wall, "run": sum(k["execution_time"] for k in path) / 1e3,
             "other_run": sum(k["execution_time"] for k in other) / 1e3}
        best = r if best is None or r["wall"] < best["wall"] else best
    out.update(best)
    print(json.dumps(out))


def run(renderer, name, phase, params, args, bvh=False, root=ROOT) -> dict:
    env = {**os.environ, "DRJIT_CACHE_DIR": tempfile.mkdtemp(prefix="drjit-cache-"),
           "PATH_KERNEL_CHECKOUT": str(root)}
    # The parameters are worked out here, by this checkout: a --baseline one may predate
    # the code that fits a film.
    cmd = [sys.executable, __file__, "--child", renderer, name, phase, json.dumps(params),
           "--spp", str(args.spp), "--repeat", str(args.repeat)] + (["--bvh"] if bvh else [])
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=root)
    if p.returncode != 0:
        raise RuntimeError(f"{renderer} {name} {phase}:\n{p.stderr[-3000:]}")
    return json.loads([ln for ln in p.stdout.splitlines() if ln.startswith("{")][-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=32)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--phases", nargs="*", default=PHASES)
    ap.add_argument("--no-mitsuba", action="store_true")
    ap.add_argument("--bvh", action="store_true",
                    help="also render with a BVH for meshes small enough to be unrolled")
    ap.add_argument("--baseline", type=Path, default=None,
                    help="another checkout of gptrace, measured just before this one")
    ap.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        renderer, name, phase, params = args.child
        child(renderer, name, phase, json.loads(params), args.spp, args.repeat, args.bvh)
        return 0
    from render import fitted_params
    from gptrace.backend import describe
    print(describe())
    print(f"short side {args.res} px, {args.spp} spp, run = best of {args.repeat} warm "
          f"renders, {os.cpu_count()} CPUs, empty kernel caches")
    print(f"{'scene':22s} {'phase':10s} | path kernel: {'ops':>5s} {'backend':>8s} "
          f"{'run':>7s} launches | other kernels: {'backend':>8s} {'run':>7s} | render")
    for name in SCENES:
        if args.only and name not in args.only:
            continue
        params = fitted_params(SCENES[name], args.res, *FILM_PARAMS.get(name, ()))
        rows = []
        for p in args.phases:
            rows += [("gptrace", p, False, args.baseline)] if args.baseline else []
            rows += [("gptrace", p, False, ROOT)]
            rows += [("gptrace", p, True, ROOT)] if args.bvh else []
        rows += [] if args.no_mitsuba else [("mitsuba", "own", False, ROOT)]
        for renderer, phase, bvh, root in rows:
            r = run(renderer, name, phase, params, args, bvh, root)
            label = "Mitsuba" if renderer == "mitsuba" else phase + (" bvh" if bvh else "") \
                + (" old" if root != ROOT else "")
            print(f"{name:22s} {label:10s} | {r['ops']:17d} {r['backend']:7.3f}s "
                  f"{r['run']:6.3f}s {r['launches']:8d} | {r['other_backend']:22.3f}s "
                  f"{r['other_run']:6.3f}s | {r['wall']:5.3f}s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
