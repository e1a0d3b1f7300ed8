"""``gptrace info SCENE``: what a scene holds, read without rendering it.

The scene file is parsed into its dict (:mod:`gptrace.readers.xml`) and summarised:
the plugins it uses with their counts, the plugins gptrace does not support yet (with
file:line, from :func:`gptrace.loader.unsupported_plugins`), the triangle count (an
instance counts its shapegroup's triangles, as rendered) and world-space bounding box of
the shapes gptrace can build, and the camera. Shapes and the
sensor are built one by one, so a scene that gptrace cannot render is still described;
a plugin that fails to build is listed with its error.
"""
from __future__ import annotations

import json
import sys
from collections import Counter

import numpy as np

from gptrace.errors import SceneError


def _plugins(scene: dict):
    """(key, dict) of every plugin dict in ``scene``, depth first, values excluded."""
    from gptrace.properties import VALUE_TYPES

    def visit(d: dict, key: str):
        if d.get("type") not in VALUE_TYPES:
            yield key, d
        for k, v in d.items():
            if isinstance(v, dict) and "type" in v and not k.startswith("__"):
                yield from visit(v, k)

    for k, v in scene.items():
        if isinstance(v, dict) and "type" in v and not k.startswith("__"):
            yield from visit(v, k)


def _kind(d: dict) -> str:
    from gptrace import registry
    return d.get("__tag__") or registry.kind_of(d.get("type")) or "plugin"


def _supported(d: dict) -> bool:
    from gptrace import registry
    kind = _kind(d)
    return kind in registry.KINDS and registry.plugin_class(kind, d.get("type")) is not None


def _camera(d: dict, sensor=None) -> dict:
    """The camera of sensor dict ``d``: from the built ``sensor`` where gptrace supports
    it, else from the dict's own entries (local +z is the viewing direction)."""
    from gptrace.core.transform import Transform
    if sensor is not None:   # a meter or a batch has no transform or field of view
        m, fov = getattr(sensor, "to_world", np.eye(4)), getattr(sensor, "fov_x", None)
        axis, film = "x", [sensor.width, sensor.height]
    else:
        try:
            m = Transform.coerce(d["to_world"]).matrix if "to_world" in d else np.eye(4)
        except Exception:
            m = np.eye(4)
        fov, axis = d.get("fov"), d.get("fov_axis", "x")
        fov = float(fov) if isinstance(fov, (int, float)) else None
        film = next(([v.get("width", 768), v.get("height", 576)] for v in d.values()
                     if isinstance(v, dict) and _kind(v) == "film"), [768, 576])
    m = np.asarray(m, np.float64)
    return {"type": d.get("type"), "position": m[:3, 3].tolist(),
            "direction": m[:3, 2].tolist(), "up": m[:3, 1].tolist(), "fov": fov,
            "fov_axis": axis, "film": film}


def describe(scene: dict, source: str) -> dict:
    """The summary of the module docstring, as a JSON-ready dict."""
    from gptrace.loader import unsupported_plugins
    from gptrace.properties import SceneContext

    counts = Counter(f"{_kind(d)} {d.get('type')}" for _, d in _plugins(scene))
    missing = unsupported_plugins(scene, source)
    ctx = SceneContext(scene, source)
    triangles, analytic, lower, upper, errors = 0, 0, [], [], []
    camera = None
    for key, d in scene.items():
        if not isinstance(d, dict) or "type" not in d or key.startswith("__"):
            continue
        kind = _kind(d)
        if kind not in ("shape", "sensor"):
            continue
        if not _supported(d):  # listed as unsupported
            if kind == "sensor":
                camera = _camera(d)
            continue
        try:
            if d.get("type") == "shapegroup":   # built once, placed by its instances
                from gptrace.shapes.shapegroup import shared_group
                shared_group(ctx, key, d)
                continue
            obj = ctx.build(d, kind, key)
        except SceneError as e:
            errors.append(str(e))
            continue
        if kind == "sensor":
            camera = _camera(d, obj)
            continue
        # An instance counts its group's shapes, as rendered.
        for shape in (obj.group.shapes if getattr(obj, "is_instance", False) else
                      obj.shapes if getattr(obj, "is_merge", False) else [obj]):
            if shape.is_mesh:
                triangles += shape.data.face_count
            else:
                analytic += 1
        lo, hi = obj.bbox()
        lower.append(lo)
        upper.append(hi)
    bbox = ([np.min(lower, 0).tolist(), np.max(upper, 0).tolist()] if lower else None)
    return {"scene": source, "plugins": dict(sorted(counts.items())), "unsupported": missing,
            "triangles": triangles, "analytic_shapes": analytic, "bbox": bbox,
            "camera": camera, "errors": errors}


def _vec(v) -> str:
    return "(" + ", ".join(f"{x:.4g}" for x in v) + ")"


def report(info: dict) -> str:
    lines = [f"{info['scene']}:", "  plugins:"]
    lines += [f"    {n:>4}  {name}" for name, n in info["plugins"].items()]
    lines.append(f"  triangles: {info['triangles']}, analytic shapes: {info['analytic_shapes']}")
    if info["bbox"]:
        lines.append(f"  bounding box: {_vec(info['bbox'][0])} to {_vec(info['bbox'][1])}")
    c = info["camera"]
    if c:
        fov = "?" if c["fov"] is None else f"{c['fov']:.4g}"
        lines.append(f"  camera: {c['type']} at {_vec(c['position'])}, looking along "
                     f"{_vec(c['direction'])}, up {_vec(c['up'])}, fov {fov} deg along "
                     f"{c['fov_axis']}, film {c['film'][0]}x{c['film'][1]}")
    if info["unsupported"]:
        lines.append("  not supported by gptrace yet:")
        lines += [f"    {m}" for m in info["unsupported"]]
    if info["errors"]:
        lines.append("  could not be built:")
        lines += [f"    {e}" for e in info["errors"]]
    return "\n".join(lines)


def cmd_info(args) -> int:
    from gptrace.cli import _parse_defines, _resolve_scene
    from gptrace.readers.xml import load_xml

    path = str(_resolve_scene(args.scene))
    try:
        scene = load_xml(path, **_parse_defines(args.define))
    except SceneError as e:
        print(f"gptrace: error: {e}", file=sys.stderr)
        return 2
    info = describe(scene, path)
    print(json.dumps(info) if args.json else report(info))
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "info", help="what a scene holds: plugins, triangles, bounds, camera, unsupported",
        description="Describe a Mitsuba 3 XML scene without rendering it, also one that "
                    "gptrace cannot render: its plugins and their counts, the triangle "
                    "count, the bounding box, the camera, and what gptrace does not "
                    "support yet (file:line).")
    p.add_argument("scene", help="scene XML file, or the name of a built-in scene")
    from gptrace.cli import add_define_argument
    add_define_argument(p)
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.set_defaults(func=cmd_info)
