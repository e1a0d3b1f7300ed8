"""``gptrace validate``: cross-validate gptrace against Mitsuba 3 on one scene or the suite."""
from __future__ import annotations

import json
import sys

from .compare import DEFAULT_ALPHA, DEFAULT_BLOCK
from .sequential import EXIT_CODES, FIRST_PASSES, RES, SPP, TIME

HELP = "test that gptrace agrees with Mitsuba 3 in expectation (one scene or the suite)"
DESCRIPTION = """\
Render a scene K times in gptrace and in Mitsuba 3 (llvm_ad_rgb) with distinct seeds and
test, block by block (Welch's t, Holm over blocks and channels) and on the whole-image
mean, whether the two agree in expectation. The film keeps the scene's aspect ratio with
--res pixels on its short side. One scene without --quick/--full: passes are added in
rounds until the 99% interval of the image mean is within 0.5% and the median block's
within 1%, or --time runs out (then INCONCLUSIVE, unless a look rejected). Without SCENE,
runs the validation suite (--full by default). Writes a JSON record, EXRs of both means
with standard errors, PNGs and an HTML report. Exit status: 0 PASS, 1 FAIL (any scene of
the suite without a known issue), 2 error, 3 INCONCLUSIVE."""


def _integrator(text):
    """A type name or a JSON plugin dict."""
    if text is None:
        return None
    text = text.strip()
    if text.startswith("{"):
        try:
            return json.loads(text)
        except json.JSONDecodeError as e:
            raise SystemExit(f"gptrace validate: error: --integrator is not valid JSON ({e})")
    return text


def add_validate_parser(subparsers):
    """Add the ``validate`` subcommand to the ``gptrace`` command's subparsers."""
    v = subparsers.add_parser("validate", help=HELP, description=DESCRIPTION)
    v.add_argument("scene", nargs="?", default=None,
                   help="scene XML file, built-in scene name, or suite scene name "
                        "(default: the whole suite)")
    v.add_argument("--suite", nargs="+", metavar="NAME", default=None,
                   help="run only these suite scenes")
    v.add_argument("--list", action="store_true", help="list the suite's scenes and exit")
    mode = v.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true",
                      help="fixed small settings for CI (32 px on the short side, 16 "
                           "passes x 32 spp)")
    mode.add_argument("--full", action="store_true",
                      help="fixed full settings (64 px on the short side, 32 passes x 64 "
                           "spp; suite default)")
    v.add_argument("--time", type=float, default=None, metavar="SECONDS",
                   help="one scene without --quick/--full: time budget "
                        f"(default {TIME:g} s)")
    v.add_argument("--ref-scene", default=None,
                   help="a different scene file for the Mitsuba side (default: the same)")
    v.add_argument("--integrator", default=None, metavar="SPEC",
                   help='integrator for both sides: a type name or a JSON dict such as '
                        '\'{"type": "path", "max_depth": 3}\' (default: the scene\'s own)')
    v.add_argument("--ref-integrator", default=None, metavar="SPEC",
                   help="integrator for the Mitsuba side (default: as --integrator)")
    from gptrace.cli import add_define_argument
    add_define_argument(v)
    v.add_argument("--res", type=int, default=None,
                   help="pixels on the film's short side; the long side keeps the scene's "
                        f"aspect ratio (default {RES}; 32 with --quick)")
    v.add_argument("--spp", type=int, default=None,
                   help=f"samples per pixel of each pass (default {SPP} for one scene)")
    v.add_argument("--passes", type=int, default=None,
                   help="passes per renderer (K; for one scene: of the first round, "
                        f"default {FIRST_PASSES})")
    v.add_argument("--block", type=int, default=None,
                   help=f"block size in pixels (default {DEFAULT_BLOCK})")
    v.add_argument("--alpha", type=float, default=DEFAULT_ALPHA,
                   help=f"family-wise error rate per scene (default {DEFAULT_ALPHA})")
    v.add_argument("--seed", type=int, default=0, help="first pass seed (default 0)")
    v.add_argument("-o", "--output", default="validation-report",
                   help="output folder (default: ./validation-report)")
    v.set_defaults(func=cmd_validate)
    return v


def cmd_validate(args) -> int:
    from gptrace.cli import _parse_defines

    from . import report, suite

    if args.list:
        for e in suite.SUITE:
            state = "" if e.available else "  (file missing: skipped)"
            print(f"{e.name:24s} {e.scene}  covers {', '.join(sorted(set(e.covers)))}{state}")
        return 0
    log = lambda s: print(s, file=sys.stderr)  # noqa: E731
    overrides = {"res": args.res, "spp": args.spp, "passes": args.passes, "block": args.block}
    integ, ref_integ = _integrator(args.integrator), _integrator(args.ref_integrator)
    ref_integ = "same" if ref_integ is None else ref_integ
    params = _parse_defines(args.define)
    in_suite = args.scene in suite.BY_NAME
    fixed = args.quick or args.full
    if args.time is not None and (fixed or args.scene is None):
        raise SystemExit("gptrace validate: error: --time needs one scene without "
                         "--quick/--full")
    if args.scene is not None and not fixed:
        return _validate_to_precision(args, params, integ, ref_integ, log)
    if args.scene is None or in_suite:
        if params or args.ref_scene:
            raise SystemExit("gptrace validate: error: -D and --ref-scene need a scene file")
        mode = "quick" if args.quick else "full"
        names = [args.scene] if in_suite else args.suite
        try:
            records = suite.run_suite(mode, names, args.output, args.alpha, args.seed, log=log,
                                      integrator=integ, ref_integrator=ref_integ, **overrides)
        except KeyError as e:
            raise SystemExit(f"gptrace validate: error: {e.args[0]}")
        ok = suite.suite_passed(records)
        log(f"{'PASS' if ok else 'FAIL'}: {sum(1 for r in records if r.get('passed'))} passed, "
            f"{sum(1 for r in records if 'passed' in r and not r['passed'])} failed, "
            f"{sum(1 for r in records if 'skipped' in r)} skipped -> {args.output}/index.html")
        return 0 if ok else 1

    from gptrace.errors import SceneError

    from .validate import validate
    s = dict(suite.QUICK if not args.full else suite.FULL)
    s.update({k: v for k, v in overrides.items() if v is not None})
    try:
        v = validate(args.scene, integrator=integ, ref_integrator=ref_integ,
                     ref_scene=args.ref_scene, params=params, res=s["res"], spp=s["spp"],
                     passes=s["passes"],
                     block=s.get("block") or DEFAULT_BLOCK, alpha=args.alpha, seed=args.seed)
    except (SceneError, FileNotFoundError, ValueError) as e:
        print(f"gptrace validate: error: {e}", file=sys.stderr)
        return 2
    rec = report.write_scene(v, args.output)
    report.write_index([rec], args.output, {"mode": "full" if args.full else "quick"})
    log(f"{v.name}: {v.verdict}  p={rec['p_value']:.3g}  rel.diff "
        f"{rec['rel_diff']:+.3%} ± {rec['rel_ci99']:.3%} (99% CI)  max|t| {rec['max_abs_t']:.2f}"
        f"  rejected blocks {rec['rejected_blocks']} -> {args.output}/{rec['dir']}/report.html")
    return EXIT_CODES[v.verdict]


def _validate_to_precision(args, params, integ, ref_integ, log) -> int:
    """One scene (a file, a built-in or a suite entry) at the precision it reaches."""
    from gptrace.errors import SceneError

    from . import report, suite
    from .sequential import validate_to_precision
    kw = dict(integrator=integ, ref_integrator=ref_integ, params=params,
              ref_scene=args.ref_scene, block=args.block or DEFAULT_BLOCK, spp=args.spp or SPP)
    scene = args.scene
    if scene in suite.BY_NAME:
        if params or args.ref_scene:
            raise SystemExit("gptrace validate: error: -D and --ref-scene need a scene file")
        e = suite.BY_NAME[scene]
        s = e.settings("quick")     # its $name parameters and, for samplers, its spp
        kw.update(params=s["params"], block=args.block or e.block, spp=args.spp or s["spp"],
                  ref_params={**s["params"], **e.ref_params} if e.ref_params else None,
                  name=e.name)
        if integ is None:
            kw.update(integrator=e.integrator)
            if ref_integ == "same":
                kw.update(ref_integrator=e.ref_integrator)
        scene = str(e.path)
    budget = TIME if args.time is None else args.time
    log(f"{kw.get('name') or scene}: adding passes until the image mean is within "
        f"±0.5% and the median block within ±1% (99% CI), or {budget:g} s")
    try:
        v = validate_to_precision(scene, res=args.res or RES,
                                  first_passes=args.passes or FIRST_PASSES,
                                  time_budget=budget, alpha=args.alpha,
                                  seed=args.seed, log=log, **kw)
    except (SceneError, FileNotFoundError, ValueError) as e:
        print(f"gptrace validate: error: {e}", file=sys.stderr)
        return 2
    rec = report.write_scene(v, args.output)
    report.write_index([rec], args.output, {"mode": "precision"})
    o, c = v.outcome, v.comparison
    d = o.detectable
    log(f"{v.name}: {o.verdict} ({o.reason}) after {c.passes_a} passes x {v.settings['spp']} "
        f"spp per side at {v.settings['size'][0]}x{v.settings['size'][1]}, "
        f"{v.seconds:.0f} s\n"
        f"  rel. diff of image means {c.rel_diff:+.3%} ± {c.rel_ci99:.3%} (99% CI), "
        f"p = {c.p_value:.3g}, max|t| {c.max_abs_t:.2f}, rejected blocks {c.rejected_blocks}\n"
        f"  detectable bias (99% CI half-width): image mean ±{d['image_mean']:.2%}, "
        f"median {c.block}x{c.block} block ±{d['median_block']:.2%}"
        f"  -> {args.output}/{rec['dir']}/report.html")
    return EXIT_CODES[o.verdict]

