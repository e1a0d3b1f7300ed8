"""A renderer for the harness's tests to validate as a candidate command: gptrace run in
another process, with bugs planted on request.

    python candidate_renderer.py SCENE --seed S --spp N -o OUT.exr [-D name=value ...]
        [--scale F] [--fail CODE] [--no-file] [--nan] [--grow]

``--scale`` multiplies the image (a biased renderer), ``--fail`` exits with CODE after
a line on stderr, ``--no-file`` writes nothing, ``--nan`` writes a NaN pixel, ``--grow``
makes the image one pixel wider at every seed after the first.
"""
import argparse
import sys

import numpy as np


def main(argv=None) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--spp", type=int, required=True)
    p.add_argument("-o", "--output", required=True)
    p.add_argument("-D", dest="define", action="append", default=[])
    p.add_argument("--scale", type=float, default=1.0)
    p.add_argument("--fail", type=int, default=None)
    p.add_argument("--no-file", action="store_true")
    p.add_argument("--nan", action="store_true")
    p.add_argument("--grow", action="store_true")
    args = p.parse_args(argv)
    if args.fail is not None:
        print("candidate_renderer: failing as asked", file=sys.stderr)
        return args.fail
    if args.no_file:
        return 0
    from gptrace.image_io import save_render
    from gptrace.loader import load_file
    from gptrace.render import render
    params = dict(d.split("=", 1) for d in args.define)
    scene = load_file(args.scene, **params)
    if args.grow and args.seed % 2:
        w, h = scene.film.size
        scene.resize_film(w + 1, h)
    r = render(scene, spp=args.spp, seed=args.seed)
    image = r.image * args.scale
    if args.nan:
        image[0, 0, 0] = float("nan")
    stderr = r.stderr * args.scale if np.isfinite(r.stderr).all() else None
    save_render(args.output, image, stderr=stderr, png=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
