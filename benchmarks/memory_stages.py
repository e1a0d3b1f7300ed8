"""Where a large render's memory goes: gptrace's resident memory stage by stage, and
both renderers' whole-process peaks.

A child process renders the scene the way ``gptrace render`` does, one stage at a time,
and reports its resident memory (``VmRSS``) and peak (``VmHWM``) after each: the
imports, the scene load, the accumulator (the film sums that all passes merge into),
each of the first ``--passes`` passes traced and merged, Dr.Jit's allocation cache
flushed (``dr.flush_malloc_cache``: memory that the passes freed and Dr.Jit keeps for
reuse), and the image and its standard errors developed. Beside each stage it gives the
bytes per pixel and lane of the arrays the stage creates. Then ``gptrace render`` and
the ``mitsuba`` command render the same file at the same size and spp, whole process,
and their peaks (``os.wait4``) give the ratio, measured in one run.

    python benchmarks/memory_stages.py [--scene mi-cbox] [--res 1080] [--spp 16] [--passes 3]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

STAGES = r"""
import json, sys
def mem():
    f = dict(l.split(":", 1) for l in open("/proc/self/status") if l.startswith("Vm"))
    return [int(f[k].split()[0]) / 1024 for k in ("VmRSS", "VmHWM")]
out = []
def stage(name, **sizes):
    out.append([name, *mem(), sizes])
import gptrace.loader
from gptrace.backend import dr
from gptrace.render.accumulator import Accumulator
from gptrace.render.loop import trace_pass
from gptrace.render.passes import PassSpec, plan_passes
stage("imports")
path, params, passes = sys.argv[1], json.loads(sys.argv[2]), int(sys.argv[3])
scene = gptrace.loader.load(path, **params)
W, H = scene.film.crop_size
lanes = plan_passes(W * H, 1, int(params["spp"]))[0] * W * H
stage("scene loaded", pixels=W * H, lanes=lanes)
acc = Accumulator(scene.film, 1)
# The device sums; the host's bad-sample counts stay untouched pages until one is bad.
a = {k: v for k, v in acc.arrays().items() if k != "bad"}
stage("accumulator", bytes_per_pixel=sum(v.nbytes for v in a.values()) / (W * H))
for i in range(passes):
    p = trace_pass(scene, PassSpec(i, 0, 1, i))
    stage(f"pass {i} traced", film_bytes_per_pixel=(p.buffers.nbytes + p.bad.nbytes) / (W * H))
    acc.add(p)
    del p
    stage(f"pass {i} merged")
dr.flush_malloc_cache()
stage("allocation cache flushed")
image = acc.image()
stage("image developed", bytes_per_pixel=image.nbytes / (W * H))
stderr = acc.stderr()
stage("standard errors", bytes_per_pixel=stderr.nbytes / (W * H))
print(json.dumps(out))
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="mi-cbox",
                    help="a scene of benchmarks/cli.py (mi-cbox, bitterli-cornell-box, ...)")
    ap.add_argument("--res", type=int, default=1080, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--passes", type=int, default=3, help="passes traced stage by stage")
    args = ap.parse_args(argv)

    sys.path.insert(0, str(ROOT / "benchmarks"))
    import gptrace  # noqa: F401  (sets DRJIT_LIBLLVM_PATH, which the children inherit)
    from cli import scenes, timed
    from gptrace.backend import describe
    from render import compile_bytecode, fitted_params

    found = {name: rest for name, *rest in scenes()}
    if args.scene not in found:
        ap.error(f"unknown scene '{args.scene}'; one of {', '.join(found)}")
    path, (wname, hname), extra = found[args.scene]
    if not path.is_file():
        ap.error(f"scene file not found: {path}")
    compile_bytecode()
    params = {**fitted_params(path, args.res, wname, hname, extra), "spp": str(args.spp)}
    print(describe())
    print(f"{args.scene}: {params[wname]} x {params[hname]} pixels, {args.spp} spp")

    run = subprocess.run([sys.executable, "-c", STAGES, str(path), json.dumps(params),
                          str(args.passes)], capture_output=True, text=True, check=False)
    if run.returncode != 0:
        raise SystemExit(f"the stage run failed:\n{run.stderr[-3000:]}")
    print(f"\n{'gptrace, stage by stage':28s} {'RSS':>8s} {'peak':>8s} {'added':>8s}  arrays")
    last = 0.0
    for name, rss, peak, sizes in json.loads(run.stdout.splitlines()[-1]):
        detail = ", ".join(f"{k} {v:,.0f}" if isinstance(v, int) else f"{k} {v:.1f}"
                           for k, v in sizes.items())
        print(f"{name:28s} {rss:7.1f}M {peak:7.1f}M {rss - last:+7.1f}M  {detail}")
        last = rss

    bindir = Path(sys.executable).parent
    defines = [x for k, v in params.items() for x in ("-D", f"{k}={v}")]
    with tempfile.TemporaryDirectory(prefix="gptrace-memory-") as tmp:
        ours = timed([str(bindir / "gptrace"), "render", str(path), *defines, "-q",
                      "-o", str(Path(tmp) / "gptrace.exr")], dict(os.environ))
        theirs = timed([str(bindir / "mitsuba"), "-m", "llvm_ad_rgb", str(path), *defines,
                        "-o", str(Path(tmp) / "mitsuba.exr")], dict(os.environ))
    print(f"\nwhole process, peak RSS: gptrace render {ours[1]:.0f} MB ({ours[0]:.1f} s), "
          f"mitsuba {theirs[1]:.0f} MB ({theirs[0]:.1f} s): {ours[1] / theirs[1]:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
