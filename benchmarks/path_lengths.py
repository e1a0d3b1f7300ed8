"""SIMD efficiency of the path megakernel over bounces: closest-hit calls (bounce-loop
iterations) per lane against their maximum in each packet of the vector width's
consecutive lanes, which the packet runs until.

The scene's own integrator samples one pass of camera rays (``--spp`` per pixel,
``--res`` pixels on the film's short side, as ``render.py``); the closest-hit query of
the scene's shapes is wrapped to count each lane's calls. Compacting finished paths
between bounces (a wavefront loop, or a ray sort that puts them last) could save at
most the idle share, 1 - efficiency, of the loop's packet iterations.

    python benchmarks/path_lengths.py [--res 128] [--spp 16] [--only NAME ...]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

import gptrace  # noqa: F401  (sets up the LLVM backend first)
from gptrace.backend import UInt32, describe, dr, llvm_target
from gptrace.loader import load_dict
from gptrace.readers.xml import load_xml

sys.path.insert(0, str(Path(__file__).parent))
from render import resized, scenes  # noqa: E402


def iterations(scene, spp: int) -> np.ndarray:
    """Closest-hit calls of each lane of one pass (lane = pixel * spp + sample)."""
    film, camera, sampler = scene.film, scene.camera, scene.sampler
    gw, gh = film.sample_grid
    n = gw * gh * spp
    counts = dr.zeros(UInt32, n)
    dr.make_opaque(counts)  # a buffer before the loop's scatters, not a literal
    shapes = scene.shapes
    intersect = shapes.intersect

    def counted(ray, active=True):
        # Each call site runs once per bounce-loop iteration on the loop's lanes. (The
        # shapes' query, not the scene's: the integrator's loop does not see a patched
        # Scene.ray_intersect on the instance.)
        dr.scatter_add(counts, UInt32(1), dr.arange(UInt32, n), active)
        return intersect(ray, active)

    shapes.intersect = counted
    idx = dr.arange(UInt32, n)
    pixel = idx // spp
    sampler.start(UInt32(0), pixel, idx % spp)
    pos = film.sample_position(pixel, sampler.next_2d())
    aperture = sampler.next_2d() if camera.needs_aperture_sample else None
    ray, _ = camera.sample(film.film_uv(pos), aperture)
    L, _ = scene.integrator.sample(scene, sampler, ray)
    dr.eval(L, counts)
    del shapes.intersect
    return np.asarray(counts)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--only", nargs="*", default=["mi-matpreview"])
    args = ap.parse_args()
    print(describe())
    width = llvm_target()[2]
    for name, path, params in scenes():
        if name not in args.only:
            continue
        scene = load_dict(resized(load_xml(str(path), **params), args.res))
        c = iterations(scene, args.spp)
        p = c[: len(c) - len(c) % width].reshape(-1, width)
        alive = [(c > k).mean() for k in range(1, 6)]
        print(f"{name}: {len(c)} lanes, closest-hit calls a lane {c.mean():.2f} (max {c.max()}), "
              f"packet maximum {p.max(1).mean():.2f}: SIMD efficiency "
              f"{c.sum() / (width * p.max(1).sum()):.3f}; lanes still tracing after "
              f"1-5 calls: {', '.join(f'{a:.1%}' for a in alive)}")


if __name__ == "__main__":
    main()
