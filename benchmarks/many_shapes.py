"""Scenes of N spheres: compile and render time of gptrace against Mitsuba as N grows.

The scene (:func:`write_spheres_scene`, one XML file read by both renderers) holds N
spheres on a jittered grid in [-1, 1]³, one in ten of them an area light (cone
sampling), under a dim constant environment, rendered by the path tracer. Each
renderer renders it in a process of its own with an empty Dr.Jit kernel cache
(``compilation.run_cold``): "first" is the first render's wall time, "compile" the
codegen and LLVM backend time of its kernels, "warm" the best of ``--repeat`` further
renders.

    python benchmarks/many_shapes.py [--counts 1 10 100 1000] [--res 64] [--spp 16]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np


def write_spheres_scene(path: Path, n: int, seed: int = 1) -> Path:
    """An XML scene of ``n`` spheres (see the module docstring) at ``path``."""
    rng = np.random.default_rng(seed)
    side = int(np.ceil(n ** (1 / 3)))
    spacing = 2.0 / side
    cells = rng.permutation(side ** 3)[:n]
    grid = np.stack(np.unravel_index(cells, (side,) * 3), axis=1)
    centers = -1.0 + spacing * (grid + 0.5 + rng.uniform(-0.15, 0.15, (n, 3)))
    radii = spacing * rng.uniform(0.2, 0.35, n)
    shapes = []
    for k, (c, r) in enumerate(zip(centers, radii)):
        light = ('<emitter type="area"><rgb name="radiance" value="4"/></emitter>'
                 if k % 10 == 0 else "")
        shapes.append(f'  <shape type="sphere"><point name="center" x="{c[0]:.6f}" '
                      f'y="{c[1]:.6f}" z="{c[2]:.6f}"/><float name="radius" '
                      f'value="{r:.6f}"/><ref id="white"/>{light}</shape>')
    path.write_text(f"""<scene version="3.0.0">
  <default name="res" value="64"/>
  <default name="spp" value="16"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="to_world"><lookat origin="0.3, 0.4, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/>
      <rfilter type="box"/></film>
  </sensor>
  <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.6"/></bsdf>
  <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
{chr(10).join(shapes)}
</scene>
""")
    return path


def main(argv=None) -> int:
    from compilation import run_cold

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--counts", type=int, nargs="+", default=[1, 10, 100, 1000])
    ap.add_argument("--res", type=int, default=64,
                    help="pixels on the film's short side (the film is square)")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args(argv)

    import gptrace  # noqa: F401
    from gptrace.backend import dr

    from gptrace.backend import describe
    print(describe())
    print(f"{args.res}x{args.res}, {args.spp} spp, path max_depth 4, "
          f"{dr.thread_count()} threads, empty kernel caches")
    print(f"{'spheres':>7s} {'gptrace first':>13s} {'compile':>8s} {'warm':>7s} "
          f"{'mitsuba first':>13s} {'compile':>8s} {'warm':>7s} "
          f"{'ratio first':>11s} {'compile':>8s} {'warm':>7s}")
    with tempfile.TemporaryDirectory() as folder:
        for n in args.counts:
            path = write_spheres_scene(Path(folder) / f"spheres-{n}.xml", n)
            params = {"res": str(args.res)}
            g = run_cold("gptrace", path, params, args.spp, args.repeat)
            m = run_cold("mitsuba", path, params, args.spp, args.repeat)
            gc, mc = g["codegen"] + g["backend"], m["codegen"] + m["backend"]
            print(f"{n:7d} {g['first']:12.2f}s {gc:7.2f}s {g['warm']:6.2f}s "
                  f"{m['first']:12.2f}s {mc:7.2f}s {m['warm']:6.2f}s "
                  f"{g['first'] / m['first']:10.2f}x {gc / mc:7.2f}x "
                  f"{g['warm'] / m['warm']:6.2f}x")
    print("compile = codegen + LLVM backend seconds of the first render's kernels; "
          "ratio = gptrace / Mitsuba")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    sys.exit(main())
