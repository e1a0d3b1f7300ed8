"""The ``gptrace`` command line."""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

DESCRIPTION = """\
gptrace: a physically based path tracer on Dr.Jit that reads Mitsuba 3 scenes and is
cross-validated against Mitsuba."""


def _parse_defines(items: list[str]) -> dict[str, str]:
    params = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"gptrace: error: -D expects name=value (got {item!r})")
        params[name] = value
    return params


def add_define_argument(parser) -> None:
    """``-D NAME=VALUE`` (repeatable) on ``parser``; :func:`_parse_defines` reads it."""
    parser.add_argument("-D", dest="define", action="append", metavar="NAME=VALUE",
                        help="set a scene parameter declared with <default> (repeatable)")


def _resolve_scene(scene: str | None):
    """A path for SCENE: an existing file, else the name of a built-in scene."""
    from gptrace.scenes import resolve
    try:
        return resolve(scene)
    except FileNotFoundError as e:
        raise SystemExit(f"gptrace: error: {e.args[0]}") from None


class Progress:
    """One status line on stderr, redrawn after every pass; with a time or error budget
    (:class:`gptrace.render.budget.Budget`), the budget and how much of it is used (as
    last seen by :meth:`budget_seen`)."""

    def __init__(self, pixels: int, stream=sys.stderr, width: int = 30, budget=None):
        from gptrace.render.budget import BudgetState
        self.pixels, self.stream, self.width, self.budget = pixels, stream, width, budget
        self.state = BudgetState()

    def budget_seen(self, state) -> None:
        """What the render's budget saw after the last pass (``budget_progress``)."""
        self.state = state

    def __call__(self, done: int, total: int, elapsed: float) -> None:
        frac = min(done / max(total, 1), 1.0)
        bar = "#" * int(round(frac * self.width))
        rate = done * self.pixels / max(elapsed, 1e-9)
        eta = elapsed * (total - done) / max(done, 1)
        if self.budget is not None and self.budget.seconds is not None:
            eta = min(eta, max(self.budget.seconds - elapsed, 0.0))
        status = f"  {self.budget.describe(self.state)}" if self.budget is not None else ""
        self.stream.write(f"\r[{bar:<{self.width}}] {done}/{total} spp  "
                          f"{rate / 1e6:6.2f} Msamples/s  ETA {eta:6.1f} s{status} ")
        self.stream.flush()

    def close(self) -> None:
        self.stream.write("\n")
        self.stream.flush()


def _report_bad_samples(result, stream) -> None:
    from gptrace.render import BAD_KINDS
    kinds = ", ".join(f"{int(n)} {k}" for k, n in zip(BAD_KINDS, result.bad_samples.sum(
        axis=(1, 2))) if n)
    pixels = result.bad_pixels()
    shown = ", ".join(f"({x}, {y}): {n}" for x, y, n in pixels[:8])
    more = f", and {len(pixels) - 8} more" if len(pixels) > 8 else ""
    print(f"gptrace: warning: {result.bad_count} bad radiance samples ({kinds}) were "
          f"zeroed, in {len(pixels)} pixels (x, y): {shown}{more}", file=stream)


def cmd_render(args) -> int:
    from gptrace.render.budget import Budget
    from gptrace.render.checkpoint import Checkpoint, CheckpointError, fingerprint, path_for
    from gptrace.render import cluster
    from gptrace.errors import SceneError
    from gptrace.image_io import save_render
    from gptrace.loader import load_dict
    from gptrace.render import BAD_KINDS, render
    from gptrace.scene_files import read_scene

    def fail(message: str) -> int:
        print(f"gptrace: error: {message}", file=sys.stderr)
        return 2

    path = _resolve_scene(args.scene)
    params = _parse_defines(args.define)
    try:
        t0 = time.perf_counter()
        source = read_scene(path, **params)
        scene = load_dict(source.scene, source=str(path), variant=args.variant)
        load_s = time.perf_counter() - t0
    except SceneError as e:
        return fail(str(e))
    try:
        scene = scene.for_sensor(args.sensor)
    except IndexError as e:
        return fail(f"--sensor {args.sensor}: {e}")
    if args.sensor and args.cluster:
        # The workers load the scene themselves, and render its sensor 0.
        return fail("--sensor other than 0 cannot be combined with --cluster yet")
    budgeted = args.time is not None or args.target_error is not None
    spp = args.spp if args.spp is not None or budgeted else scene.sampler.sample_count
    if spp is not None and spp < 1:
        return fail(f"--spp must be >= 1 (got {spp})")
    try:
        budget = Budget(spp=spp, seconds=args.time, target_error=args.target_error)
    except ValueError as e:
        return fail(f"{e}")
    out = args.output or os.path.splitext(os.path.basename(str(path)))[0] + ".exr"
    if not out.lower().endswith(".exr"):
        return fail(f"-o {out}: the output is an OpenEXR file and must end in .exr "
                    "(the PNG preview is written beside it)")
    if not os.path.isdir(os.path.dirname(os.path.abspath(out))):
        return fail(f"-o {out}: folder {os.path.dirname(os.path.abspath(out))} does not exist")
    scene_fp = fingerprint(source)
    if args.sensor:   # only then: checkpoints of sensor 0 stay as they were
        scene_fp["sensor"] = args.sensor
    if args.variant != "rgb":   # likewise: RGB checkpoints stay as they were
        scene_fp["variant"] = args.variant
    checkpoint = None if args.no_checkpoint else Checkpoint(path_for(out), scene_fp)
    if args.resume and (checkpoint is None or not checkpoint.exists()):
        return fail(f"--resume: there is no checkpoint {path_for(out)} to resume from")
    if not args.resume and checkpoint is not None and checkpoint.exists():
        return fail(f"{checkpoint.path} exists: a render to {out} was stopped before it "
                    "finished. Continue it with --resume, or delete that file to start over")
    W, H = scene.film.crop_size
    if not args.quiet:
        what = ", ".join(x for x in (
            f"{spp} spp" if spp is not None else "",
            f"{args.time:g} s" if args.time is not None else "",
            f"target error {args.target_error:g}" if args.target_error is not None else "",
            f"on {args.cluster}" if args.cluster else "",
            f"{args.variant} variant" if args.variant != "rgb" else "") if x)
        print(f"{path}: {W}x{H}, {what}, loaded in {load_s:.2f} s", file=sys.stderr)
    progress = None if args.quiet else Progress(W * H, stream=sys.stderr,
                                                budget=budget if budgeted else None)
    options = dict(seed=args.seed, progress=progress, budget=budget, checkpoint=checkpoint,
                   resume=args.resume,
                   budget_progress=progress.budget_seen if progress is not None else None)
    try:
        if args.cluster:
            with cluster.connect(args.cluster) as (client, threads):
                pkg = cluster.package(source, shared_fs=args.shared_fs, threads=threads,
                                      variant=args.variant)
                result = render(scene, executor=cluster.ClusterPasses(client, pkg), **options)
        else:
            result = render(scene, **options)
    except (CheckpointError, cluster.ClusterError) as e:
        if progress is not None:
            progress.close()
        return fail(f"--cluster {args.cluster}: {e}" if args.cluster and
                    isinstance(e, cluster.ClusterError) else f"{e}")
    if progress is not None:
        progress.close()
    aovs = dict(result.aovs)
    if args.bad_samples_layer:
        aovs.update({f"bad.{k}": result.bad_samples[i].astype("float32")
                     for i, k in enumerate(BAD_KINDS)})
    film = scene.film
    preview = dict(tonemap=args.tonemap, exposure=args.exposure,
                   names=film.color_channels,
                   preview=film.preview_rgb(result.image),
                   metadata={"spp": result.spp, "seed": args.seed, "passes": result.passes,
                             "render_seconds": result.seconds, "scene": str(path),
                             "rel_stderr_mean": result.error_mean,
                             "rel_stderr_median_pixel": result.error_median,
                             "stop_reason": result.stop_reason,
                             "bad_samples": result.bad_count,
                             **({"variant": args.variant} if args.variant != "rgb" else {}),
                             **({"budget_seconds": args.time} if args.time else {}),
                             **({"target_error": args.target_error}
                                if args.target_error else {})})
    try:
        written = save_render(out, result.image, result.stderr, png=not args.no_png,
                              aovs=aovs, **preview)
    except OSError as e:
        # Keep the render: write it where it can be written, and say so.
        fallback = os.path.join(tempfile.gettempdir(), os.path.basename(out))
        written = save_render(fallback, result.image, result.stderr, png=not args.no_png,
                              aovs=aovs, **preview)
        print(f"gptrace: error: could not write {out} ({e}); the render was saved to "
              f"{', '.join(written)}", file=sys.stderr)
        return 1
    if result.checkpoint is not None and not result.interrupted:
        result.checkpoint.remove()
    if result.bad_count:
        _report_bad_samples(result, sys.stderr)
    if not args.quiet:
        note = "interrupted: wrote what was rendered; --resume continues" \
            if result.interrupted else result.stop_reason
        resumed = f", {result.resumed_passes} of them resumed" if result.resumed_passes else ""
        print(f"{result.spp} spp in {result.passes} passes{resumed}, {result.seconds:.2f} s "
              f"({note}) -> {', '.join(written)}", file=sys.stderr)
        print(f"relative standard error: image mean {result.error_mean:.3g}, median pixel "
              f"{result.error_median:.3g}" + (f" (target {args.target_error:g})"
                                              if args.target_error else ""), file=sys.stderr)
    return 130 if result.interrupted else 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="gptrace", description=DESCRIPTION)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    r = sub.add_parser(
        "render", help="render a scene to EXR (with standard errors) and a PNG preview",
        description="Render a Mitsuba 3 XML scene progressively, in passes. Ctrl-C stops "
                    "after the current pass and still writes what was accumulated; a "
                    "checkpoint beside the output lets --resume continue a stopped "
                    "render.")
    r.add_argument("scene", nargs="?", default=None,
                   help="scene XML file, or the name of a built-in scene "
                        "(default: the built-in Cornell box)")
    add_define_argument(r)
    r.add_argument("--variant", default="rgb", choices=("rgb", "spectral", "mono"),
                   help="rgb (default): linear sRGB; spectral: four wavelengths a path, the "
                        "film the CIE 1931 estimate in linear sRGB; mono: luminance (as "
                        "Mitsuba's llvm_ad_rgb, llvm_ad_spectral, llvm_ad_mono)")
    r.add_argument("--sensor", type=int, default=0, metavar="N",
                   help="render the scene's sensor N, in the order the scene declares them "
                        "(a shape's sensor where the shape is), as mi.render(scene, "
                        "sensor=N) (default 0)")
    r.add_argument("--spp", type=int, default=None,
                   help="samples per pixel (default: the scene sampler's sample_count)")
    r.add_argument("--seed", type=int, default=0,
                   help="random seed; different seeds give independent images (default 0)")
    r.add_argument("-o", "--output", default=None,
                   help="output EXR path (default: <scene name>.exr in the current folder)")
    r.add_argument("--no-png", action="store_true", help="do not write the PNG preview")
    r.add_argument("--time", type=float, default=None, metavar="SECONDS",
                   help="render until SECONDS have passed (the pass in flight finishes); "
                        "with --spp, stop at whichever comes first")
    r.add_argument("--target-error", type=float, default=None, metavar="E",
                   help="render until the relative standard error of the image mean and "
                        "of the median pixel are both at most E")
    r.add_argument("--resume", action="store_true",
                   help="continue the stopped render to -o from its checkpoint "
                        "(<output>.checkpoint); the scene, its files and every "
                        "parameter must be unchanged")
    r.add_argument("--no-checkpoint", action="store_true",
                   help="do not keep a checkpoint beside the output while rendering")
    r.add_argument("--cluster", default=None, metavar="ADDRESS",
                   help="trace the passes on a Dask cluster: a scheduler address "
                        "(tcp://host:8786), or local:N for N local worker processes")
    r.add_argument("--shared-fs", action="store_true",
                   help="with --cluster: workers read the scene files from the same paths "
                        "on a shared file system (default: the files are sent to them)")
    r.add_argument("--bad-samples-layer", action="store_true",
                   help="add EXR channels bad.NaN, bad.Inf, bad.negative: the zeroed bad "
                        "radiance samples per pixel")
    from gptrace.tools import add_preview_arguments, diff, info
    add_preview_arguments(r)
    r.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    r.set_defaults(func=cmd_render)
    from gptrace.validation.cli import add_validate_parser
    add_validate_parser(sub)
    diff.add_parser(sub)
    info.add_parser(sub)
    from gptrace.validation.convergence.cli import add_compare_parser
    add_compare_parser(sub)

    return parser


def _format_warning(message, category, filename, lineno, line=None):
    return f"gptrace: warning: {message}\n"


def main(argv=None) -> int:
    import warnings
    warnings.formatwarning = _format_warning
    parser = build_parser()
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
