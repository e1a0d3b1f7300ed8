"""Which of a path's draws carry a sampler's error: RMSE with one draw made independent.

A path draws its numbers in a fixed order (``gptrace/render/loop.py``: the pixel position,
dimensions 0-1; ``integrators/path.py``, per bounce k = 0, 1, ...: the emitter sample
at 2 + 6k (2D), the BSDF lobe at 4 + 6k (1D), the BSDF direction at 5 + 6k (2D),
Russian roulette at 7 + 6k (1D)). For each draw named by its first dimension, the
sampler is rendered with that draw replaced by independent uniform numbers (a hash of
seed, pixel, sample index and dimension), everything else unchanged, and its RMSE
against the reference of ``sampler_rmse.py`` (half gptrace ``sobol``, half Mitsuba
``multijitter``, own MSE subtracted) is compared with the unchanged sampler's: a ratio
well above 1 says that the draw's stratification lowers the error that much. ``8+``
replaces every draw from dimension 8 on (the second bounce and later), ``all`` every
draw (the independent sampler's error, for scale).

``--pixel-repeat R`` splits the error into that of the pixel positions and the rest: it
renders n R spp whose pixel positions are the n of an n-spp render, each R times (the
other draws take all n R samples), so that its MSE is the pixel positions' part at n spp
plus the rest's MSE at n R spp, about 1/R of the rest at n spp.

``--timing N`` instead times the samplers of ``--samplers`` (names or JSON dicts):
renders of ``--spp`` interleaved, sampler after sampler, N rounds, best CPU seconds of
each and its ratio to the first.

    python benchmarks/sampler_dimensions.py [--res 64] [--spp 64] [--repeats 3]
                                            [--ref-spp 4096] [--scenes mi-cbox,...]
                                            [--samplers sobol,multijitter]
                                            [--draws 0,2,4,5,7,8+,all]
                                            [--pixel-repeat 16] [--timing 5]
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from sampler_rmse import (Gptrace, Mitsuba, measure, reference, scene_params,  # noqa: E402
                          scene_text)

#: Names of the draws of the first bounce, by their first dimension.
DRAWS = {"0": "pixel 2D", "2": "emitter 2D", "4": "BSDF lobe 1D", "5": "BSDF dir 2D",
         "7": "roulette 1D", "8": "bounce-2 emitter 2D", "11": "bounce-2 BSDF 2D"}


def independent_variant(base: str) -> str:
    """Register ``<base>-indep``: sampler ``base`` whose draws starting at the
    dimensions of its ``independent`` parameter ("2,5", "8+", "all") are independent."""
    from gptrace import registry
    from gptrace.backend import Array2f, Bool, dr
    from gptrace.samplers.hashing import hash_words, unit_float

    name = f"{base}-indep"
    registry._load()
    if name in registry._plugins["sampler"]:
        return name
    cls = registry._plugins["sampler"][base]

    class Independent(cls):
        CONFIG = cls.CONFIG + ("independent", "pixel_repeat")

        def configure(self, props):
            super().configure(props)
            self.independent = props.string("independent", "")
            self.pixel_repeat = props.int("pixel_repeat", 1)

        def replaced(self, d):
            m = Bool(False)
            for item in self.independent.split(","):
                if item == "all":
                    m |= d >= 0
                elif item.endswith("+"):
                    m |= d >= int(item[:-1])
                elif item:
                    m |= d == int(item)
            return m

        def uniform(self, d, salt):
            return unit_float(hash_words(self.key, self.index, d, 0xD1A6, salt))

        def sample_1d(self, d):
            return dr.select(self.replaced(d), self.uniform(d, 0), super().sample_1d(d))

        def sample_2d(self, d):
            u = super().sample_2d(d)
            if self.pixel_repeat > 1:  # the pixel pair of sample index // R
                index = self.index
                self.index = index // self.pixel_repeat
                p = super().sample_2d(d)
                self.index = index
                u = Array2f(dr.select(d == 0, p.x, u.x), dr.select(d == 0, p.y, u.y))
            r = self.replaced(d)
            return Array2f(dr.select(r, self.uniform(d, 0), u.x),
                           dr.select(r, self.uniform(d, 1), u.y))

    Independent.__name__ = Independent.__qualname__ = f"Independent_{base}"
    registry.register("sampler", name)(Independent)
    return name


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=64, help="pixels on the film's short side")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--ref-spp", type=int, default=4096)
    ap.add_argument("--scenes", default="mi-cbox,bitterli-cornell-box,mi-matpreview")
    ap.add_argument("--samplers", default="sobol,multijitter")
    ap.add_argument("--draws", default="0,2,4,5,7,8,11,8+,all")
    ap.add_argument("--pixel-repeat", type=int, default=0)
    ap.add_argument("--timing", type=int, default=0)
    args = ap.parse_args(argv)

    import gptrace  # noqa: F401  (sets up libLLVM before Mitsuba initialises Dr.Jit)
    from gptrace.backend import describe
    print(describe())
    if args.timing:
        return timing(args)
    for name in args.scenes.split(","):
        path, params = scene_params(name, args.res)
        text = scene_text(path)
        g = Gptrace(text, path.parent, params, "cpu")
        m = Mitsuba(text, path.parent, params, "cpu")
        t0 = time.perf_counter()
        ref, ref_mse = reference(g, m, args.ref_spp)
        W, H = g.bench.size
        print(f"\n{name}: {W}x{H}, {args.spp} spp, {args.repeats} repeats, "
              f"reference {args.ref_spp} spp (own RMSE {math.sqrt(ref_mse):.3g}) "
              f"in {time.perf_counter() - t0:.0f} s")
        for base in args.samplers.split(","):
            variant = independent_variant(base)
            e0, _, _ = measure(lambda spp, seed: g.render(base, spp, seed), ref, ref_mse,
                               args.spp, args.repeats)
            print(f"  {base:12s} RMSE {e0:.4g}")
            for item in args.draws.split(","):
                spec = {"type": variant, "independent": item}
                e, _, _ = measure(lambda spp, seed: g.render(spec, spp, seed), ref, ref_mse,
                                  args.spp, args.repeats)
                what = DRAWS.get(item, "every draw" if item == "all" else f"dims {item}")
                print(f"    independent {item:>4s} ({what:20s}) RMSE {e:.4g}  x{e / e0:.3f}")
            if args.pixel_repeat > 1:
                r = args.pixel_repeat
                spec = {"type": variant, "pixel_repeat": r}
                e, _, _ = measure(lambda spp, seed: g.render(spec, spp, seed), ref, ref_mse,
                                  args.spp * r, args.repeats)
                print(f"    pixel positions only ({args.spp} x {r} paths) RMSE {e:.4g}  "
                      f"x{e / e0:.3f}: {100 * (e / e0) ** 2:.0f}% of the MSE")
    return 0


def timing(args) -> int:
    from gptrace.validation.convergence.specs import label, parse_specs
    specs = parse_specs(args.samplers, "--samplers")
    for name in args.scenes.split(","):
        path, params = scene_params(name, args.res)
        g = Gptrace(scene_text(path), path.parent, params, "cpu")
        for s in specs:
            g.render(s, args.spp, 0)  # compile
        best = [math.inf] * len(specs)
        for r in range(args.timing):
            for k, s in enumerate(specs):
                best[k] = min(best[k], g.render(s, args.spp, 1 + r)[1])
        W, H = g.bench.size
        print(f"{name}: {W}x{H}, {args.spp} spp, best of {args.timing} "
              f"(CPU s, interleaved)")
        for s, t in zip(specs, best):
            print(f"  {label(s):24s} {t:.3f} s  x{t / best[0]:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
