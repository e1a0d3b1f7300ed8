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


def _resolve_scene(scene: str | None):
    """A path for SCENE: an existing file, else the name of a built-in scene."""
    from gptrace.scenes import resolve
    try:
        return resolve(scene)
    except FileNotFoundError as e:
        raise SystemExit(f"gptrace: error: {e.args[0]}") from None


class Progress:
    """One status line on stderr, redrawn after every pass."""

    def __init__(self, pixels: int, stream=sys.stderr, width: int = 30):
        self.pixels, self.stream, self.width = pixels, stream, width

    def __call__(self, done: int, total: int, elapsed: float) -> None:
        frac = done / total
        bar = "#" * int(round(frac * self.width))
        rate = done * self.pixels / max(elapsed, 1e-9)
        eta = elapsed * (total - done) / max(done, 1)
        self.stream.write(f"\r[{bar:<{self.width}}] {done}/{total} spp  "
                          f"{rate / 1e6:6.2f} Msamples/s  ETA {eta:6.1f} s ")
        self.stream.flush()

    def close(self) -> None:
        self.stream.write("\n")
        self.stream.flush()


def cmd_render(args) -> int:
    from gptrace.errors import SceneError
    from gptrace.image_io import save_render
    from gptrace.loader import load_file
    from gptrace.render import render

    path = _resolve_scene(args.scene)
    params = _parse_defines(args.define)
    try:
        t0 = time.perf_counter()
        scene = load_file(path, **params)
        load_s = time.perf_counter() - t0
    except SceneError as e:
        print(f"gptrace: error: {e}", file=sys.stderr)
        return 2
    spp = args.spp if args.spp is not None else scene.sampler.sample_count
    if spp < 1:
        print(f"gptrace: error: --spp must be >= 1 (got {spp})", file=sys.stderr)
        return 2
    out = args.output or os.path.splitext(os.path.basename(str(path)))[0] + ".exr"
    if not out.lower().endswith(".exr"):
        print(f"gptrace: error: -o {out}: the output is an OpenEXR file and must end in .exr "
              "(the PNG preview is written beside it)", file=sys.stderr)
        return 2
    if not os.path.isdir(os.path.dirname(os.path.abspath(out))):
        print(f"gptrace: error: -o {out}: folder {os.path.dirname(os.path.abspath(out))} "
              "does not exist", file=sys.stderr)
        return 2
    W, H = scene.film.size
    if not args.quiet:
        print(f"{path}: {W}x{H}, {spp} spp, loaded in {load_s:.2f} s", file=sys.stderr)
    progress = None if args.quiet else Progress(W * H)
    result = render(scene, spp=spp, seed=args.seed, progress=progress)
    if progress is not None:
        progress.close()
    try:
        written = save_render(out, result.image, result.stderr, png=not args.no_png,
                              aovs=result.aovs)
    except OSError as e:
        # Keep the render: write it where it can be written, and say so.
        fallback = os.path.join(tempfile.gettempdir(), os.path.basename(out))
        written = save_render(fallback, result.image, result.stderr, png=not args.no_png,
                              aovs=result.aovs)
        print(f"gptrace: error: could not write {out} ({e}); the render was saved to "
              f"{', '.join(written)}", file=sys.stderr)
        return 1
    if not args.quiet:
        note = " (interrupted: wrote what was rendered)" if result.interrupted else ""
        print(f"{result.spp} spp in {result.passes} passes, {result.seconds:.2f} s"
              f"{note} -> {', '.join(written)}", file=sys.stderr)
    return 130 if result.interrupted else 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="gptrace", description=DESCRIPTION)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    r = sub.add_parser(
        "render", help="render a scene to EXR (with standard errors) and a PNG preview",
        description="Render a Mitsuba 3 XML scene progressively. Ctrl-C stops after the "
                    "current pass and still writes what was accumulated.")
    r.add_argument("scene", nargs="?", default=None,
                   help="scene XML file, or the name of a built-in scene "
                        "(default: the built-in Cornell box)")
    r.add_argument("-D", dest="define", action="append", metavar="NAME=VALUE",
                   help="set a scene parameter declared with <default> (repeatable)")
    r.add_argument("--spp", type=int, default=None,
                   help="samples per pixel (default: the scene sampler's sample_count)")
    r.add_argument("--seed", type=int, default=0,
                   help="random seed; different seeds give independent images (default 0)")
    r.add_argument("-o", "--output", default=None,
                   help="output EXR path (default: <scene name>.exr in the current folder)")
    r.add_argument("--no-png", action="store_true", help="do not write the PNG preview")
    r.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    r.set_defaults(func=cmd_render)
    from gptrace.validation.cli import add_validate_parser
    add_validate_parser(sub)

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
