"""RMSE of gptrace's samplers against Mitsuba's, at equal spp and at equal time.

Both renderers read the same scene files with the same parameter overrides, the
sampler of the file replaced by each sampler in turn (``sample_count`` = the spp, as
``mi.render(spp=n)`` sets it), and are compared with one reference per scene rendered
once: the mean of a gptrace half (``sobol``) and a Mitsuba half (``multijitter``), each
``--ref-spp / 2`` spp, so that neither renderer is measured against itself. Its own
mean squared error is estimated from the difference of the halves, ``mean (a - b)^2 /
4`` (which also holds any difference between the renderers), and subtracted:
``E (x - ref)^2 = MSE(x) + MSE(ref)`` for a render x independent of the reference.
Each figure is the mean MSE of ``--repeats`` renders with distinct seeds. Times are CPU
seconds of the process (all threads of either renderer), which other jobs on a shared
machine do not inflate, or with ``--clock wall`` elapsed seconds. Every film
gets ``--res`` pixels on its short side, its aspect ratio kept.

Equal spp: every sampler at every ``--spp``. Equal time: Mitsuba's best sampler renders
each ``--spp`` (warm), and right after each such render gptrace's best sampler renders for
as long as it took (``validation.convergence.equal_time.render_equal_time``: compilation
excluded, one render of the largest whole sample set the budget fits, with one seed), so
both see the same load on a shared machine.
"Best" is the lowest RMSE at the largest spp.

    python benchmarks/sampler_rmse.py [--res 64] [--spp 16,64,256] [--repeats 4]
                                      [--ref-spp 8192] [--scenes mi-cbox,...] [--json out.json]
                                      [--gptrace-samplers sobol,...] [--mitsuba-samplers ...]
                                      [--clock cpu|wall] [--no-equal-time]
                                      [--first-seed 1]

Samplers are names or JSON dicts (``'sobol,{"type": "sobol", "dimensions": 4}'``).
"""
from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "scenes"

#: name: (scene file, ``$`` parameters, the names of its film's width and height).
SCENES = {
    "mi-cbox": (SHARED / "mi-cbox/scenes/cbox/cbox.xml", {}, ("res", "res")),
    "bitterli-cornell-box": (SHARED / "bitterli-cornell-box/scenes/cornell-box/scene.xml",
                             {"integrator": "path"}, ("resx", "resy")),
    "mi-matpreview": (SHARED / "mi-matpreview/scenes/matpreview/matpreview.xml", {},
                      ("width", "height")),
}
GPTRACE_SAMPLERS = ("independent", "stratified", "multijitter", "ldsampler", "sobol", "zsobol")
MITSUBA_SAMPLERS = ("independent", "multijitter", "ldsampler")
REF_SEED = 50000
REF_CHUNK = 1024  # spp per reference render (Mitsuba holds a whole render in memory)


def scene_params(name: str, res: int) -> tuple[Path, dict]:
    """(scene file, ``$`` parameters) of scene ``name`` with ``res`` pixels on its film's
    short side."""
    from render import fitted_params
    path, params, (width, height) = SCENES[name]
    return path, fitted_params(path, res, width, height, params)


def scene_text(path: Path) -> str:
    """The file with its sampler's type made the parameter ``$sampler``."""
    text = path.read_text()
    new, n = re.subn(r'<sampler\s+type="[^"$]*"', '<sampler type="$sampler"', text)
    if n != 1:
        raise SystemExit(f"{path}: expected one <sampler> element (found {n})")
    return new


class Mitsuba:
    """Mitsuba 3 rendering one scene text with each sampler."""

    def __init__(self, text: str, folder: Path, params: dict, clock: str):
        from gptrace.validation.convergence.bench import CLOCKS
        from gptrace.validation.harness import mitsuba
        self.clock = CLOCKS[clock]
        self.mi = mitsuba()
        self.mi.file_resolver().prepend(str(folder))
        self.text, self.params, self.scenes = text, params, {}

    def render(self, sampler: str, spp: int, seed: int):
        """(image, seconds): ``mi.render`` and the transfer of its result."""
        if sampler not in self.scenes:
            self.scenes[sampler] = self.mi.load_string(self.text, sampler=sampler,
                                                       spp=str(spp), **self.params)
        t = self.clock()
        img = np.asarray(self.mi.render(self.scenes[sampler], spp=spp, seed=seed),
                         dtype=np.float64)[..., :3]
        return img, self.clock() - t


class Gptrace:
    """gptrace rendering the same text, its sampler swapped (``convergence.Bench``)."""

    def __init__(self, text: str, folder: Path, params: dict, clock: str):
        from gptrace.readers.xml import load_xml_string
        from gptrace.validation.convergence.bench import Bench
        d = load_xml_string(text, str(folder), sampler="independent", spp="4", **params)
        self.bench = Bench(d, clock=clock)
        self.integrator = self.bench.scene_integrator

    def render(self, sampler: str, spp: int, seed: int):
        from gptrace.validation.convergence.equal_time import render_equal_spp
        img, seconds, _, _ = render_equal_spp(self.bench, self.integrator, sampler, spp, seed)
        return img, seconds

    def render_for(self, sampler: str, budget: float, seed: int):
        """(image, seconds, spp) of ``budget`` seconds of rendering."""
        from gptrace.validation.convergence.equal_time import render_equal_time
        img, seconds, spp, _ = render_equal_time(self.bench, self.integrator, sampler,
                                                 budget, seed)
        return img, seconds, spp


def reference(g: Gptrace, m: Mitsuba, spp: int):
    """(image, its estimated MSE): half gptrace ``sobol``, half Mitsuba ``multijitter``."""
    chunks = max(1, spp // 2 // REF_CHUNK)
    n = max(1, spp // 2 // chunks)
    a = np.mean([g.render("sobol", n, REF_SEED + k)[0] for k in range(chunks)], axis=0)
    m.render("multijitter", n, REF_SEED)  # compile outside the reference's chunks
    b = np.mean([m.render("multijitter", n, REF_SEED + k)[0] for k in range(chunks)], axis=0)
    return (a + b) / 2, float(np.mean((a - b) ** 2)) / 4


def measure(render, ref, ref_mse, spp, repeats, first_seed=1):
    """(RMSE with the reference's MSE removed, raw RMSE, seconds per render): the renders
    of seeds ``first_seed``, ``first_seed + 1``, ..."""
    render(spp, 0)  # compile
    mse, secs = [], []
    for r in range(repeats):
        img, t = render(spp, first_seed + r)
        mse.append(float(np.mean((img - ref) ** 2)))
        secs.append(t)
    m = float(np.mean(mse))
    return math.sqrt(max(m - ref_mse, 0.0)), math.sqrt(m), float(np.median(secs))


def run_scene(name, path, params, args, out):
    text = scene_text(path)
    g = Gptrace(text, path.parent, params, args.clock)
    m = Mitsuba(text, path.parent, params, args.clock)
    t0 = time.perf_counter()
    ref, ref_mse = reference(g, m, args.ref_spp)
    W, H = g.bench.size
    print(f"\n{name}: {W}x{H}, reference {args.ref_spp} spp "
          f"(own RMSE {math.sqrt(ref_mse):.3g}, mean {ref.mean():.4g}) in "
          f"{time.perf_counter() - t0:.0f} s")
    rec = {"reference_rmse": math.sqrt(ref_mse), "equal_spp": {}, "equal_time": {}}
    from gptrace.validation.convergence.specs import label, parse_specs
    ours = parse_specs(args.gptrace_samplers, "--gptrace-samplers")
    theirs = args.mitsuba_samplers.split(",")
    for who, r, samplers in (("gptrace", g, ours), ("mitsuba", m, theirs)):
        for s in samplers:
            for n in args.spp:
                e, raw, t = measure(lambda spp, seed: r.render(s, spp, seed), ref, ref_mse,
                                    n, args.repeats, args.first_seed)
                rec["equal_spp"][f"{who}/{label(s)}/{n}"] = {"rmse": e, "rmse_raw": raw,
                                                             "seconds": t}
                print(f"  {who:8s} {label(s):12s} {n:5d} spp  RMSE {e:.4g} (raw {raw:.4g})"
                      f"  {t:.3f} s")
    top = max(args.spp)

    def best(who, samplers):
        return min(samplers, key=lambda s: rec["equal_spp"][f"{who}/{label(s)}/{top}"]["rmse"])

    gb, mb = best("gptrace", ours), best("mitsuba", theirs)
    rec["best"] = {"gptrace": label(gb), "mitsuba": mb}
    print(f"  best at {top} spp: gptrace {label(gb)}, Mitsuba {mb}")
    print(f"  {'spp':>5s} {'gptrace ' + label(gb):>22s} {'Mitsuba ' + mb:>22s} {'ratio':>6s}")
    for n in args.spp:
        a = rec["equal_spp"][f"gptrace/{label(gb)}/{n}"]["rmse"]
        b = rec["equal_spp"][f"mitsuba/{mb}/{n}"]["rmse"]
        print(f"  {n:5d} {a:22.4g} {b:22.4g} {a / b:6.3f}")
    for n in args.spp if args.equal_time else ():
        # Interleaved, so that the load of the machine is the same for both: each repeat
        # times Mitsuba's render, then gives gptrace that long.
        m.render(mb, n, 0)
        mse_g, mse_m, budgets, secs, spps = [], [], [], [], []
        for r in range(args.repeats):
            img, budget = m.render(mb, n, 1 + r)
            mse_m.append(float(np.mean((img - ref) ** 2)))
            img, t, k = g.render_for(gb, budget, 1 + r)
            mse_g.append(float(np.mean((img - ref) ** 2)))
            budgets.append(budget), secs.append(t), spps.append(k)
        e = math.sqrt(max(float(np.mean(mse_g)) - ref_mse, 0.0))
        b = math.sqrt(max(float(np.mean(mse_m)) - ref_mse, 0.0))
        rec["equal_time"][str(n)] = {"budget": float(np.mean(budgets)),
                                     "gptrace_seconds": float(np.mean(secs)),
                                     "gptrace_spp": float(np.mean(spps)), "gptrace_rmse": e,
                                     "mitsuba_rmse": b}
        print(f"  equal time {np.mean(budgets):.3f} s (Mitsuba {mb} at {n} spp): "
              f"gptrace {label(gb)} "
              f"{np.mean(spps):.0f} spp in {np.mean(secs):.3f} s "
              f"({np.mean(secs) / np.mean(budgets):.0%}), RMSE {e:.4g} vs {b:.4g}, "
              f"ratio {e / b:.3f}")
    out[name] = rec


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=64, help="pixels on the film's short side")
    ap.add_argument("--spp", default="16,64,256")
    ap.add_argument("--repeats", type=int, default=4)
    ap.add_argument("--ref-spp", type=int, default=8192)
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--gptrace-samplers", default=",".join(GPTRACE_SAMPLERS))
    ap.add_argument("--mitsuba-samplers", default=",".join(MITSUBA_SAMPLERS))
    ap.add_argument("--clock", choices=("cpu", "wall"), default="cpu",
                    help="CPU seconds of the process (default) or elapsed seconds")
    ap.add_argument("--json", default=None, help="write the figures to this JSON file")
    ap.add_argument("--first-seed", type=int, default=1,
                    help="seed of the first of the --repeats renders at equal spp")
    ap.add_argument("--no-equal-time", dest="equal_time", action="store_false",
                    help="measure at equal spp only")
    args = ap.parse_args(argv)
    args.spp = sorted({int(v) for v in args.spp.split(",")})

    import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)
    from gptrace.backend import dr
    from gptrace.backend import describe
    print(describe())
    print(f"{dr.thread_count()} threads, {args.repeats} repeats per figure")
    out = {}
    for name in args.scenes.split(","):
        path = SCENES[name][0]
        if not path.is_file():
            print(f"{name}: scene file not found ({path})")
            continue
        run_scene(name, *scene_params(name, args.res), args, out)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
