"""The time per sample of gptrace's three variants against each other and against
Mitsuba's matching variants, measured in one run on the same scene.

Each renderer renders the scene through the validation harness's sides (the same film
size, spp and integrator for all): gptrace in ``rgb``, ``spectral`` and ``mono``, Mitsuba
3 in ``llvm_ad_rgb``, ``llvm_ad_spectral`` and ``llvm_ad_mono``. One render first
(compilation, kernel caches), then the best of ``--repeat`` warm renders; the sides
alternate, so a machine's load falls on all of them alike. Printed: seconds, samples per
second, and the ratios spectral / rgb and mono / rgb of each renderer and gptrace /
Mitsuba of each variant.

    python benchmarks/variants.py [--scene FILE] [--res 128] [--spp 64] [--repeat 3]
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

SHARED = Path(__file__).resolve().parents[2] / "shared" / "scenes"
DEFAULT = SHARED / "mi-cbox/scenes/cbox/cbox-spectral.xml"
VARIANTS = ("rgb", "spectral", "mono")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=str(DEFAULT))
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()

    from gptrace.backend import describe
    from gptrace.validation.harness import make_side

    print(describe())
    names = [f"gptrace:{v}" for v in VARIANTS] + [f"mitsuba:llvm_ad_{v}" for v in VARIANTS]
    sides = {n: make_side(n, args.scene, res=args.res) for n in names}
    W, H = next(iter(sides.values())).size
    for side in sides.values():
        side.render(args.spp, 0)          # compilation and caches
    best = {n: float("inf") for n in names}
    for k in range(args.repeat):
        for n, side in sides.items():
            t0 = time.perf_counter()
            side.render(args.spp, k + 1)
            best[n] = min(best[n], time.perf_counter() - t0)
    samples = W * H * args.spp
    print(f"{args.scene}: {W}x{H}, {args.spp} spp, warm = best of {args.repeat}")
    for n in names:
        print(f"  {n:26s} {best[n]:7.3f} s  {samples / best[n] / 1e6:6.2f} Msamples/s")
    for who in ("gptrace", "mitsuba"):
        key = {v: next(n for n in names if n.startswith(who) and n.endswith(v))
               for v in VARIANTS}
        print(f"  {who}: spectral / rgb {best[key['spectral']] / best[key['rgb']]:.2f}x, "
              f"mono / rgb {best[key['mono']] / best[key['rgb']]:.2f}x")
    for v in VARIANTS:
        print(f"  {v}: gptrace / Mitsuba "
              f"{best[f'gptrace:{v}'] / best[f'mitsuba:llvm_ad_{v}']:.2f}x")


if __name__ == "__main__":
    main()
