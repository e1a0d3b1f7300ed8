"""``gptrace compare``: the subcommand's arguments, and the command."""
from __future__ import annotations

import sys
import time

from .bench import CLOCKS
from .reference import DEFAULT_REF_SPP
from .slopes import METRIC_NAMES
from .specs import parse_numbers, parse_specs

HELP = "compare integrators and samplers: relMSE and RMSE at equal spp and equal time"
DESCRIPTION = """\
Render every integrator x sampler combination of a scene at each equal spp (--spp) and
each equal time (--seconds), compute relMSE and RMSE against a reference (--reference, or
one rendered with `path` at --ref-spp and cached in the output folder), and write a figure
grid, a log-log convergence plot of relMSE (or --metric rmse) with fitted slopes, and the
numbers as JSON and CSV. A slope steeper than independent Monte Carlo's (-1 for relMSE,
-1/2 for RMSE) by more than its standard error is warned of."""


def add_compare_parser(subparsers):
    """Add the ``compare`` subcommand to the ``gptrace`` command's subparsers."""
    c = subparsers.add_parser("compare", help=HELP, description=DESCRIPTION)
    c.add_argument("scene", help="scene XML file or built-in scene name")
    c.add_argument("--integrators", required=True, metavar="LIST",
                   help='comma-separated integrators: type names or JSON dicts such as '
                        '\'{"type": "path", "mis": "balance"}\'')
    c.add_argument("--samplers", default=None, metavar="LIST",
                   help="comma-separated samplers (names or JSON dicts; default: the "
                        "scene's); sample_count is set to each spp")
    c.add_argument("--spp", default=None, metavar="N,N,...", help="equal-spp budgets")
    c.add_argument("--seconds", default=None, metavar="S,S,...",
                   help="equal-time budgets in seconds (compilation excluded)")
    c.add_argument("--reference", default=None, metavar="EXR",
                   help="reference image (default: rendered with path and cached in -o)")
    c.add_argument("--ref-spp", type=int, default=DEFAULT_REF_SPP,
                   help=f"spp of a rendered reference (default {DEFAULT_REF_SPP})")
    c.add_argument("--ref-integrator", default=None, metavar="SPEC",
                   help="integrator of a rendered reference (default: the scene's if it "
                        "is path, else path)")
    c.add_argument("--repeats", type=int, default=1,
                   help="independent renders per figure; their errors are averaged "
                        "(default 1)")
    c.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    c.add_argument("--clock", choices=sorted(CLOCKS), default="wall",
                   help="seconds of --seconds and of the figures: wall (elapsed, default) or "
                        "cpu (CPU time of all threads: steady on a shared machine)")
    c.add_argument("--metric", choices=list(METRIC_NAMES), default="relmse",
                   help="the error convergence.png plots: relmse (default; weighs dark "
                        "regions as much as bright ones) or rmse (dominated by the "
                        "brightest pixels)")
    from gptrace.cli import add_define_argument
    add_define_argument(c)
    c.add_argument("--res", type=int, default=None,
                   help="pixels on the film's short side (the long side keeps the "
                        "aspect ratio)")
    c.add_argument("-o", "--output", default="compare", help="output folder (default ./compare)")
    c.set_defaults(func=cmd_compare)
    return c


def cmd_compare(args) -> int:
    from gptrace.cli import _parse_defines, _resolve_scene
    from gptrace.errors import SceneError

    from .study import compare_estimators

    def fail(message):
        print(f"gptrace compare: error: {message}", file=sys.stderr)
        return 2

    try:
        integrators = parse_specs(args.integrators, "--integrators")
        samplers = parse_specs(args.samplers, "--samplers") if args.samplers else None
        ref_integ = parse_specs(args.ref_integrator, "--ref-integrator")[0] \
            if args.ref_integrator else None
        spp = parse_numbers(args.spp, int, "--spp") if args.spp else []
        seconds = parse_numbers(args.seconds, float, "--seconds") if args.seconds else []
        if not spp and not seconds:
            return fail("give --spp, --seconds or both")
        if args.repeats < 1 or args.ref_spp < 2:
            return fail("--repeats must be >= 1 and --ref-spp >= 2")
        if args.res is not None and args.res < 1:
            return fail(f"--res must be >= 1 (got {args.res})")
    except ValueError as e:
        return fail(e)
    log = lambda s: print(s, file=sys.stderr)  # noqa: E731
    t0 = time.perf_counter()
    try:
        record = compare_estimators(
            str(_resolve_scene(args.scene)), integrators, samplers, spp, seconds,
            args.reference, _parse_defines(args.define), args.res, args.output,
            args.ref_spp, ref_integ, args.repeats, args.seed, args.clock, args.metric, log)
    except (SceneError, FileNotFoundError, ValueError) as e:
        return fail(e)
    log(f"{len(record['rows'])} figures in {time.perf_counter() - t0:.1f} s -> "
        f"{args.output}/numbers.json, numbers.csv, grid.png, convergence.png")
    return 0
