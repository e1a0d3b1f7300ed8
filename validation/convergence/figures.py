r"""The figures of ``gptrace compare``: ``grid.png`` and ``convergence.png``.

``grid.png``: each combination's images and false-colour error maps ``sqrt(mean_c (x -
ref)^2 / (ref + 0.01)^2)`` (the root of relMSE's terms per pixel) on one scale.
``convergence.png``: the plotted figure (relMSE, or RMSE) against spp and against the
time budget on log-log axes, each combination labelled with its fitted slope and standard
error, the reference's own error dashed.
"""
from __future__ import annotations

import os

import numpy as np

from .slopes import METRIC_NAMES, slope_text


def error_map(x: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per-pixel relative error ``sqrt(mean_c (x - ref)^2 / (ref + 0.01)^2)``, (H, W)."""
    from gptrace.tools.diff import relative_squared_error
    return np.sqrt(np.mean(relative_squared_error(x, ref), axis=-1))


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path: str, dpi: float = 110, **kwargs) -> str:
    """Save ``fig`` as a PNG of 256 adaptive colours (a few times smaller than RGB)."""
    import io

    from PIL import Image
    plt = _pyplot()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, **kwargs)
    plt.close(fig)
    buf.seek(0)
    Image.open(buf).convert("RGB").quantize(256).save(path, optimize=True)
    return path


def _budget_title(mode, b) -> str:
    return f"{b:g} spp" if mode == "spp" else f"{b:g} s"


def write_grid(images: dict, ref: np.ndarray, budgets, outdir: str) -> str:
    """``grid.png``: per combination (a row), its image at every budget, then its error
    maps, all error maps on one false-colour scale; the reference above."""
    from gptrace.image_io import preview_8bit
    plt = _pyplot()
    combos = list(dict.fromkeys(k[:2] for k in images))
    maps = {k: error_map(v, ref) for k, v in images.items()}
    vmax = max(float(np.percentile(np.concatenate([m.ravel() for m in maps.values()]), 99)),
               1e-6)
    H, W = ref.shape[:2]
    cols = 2 * len(budgets)
    cell = 1.6
    fig, axes = plt.subplots(len(combos) + 1, cols, squeeze=False,
                             figsize=(cell * cols, cell * H / W * (len(combos) + 1) + 0.6))
    for ax in axes.ravel():
        ax.set_axis_off()
    axes[0, 0].imshow(preview_8bit(ref))
    axes[0, 0].set_title("reference", fontsize=7)
    mappable = None
    for i, (integ, samp) in enumerate(combos, start=1):
        for j, (mode, b) in enumerate(budgets):
            img = images.get((integ, samp, mode, b))
            if img is None:
                continue
            axes[i, j].imshow(preview_8bit(img))
            axes[i, j].set_title(_budget_title(mode, b), fontsize=6)
            mappable = axes[i, len(budgets) + j].imshow(maps[(integ, samp, mode, b)],
                                                        cmap="inferno", vmin=0, vmax=vmax)
            axes[i, len(budgets) + j].set_title(f"error, {_budget_title(mode, b)}",
                                                fontsize=6)
        axes[i, 0].text(-0.05, 0.5, f"{integ}\n{samp}", transform=axes[i, 0].transAxes,
                        fontsize=6, ha="right", va="center")
    if mappable is not None:
        # In the reference row's empty cells above the error maps, clear of the titles
        # of the row below.
        p0, p1 = axes[0, len(budgets)].get_position(), axes[0, -1].get_position()
        cax = fig.add_axes([p0.x0, p0.y0 + 0.45 * p0.height, p1.x1 - p0.x0,
                            0.12 * p0.height])
        cb = fig.colorbar(mappable, cax=cax, orientation="horizontal")
        cb.ax.tick_params(labelsize=6)
        cb.ax.xaxis.set_label_position("top")
        cb.set_label("error: sqrt(mean_c (x - ref)^2 / (ref + 0.01)^2)", fontsize=7)
    # About one figure pixel per image pixel, but no fewer than text needs.
    dpi = min(max(W / cell, 80), 200)
    return _save(fig, os.path.join(outdir, "grid.png"), dpi=dpi, bbox_inches="tight")


def write_plot(rows: list, slopes: list, ref_info: dict, metric: str, outdir: str) -> str:
    """``convergence.png``: log-log ``metric`` against spp and against the time budget,
    one line per combination, labelled with its fitted slope; the reference's own error
    dashed."""
    plt = _pyplot()
    from matplotlib.ticker import NullFormatter, ScalarFormatter
    name = METRIC_NAMES[metric]
    modes = [m for m in ("spp", "time") if any(r["mode"] == m for r in rows)]
    lines = len({(r["integrator"], r["sampler"]) for r in rows}) + 1
    fig, axes = plt.subplots(1, len(modes), squeeze=False,
                             figsize=(4.6 * len(modes), 3.4 + 0.12 * lines))
    for ax, mode in zip(axes[0], modes):
        x = "spp" if mode == "spp" else "budget"
        for s in (s for s in slopes if s["mode"] == mode and s["metric"] == metric):
            sel = [r for r in rows if r["mode"] == mode and r["integrator"] == s["integrator"]
                   and r["sampler"] == s["sampler"]]
            slope = "n/a" if s["slope"] is None else slope_text(s["slope"], s["stderr"])
            ax.loglog([r[x] for r in sel], [r[metric] for r in sel], "o-", ms=3,
                      label=f"{s['integrator']} / {s['sampler']}: slope {slope}")
        if ref_info.get(metric):
            ax.axhline(ref_info[metric], color="grey", ls="--", lw=0.8,
                       label=f"reference's own {name}")
        ax.set_xticks(sorted({r["budget"] for r in rows if r["mode"] == mode}))
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("samples per pixel" if mode == "spp" else "time budget, seconds")
        ax.set_ylabel(name)
        ax.grid(True, which="both", lw=0.3)
        # Below the axes: inside, a legend of many combinations hides their curves.
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(0.0, -0.2),
                  borderaxespad=0.0)
    fig.tight_layout()
    return _save(fig, os.path.join(outdir, "convergence.png"), bbox_inches="tight")
