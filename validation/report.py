"""Write what a validation found: JSON, EXR, PNG and one HTML page.

Per scene (``<outdir>/<name>/``): ``result.json`` (every figure and the per-block t, p
and rejection maps), ``<renderer>.exr`` for each side (mean over passes as ``R, G, B``
and its standard error as ``stderr.R, ...``), PNG previews of both means at the same
exposure, their difference and the per-block t map (both in a blue–white–red diverging
colormap), and ``report.html``. :func:`write_index` writes a suite's ``summary.json``
and ``index.html``.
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
    """Write one :class:`~gptrace.validation.run.Validation`; returns its record."""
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
    rec["files"] = files
    rec["diff_scale"] = dscale
    rec["t_scale"] = tscale
    (out / "result.json").write_text(json.dumps(rec, indent=1))
    (out / "report.html").write_text(_scene_html(rec, v))
    rec["dir"] = out.name
    return rec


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
    verdict = "PASS" if rec["passed"] else "FAIL"
    rows = [("verdict", verdict), ("p-value", rec["p_value"]),
            ("relative difference of image means", f"{rec['rel_diff']:+.4%} ± {rec['rel_ci99']:.4%} (99% CI)"),
            ("smallest detectable relative bias (99% CI half-width)", f"{rec['rel_ci99']:.4%}"),
            ("per channel", ", ".join(f"{c} {_percent(d, '+.3%')} ± {_percent(e, '.3%')}"
                                      for c, d, e in zip("RGB", rec["rel_diff_rgb"],
                                                         rec["rel_ci99_rgb"]))),
            ("image-mean test", f"t = {rec['t_image']:.3f}, dof = {rec['dof_image']:.1f}, p = {rec['p_image']:.4g}"),
            ("blocks", f"{rec['blocks'][0]} × {rec['blocks'][1]} of {rec['block']} px, {rec['tests']} tests"),
            ("rejected blocks (Holm, α/2)", rec["rejected_blocks"]),
            ("largest |t|", f"{rec['max_abs_t']:.3f} at block {rec['max_t_where']}"),
            ("settings", json.dumps(rec["settings"])),
            ("seconds", json.dumps(rec["seconds"]))]
    table = "\n".join(f"<tr><th>{html.escape(k)}</th><td>{_fmt(val)}</td></tr>" for k, val in rows)
    return f"""<!doctype html><html><head><meta charset="utf-8"><title>{html.escape(rec['name'])}</title>
<style>body{{font-family:sans-serif}} img{{image-rendering:pixelated;margin:4px}}
th{{text-align:left;padding-right:1em}} figure{{display:inline-block;margin:0}}</style></head><body>
<h1>{html.escape(rec['name'])}: {verdict}</h1>
<figure><img src="{f['png_a']}"><figcaption>{html.escape(v.a.renderer)} (under test)</figcaption></figure>
<figure><img src="{f['png_b']}"><figcaption>{html.escape(v.b.renderer)} (reference)</figcaption></figure>
<figure><img src="{f['png_difference']}"><figcaption>difference, ±{rec['diff_scale']:.3g}</figcaption></figure>
<figure><img src="{f['png_t']}"><figcaption>block t, ±{rec['t_scale']:.3g}</figcaption></figure>
<table>{table}</table></body></html>
"""


def write_index(records: list[dict], outdir, meta: dict | None = None) -> Path:
    """``summary.json`` and ``index.html`` for a list of scene records."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    meta = {"date": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "machine": machine(), **(meta or {})}
    slim = [{k: r[k] for k in r if k != "maps"} for r in records]
    (out / "summary.json").write_text(json.dumps({"meta": meta, "scenes": slim}, indent=1))
    rows = []
    for r in records:
        if r.get("skipped"):
            rows.append(f"<tr><td>{html.escape(r['name'])}</td><td colspan=7>skipped: "
                        f"{html.escape(r['skipped'])}</td></tr>")
            continue
        link = f'<a href="{r["dir"]}/report.html">{html.escape(r["name"])}</a>' if "dir" in r \
            else html.escape(r["name"])
        rows.append(
            f"<tr><td>{link}</td><td>{'PASS' if r['passed'] else '<b>FAIL</b>'}</td>"
            f"<td>{r['p_value']:.3g}</td><td>{r['rel_diff']:+.3%} ± {r['rel_ci99']:.3%}</td>"
            f"<td>{r['max_abs_t']:.2f}</td><td>{r['rejected_blocks']}/{r['tests'] // 3}</td>"
            f"<td>{r['settings']['size'][0]}×{r['settings']['size'][1]}, {r['settings']['passes']}×"
            f"{r['settings']['spp']} spp</td></tr>")
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>gptrace validation</title>
<style>body{{font-family:sans-serif}} td,th{{padding:2px 8px}}</style></head><body>
<h1>gptrace validation</h1><p>{html.escape(json.dumps(meta))}</p>
<table><tr><th>scene</th><th>verdict</th><th>p</th><th>rel. difference (99% CI)</th>
<th>max |t|</th><th>rejected blocks</th><th>settings</th></tr>
{''.join(rows)}</table></body></html>
"""
    (out / "index.html").write_text(page)
    return out / "index.html"
