"""``gptrace validate``: cross-validate gptrace, or any renderer (``--candidate``), against
Mitsuba 3, gptrace or a stored reference, on one scene or the suite."""
from __future__ import annotations

import json
import sys

from .compare import DEFAULT_ALPHA, DEFAULT_BLOCK
from .sequential import EXIT_CODES, FIRST_PASSES, RES, SPP, TIME

STORED_PASSES = 64         # passes of a stored reference by default (--write-reference)

HELP = "test that gptrace agrees with Mitsuba 3 in expectation (one scene or the suite)"
DESCRIPTION = """\
Render a scene K times in gptrace and in Mitsuba 3 (llvm_ad_rgb) with distinct seeds and
test, block by block (Welch's t, Holm over blocks and channels) and on the whole-image
mean, whether the two agree in expectation. The film keeps the scene's aspect ratio with
--res pixels on its short side. One scene without --quick/--full: passes are added in
rounds until the 99% interval of the image mean is within 0.5% and the median block's
within 1%, or --time runs out (then INCONCLUSIVE, unless a look rejected). Without SCENE,
runs the validation suite (--full by default). Writes a JSON record, EXRs of both means
with standard errors, PNGs and an HTML report (--junit: a JUnit XML report besides).
--candidate 'CMD' validates any renderer instead of gptrace, on one scene or the suite:
CMD is run once per pass with {scene}, {seed}, {spp}, {out} (the OpenEXR file it
writes), {res} and {params} (the -D parameters) filled in; --candidate mitsuba:VARIANT
puts that Mitsuba variant under test. --reference picks the reference: mitsuba
(llvm_ad_rgb), mitsuba:VARIANT, gptrace, or stored:DIR (written by --write-reference
DIR). Exit status: 0 PASS, 1 FAIL (any scene of the suite without a known issue), 2
error (bad input, or a candidate that could not render a scene), 3 INCONCLUSIVE."""

EXIT_ERROR = 2


class UsageError(Exception):
    """Bad arguments or input: reported in one line, exit status 2."""


def _integrator(text):
    """A type name or a JSON plugin dict."""
    if text is None:
        return None
    text = text.strip()
    if text.startswith("{"):
        try:
            return json.loads(text)
        except json.JSONDecodeError as e:
            raise UsageError(f"--integrator is not valid JSON ({e})")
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
    v.add_argument("--candidate", default=None, metavar="CMD",
                   help="validate this renderer instead of gptrace: a command run once "
                        "per pass, with {scene}, {seed}, {spp}, {out} (the EXR it must "
                        "write), {res} and {params} (the -D parameters) filled in; run "
                        "without a shell. Or a renderer's name: mitsuba:VARIANT")
    v.add_argument("--candidate-timeout", type=float, default=None, metavar="SECONDS",
                   help="seconds a candidate pass may take (default: no limit)")
    v.add_argument("--reference", default=None, metavar="REF",
                   help="the reference: mitsuba (llvm_ad_rgb; default), mitsuba:VARIANT, "
                        "gptrace, or stored:DIR")
    v.add_argument("--variant", default="rgb", choices=("rgb", "spectral", "mono"),
                   help="gptrace's variant (default rgb); the default reference is then "
                        "Mitsuba's llvm_ad_VARIANT")
    v.add_argument("--write-reference", default=None, metavar="DIR",
                   help="render the reference's passes (--passes, default "
                        f"{STORED_PASSES}, x --spp) and store them in DIR for "
                        "--reference stored:DIR, then exit")
    v.add_argument("--junit", default=None, metavar="FILE",
                   help="also write the verdicts as a JUnit XML report")
    v.add_argument("-o", "--output", default="validation-report",
                   help="output folder (default: ./validation-report)")
    v.set_defaults(func=cmd_validate)
    return v


def cmd_validate(args) -> int:
    """``gptrace validate``; bad input is one line on stderr and exit status 2."""
    from gptrace.errors import SceneError

    from .candidate import CandidateError

    try:
        _variant_sides(args)
        return _cmd_validate(args)
    except (UsageError, CandidateError, SceneError, FileNotFoundError, ValueError) as e:
        print(f"gptrace validate: error: {e}", file=sys.stderr)
        return EXIT_ERROR


def _variant_sides(args) -> None:
    """``--variant``: gptrace in it as the candidate, Mitsuba's ``llvm_ad_VARIANT`` as the
    default reference."""
    if args.reference is None:
        args.reference = ("mitsuba" if args.variant == "rgb"
                          else f"mitsuba:llvm_ad_{args.variant}")
    if args.variant != "rgb":
        if args.candidate is not None:
            raise UsageError("--variant picks gptrace's variant; it cannot be combined "
                             "with --candidate")
        args.candidate = f"gptrace:{args.variant}"


def _candidate(text):
    """(template, renderer) of ``--candidate``: a command template (it has placeholders)
    and gptrace, or None and a renderer's name (``mitsuba:scalar_rgb``, ...)."""
    from .harness import SIDES
    if text is None:
        return None, "gptrace"
    if text.startswith("gptrace:"):
        return None, text
    if "{" in text:
        from .candidate import Template
        Template(text)          # refused here, before anything renders
        return text, "gptrace"
    if text in SIDES or text.startswith("mitsuba:"):
        return None, text
    raise UsageError(f"--candidate {text!r} is neither a command template (with {{out}} and "
                     "{seed}) nor a renderer (gptrace, mitsuba, mitsuba:VARIANT)")


def _junit(args, records) -> None:
    if args.junit:
        from .junit import write_junit
        write_junit(args.junit, records)


def _cmd_validate(args) -> int:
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
        raise UsageError("--time needs one scene without --quick/--full")
    if args.write_reference:
        if args.scene is None:
            raise UsageError("--write-reference needs a scene")
        if args.candidate or args.junit:
            raise UsageError("--write-reference renders --reference and validates nothing: "
                             "leave out --candidate and --junit")
        return _write_reference(args, params, integ, log)
    template, renderer = _candidate(args.candidate)
    if template and integ is not None:
        raise UsageError("--integrator applies to gptrace; a candidate renders the scene's "
                         "own (--ref-integrator sets the reference's)")
    if template and args.scene is not None and not (in_suite and fixed):
        return _validate_candidate(args, params, integ, ref_integ, log)
    if args.scene is not None and not fixed:
        return _validate_to_precision(args, params, integ, ref_integ, log, renderer)
    if args.scene is None or in_suite:
        if params or args.ref_scene:
            raise UsageError("-D and --ref-scene need a scene file")
        if args.reference.startswith("stored:"):
            raise UsageError("a stored reference is of one scene: give its file")
        mode = "quick" if args.quick else "full"
        names = [args.scene] if in_suite else args.suite
        try:
            records = suite.run_suite(mode, names, args.output, args.alpha, args.seed, log=log,
                                      integrator=integ, ref_integrator=ref_integ,
                                      renderer=renderer, reference=args.reference,
                                      candidate=template, timeout=args.candidate_timeout,
                                      **overrides)
        except KeyError as e:
            raise UsageError(e.args[0])
        _junit(args, records)
        failed = not suite.suite_passed([r for r in records if "error" not in r])
        errors = sum(1 for r in records if "error" in r)
        log(f"{'FAIL' if failed else 'ERROR' if errors else 'PASS'}: "
            f"{sum(1 for r in records if r.get('passed'))} passed, "
            f"{sum(1 for r in records if 'passed' in r and not r['passed'])} failed, "
            f"{errors} not rendered, {sum(1 for r in records if 'skipped' in r)} skipped "
            f"-> {args.output}/index.html")
        return 1 if failed else EXIT_ERROR if errors else 0

    from .validate import validate
    s = dict(suite.QUICK if not args.full else suite.FULL)
    s.update({k: v for k, v in overrides.items() if v is not None})
    v = validate(args.scene, integrator=integ, ref_integrator=ref_integ,
                 ref_scene=args.ref_scene, params=params, res=s["res"], spp=s["spp"],
                 passes=s["passes"], block=s.get("block") or DEFAULT_BLOCK, alpha=args.alpha,
                 seed=args.seed, renderer=renderer, reference=args.reference)
    return _finish_fixed(args, v, log)


def _finish_fixed(args, v, log) -> int:
    """Report a validation of fixed passes; its exit status."""
    from . import report
    rec = report.write_scene(v, args.output)
    report.write_index([rec], args.output, {"mode": "full" if args.full else "quick"})
    _junit(args, [rec])
    log(f"{v.name}: {v.verdict}  p={rec['p_value']:.3g}  rel.diff "
        f"{rec['rel_diff']:+.3%} ± {rec['rel_ci99']:.3%} (99% CI)  max|t| {rec['max_abs_t']:.2f}"
        f"  rejected blocks {rec['rejected_blocks']} -> {args.output}/{rec['dir']}/report.html")
    return EXIT_CODES[v.verdict]


def _suite_scene(args, params, integ, kw) -> str:
    """The scene file of SCENE; a suite entry's name also sets ``kw``'s parameters,
    block, spp and integrators as the entry does."""
    from . import suite
    scene = args.scene
    if scene not in suite.BY_NAME:
        return scene
    if params or args.ref_scene:
        raise UsageError("-D and --ref-scene need a scene file")
    e = suite.BY_NAME[scene]
    s = e.settings("quick")     # its $name parameters and, for samplers, its spp
    kw.update(params=s["params"], block=args.block or e.block, spp=args.spp or s["spp"],
              ref_params={**s["params"], **e.ref_params} if e.ref_params else None,
              name=e.name)
    if integ is None and "integrator" in kw:
        kw.update(integrator=e.integrator)
        if kw.get("ref_integrator") == "same":
            kw.update(ref_integrator=e.ref_integrator)
    elif e.integrator is not None and "integrator" not in kw:
        raise UsageError(f"suite scene {e.name} sets its integrator ({e.integrator}), "
                         "which a candidate command cannot be given: validate its scene "
                         f"file {e.path} with that integrator in it")
    return str(e.path)


def _log_outcome(args, v, rec, log) -> None:
    o, c = v.outcome, v.comparison
    d = o.detectable
    ratio = v.settings.get("candidate_variance_ratio")
    stated = (f"\n  the candidate's own variance layer over the measured pass variance: "
              f"{ratio:.3g}" if ratio is not None else "")
    log(f"{v.name}: {o.verdict} ({o.reason}) after {c.passes_a} passes x {v.settings['spp']} "
        f"spp per side at {v.settings['size'][0]}x{v.settings['size'][1]}, "
        f"{v.seconds:.0f} s\n"
        f"  rel. diff of image means {c.rel_diff:+.3%} ± {c.rel_ci99:.3%} (99% CI), "
        f"p = {c.p_value:.3g}, max|t| {c.max_abs_t:.2f}, rejected blocks {c.rejected_blocks}\n"
        f"  detectable bias (99% CI half-width): image mean ±{d['image_mean']:.2%}, "
        f"median {c.block}x{c.block} block ±{d['median_block']:.2%}{stated}"
        f"  -> {args.output}/{rec['dir']}/report.html")


def _validate_candidate(args, params, integ, ref_integ, log) -> int:
    """One scene rendered by the command ``--candidate``, against ``--reference``."""
    from . import report
    from .validate import validate_renderer
    kw = dict(ref_integrator=None if ref_integ == "same" else ref_integ, params=params,
              ref_scene=args.ref_scene, block=args.block or DEFAULT_BLOCK,
              spp=args.spp or SPP)
    scene = _suite_scene(args, params, integ, kw)
    fixed = args.quick or args.full
    if fixed:
        from . import suite
        s = dict(suite.FULL if args.full else suite.QUICK)
        kw.update(spp=args.spp or s["spp"], passes=args.passes or s["passes"],
                  sequential=False)
    else:
        budget = TIME if args.time is None else args.time
        kw.update(passes=args.passes or FIRST_PASSES, time_budget=budget, log=log)
        log(f"{kw.get('name') or scene}: adding passes until the image mean is within "
            f"±0.5% and the median block within ±1% (99% CI), or {budget:g} s")
    v = validate_renderer(scene, args.candidate, reference=args.reference, res=args.res,
                          alpha=args.alpha, seed=args.seed, timeout=args.candidate_timeout,
                          **kw)
    if fixed:
        return _finish_fixed(args, v, log)
    rec = report.write_scene(v, args.output)
    report.write_index([rec], args.output, {"mode": "precision"})
    _junit(args, [rec])
    _log_outcome(args, v, rec, log)
    return EXIT_CODES[v.verdict]


def _write_reference(args, params, integ, log) -> int:
    """Render ``--reference``'s passes of SCENE and store them (``stored_reference``)."""
    from .harness import make_side, render_passes
    from .sequential import MAX_PASSES
    from .stored_reference import write_reference
    if args.reference.startswith("stored:"):
        raise UsageError("--write-reference renders a reference: mitsuba, "
                         "mitsuba:VARIANT or gptrace")
    kw = dict(params=params, integrator=integ, ref_integrator="same", block=None,
              spp=args.spp or SPP)
    scene = _suite_scene(args, params, integ, kw)
    # A suite entry's reference renders with its reference's parameters and integrator.
    params = kw.get("ref_params") or kw["params"]
    integ = kw["integrator"] if kw["ref_integrator"] == "same" else kw["ref_integrator"]
    side = make_side(args.reference, scene, params, integ, res=args.res or RES)
    passes, spp = args.passes or STORED_PASSES, kw["spp"]
    log(f"{args.reference}: {passes} passes x {spp} spp of {scene} at "
        f"{side.size[0]}x{side.size[1]}")
    # Seeds from seed + MAX_PASSES, disjoint from those of a run against it.
    p = render_passes(side, passes, spp, args.seed + MAX_PASSES)
    out = write_reference(args.write_reference, p, {
        "renderer": args.reference, "scene": str(scene), "params": params or {},
        "integrator": integ, "mono": bool(getattr(side, "mono", False))})
    log(f"stored {p.count} passes ({p.count * spp} spp) in {out} ({p.seconds:.1f} s)")
    return 0


def _validate_to_precision(args, params, integ, ref_integ, log, renderer="gptrace") -> int:
    """One scene (a file, a built-in or a suite entry) at the precision it reaches."""
    from . import report
    from .sequential import validate_to_precision
    kw = dict(integrator=integ, ref_integrator=ref_integ, params=params,
              ref_scene=args.ref_scene, block=args.block or DEFAULT_BLOCK, spp=args.spp or SPP)
    scene = _suite_scene(args, params, integ, kw)
    budget = TIME if args.time is None else args.time
    log(f"{kw.get('name') or scene}: adding passes until the image mean is within "
        f"±0.5% and the median block within ±1% (99% CI), or {budget:g} s")
    v = validate_to_precision(scene, res=args.res or RES,
                              first_passes=args.passes or FIRST_PASSES, time_budget=budget,
                              alpha=args.alpha, seed=args.seed, renderer=renderer,
                              reference=args.reference, log=log, **kw)
    rec = report.write_scene(v, args.output)
    report.write_index([rec], args.output, {"mode": "precision"})
    _junit(args, [rec])
    _log_outcome(args, v, rec, log)
    return EXIT_CODES[v.verdict]

