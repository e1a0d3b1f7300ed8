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
covariances.

A folder with only the mean, the variance and ``reference.json`` (``spp`` at least: a
Mitsuba render test's pair, say, rendered at 32000 spp) is compared with the variance of
each block mean bounded instead: by Cauchy–Schwarz, Var(Σ x_i / n) ≤ (Σ σ_i / n)²
whatever the correlations, equality when they are all 1. :func:`bounding_passes` makes
K = 32 pseudo-passes ``mean + σ_i e_k`` (σ_i² = K var_i / spp, one e_k for all pixels,
Σ e_k = 0, Σ e_k² = K − 1), whose per-pixel variance of the mean is var_i / spp and whose
block means have exactly that bound as theirs: the same tests are then conservative
(never rejecting more than their α), with K − 1 = 31 degrees of freedom where the
reference has spp − 1. The bound costs little when the reference has many more samples
than the candidate, as such references do.

A stored reference cannot render more passes: in a sequential run its precision is a
floor, and a run whose targets lie below it ends INCONCLUSIVE at once
(``sequential.run_looks``).
"""
from __future__ import annotations

import json
import time
import warnings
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
    if "spp" not in meta:
        raise ValueError(f"stored reference {d}: {META} gives no spp (its sample count)")
    if not (d / PASSES).is_file():
        rgb = {}
        for f in (MEAN, VARIANCE):
            if not (d / f).is_file():
                raise ValueError(f"stored reference {d}: neither {PASSES} nor {f}")
            ch = read_exr(d / f)
            if not all(c in ch for c in "RGB"):
                raise ValueError(f"stored reference {d}: {f} has no R, G, B channels")
            rgb[f] = np.stack([ch[c] for c in "RGB"], axis=-1).astype(np.float64)
        meta = {**meta, "bounded": True}
        return bounding_passes(rgb[MEAN], rgb[VARIANCE], int(meta["spp"]),
                               meta.get("renderer", "stored")), meta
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


BOUND_PASSES = 32


def bounding_passes(mean: np.ndarray, variance: np.ndarray, spp: int,
                    renderer: str = "stored", count: int = BOUND_PASSES) -> Passes:
    """``count`` pseudo-passes (module docstring) of a stored ``mean`` and per-sample
    ``variance`` at ``spp`` samples: their mean is ``mean``, each pixel's variance of the
    mean ``variance / spp``, and each block mean's the Cauchy–Schwarz bound."""
    if count % 2 or count < 2:
        raise ValueError("the pseudo-passes come in pairs")
    if spp < 1 or not np.isfinite(variance).all() or (variance < 0).any():
        raise ValueError("a stored reference needs spp >= 1 and finite variances >= 0")
    # e_k = ±sqrt((K − 1) / K), alternating: mean 0, sample variance (ddof 1) 1.
    e = np.tile([1.0, -1.0], count // 2) * np.sqrt((count - 1) / count)
    sigma = np.sqrt(variance * count / spp)
    images = mean[None] + sigma[None] * e[:, None, None, None]
    return Passes(renderer, images, max(1, spp // count), [])


def stored_about(side, scene) -> dict:
    """``{"stored": reference.json}`` for a stored reference ``side`` (else {}), for a
    validation's settings; warns where it was rendered from a scene file of another name
    than ``scene``."""
    meta = getattr(side, "meta", None)
    if meta is None:
        return {}
    if isinstance(scene, str) and meta.get("scene") and \
            Path(meta["scene"]).name != Path(scene).name:
        warnings.warn(f"the stored reference {side.folder} was rendered from "
                      f"{meta['scene']}, not {scene}", stacklevel=2)
    return {"stored": meta}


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
        self.size = (self.passes.images.shape[2], self.passes.images.shape[1])
        self.mono = bool(self.meta.get("mono", False))

    def render(self, spp: int, seed: int):
        raise RuntimeError("a stored reference renders no passes")
