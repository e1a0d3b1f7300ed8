"""``gptrace diff A.exr B.exr``: how far image A is from the reference B.

Metrics, over all pixels and the R, G, B channels (``d = a - b``):

- MAE ``mean |d|``, MSE ``mean d²``, RMSE ``sqrt(MSE)``;
- relMSE, pbrt-v4's relative MSE (``Image::MRSE``, ``src/pbrt/util/image.cpp``):
  ``mean d² / (b + 0.01)²``, with infinite terms left out;
- FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG
  2020; HDR-FLIP, 2021), the mean of the ``flip-evaluator`` package's HDR error map,
  when that package is installed.

When both files carry standard-error layers (``stderr.R``, ``stderr.G``, ``stderr.B``,
as ``gptrace render`` writes), each pixel channel gets ``z = d / sqrt(σa² + σb²)``; with
two unbiased renders of one scene z is close to standard normal, so about 0.27% of the
values lie outside ±3. Channels whose σ is not finite (renders of fewer than two passes)
are left out.

Images written: the signed difference of the channel means in a blue-white-red colour
map (``-o``), the z map beside it (``<stem>-z.png``, ±3 at full colour) and, with
``--previews``, both images tone mapped alike (``<stem>-a.png``, ``<stem>-b.png``).
"""
from __future__ import annotations

import json
import os
import sys

import numpy as np

from . import add_preview_arguments

#: pbrt-v4's offset in the relative MSE's denominator.
RELMSE_EPSILON = 0.01
#: |z| beyond which a pixel channel counts as outside.
Z_OUTSIDE = 3.0


class ImageError(ValueError):
    """An image file that ``gptrace diff`` cannot compare; the message names it."""


def read_layers(path) -> tuple[np.ndarray, np.ndarray | None]:
    """(H, W, 3) RGB of an OpenEXR file (a ``Y`` channel counts as grey) and its (H, W, 3)
    standard errors, or None where the file has no ``stderr.R/G/B`` layer."""
    from gptrace.readers.exr import read_exr_file

    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ImageError(f"{path}: file not found")
    try:
        ch = read_exr_file(path).channels
    except ValueError as e:  # names the file, and says what is wrong with it
        raise ImageError(str(e)) from None
    if all(c in ch for c in "RGB"):
        rgb = np.stack([ch[c] for c in "RGB"], -1)
    elif "Y" in ch:
        rgb = np.repeat(ch["Y"][..., None], 3, -1)
    else:
        raise ImageError(f"{path}: no R, G, B (or Y) channels (it has: "
                         f"{', '.join(sorted(ch)) or 'none'})")
    err = None
    if all(f"stderr.{c}" in ch for c in "RGB"):
        err = np.stack([ch[f"stderr.{c}"] for c in "RGB"], -1).astype(np.float64)
    return rgb.astype(np.float64), err


def relative_squared_error(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(a - b)² / (b + 0.01)²`` per element, the terms of pbrt-v4's relMSE; infinite
    or NaN where that is."""
    d = np.asarray(a, np.float64) - b
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return d * d / (np.asarray(b, np.float64) + RELMSE_EPSILON) ** 2


def metrics(a: np.ndarray, b: np.ndarray) -> dict:
    """MAE, MSE, RMSE and relMSE of ``a`` against the reference ``b`` (same shape)."""
    d = a - b
    rel = relative_squared_error(a, b)
    rel = rel[np.isfinite(rel)]
    mse = float(np.mean(d * d))
    return {"mae": float(np.mean(np.abs(d))), "mse": mse, "rmse": float(np.sqrt(mse)),
            "relmse": float(rel.mean()) if rel.size else float("nan")}


def flip(a: np.ndarray, b: np.ndarray) -> float | None:
    """Mean HDR-FLIP error of ``a`` against ``b``, or None without ``flip-evaluator``."""
    try:
        import flip_evaluator
    except ImportError:
        return None
    clean = [np.ascontiguousarray(np.clip(np.nan_to_num(x, posinf=0.0), 0, None), np.float32)
             for x in (b, a)]
    return float(flip_evaluator.evaluate(clean[0], clean[1], "HDR")[1])


def z_scores(a, b, sa, sb) -> np.ndarray:
    """``(a - b) / sqrt(sa² + sb²)`` per pixel channel; NaN where σ is not finite; ±inf
    where the images differ and σ is 0."""
    d = a - b
    s = np.sqrt(sa * sa + sb * sb)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.where(s > 0, d / np.where(s > 0, s, 1.0), np.where(d == 0, 0.0, np.inf * d))
    return np.where(np.isfinite(s), z, np.nan)


def diff_files(path_a, path_b) -> dict:
    """Every figure of the module docstring for ``path_a`` against ``path_b``, and the
    arrays the images are drawn from (keys ``a``, ``b``, ``z``)."""
    a, sa = read_layers(path_a)
    b, sb = read_layers(path_b)
    if a.shape != b.shape:
        raise ImageError(f"{os.fspath(path_a)} is {a.shape[1]}x{a.shape[0]} pixels but "
                         f"{os.fspath(path_b)} is {b.shape[1]}x{b.shape[0]}")
    out = {"width": a.shape[1], "height": a.shape[0], **metrics(a, b), "flip": flip(a, b),
           "a": a, "b": b, "z": None}
    if sa is not None and sb is not None:
        z = z_scores(a, b, sa, sb)
        valid = ~np.isnan(z)
        out["z"] = z
        out["z_channels"] = int(valid.sum())
        out["outside_3sigma"] = (float(np.mean(np.abs(z[valid]) > Z_OUTSIDE))
                                 if valid.any() else float("nan"))
    return out


def write_images(result: dict, png: str, previews: bool, tonemap: str,
                 exposure: float) -> list[str]:
    """The PNGs of the module docstring, named after ``png``; returns their paths."""
    from gptrace.image_io import preview_8bit, write_png
    from gptrace.validation.report import diverging

    stem = os.path.splitext(png)[0]
    d = (result["a"] - result["b"]).mean(-1)
    scale = float(np.percentile(np.abs(np.nan_to_num(d)), 99)) or 1.0
    write_png(png, diverging(d, scale))
    written = [png]
    if result["z"] is not None:
        z = np.nan_to_num(result["z"], nan=0.0, posinf=1e9, neginf=-1e9)
        pick = np.take_along_axis(z, np.abs(z).argmax(-1)[..., None], -1)[..., 0]
        write_png(stem + "-z.png", diverging(pick, Z_OUTSIDE))
        written.append(stem + "-z.png")
    if previews:
        for tag in ("a", "b"):
            write_png(f"{stem}-{tag}.png", preview_8bit(result[tag], exposure, tonemap))
            written.append(f"{stem}-{tag}.png")
    return written


def report(result: dict, name_a: str, name_b: str) -> str:
    lines = [f"{name_a} against {name_b} ({result['width']}x{result['height']}):",
             f"  MAE     {result['mae']:.6g}",
             f"  MSE     {result['mse']:.6g}",
             f"  RMSE    {result['rmse']:.6g}",
             f"  relMSE  {result['relmse']:.6g}   (pbrt-v4: mean (a-b)^2 / (b+0.01)^2)"]
    if result["flip"] is not None:
        lines.append(f"  FLIP    {result['flip']:.6g}   (mean HDR-FLIP)")
    if result["z"] is not None:
        lines.append(f"  |z| > 3 {100 * result['outside_3sigma']:.3f}% of "
                     f"{result['z_channels']} pixel channels (0.27% if z is standard "
                     "normal; standard errors from few passes give more)")
    return "\n".join(lines)


def cmd_diff(args) -> int:
    try:
        result = diff_files(args.a, args.b)
        written = []
        if args.output:
            if not args.output.lower().endswith(".png"):
                raise ImageError(f"-o {args.output}: the difference image is a PNG file and "
                                 "must end in .png")
            written = write_images(result, args.output, args.previews, args.tonemap,
                                   args.exposure)
    except (ImageError, OSError) as e:
        print(f"gptrace: error: {e}", file=sys.stderr)
        return 2
    if args.json:
        figures = {k: v for k, v in result.items() if k not in ("a", "b", "z")}
        print(json.dumps({**figures, "written": written}))
    else:
        print(report(result, args.a, args.b))
        if written:
            print("wrote " + ", ".join(written))
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "diff", help="compare two EXR images: MAE, MSE, RMSE, relMSE, FLIP, z-scores",
        description="Compare image A with the reference B (OpenEXR, as gptrace render "
                    "writes). With standard-error layers in both, also a z map and the "
                    "fraction of pixel channels outside 3 sigma.")
    p.add_argument("a", help="the image to compare (EXR)")
    p.add_argument("b", help="the reference image (EXR)")
    p.add_argument("-o", "--output", default=None, metavar="DIFF.png",
                   help="write the false-colour difference here (and the z map, with "
                        "standard errors, as <stem>-z.png)")
    p.add_argument("--previews", action="store_true",
                   help="with -o, also write both images tone mapped alike as "
                        "<stem>-a.png and <stem>-b.png")
    add_preview_arguments(p)
    p.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    p.set_defaults(func=cmd_diff)
