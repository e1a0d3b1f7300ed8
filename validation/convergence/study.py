r"""``gptrace compare``: integrators x samplers on one scene, at equal spp and equal time.

Every combination is rendered at each sample count of ``--spp`` and for each budget of
``--seconds``, and compared with one reference image ``ref``, over all pixels and
channels:

- ``RMSE = sqrt(mean (x - ref)^2)``;
- ``relMSE = mean (x - ref)^2 / (ref + 0.01)^2``, pbrt-v4's relative MSE
  (``Image::MRSE``), as ``gptrace diff`` reports it (``gptrace.tools.diff.metrics``):
  it weighs dark regions as much as bright ones.

The reference is ``--reference`` (an EXR), or rendered with ``path`` at ``--ref-spp``
and cached in the output folder under a key of the scene file, its parameters, the
resolution, the integrator and the spp. A rendered reference is the mean of two
independent halves h1, h2, so its own mean squared error is estimated as
``mean (h1 - h2)^2 / 4``: a render x independent of it has ``E (x - ref)^2 =
MSE(x) + MSE(ref)``, so ``rmse_corrected = sqrt(max(0, mse - mse_ref))`` is the error of
x alone, and the reference's ``rmse`` (in ``numbers.json``) is the floor under which
the raw figures cannot fall.

Seconds are elapsed (``--clock wall``) or CPU seconds of the process (``--clock cpu``).
Slopes are least-squares fits of log RMSE on log spp (equal spp) or on log seconds
(equal time): independent Monte Carlo gives -1/2.

**Equal spp.** Each combination renders ``n`` spp in one :func:`gptrace.render.render`
call, with a sampler whose ``sample_count`` is ``n`` (stratified samplers stratify over
it, as Mitsuba's ``mi.render(spp=n)`` sets it).

**Equal time.** Kernel compilation is not counted. The render is one sample sequence,
as one :func:`gptrace.render.render` makes it: one seed, consecutive sample offsets,
the sampler's ``sample_count`` the whole count (stratified samplers stratify over it).
The count is the largest *whole set* whose render fits the budget: one the sampler
takes as it is, neither rounded (``multijitter``: to ``n_x n_y``) nor warned of
(``zsobol``: not a power of two), since samples short of or past a stratified set are
worth much less than its own (on ``mi-cbox``, 17 samples continuing a 272-sample
``multijitter`` set raise its RMSE by a third). It is found by bisection on measured
renders (untimed), the first pass of a count recorded as in the timed render
(``gptrace/frozen_pass.py``), because a sample's cost depends on the count
(``multijitter``'s permutations have as many rounds as it has bits); then the timed
render of that count. The time left below the next whole set is not spent.

Writes to the output folder: ``numbers.json`` and ``numbers.csv`` (one row per
combination and budget), ``grid.png`` (each combination's images and false-colour error
maps ``sqrt(mean_c (x - ref)^2 / (ref + 0.01)^2)`` on one scale), ``convergence.png``
(log-log RMSE with the fitted slopes) and the EXR of every render under ``images/``.
"""
from __future__ import annotations

import copy
import csv
import hashlib
import json
import math
import os
import re
import sys
import time
import warnings

import numpy as np

#: Seeds of the reference's two halves: far from those of the compared renders
#: (``seed + repeat``).
REF_SEED = 40000
DEFAULT_REF_SPP = 4096
CALIBRATION_SPP = 16
#: ``wall``: elapsed seconds; ``cpu``: CPU seconds of the process, all its threads, which
#: other jobs on a shared machine do not inflate (on an idle one, wall ~ cpu / threads).
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}
CSV_FIELDS = ("integrator", "sampler", "mode", "budget", "spp", "seconds", "passes",
              "rmse", "relmse", "rmse_corrected")

HELP = "compare integrators and samplers: RMSE at equal spp and equal time"
DESCRIPTION = """\
Render every integrator x sampler combination of a scene at each equal spp (--spp) and
each equal time (--seconds), compute RMSE and relMSE against a reference (--reference, or
one rendered with `path` at --ref-spp and cached in the output folder), and write a figure
grid, a log-log convergence plot with fitted slopes, and the numbers as JSON and CSV."""


# ---------------------------------------------------------------------- error measures
def rmse(x: np.ndarray, ref: np.ndarray) -> float:
    """Root mean squared error over all pixels and channels."""
    return math.sqrt(float(np.mean((np.asarray(x, float) - ref) ** 2)))


def relmse(x: np.ndarray, ref: np.ndarray) -> float:
    """pbrt-v4's relative MSE, ``mean (x - ref)^2 / (ref + 0.01)^2``."""
    from gptrace.tools.diff import metrics
    return metrics(np.asarray(x, float), np.asarray(ref, float))["relmse"]


def error_map(x: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per-pixel relative error ``sqrt(mean_c (x - ref)^2 / (ref + 0.01)^2)``, (H, W)."""
    from gptrace.tools.diff import RELMSE_EPSILON
    ref = np.asarray(ref, float)
    return np.sqrt(np.mean((np.asarray(x, float) - ref) ** 2 / (ref + RELMSE_EPSILON) ** 2,
                           axis=-1))


def fit_slope(xs, ys) -> float | None:
    """Least-squares slope of log ``ys`` on log ``xs`` (None with < 2 usable points)."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2 or len({p[0] for p in pts}) < 2:
        return None
    lx, ly = np.array(pts).T
    return float(np.polyfit(lx, ly, 1)[0])


# ---------------------------------------------------------------------- specifications
def parse_specs(text: str, option: str) -> list:
    """A comma-separated list of plugin names and JSON dicts (commas inside a dict's
    braces do not split): ``'path,{"type": "path", "mis": "balance"}'``."""
    items, depth, start = [], 0, 0
    for i, c in enumerate(text + ","):
        depth += (c == "{") - (c == "}")
        if c == "," and depth == 0:
            item = text[start:i].strip()
            start = i + 1
            if not item:
                continue
            if item.startswith("{"):
                try:
                    spec = json.loads(item)
                except json.JSONDecodeError as e:
                    raise ValueError(f"{option}: {item!r} is not valid JSON ({e})") from None
                if not isinstance(spec, dict) or "type" not in spec:
                    raise ValueError(f"{option}: {item!r} needs a \"type\"")
                items.append(spec)
            else:
                items.append(item)
    if not items:
        raise ValueError(f"{option}: no plugin given")
    return items


def spec_dict(spec) -> dict:
    return {"type": spec} if isinstance(spec, str) else dict(spec)


def label(spec) -> str:
    """``path`` or ``path(mis=balance)``: the type and the parameters given."""
    d = spec_dict(spec)
    rest = ",".join(f"{k}={v}" for k, v in d.items() if k != "type")
    return f"{d['type']}({rest})" if rest else d["type"]


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.=-]+", "_", text).strip("_")


def parse_numbers(text: str, kind, option: str) -> list:
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ValueError(f"{option}: expected comma-separated numbers (got {text!r})") from None
    if not values or any(v <= 0 for v in values):
        raise ValueError(f"{option}: expected positive numbers (got {text!r})")
    return sorted(set(values))


# ---------------------------------------------------------------------- the scene
def _kind(d) -> str | None:
    from gptrace import registry
    return registry.kind_of(d.get("type")) if isinstance(d, dict) else None


def _child(d: dict, kind: str):
    """(key, value) of the first plugin of ``kind`` among ``d``'s entries, or None."""
    for k, v in d.items():
        if _kind(v) == kind:
            return k, v
    return None


class Bench:
    """One loaded scene whose integrator and sampler are swapped per combination."""

    def __init__(self, scene, params: dict | None = None, res: int | None = None,
                 clock: str = "wall"):
        from gptrace.loader import load_dict
        from gptrace.readers.xml import load_xml
        from gptrace.scenes import resolve

        src = resolve(scene)
        self.source = src if isinstance(src, str) else "<dict>"
        d = copy.deepcopy(src) if isinstance(src, dict) else load_xml(src, **(params or {}))
        sensor = _child(d, "sensor")
        if sensor is None:
            d["sensor"] = sensor_d = {"type": "perspective"}
        else:
            sensor_d = sensor[1]
        film = _child(sensor_d, "film")
        film_d = film[1] if film else sensor_d.setdefault("film", {"type": "hdrfilm"})
        if res is not None:
            # Width ``res``, the height keeping the film's aspect ratio (Mitsuba's
            # defaults 768 x 576 where the file gives none).
            w, h = int(film_d.get("width", 768)), int(film_d.get("height", 576))
            film_d["width"], film_d["height"] = int(res), max(1, round(res * h / w))
        sampler = _child(sensor_d, "sampler")
        self.scene_sampler = {k: v for k, v in (sampler[1] if sampler else
                                                {"type": "independent"}).items()
                              if not k.startswith("__") and k != "sample_count"}
        integ = _child(d, "integrator")
        self.scene_integrator = ({k: v for k, v in integ[1].items() if not k.startswith("__")}
                                 if integ else {"type": "path"})
        self.scene = load_dict(d, source=self.source)
        self.size = tuple(self.scene.film.size)  # (W, H)
        self.params = dict(params or {})
        self.res = res
        if clock not in CLOCKS:
            raise ValueError(f"clock {clock!r} is not one of {', '.join(CLOCKS)}")
        self.clock = CLOCKS[clock]

    def use(self, integrator, sampler, spp: int) -> None:
        """Render next with ``integrator`` and ``sampler`` (specs), ``sample_count`` spp."""
        from gptrace.loader import load_plugin
        self.scene.integrator = load_plugin(spec_dict(integrator), "integrator")
        s = spec_dict(sampler)
        s.setdefault("sample_count", int(spp))
        self.scene.sampler = load_plugin(s, "sampler")
        self.scene.sampler.set_film_size(*self.size)

    def render(self, spp: int, seed: int):
        """(image, seconds on the bench's clock) of one :func:`gptrace.render.render`."""
        from gptrace.render import render
        t = self.clock()
        r = render(self.scene, spp=spp, seed=seed, min_passes=1)
        return np.asarray(r.image, np.float64), self.clock() - t

    def warm(self, spp: int) -> None:
        """Compile the kernels of a render of ``spp`` with the current combination (not
        timed): one of two spp, or of one, since a render of one spp per pixel compiles
        other kernels than one of more."""
        self.render(min(spp, 2), REF_SEED - 1)

    def trace(self, spp: int, seed: int):
        """Seconds on the bench's clock of ``spp`` samples per pixel with ``seed`` in
        :func:`gptrace.render.plan_passes`'s passes, without a result's extras (standard
        errors, the device's memory released): what the equal-time search measures."""
        from gptrace.render import Accumulator, PassSpec, plan_passes, trace_pass
        t = self.clock()
        names = list(getattr(self.scene.integrator, "aov_names", list)())
        acc = Accumulator(self.scene.film, 1 + (len(names) + 2) // 3)
        for n in plan_passes(*self.size, spp, min_passes=1):
            acc.add(trace_pass(self.scene, PassSpec(len(acc.passes), seed, n, acc.spp)))
        return self.clock() - t


def render_equal_spp(bench: Bench, integrator, sampler, spp: int, seed: int):
    """(image, seconds, spp, passes) of ``spp`` samples per pixel in one render
    (compilation excluded)."""
    bench.use(integrator, sampler, spp)
    bench.warm(spp)
    image, seconds = bench.render(spp, seed)
    return image, seconds, spp, 1


def complete_count(bench: Bench, integrator, sampler, spp: int) -> int:
    """The largest sample count of at most ``spp`` that the sampler takes as it is, one
    whole stratified set (``multijitter`` rounds a count up to ``n_x n_y``, ``zsobol``
    warns of one not a power of two); the bench then uses it."""
    def take(n):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            bench.use(integrator, sampler, n)
        return bench.scene.sampler.sample_count, bool(caught)

    # A rounding is monotonic and keeps a rounded count: bisect for the largest count
    # whose rounding is at most spp, then step down past the counts warned of.
    lo, hi = 1, max(1, int(spp))
    while lo < hi:
        mid = (lo + hi + 1) // 2
        lo, hi = (mid, hi) if take(mid)[0] <= spp else (lo, mid - 1)
    n, warned = take(lo)
    while warned and n > 1:
        n, warned = take(n - 1)
    return n


def render_equal_time(bench: Bench, integrator, sampler, budget: float, seed: int):
    """(image, seconds, spp, passes): one render of the largest whole sample set that
    fits ``budget`` seconds (compilation excluded); see the module docstring."""
    from gptrace.render import plan_passes
    # A rough rate from replayed passes of CALIBRATION_SPP bounds the search.
    complete_count(bench, integrator, sampler, CALIBRATION_SPP)
    bench.warm(CALIBRATION_SPP)
    bench.trace(CALIBRATION_SPP, seed)
    per_spp = max(min(bench.trace(CALIBRATION_SPP, seed) for _ in range(2)), 1e-9) \
        / CALIBRATION_SPP
    seconds = {}   # whole count -> seconds of its first pass plan (recorded, not replayed)

    def fits(n):
        c = complete_count(bench, integrator, sampler, n)
        if c not in seconds:
            bench.warm(c)
            seconds[c] = bench.trace(c, seed)
        return seconds[c] <= budget

    # Measured, not extrapolated: a sample's cost depends on the count (multijitter's
    # permutations have as many rounds as the count has bits). Its render's time grows
    # with the count, so bisect for the largest that fits.
    lo, hi = 1, max(2, 2 * int(budget / per_spp))
    while lo < hi:
        mid = (lo + hi + 1) // 2
        lo, hi = (mid, hi) if fits(mid) else (lo, mid - 1)
    n = complete_count(bench, integrator, sampler, lo)
    bench.warm(n)
    image, spent = bench.render(n, seed)
    return image, spent, n, len(plan_passes(*bench.size, n, min_passes=1))


# ---------------------------------------------------------------------- the reference
def reference_key(bench: Bench, integrator, spp: int) -> str:
    h = hashlib.sha256()
    if os.path.isfile(bench.source):
        h.update(os.path.abspath(bench.source).encode())
        with open(bench.source, "rb") as f:
            h.update(f.read())
    else:
        h.update(bench.source.encode())
    h.update(json.dumps({"params": {k: str(v) for k, v in sorted(bench.params.items())},
                         "size": bench.size, "integrator": spec_dict(integrator),
                         "spp": spp}, sort_keys=True, default=str).encode())
    return h.hexdigest()[:16]


def make_reference(bench: Bench, outdir: str, integrator=None, spp: int = DEFAULT_REF_SPP,
                   log=None):
    """(image, info): the cached reference for ``bench`` in ``outdir``, rendered (two
    halves of ``spp / 2`` with the ``sobol`` sampler) if it is not there yet."""
    from gptrace.image_io import write_exr
    from gptrace.readers.exr import read_exr
    if integrator is None:
        integrator = (bench.scene_integrator if bench.scene_integrator["type"] == "path"
                      else {"type": "path"})
    key = reference_key(bench, integrator, spp)
    path = os.path.join(outdir, f"reference-{key}.exr")
    meta = os.path.join(outdir, f"reference-{key}.json")
    if os.path.isfile(path) and os.path.isfile(meta):
        with open(meta) as f:
            info = json.load(f)
        ch = read_exr(path)
        return np.stack([ch[c] for c in "RGB"], -1).astype(np.float64), info
    half = max(1, spp // 2)
    if log:
        log(f"reference: {label(integrator)} at {2 * half} spp -> {path}")
    bench.use(integrator, "sobol", half)
    h1, t1 = bench.render(half, REF_SEED)
    h2, t2 = bench.render(half, REF_SEED + 1)
    image = (h1 + h2) / 2
    info = {"file": os.path.basename(path), "integrator": spec_dict(integrator),
            "sampler": "sobol", "spp": 2 * half, "seconds": t1 + t2,
            "rmse": math.sqrt(float(np.mean((h1 - h2) ** 2)) / 4)}
    write_exr(path, {c: image[..., i] for i, c in enumerate("RGB")})
    with open(meta, "w") as f:
        json.dump(info, f, indent=1)
    return image, info


def read_reference(path: str, size) -> np.ndarray:
    from gptrace.readers.exr import read_exr
    ch = read_exr(path)
    if not {"R", "G", "B"} <= set(ch):
        raise ValueError(f"--reference {path}: no R, G, B channels (has {', '.join(ch)})")
    image = np.stack([ch[c] for c in "RGB"], -1).astype(np.float64)
    if image.shape[:2] != (size[1], size[0]):
        raise ValueError(f"--reference {path}: {image.shape[1]}x{image.shape[0]} pixels, "
                         f"the renders have {size[0]}x{size[1]}")
    return image


# ---------------------------------------------------------------------- the comparison
def compare(scene, integrators, samplers=None, spp=(), seconds=(), reference=None,
            params=None, res=None, outdir="compare", ref_spp=DEFAULT_REF_SPP,
            ref_integrator=None, repeats=1, seed=0, clock="wall", log=None) -> dict:
    """Render, measure and write everything (see the module docstring); returns the
    record written to ``numbers.json``."""
    from gptrace.image_io import write_exr
    if not spp and not seconds:
        raise ValueError("give --spp, --seconds or both")
    os.makedirs(os.path.join(outdir, "images"), exist_ok=True)
    bench = Bench(scene, params, res, clock)
    samplers = list(samplers or [bench.scene_sampler])
    if reference is not None:
        ref = read_reference(reference, bench.size)
        ref_info = {"file": os.path.abspath(reference), "rmse": None}
    else:
        ref, ref_info = make_reference(bench, outdir, ref_integrator, ref_spp, log)
    ref_mse = ref_info["rmse"] ** 2 if ref_info.get("rmse") is not None else None
    budgets = [("spp", n) for n in spp] + [("time", s) for s in seconds]
    rows, images = [], {}
    for integ in integrators:
        for samp in samplers:
            for mode, b in budgets:
                mse, rel, secs, done, passes = [], [], [], [], []
                for r in range(repeats):
                    if mode == "spp":
                        out = render_equal_spp(bench, integ, samp, b, seed + r)
                    else:
                        out = render_equal_time(bench, integ, samp, b, seed + r)
                    img = out[0]
                    mse.append(float(np.mean((img - ref) ** 2)))
                    rel.append(relmse(img, ref))
                    secs.append(out[1]), done.append(out[2]), passes.append(out[3])
                    if r == 0:
                        images[(label(integ), label(samp), mode, b)] = img
                        name = f"{slug(label(integ))}-{slug(label(samp))}-{mode}{b:g}.exr"
                        write_exr(os.path.join(outdir, "images", name),
                                  {c: img[..., i] for i, c in enumerate("RGB")})
                m = float(np.mean(mse))
                row = {"integrator": label(integ), "sampler": label(samp), "mode": mode,
                       "budget": b, "spp": float(np.mean(done)),
                       "seconds": float(np.mean(secs)), "passes": float(np.mean(passes)),
                       "rmse": math.sqrt(m), "relmse": float(np.mean(rel)),
                       "rmse_corrected": (math.sqrt(max(0.0, m - ref_mse))
                                          if ref_mse is not None else None)}
                rows.append(row)
                if log:
                    log(f"{row['integrator']} / {row['sampler']} {mode} {b:g}: "
                        f"{row['spp']:g} spp, {row['seconds']:.2f} s, RMSE {row['rmse']:.4g}, "
                        f"relMSE {row['relmse']:.4g}")
    slopes = []
    for integ in integrators:
        for samp in samplers:
            for mode, x in (("spp", "spp"), ("time", "seconds")):
                sel = [r for r in rows if r["integrator"] == label(integ)
                       and r["sampler"] == label(samp) and r["mode"] == mode]
                if sel:
                    slopes.append({"integrator": label(integ), "sampler": label(samp),
                                   "mode": mode, "x": x,
                                   "slope": fit_slope([r[x] for r in sel],
                                                      [r["rmse"] for r in sel])})
    record = {"scene": bench.source, "params": {k: str(v) for k, v in bench.params.items()},
              "size": list(bench.size), "repeats": repeats, "seed": seed, "clock": clock,
              "reference": ref_info, "rows": rows, "slopes": slopes}
    write_numbers(record, outdir)
    write_grid(images, ref, budgets, outdir)
    write_plot(rows, slopes, ref_info.get("rmse"), outdir)
    return record


# ---------------------------------------------------------------------- outputs
def write_numbers(record: dict, outdir: str) -> None:
    with open(os.path.join(outdir, "numbers.json"), "w") as f:
        json.dump(record, f, indent=1)
    with open(os.path.join(outdir, "numbers.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        for row in record["rows"]:
            w.writerow({k: ("" if row[k] is None else row[k]) for k in CSV_FIELDS})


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
        cb = fig.colorbar(mappable, ax=axes[0, len(budgets):].tolist(),
                          orientation="horizontal", fraction=0.25, aspect=30)
        cb.ax.tick_params(labelsize=6)
        cb.ax.xaxis.set_label_position("top")
        cb.set_label("error: sqrt(mean_c (x - ref)^2 / (ref + 0.01)^2)", fontsize=7)
    # About one figure pixel per image pixel, but no fewer than text needs.
    dpi = min(max(W / cell, 80), 200)
    return _save(fig, os.path.join(outdir, "grid.png"), dpi=dpi, bbox_inches="tight")


def write_plot(rows: list, slopes: list, ref_rmse, outdir: str) -> str:
    """``convergence.png``: log-log RMSE against spp and against seconds, one line per
    combination, labelled with its fitted slope; the reference's own RMSE dashed."""
    plt = _pyplot()
    from matplotlib.ticker import NullFormatter, ScalarFormatter
    modes = [m for m in ("spp", "time") if any(r["mode"] == m for r in rows)]
    fig, axes = plt.subplots(1, len(modes), squeeze=False, figsize=(4.6 * len(modes), 3.6))
    for ax, mode in zip(axes[0], modes):
        x = "spp" if mode == "spp" else "seconds"
        for s in (s for s in slopes if s["mode"] == mode):
            sel = [r for r in rows if r["mode"] == mode and r["integrator"] == s["integrator"]
                   and r["sampler"] == s["sampler"]]
            slope = "n/a" if s["slope"] is None else f"{s['slope']:+.2f}"
            ax.loglog([r[x] for r in sel], [r["rmse"] for r in sel], "o-", ms=3,
                      label=f"{s['integrator']} / {s['sampler']}: slope {slope}")
        if ref_rmse:
            ax.axhline(ref_rmse, color="grey", ls="--", lw=0.8, label="reference's own RMSE")
        ax.set_xticks(sorted({r["budget"] for r in rows if r["mode"] == mode}))
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("samples per pixel" if mode == "spp" else "seconds (equal time)")
        ax.set_ylabel("RMSE")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    return _save(fig, os.path.join(outdir, "convergence.png"))


# ---------------------------------------------------------------------- command line
def add_compare_parser(subparsers):
    """Add the ``compare`` subcommand to the ``gptrace`` command's subparsers."""
    c = subparsers.add_parser("compare", help=HELP, description=DESCRIPTION)
    c.add_argument("scene", help="scene XML file or built-in scene name")
    c.add_argument("--integrators", required=True, metavar="LIST",
                   help='comma-separated integrators: type names or JSON dicts such as '
                        '\'{"type": "path", "mis": "balance"}\'')
    c.add_argument("--samplers", default=None, metavar="LIST",
                   help="comma-separated samplers (names or JSON dicts; default: the "
                        "scene's); sample_count is set to each spp")
    c.add_argument("--spp", default=None, metavar="N,N,...", help="equal-spp budgets")
    c.add_argument("--seconds", default=None, metavar="S,S,...",
                   help="equal-time budgets in seconds (compilation excluded)")
    c.add_argument("--reference", default=None, metavar="EXR",
                   help="reference image (default: rendered with path and cached in -o)")
    c.add_argument("--ref-spp", type=int, default=DEFAULT_REF_SPP,
                   help=f"spp of a rendered reference (default {DEFAULT_REF_SPP})")
    c.add_argument("--ref-integrator", default=None, metavar="SPEC",
                   help="integrator of a rendered reference (default: the scene's if it "
                        "is path, else path)")
    c.add_argument("--repeats", type=int, default=1,
                   help="independent renders per figure; their MSE is averaged (default 1)")
    c.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    c.add_argument("--clock", choices=sorted(CLOCKS), default="wall",
                   help="seconds of --seconds and of the figures: wall (elapsed, default) or "
                        "cpu (CPU time of all threads: steady on a shared machine)")
    from gptrace.cli import add_define_argument
    add_define_argument(c)
    c.add_argument("--res", type=int, default=None,
                   help="film width in pixels (the height keeps the aspect ratio)")
    c.add_argument("-o", "--output", default="compare", help="output folder (default ./compare)")
    c.set_defaults(func=cmd_compare)
    return c


def cmd_compare(args) -> int:
    from gptrace.cli import _parse_defines, _resolve_scene
    from gptrace.errors import SceneError

    def fail(message):
        print(f"gptrace compare: error: {message}", file=sys.stderr)
        return 2

    try:
        integrators = parse_specs(args.integrators, "--integrators")
        samplers = parse_specs(args.samplers, "--samplers") if args.samplers else None
        ref_integ = parse_specs(args.ref_integrator, "--ref-integrator")[0] \
            if args.ref_integrator else None
        spp = parse_numbers(args.spp, int, "--spp") if args.spp else []
        seconds = parse_numbers(args.seconds, float, "--seconds") if args.seconds else []
        if not spp and not seconds:
            return fail("give --spp, --seconds or both")
        if args.repeats < 1 or args.ref_spp < 2:
            return fail("--repeats must be >= 1 and --ref-spp >= 2")
        if args.res is not None and args.res < 1:
            return fail(f"--res must be >= 1 (got {args.res})")
    except ValueError as e:
        return fail(e)
    log = lambda s: print(s, file=sys.stderr)  # noqa: E731
    t0 = time.perf_counter()
    try:
        record = compare(str(_resolve_scene(args.scene)), integrators, samplers, spp, seconds,
                         args.reference, _parse_defines(args.define), args.res, args.output,
                         args.ref_spp, ref_integ, args.repeats, args.seed, args.clock, log)
    except (SceneError, FileNotFoundError, ValueError) as e:
        return fail(e)
    log(f"{len(record['rows'])} figures in {time.perf_counter() - t0:.1f} s -> "
        f"{args.output}/numbers.json, numbers.csv, grid.png, convergence.png")
    return 0
