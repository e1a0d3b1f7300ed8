"""Render the same scenes with gptrace and Mitsuba 3: wall time, ratio and peak memory.

Scene list (:func:`scenes`): the built-in Cornell box and every shared real scene, each
in its own materials ("own") and in a diffuse-only version ("diffuse": every BSDF
replaced by a default ``diffuse``). Both renderers get the same scene: gptrace's XML
reader turns the file into a ``load_dict`` dict, the film gets ``--res`` pixels on its
short side (aspect kept), and the dict is written as JSON for both sides; a renderer
that needs a ``$`` parameter (the Bitterli box's ``integrator=path``) gets it in the
reader. Same spp, max_depth and reconstruction filter on both sides.

Each renderer runs in a process of its own, per scene, so every figure is a
whole-process one: "process" is the wall time of the subprocess end to end (interpreter
start, imports, scene load, BVH build, the first render with its kernel compilation or
kernel-cache loads, the image in host memory), "load" the scene load inside it (for
gptrace with the BVH build), "first" the first render, "warm" the best of ``--repeat``
further renders (the first with ``--repeat 0``), and "RSS" the subprocess's peak
resident memory (``os.wait4``). gptrace and Mitsuba alternate, scene by scene.
``--cold`` points Dr.Jit's kernel cache (both renderers') at an empty folder, so first
runs include compilation; otherwise first runs find their kernels on disk. gptrace's BVH
cache is off (every load builds its BVHs, as Mitsuba builds Embree's); ``cli.py``
measures whole-process renders with it, as a user runs them.

    python benchmarks/render.py [--res 128 | --size WxH] [--spp 64] [--repeat 3] [--cold]
        [--only NAME ...] [--variants own diffuse] [--max-lanes N] [--baseline DIR]

``--baseline DIR`` runs the gptrace of another checkout too (``git worktree add DIR
COMMIT``), just before this one on each scene, so old and new are measured in one run.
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


def compile_bytecode() -> None:
    """Write the bytecode of gptrace's modules, as an installed package has it. Where
    ``PYTHONDONTWRITEBYTECODE`` is set and an editable install has none, every process
    would otherwise compile its hundred modules from source (about 0.2 s), which
    Mitsuba's installed modules never do."""
    import compileall
    for folder in ("gptrace", "integrators", "materials", "scenes", "validation"):
        compileall.compile_dir(ROOT / folder, quiet=1)


def scenes():
    """(name, scene file, ``$`` parameters for the reader)."""
    from gptrace.scenes import default_scene_path
    yield "built-in cornell-box", default_scene_path(), {}
    yield "mi-cbox", SHARED / "mi-cbox/scenes/cbox/cbox.xml", {}
    yield ("bitterli-cornell-box", SHARED / "bitterli-cornell-box/scenes/cornell-box/scene.xml",
           {"integrator": "path"})
    yield "mi-tut-teapot", SHARED / "mi-tut-teapot/scenes/simple.xml", {}
    yield ("mi-docs-veach-mis", SHARED / "mi-docs-veach-mis/docs/scenes/integrator_direct_both.xml",
           {})
    yield "mi-matpreview", SHARED / "mi-matpreview/scenes/matpreview/matpreview.xml", {}
    yield ("mi-docs-normalmap", SHARED / "mi-docs-normalmap/docs/scenes/bsdf_normalmap_with.xml",
           {})
    yield "lajolla-blender-test", SHARED / "lajolla-blender-test/scenes/test/untitled.xml", {}


# -- the scene both renderers get -------------------------------------------------------

def _is(d, tag: str) -> bool:
    return isinstance(d, dict) and d.get("__tag__") == tag


def _film_size(v: dict) -> tuple[int, int]:
    """(width, height) of the film dict ``v`` (hdrfilm's 768 x 576 where it gives none)."""
    return int(v.get("width", 768)), int(v.get("height", 576))


def resized(d: dict, res) -> dict:
    """``d`` with every film's short side set to ``res`` pixels (aspect ratio kept,
    ``harness.fitted_size``), or with every film ``res = (width, height)`` pixels."""
    from gptrace.validation.harness import fitted_size
    out = {}
    for k, v in d.items():
        if _is(v, "film"):
            w, h = res if isinstance(res, tuple) else fitted_size(_film_size(v), res)
            v = {**v, "width": w, "height": h}
        elif isinstance(v, dict):
            v = resized(v, res)
        out[k] = v
    return out


def fitted_params(path, res: int, width: str = "res", height: str = "res",
                  params: dict | None = None) -> dict:
    """The ``$`` parameters (``params`` and the film-size ones named ``width`` and
    ``height``, one name for both on a square film) that give the film of the scene file
    ``path`` ``res`` pixels on its short side, its aspect ratio kept."""
    from gptrace.readers.xml import load_xml
    from gptrace.validation.harness import fitted_size

    def size(**p):
        films = [v for v in _walk(load_xml(str(path), **p)) if _is(v, "film")]
        return _film_size(films[0])

    W, H = size(**(params or {}))
    w, h = fitted_size((W, H), res)
    out = {**(params or {}), width: str(w), height: str(h)}
    if size(**out) != (w, h):
        raise ValueError(f"{path}: ${width} and ${height} do not give its {W} x {H} film "
                         f"{w} x {h} pixels")
    return out


def _walk(d: dict):
    """The dicts nested in ``d``, depth first."""
    for v in d.values():
        if isinstance(v, dict):
            yield v
            yield from _walk(v)


def _diffuse(d: dict) -> dict:
    """``d`` with every BSDF (nested ones with their parent) a default ``diffuse``."""
    return {k: ({"type": "diffuse", "__tag__": "bsdf"} if _is(v, "bsdf")
                else _diffuse(v) if isinstance(v, dict) else v) for k, v in d.items()}


def _plain_names(d):
    """Mitsuba reserves '.' in object names: both sides get '_' instead."""
    if isinstance(d, dict):
        return {(k.replace(".", "_") if not k.startswith("__") else k):
                (v.replace(".", "_") if k == "id" and isinstance(v, str) else _plain_names(v))
                for k, v in d.items()}
    return d


def _to_json(x):
    from gptrace.core.transform import Transform
    import numpy as np
    if isinstance(x, dict):
        return {k: _to_json(v) for k, v in x.items() if k != "__where__"}
    if isinstance(x, Transform):
        return {"__transform__": np.asarray(x.matrix, dtype=float).tolist()}
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (list, tuple)):
        return [_to_json(v) for v in x]
    if isinstance(x, (str, int, float, bool)) or x is None:
        return x
    raise TypeError(f"cannot write {type(x).__name__} of the scene dict as JSON")


def scene_json(path, params: dict, res, variant: str) -> dict:
    """The scene dict both renderers load, in JSON form (transforms as 4x4 lists); ``res``
    as :func:`resized` takes it."""
    from gptrace.readers.xml import load_xml
    d = resized(load_xml(str(path), **params), res)
    if variant == "diffuse":
        d = _diffuse(d)
    return _to_json(_plain_names(d))


def _from_json(x, transform, keep_tags: bool):
    if isinstance(x, dict):
        if "__transform__" in x:
            return transform(x["__transform__"])
        return {k: _from_json(v, transform, keep_tags) for k, v in x.items()
                if keep_tags or not k.startswith("__")}
    if isinstance(x, list):
        return [_from_json(v, transform, keep_tags) for v in x]
    return x


# -- one renderer, one scene, in its own process ----------------------------------------

def use_checkout(root: Path) -> None:
    """Point gptrace's top-level namespaces (``gptrace.materials`` etc., which an
    editable install maps to its own folders) at the checkout ``root``, so that a
    baseline checkout runs its own plugins, not this one's."""
    import importlib.util
    for name in ("integrators", "materials", "scenes"):
        spec = importlib.util.spec_from_file_location(
            f"gptrace.{name}", root / name / "__init__.py",
            submodule_search_locations=[str(root / name)])
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module
        spec.loader.exec_module(module)


def child(renderer: str, file: str, spp: int, repeat: int, max_lanes: int) -> None:
    """Load the JSON scene ``file``, render it 1 + ``repeat`` times, print the times."""
    import numpy as np
    d = json.loads(Path(file).read_text())
    t0 = time.perf_counter()
    if renderer == "gptrace":
        import gptrace
        root = Path(gptrace.__file__).resolve().parents[1]
        if root != ROOT:   # a baseline checkout, found through PYTHONPATH
            use_checkout(root)
        from gptrace.core.transform import Transform
        from gptrace.loader import load_dict
        from gptrace.render import DEFAULT_MAX_LANES, render
        scene = load_dict(_from_json(d, lambda m: Transform(np.array(m)), True))

        def once(seed):
            return render(scene, spp=spp, seed=seed,
                          max_lanes=max_lanes or DEFAULT_MAX_LANES).image
    else:
        import mitsuba as mi
        mi.set_variant("llvm_ad_rgb")
        scene = mi.load_dict(_from_json(d, lambda m: mi.ScalarTransform4f(m), False))

        def once(seed):
            return np.asarray(mi.render(scene, spp=spp, seed=seed))
    t_load = time.perf_counter() - t0
    times = []
    for k in range(1 + repeat):
        t = time.perf_counter()
        img = once(k)
        times.append(time.perf_counter() - t)
    print(json.dumps({"load": t_load, "first": times[0], "warm": min(times[1:] or times),
                      "mean": float(np.mean(img))}))


def run_child(renderer: str, file: str, args, env, root: Path = ROOT) -> dict:
    """Run :func:`child` in a fresh interpreter: its figures, process wall time and
    peak RSS (MB). ``root``: the checkout whose gptrace runs."""
    # This script in every case (the child puts the baseline's plugin packages in place).
    cmd = [sys.executable, str(ROOT / "benchmarks" / "render.py"), "--child", renderer, file,
           "--spp", str(args.spp), "--repeat", str(args.repeat), "--max-lanes",
           str(args.max_lanes)]
    if root != ROOT:
        env = {**env, "PYTHONPATH": os.pathsep.join([str(root), env.get("PYTHONPATH", "")])}
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    out, err = p.stdout.read(), p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise RuntimeError(f"{renderer} on {file} failed:\n{err.decode()[-3000:]}")
    lines = [ln for ln in out.decode().splitlines() if ln.startswith("{")]
    return {**json.loads(lines[-1]), "process": wall, "rss": usage.ru_maxrss / 1024}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128, help="pixels on the film's short side")
    ap.add_argument("--size", default=None, metavar="WxH",
                    help="every film exactly W x H pixels (instead of --res)")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cold", action="store_true",
                    help="use an empty Dr.Jit kernel cache, so first runs include compilation")
    ap.add_argument("--only", nargs="*", default=None, help="scene names (default: all)")
    ap.add_argument("--variants", nargs="*", default=["own", "diffuse"])
    ap.add_argument("--max-lanes", type=int, default=0, help="gptrace's pass size (0: default)")
    ap.add_argument("--baseline", type=Path, default=None,
                    help="another checkout of gptrace (e.g. a git worktree of an older "
                         "commit), run before this one on every scene: a row of its own")
    ap.add_argument("--child", nargs=2, metavar=("RENDERER", "FILE"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        child(args.child[0], args.child[1], args.spp, args.repeat, args.max_lanes)
        return 0

    sys.path.insert(0, str(ROOT))
    import gptrace  # noqa: F401  (sets DRJIT_LIBLLVM_PATH, which the children inherit)
    compile_bytecode()
    env = {**os.environ, "GPTRACE_BVH_CACHE": "0"}
    if args.cold:
        env["DRJIT_CACHE_DIR"] = tempfile.mkdtemp(prefix="drjit-cache-")
    res = tuple(int(x) for x in args.size.split("x")) if args.size else args.res
    sides = f"film {args.size}" if args.size else f"short side {args.res}"
    from gptrace.backend import describe
    print(describe())
    print(f"{sides} px, {args.spp} spp, warm = best of {args.repeat}, "
          f"{os.cpu_count()} CPUs{', empty kernel cache' if args.cold else ''}")
    print(f"{'scene':22s} {'variant':7s} {'size':>9s} | {'gptrace process':>15s} {'load':>6s} "
          f"{'first':>6s} {'warm':>6s} {'RSS':>6s} | {'Mitsuba process':>15s} {'load':>6s} "
          f"{'first':>6s} {'warm':>6s} {'RSS':>6s} | ratio process  first   warm    RSS")
    tmp = Path(tempfile.mkdtemp(prefix="gptrace-bench-"))
    for name, path, params in scenes():
        if args.only and name not in args.only:
            continue
        if not Path(path).is_file():
            print(f"{name:22s} (scene file not found: {path})")
            continue
        for variant in args.variants:
            d = scene_json(path, params, res, variant)
            file = tmp / f"{name}-{variant}.json"
            file.write_text(json.dumps(d))
            film = next(v for s in d.values() if isinstance(s, dict)
                        for v in s.values() if _is(v, "film"))
            rows = [("", ROOT)] + ([("baseline ", args.baseline)] if args.baseline else [])
            results = [(label, run_child("gptrace", str(file), args, env, root))
                       for label, root in rows[::-1]]
            m = run_child("mitsuba", str(file), args, env)
            for label, g in results:
                r = {k: g[k] / m[k] for k in ("process", "first", "warm", "rss")}
                print(f"{label + name:22s} {variant:7s} {film['width']:4d}x{film['height']:<4d} | "
                      f"{g['process']:14.2f}s {g['load']:5.2f}s {g['first']:5.2f}s "
                      f"{g['warm']:5.2f}s {g['rss']:5.0f}M | {m['process']:14.2f}s "
                      f"{m['load']:5.2f}s {m['first']:5.2f}s {m['warm']:5.2f}s "
                      f"{m['rss']:5.0f}M | {r['process']:12.2f}x "
                      f"{r['first']:5.2f}x {r['warm']:5.2f}x {r['rss']:5.2f}x", flush=True)
    print("ratio = gptrace / Mitsuba (lower is better for gptrace); process = whole process, "
          "end to end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
