"""Write what a validation found: JSON, EXR, PNG and HTML pages.

Per scene (``<outdir>/<name>/``): ``result.json`` (every figure and the per-block t, p
and rejection maps), ``<renderer>.exr`` for each side (mean over passes as ``R, G, B``
and its standard error as ``stderr.R, ...``), PNG previews of both means at the same
exposure, their difference and the per-block t map (both in a blue–white–red diverging
colormap), two matplotlib figures (:func:`plot_images`: the means, difference and t map
with colour bars; :func:`plot_t_statistics`: a QQ plot and a histogram of the block
statistics against their null distribution), and ``report.html``. :func:`write_index`
writes ``summary.json`` and ``index.html``, a table of every scene's verdict and the
biases it could detect.

The block statistics are shown as normal scores z = sign(t) Φ⁻¹(1 − p/2) of their
two-sided Welch p-values: under the null hypothesis each is standard normal whatever
its degrees of freedom, so one QQ line and one density fit all blocks.
"""
from __future__ import annotations

import html
import json
import math
import os
import platform
import time
from pathlib import Path

import numpy as np

from gptrace.image_io import preview_8bit, write_exr, write_png

PNG_MIN_SIZE = 256  # previews are enlarged (nearest neighbour) to at least this width


def diverging(x: np.ndarray, scale: float) -> np.ndarray:
    """Blue (−scale) – white (0) – red (+scale) colours for ``x``, as (…, 3) uint8."""
    s = np.clip(np.nan_to_num(np.asarray(x, np.float64)) / max(scale, 1e-300), -1.0, 1.0)
    pos, neg = np.clip(s, 0, 1)[..., None], np.clip(-s, 0, 1)[..., None]
    white = np.ones(s.shape + (3,))
    red, blue = np.array([0.70, 0.09, 0.17]), np.array([0.13, 0.40, 0.67])
    rgb = white * (1 - pos - neg) + red * pos + blue * neg
    return np.round(rgb * 255).astype(np.uint8)


def _enlarge(img: np.ndarray, width: int) -> np.ndarray:
    f = max(1, int(math.ceil(PNG_MIN_SIZE / max(width, 1))))
    return np.repeat(np.repeat(img, f, axis=0), f, axis=1)


def _exposure(mean: np.ndarray) -> float:
    """Exposure (in stops) that maps the 99th percentile of ``mean`` to 1."""
    q = float(np.percentile(np.nan_to_num(mean), 99))
    return -math.log2(q) if q > 0 else 0.0


def machine() -> str:
    return f"{platform.machine()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def write_scene(v, outdir) -> dict:
    """Write one :class:`~gptrace.validation.validate.Validation`; returns its record."""
    out = Path(outdir) / v.name.replace("/", "_")
    out.mkdir(parents=True, exist_ok=True)
    rec = v.record()
    c = v.comparison
    W = v.a.images.shape[2]
    files = {}
    ma, mb = v.a.mean, v.b.mean
    ea, eb = v.a.stderr, v.b.stderr
    for side, m, e, tag in ((v.a, ma, ea, "a"), (v.b, mb, eb, "b")):
        name = f"{tag}-{side.renderer}.exr"
        ch = {k: m[..., i] for i, k in enumerate("RGB")}
        ch.update({f"stderr.{k}": e[..., i] for i, k in enumerate("RGB")})
        write_exr(out / name, ch)
        files[f"exr_{tag}"] = name
    exposure = _exposure(mb)
    for tag, m in (("a", ma), ("b", mb)):
        name = f"{tag}-mean.png"
        write_png(out / name, _enlarge(preview_8bit(m, exposure), W))
        files[f"png_{tag}"] = name
    diff = (ma - mb).mean(-1)
    dscale = float(np.percentile(np.abs(diff), 99)) or 1.0
    write_png(out / "difference.png", _enlarge(diverging(diff, dscale), W))
    files["png_difference"] = "difference.png"
    # Per-block t (largest |t| over channels, with its sign) painted over the pixels.
    t = np.nan_to_num(c.t_map, posinf=1e9, neginf=-1e9)
    pick = np.take_along_axis(t, np.abs(t).argmax(-1)[..., None], -1)[..., 0]
    from .compare import block_edges
    H = v.a.images.shape[1]
    ey, ex = block_edges(H, c.block), block_edges(W, c.block)
    tpix = np.zeros((H, W))
    for i in range(len(ey) - 1):
        for j in range(len(ex) - 1):
            tpix[ey[i]:ey[i + 1], ex[j]:ex[j + 1]] = pick[i, j]
    tscale = max(4.0, float(np.abs(pick).max()) if np.isfinite(pick).all() else 4.0)
    write_png(out / "t-map.png", _enlarge(diverging(tpix, tscale), W))
    files["png_t"] = "t-map.png"
    try:
        import matplotlib
    except ImportError:  # the validation extra brings it; without it, no figures
        matplotlib = None
    if matplotlib is not None:
        plot_images(out / "figure-images.png", v, preview=(_preview(ma, exposure),
                    _preview(mb, exposure)), diff=diff, dscale=dscale, tpix=tpix,
                    tscale=tscale)
        plot_t_statistics(out / "figure-t.png", c)
        files["fig_images"], files["fig_t"] = "figure-images.png", "figure-t.png"
    rec["files"] = files
    rec["diff_scale"] = dscale
    rec["t_scale"] = tscale
    (out / "result.json").write_text(json.dumps(rec, indent=1))
    (out / "report.html").write_text(_scene_html(rec, v))
    rec["dir"] = out.name
    return rec


def _preview(mean: np.ndarray, exposure: float) -> np.ndarray:
    return preview_8bit(mean, exposure)


def z_scores(c) -> np.ndarray:
    """Normal scores of the block tests of comparison ``c`` (module docstring), finite."""
    from scipy.stats import norm
    t = np.nan_to_num(np.asarray(c.t_map, np.float64))
    z = np.sign(t) * norm.isf(np.asarray(c.p_map, np.float64) / 2)
    return np.clip(np.nan_to_num(z, posinf=40.0, neginf=-40.0), -40.0, 40.0).ravel()


def _figure(width: float, height: float):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt, plt.figure(figsize=(width, height), dpi=100)


def plot_images(path, v, preview, diff, dscale, tpix, tscale) -> None:
    """Both means, their difference (mean over channels) and the per-block t, with
    colour bars, side by side."""
    plt, fig = _figure(13, 3.4)
    c = v.comparison
    panels = ((preview[0], f"{v.a.renderer} (under test)", None),
              (preview[1], f"{v.b.renderer} (reference)", None),
              (diff, "difference a − b (mean of RGB)", dscale),
              (tpix, f"block t (largest |t| of RGB), max {c.max_abs_t:.2f}", tscale))
    for i, (img, title, scale) in enumerate(panels):
        ax = fig.add_subplot(1, 4, i + 1)
        if scale is None:
            ax.imshow(img, interpolation="nearest")
        else:
            im = ax.imshow(img, cmap="RdBu_r", vmin=-scale, vmax=scale,
                           interpolation="nearest")
            fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04)
        ax.set_title(title, fontsize=9)
        ax.set_xticks([]), ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_t_statistics(path, c) -> None:
    """QQ plot of the block normal scores against the standard normal, with Holm's
    first critical value, and their histogram under the standard normal density."""
    from scipy.stats import norm
    z = np.sort(z_scores(c))
    m = z.size
    theory = norm.ppf((np.arange(1, m + 1) - 0.5) / m)
    crit = float(norm.isf(c.alpha / 2 / m / 2))   # Holm's first step at α/2 over m tests
    plt, fig = _figure(9, 3.6)
    ax = fig.add_subplot(1, 2, 1)
    ax.plot(theory, z, ".", ms=3)
    lim = max(4.0, float(np.abs(z).max()) if m else 4.0, crit) * 1.05
    ax.plot([-lim, lim], [-lim, lim], "k-", lw=0.8, label="null: z ~ N(0, 1)")
    for s in (-crit, crit):
        ax.axhline(s, color="C3", lw=0.8, ls="--")
    ax.plot([], [], color="C3", lw=0.8, ls="--", label=f"rejection, |z| > {crit:.2f}")
    ax.set_xlim(-lim, lim), ax.set_ylim(-lim, lim)
    ax.set_xlabel("standard normal quantile"), ax.set_ylabel("block z (sorted)")
    ax.set_title(f"QQ plot, {m} block tests", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    ax = fig.add_subplot(1, 2, 2)
    bins = np.linspace(-lim, lim, 41)
    ax.hist(z, bins=bins, density=True, alpha=0.6, label="block z")
    x = np.linspace(-lim, lim, 400)
    ax.plot(x, norm.pdf(x), "k-", lw=0.8, label="N(0, 1)")
    ax.set_xlabel("z"), ax.set_title("histogram of the block statistics", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _fmt(x, digits=4):
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return html.escape(str(x))


def _percent(x, spec: str) -> str:
    """``x`` as a percentage, or as it is where the record holds no number (a channel
    whose mean is 0 has no relative difference)."""
    return format(x, spec) if isinstance(x, (int, float)) else html.escape(str(x))


def _scene_html(rec: dict, v) -> str:
    f = rec["files"]
    verdict = rec["verdict"]
    seq = rec.get("sequential")
    det = rec["detectable"]
    rows = [("verdict", verdict + (f" ({seq['reason']})" if seq else "")),
            ("p-value", rec["p_value"]),
            ("relative difference of image means", f"{rec['rel_diff']:+.4%} ± {rec['rel_ci99']:.4%} (99% CI)"),
            ("detectable relative bias (99% CI half-width)",
             f"image mean ±{_percent(det['image_mean'], '.3%')}, median block "
             f"±{_percent(det['median_block'], '.3%')}"),
            ("per channel", ", ".join(f"{c} {_percent(d, '+.3%')} ± {_percent(e, '.3%')}"
                                      for c, d, e in zip("RGB", rec["rel_diff_rgb"],
                                                         rec["rel_ci99_rgb"]))),
            ("image-mean test", f"t = {rec['t_image']:.3f}, dof = {rec['dof_image']:.1f}, p = {rec['p_image']:.4g}"),
            ("blocks", f"{rec['blocks'][0]} × {rec['blocks'][1]} of {rec['block']} px, {rec['tests']} tests"),
            ("rejected blocks (Holm, α/2)", rec["rejected_blocks"]),
            ("largest |t|", f"{rec['max_abs_t']:.3f} at block {rec['max_t_where']}"),
            ("compared", f"{v.a.renderer} (under test) against {v.b.renderer} "
                         f"(reference: {rec['settings'].get('reference')})"),
            ("settings", json.dumps(rec["settings"])),
            ("seconds", json.dumps(rec["seconds"]))]
    ratio = rec["settings"].get("candidate_variance_ratio")
    if ratio is not None:
        rows.insert(-2, ("the candidate's own variance layer / the measured pass variance",
                         f"{ratio:.3g} (1 where its error estimate is right; not used "
                         "in the verdict)"))
    if seq:
        rows.insert(2, ("looks (passes per side: image mean, median block, p, level)",
                        "; ".join(f"{x['passes']}: ±{x['mean_ci99']:.3%}, ±{x['block_ci99']:.3%}, "
                                  f"p = {x['p_value']:.3g}, {x['level']:.2g}"
                                  for x in seq["looks"])))
    table = "\n".join(f"<tr><th>{html.escape(k)}</th><td>{_fmt(val)}</td></tr>" for k, val in rows)
    figures = "".join(f'<p><img src="{f[k]}" style="image-rendering:auto"></p>'
                      for k in ("fig_images", "fig_t") if k in f)
    return f"""<!doctype html><html><head><meta charset="utf-8"><title>{html.escape(rec['name'])}</title>
<style>body{{font-family:sans-serif}} img{{image-rendering:pixelated;margin:4px}}
th{{text-align:left;padding-right:1em}} figure{{display:inline-block;margin:0}}</style></head><body>
<h1>{html.escape(rec['name'])}: {verdict}</h1>
<figure><img src="{f['png_a']}"><figcaption>{html.escape(v.a.renderer)} (under test)</figcaption></figure>
<figure><img src="{f['png_b']}"><figcaption>{html.escape(v.b.renderer)} (reference)</figcaption></figure>
<figure><img src="{f['png_difference']}"><figcaption>difference, ±{rec['diff_scale']:.3g}</figcaption></figure>
<figure><img src="{f['png_t']}"><figcaption>block t, ±{rec['t_scale']:.3g}</figcaption></figure>
{figures}
<table>{table}</table></body></html>
"""


_VERDICT_STYLE = {"PASS": "color:#1a7f37", "FAIL": "color:#b3141b;font-weight:bold",
                  "INCONCLUSIVE": "color:#9a6700;font-weight:bold"}


def _index_row(r: dict) -> str:
    name = html.escape(r["name"])
    if r.get("skipped") or r.get("error"):
        what = "skipped" if r.get("skipped") else "error"
        return (f"<tr><td></td><td>{name}</td><td colspan=8>{what}: "
                f"{html.escape(r[what])}</td></tr>")
    link = f'<a href="{r["dir"]}/report.html">{name}</a>' if "dir" in r else name
    thumb = (f'<img src="{r["dir"]}/{r["files"]["png_a"]}" width=48>'
             if "dir" in r and "files" in r else "")
    verdict = r.get("verdict") or ("PASS" if r["passed"] else "FAIL")
    note = ""
    if r.get("known_issue") and verdict != "PASS":
        verdict, note = verdict + " (known issue)", f'<br><small>{html.escape(r["known_issue"])}</small>'
    det = r.get("detectable", {})
    st = r["settings"]
    seq = r.get("sequential")
    why = f"<br><small>{html.escape(seq['reason'])}</small>" if seq else ""
    return (f"<tr><td>{thumb}</td><td>{link}</td>"
            f"<td style=\"{_VERDICT_STYLE.get(verdict.split()[0], '')}\">{verdict}{why}{note}</td>"
            f"<td>±{_percent(det.get('image_mean', r['rel_ci99']), '.2%')}</td>"
            f"<td>±{_percent(det.get('median_block', '—'), '.2%')}</td>"
            f"<td>{r['rel_diff']:+.3%} ± {r['rel_ci99']:.3%}</td><td>{r['p_value']:.3g}</td>"
            f"<td>{r['max_abs_t']:.2f}</td><td>{r['rejected_blocks']}/{r['tests'] // 3}</td>"
            f"<td>{st['size'][0]}×{st['size'][1]}, {st['passes']}×{st['spp']} spp, "
            f"{r['seconds']['total']:.0f} s</td></tr>")


def write_index(records: list[dict], outdir, meta: dict | None = None) -> Path:
    """``summary.json`` and ``index.html`` for a list of scene records: one row per scene
    with its verdict, the relative biases it could detect (99% CI half-widths of the
    image mean and of the median block test), the measured difference and the
    settings."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    meta = {"date": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "machine": machine(), **(meta or {})}
    slim = [{k: r[k] for k in r if k != "maps"} for r in records]
    (out / "summary.json").write_text(json.dumps({"meta": meta, "scenes": slim}, indent=1))
    counts: dict[str, int] = {}
    for r in records:
        v = "skipped" if r.get("skipped") else "error" if r.get("error") else (
            r.get("verdict") or ("PASS" if r["passed"] else "FAIL"))
        if r.get("known_issue") and v == "FAIL":
            v = "FAIL (known issue)"
        counts[v] = counts.get(v, 0) + 1
    tally = ", ".join(f"{n} {k}" for k, n in sorted(counts.items()))
    about = "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(val))}</td></tr>"
                    for k, val in meta.items())
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>gptrace validation</title>
<style>body{{font-family:sans-serif}} td,th{{padding:2px 8px;text-align:left;vertical-align:top}}
img{{image-rendering:pixelated}} tr:nth-child(even){{background:#f4f4f4}}</style></head><body>
<h1>gptrace validation</h1><p>{len(records)} scenes: {html.escape(tally)}</p>
<table>{about}</table>
<p>Detectable bias: the 99% confidence-interval half-width of the relative difference,
for the whole-image mean and for the median block test, the resolution of the run: a
bias much smaller cannot be told from noise, one about twice as large is usually
rejected.</p>
<table><tr><th></th><th>scene</th><th>verdict</th><th>detectable: image mean</th>
<th>detectable: median block</th><th>rel. difference of image means (99% CI)</th><th>p</th>
<th>max |t|</th><th>rejected blocks</th><th>film, passes × spp, time</th></tr>
{''.join(_index_row(r) for r in records)}</table></body></html>
"""
    (out / "index.html").write_text(page)
    return out / "index.html"
