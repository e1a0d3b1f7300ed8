r"""Every integrator x sampler combination at every budget, measured and written.

Each image x is measured against the reference over all pixels and channels with
``gptrace diff``'s figures (:func:`gptrace.tools.diff.metrics`):

- ``RMSE = sqrt(mean (x - ref)^2)``;
- ``relMSE = mean (x - ref)^2 / (ref + 0.01)^2``, pbrt-v4's relative MSE
  (``Image::MRSE``): it weighs dark regions as much as bright ones, where RMSE is
  dominated by the brightest pixels (directly seen lights).

With a rendered reference, whose own error is known (``reference``), ``rmse_corrected =
sqrt(max(0, MSE - MSE_ref))`` and ``relmse_corrected = max(0, relMSE - relMSE_ref)``
are the error of x alone. Slopes (``slopes``) are fitted to both figures against spp
(equal spp) and against the budget (equal time): a render's error depends on the spp
the budget bought, and the seconds its own render measured (in the rows) would add the
clock's noise to the fit. A slope steeper than Monte Carlo's rate by more than its
standard error is warned of.

Writes to the output folder: ``numbers.json`` and ``numbers.csv`` (one row per
combination and budget), ``grid.png`` and ``convergence.png`` (``figures``) and the EXR
of every render under ``images/``.
"""
from __future__ import annotations

import csv
import json
import os
import warnings

import numpy as np

from .bench import Bench
from .equal_time import render_equal_spp, render_equal_time
from .reference import DEFAULT_REF_SPP, make_reference, read_reference
from .slopes import METRIC_NAMES, MONTE_CARLO_RATE, fit_slope, slope_text
from .specs import label, slug

METRICS = tuple(METRIC_NAMES)
CSV_FIELDS = ("integrator", "sampler", "mode", "budget", "spp", "seconds", "passes",
              "rmse", "relmse", "rmse_corrected", "relmse_corrected")


def compare_estimators(scene, integrators, samplers=None, spp=(), seconds=(),
                       reference=None, params=None, res=None, outdir="compare",
                       ref_spp=DEFAULT_REF_SPP, ref_integrator=None, repeats=1, seed=0,
                       clock="wall", metric="relmse", log=None) -> dict:
    """Render every combination of ``integrators`` and ``samplers`` (specs; a test may
    pass integrator objects) at each of ``spp`` and ``seconds`` on ``clock`` (a name of
    ``bench.CLOCKS`` or a callable), measure, and write everything, the figures plotting
    ``metric``; returns the record written to ``numbers.json``."""
    from gptrace.image_io import write_exr
    from gptrace.tools.diff import metrics

    from .figures import write_grid, write_plot
    if not spp and not seconds:
        raise ValueError("give --spp, --seconds or both")
    if metric not in METRICS:
        raise ValueError(f"metric {metric!r} is not one of {', '.join(METRICS)}")
    os.makedirs(os.path.join(outdir, "images"), exist_ok=True)
    bench = Bench(scene, params, res, clock)
    samplers = list(samplers or [bench.scene_sampler])
    if reference is not None:
        ref = read_reference(reference, bench.size)
        ref_info = {"file": os.path.abspath(reference), "rmse": None, "relmse": None}
    else:
        ref, ref_info = make_reference(bench, outdir, ref_integrator, ref_spp, log)
    budgets = [("spp", n) for n in spp] + [("time", s) for s in seconds]
    rows, images = [], {}
    for integ in integrators:
        for samp in samplers:
            for mode, b in budgets:
                figures, secs, done, passes = [], [], [], []
                for r in range(repeats):
                    render = render_equal_spp if mode == "spp" else render_equal_time
                    img, t, n, k = render(bench, integ, samp, b, seed + r)
                    figures.append(metrics(img, ref))
                    secs.append(t), done.append(n), passes.append(k)
                    if r == 0:
                        images[(label(integ), label(samp), mode, b)] = img
                        name = f"{slug(label(integ))}-{slug(label(samp))}-{mode}{b:g}.exr"
                        write_exr(os.path.join(outdir, "images", name),
                                  {c: img[..., i] for i, c in enumerate("RGB")})
                rows.append(_row(integ, samp, mode, b, figures, secs, done, passes, ref_info))
                if log:
                    row = rows[-1]
                    log(f"{row['integrator']} / {row['sampler']} {mode} {b:g}: "
                        f"{row['spp']:g} spp, {row['seconds']:.2f} s, RMSE "
                        f"{row['rmse']:.4g}, relMSE {row['relmse']:.4g}")
    slopes = fit_slopes(rows)
    for s in slopes:
        if s["steep"]:
            warnings.warn(steep_message(s))
    record = {"scene": bench.source, "params": {k: str(v) for k, v in bench.params.items()},
              "size": list(bench.size), "repeats": repeats, "seed": seed,
              "clock": bench.clock_name, "metric": metric, "reference": ref_info,
              "rows": rows, "slopes": slopes}
    write_numbers(record, outdir)
    write_grid(images, ref, budgets, outdir)
    write_plot(rows, slopes, ref_info, metric, outdir)
    return record


def _row(integ, samp, mode, budget, figures, secs, done, passes, ref_info) -> dict:
    """One row of ``numbers.json``: the means over the repeats."""
    mse = float(np.mean([f["mse"] for f in figures]))
    rel = float(np.mean([f["relmse"] for f in figures]))
    ref_mse = ref_info["rmse"] ** 2 if ref_info.get("rmse") is not None else None
    ref_rel = ref_info.get("relmse")
    return {"integrator": label(integ), "sampler": label(samp), "mode": mode,
            "budget": budget, "spp": float(np.mean(done)), "seconds": float(np.mean(secs)),
            "passes": float(np.mean(passes)), "rmse": float(np.sqrt(mse)), "relmse": rel,
            "rmse_corrected": (float(np.sqrt(max(0.0, mse - ref_mse)))
                               if ref_mse is not None else None),
            "relmse_corrected": max(0.0, rel - ref_rel) if ref_rel is not None else None}


def fit_slopes(rows: list) -> list:
    """Per combination, mode (``spp`` or ``time``) and figure: the fitted slope, its
    standard error, and whether it is steeper than Monte Carlo's rate."""
    out = []
    combos = dict.fromkeys((r["integrator"], r["sampler"]) for r in rows)
    for integ, samp in combos:
        for mode, x in (("spp", "spp"), ("time", "budget")):
            sel = [r for r in rows if (r["integrator"], r["sampler"], r["mode"]) ==
                   (integ, samp, mode)]
            if not sel:
                continue
            for m in METRICS:
                fit = fit_slope([r[x] for r in sel], [r[m] for r in sel])
                out.append({"integrator": integ, "sampler": samp, "mode": mode, "x": x,
                            "metric": m, "slope": fit.value if fit else None,
                            "stderr": fit.stderr if fit else None,
                            "points": fit.points if fit else len(sel),
                            "steep": bool(fit and fit.steeper_than(MONTE_CARLO_RATE[m]))})
    return out


def steep_message(s: dict) -> str:
    """The warning of a slope steeper than Monte Carlo's rate."""
    against = "spp" if s["mode"] == "spp" else "the time budget"
    return (f"{s['integrator']} / {s['sampler']}: the {METRIC_NAMES[s['metric']]} slope "
            f"against {against} is {slope_text(s['slope'], s['stderr'])}, steeper than the "
            f"{MONTE_CARLO_RATE[s['metric']]:+g} of independent samples by more than its "
            "standard error (stratified samples can be; independent ones are not yet in "
            "their asymptotic regime)")


def write_numbers(record: dict, outdir: str) -> None:
    """``numbers.json`` (the record) and ``numbers.csv`` (its rows)."""
    with open(os.path.join(outdir, "numbers.json"), "w") as f:
        json.dump(record, f, indent=1)
    with open(os.path.join(outdir, "numbers.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        for row in record["rows"]:
            w.writerow({k: ("" if row[k] is None else row[k]) for k in CSV_FIELDS})
