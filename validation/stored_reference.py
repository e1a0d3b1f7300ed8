"""Stored references: a reference renderer's passes rendered once, kept in a folder, and
validated against later without the reference renderer (``--reference stored:DIR``).

The folder (written by :func:`write_reference`, ``gptrace validate SCENE
--write-reference DIR``):

* ``ref.exr``: the mean over the passes, ``R, G, B``, as the ``*_ref_rgb.exr`` of
  Mitsuba 3's render tests (``src/render/tests/test_renders.py``);
* ``ref_var.exr``: the per-sample variance, ``R, G, B``, as their ``*_ref_rgb_var.exr``:
  the variance of the mean of N samples is it over N. It is the variance between passes
  times the samples per pass (the 1/N law of independent samples);
* ``ref_passes.exr``: the K pass images, layers ``pass0000.R, ...``;
* ``reference.json``: ``spp`` (samples per pixel in all, K times ``pass_spp``),
  ``passes`` (K), ``pass_spp``, ``size`` (W, H), and what rendered it (renderer,
  scene, parameters, integrator, first seed).

The comparison is :func:`gptrace.validation.compare.two_sample` with the stored passes
as the reference side: Welch's test of the block and image means, the reference's
variance its spread between the K passes over K with K − 1 degrees of freedom, the
whole of ``validate``'s procedure unchanged. The passes are kept because the block and
image-mean tests need the variance of a mean over many pixels, which per-pixel
variances cannot give: a reconstruction filter wider than a pixel (Mitsuba's default
Gaussian) correlates neighbouring pixels, and a block mean's variance holds their
covariances. A folder without ``ref_passes.exr`` is refused with that reason.

A stored reference cannot render more passes: in a sequential run its precision is a
floor, and a run whose targets lie below it ends INCONCLUSIVE at once
(``sequential.run_looks``).
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from .harness import Passes

FORMAT = 1
MEAN, VARIANCE, PASSES, META = "ref.exr", "ref_var.exr", "ref_passes.exr", "reference.json"


def _layer(k: int) -> str:
    return f"pass{k:04d}"


def write_reference(folder, passes: Passes, about: dict | None = None) -> Path:
    """Write ``passes`` (one renderer's K independent passes) as a stored reference in
    ``folder`` (module docstring); ``about``: what rendered them, kept in
    ``reference.json``. Returns the folder."""
    from gptrace.image_io import write_exr
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    if passes.count < 2:
        raise ValueError("a stored reference needs at least 2 passes")
    mean = passes.mean
    var = passes.images.var(axis=0, ddof=1) * passes.spp
    write_exr(out / MEAN, {c: mean[..., i] for i, c in enumerate("RGB")})
    write_exr(out / VARIANCE, {c: var[..., i] for i, c in enumerate("RGB")})
    write_exr(out / PASSES, {f"{_layer(k)}.{c}": img[..., i]
                             for k, img in enumerate(passes.images)
                             for i, c in enumerate("RGB")})
    H, W = mean.shape[:2]
    meta = {"format": FORMAT, "spp": passes.count * passes.spp, "passes": passes.count,
            "pass_spp": passes.spp, "size": [W, H], "renderer": passes.renderer,
            "seeds": [passes.seeds[0], passes.seeds[-1]] if passes.seeds else None,
            "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"), **(about or {})}
    (out / META).write_text(json.dumps(meta, indent=1))
    return out


def read_reference(folder) -> tuple[Passes, dict]:
    """The stored passes of ``folder`` and its ``reference.json``; ValueError naming
    the folder and what is missing or inconsistent."""
    from gptrace.readers.exr import read_exr
    d = Path(folder)
    if not d.is_dir():
        raise ValueError(f"stored reference {d}: no such folder")
    if not (d / META).is_file():
        raise ValueError(f"stored reference {d}: no {META} (its sample count and size)")
    meta = json.loads((d / META).read_text())
    if not (d / PASSES).is_file():
        raise ValueError(
            f"stored reference {d}: no {PASSES}. A mean and a per-pixel variance alone "
            "cannot give the variance of a block's mean (a reconstruction filter wider "
            "than a pixel correlates neighbouring pixels), so the block tests need the "
            "passes; write the reference with `gptrace validate SCENE --write-reference`")
    ch = read_exr(d / PASSES)
    K, n = int(meta["passes"]), int(meta["pass_spp"])
    try:
        images = np.stack([np.stack([ch[f"{_layer(k)}.{c}"] for c in "RGB"], axis=-1)
                           for k in range(K)]).astype(np.float64)
    except KeyError as e:
        raise ValueError(f"stored reference {d}: {PASSES} lacks channel {e.args[0]} of "
                         f"the {K} passes {META} gives") from None
    if (d / MEAN).is_file():
        mean = np.stack([read_exr(d / MEAN)[c] for c in "RGB"], axis=-1)
        if mean.shape != images.shape[1:] or not np.allclose(
                mean, images.mean(0), rtol=1e-5, atol=1e-6 * float(np.abs(mean).max())):
            raise ValueError(f"stored reference {d}: {MEAN} is not the mean of {PASSES}")
    seeds = meta.get("seeds") or [0, K - 1]
    passes = Passes(meta.get("renderer", "stored"), images, n,
                    list(range(seeds[0], seeds[0] + K)))
    return passes, meta


class StoredSide:
    """A stored reference as a side (``harness``): *fixed*, its passes read, none
    rendered."""

    fixed = True

    def __init__(self, folder):
        self.folder = str(folder)
        self.passes, self.meta = read_reference(folder)
        self.name = "stored-" + self.passes.renderer.replace(":", "-")
        self.passes.renderer = self.name
        self.source = self.folder
        self.size = tuple(self.meta["size"])
        self.mono = bool(self.meta.get("mono", False))

    def render(self, spp: int, seed: int):
        raise RuntimeError("a stored reference renders no passes")
