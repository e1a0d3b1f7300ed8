"""Does Mitsuba's ``volpathmis`` pay over ``volpath`` on chromatic media?

``volpath`` samples free flights in one channel per path (chosen uniformly) and weights
the others by the ratio of their transmittances to that channel's pdf, which can be large
when the channels' extinctions differ much; ``volpathmis`` (Miller, Georgiev and Jarosz
2019, "A null-scattering path integral formulation of light transport", spectral MIS)
combines the channels' sampling densities by the balance heuristic instead. Whether that
pays is a question of variance per unit time, so this script measures it for Mitsuba's
two integrators and for gptrace's, on the same scenes, equal spp:

- ``var``: the mean over pixels and channels of the variance between ``--renders``
  renders with distinct seeds;
- ``time``: the best render time (after a warm-up render that compiles);
- ``efficiency`` = 1 / (var x time), and its ratio volpathmis / volpath (above 1: it pays).

Scenes: ``scenes/validation/medium-chromatic.xml`` as it is (extinction RGB 1, 0.5, 0.15
scaled by 4) and with its cube's extinction made ``--contrast`` times more chromatic,
plus ``medium-homogeneous.xml`` (grey: the two should tie).

    python benchmarks/volpathmis.py [--res 64] [--spp 64] [--renders 16] [--contrast 10]
"""
from __future__ import annotations

import argparse
import os
import re
import time

import numpy as np

import gptrace  # noqa: F401  (sets Dr.Jit's libLLVM before Mitsuba loads it)

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "scenes", "validation")


def variants(contrast: float) -> list[tuple[str, str]]:
    chromatic = open(os.path.join(SCENES, "medium-chromatic.xml")).read()
    strong = re.sub(r'<rgb name="sigma_t" value="1, 0.5, 0.15"/>',
                    f'<rgb name="sigma_t" value="1, {1 / contrast:g}, {1 / contrast ** 2:g}"/>',
                    chromatic)
    if strong == chromatic:
        raise SystemExit("medium-chromatic.xml no longer has the extinction this script edits")
    grey = open(os.path.join(SCENES, "medium-homogeneous.xml")).read()
    return [("medium-chromatic", chromatic),
            (f"medium-chromatic, sigma_t 1, 1/{contrast:g}, 1/{contrast ** 2:g}", strong),
            ("medium-homogeneous (grey)", grey)]


def measure(mi, text: str, integrator: str, res: int, spp: int, renders: int):
    """(variance, best seconds, mean) of ``renders`` renders by Mitsuba (``mi``) or gptrace
    (``mi`` None)."""
    text = re.sub(r'<integrator type="volpath"', f'<integrator type="{integrator}"', text)
    if mi is not None:
        scene = mi.load_string(text, res=res, spp=spp)
        render = lambda seed: np.array(mi.render(scene, spp=spp, seed=seed))[..., :3]
    else:
        from gptrace.loader import load_dict
        from gptrace.readers.xml import load_xml_string
        from gptrace.render import render as gp_render
        scene = load_dict(load_xml_string(text, base_dir=SCENES, res=res, spp=spp))
        render = lambda seed: gp_render(scene, spp=spp, seed=seed, min_passes=1).image
    render(10 ** 6)  # compiles
    images, best = [], float("inf")
    for seed in range(renders):
        t0 = time.perf_counter()
        img = render(seed)
        best = min(best, time.perf_counter() - t0)
        images.append(img)
    var = float(np.var(np.stack(images), axis=0, ddof=1).mean())
    return var, best, float(np.mean(images))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--res", type=int, default=64,
                    help="pixels on the film's short side (the film is square)")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--renders", type=int, default=16)
    ap.add_argument("--contrast", type=float, default=10.0)
    args = ap.parse_args()

    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")
    mi.file_resolver().prepend(SCENES)
    from gptrace.backend import describe
    print(describe())
    print(f"{args.res}x{args.res}, {args.spp} spp, {args.renders} renders per integrator")
    print(f"{'scene':48s} {'renderer':9s} {'integrator':11s} {'mean':>9s} {'var':>10s} "
          f"{'time':>8s} {'efficiency':>11s}")
    for name, text in variants(args.contrast):
        for renderer, module in (("Mitsuba", mi), ("gptrace", None)):
            eff = {}
            for integrator in ("volpath", "volpathmis"):
                var, seconds, mean = measure(module, text, integrator, args.res, args.spp,
                                             args.renders)
                eff[integrator] = 1.0 / (var * seconds)
                print(f"{name:48s} {renderer:9s} {integrator:11s} {mean:9.5f} {var:10.3e} "
                      f"{seconds:7.3f}s {eff[integrator]:11.4g}")
            print(f"{'':48s} {renderer:9s} volpathmis / volpath efficiency: "
                  f"{eff['volpathmis'] / eff['volpath']:.2f}x")


if __name__ == "__main__":
    main()
