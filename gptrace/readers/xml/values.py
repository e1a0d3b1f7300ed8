"""Property elements (``<float>``, ``<point>``, ``<rgb>``, ``<spectrum>``...) and ``<transform>``
to Python values."""
from __future__ import annotations

import math
import re
from typing import Callable

import numpy as np

from ...core.transform import Transform, look_at, rotate, scale, translate
from ...errors import SceneError
from ...core.spectrum import parse_spectrum_string
from .tree import Node, SceneFile, check_attrs, fail

_FLOAT_RE = re.compile(
    r"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf(?:inity)?|nan)", re.IGNORECASE)
_INT_RE = re.compile(r"-?\d+")
_TOKEN_SPLIT_RE = re.compile(r"[,\s]+")


def _tokens(s: str) -> list[str]:
    return [t for t in _TOKEN_SPLIT_RE.split(s.strip()) if t]


def _number(s: str) -> float:
    # Python's float() also takes "1_000" and padding, which scene files do not.
    if not _FLOAT_RE.fullmatch(s):
        raise ValueError(f"could not convert string to float: {s!r}")
    return float(s)


def parse_float(f: SceneFile, node: Node, s: str, what="floating point value") -> float:
    s2 = s.strip()
    if not _FLOAT_RE.fullmatch(s2):
        fail(f, node, f'could not parse {what} "{s}"')
    return float(s2)


def floats(f: SceneFile, node: Node, s: str, counts, what) -> list[float]:
    toks = _tokens(s)
    if len(toks) not in counts:
        want = " or ".join(str(c) for c in counts)
        fail(f, node, f"{what} needs {want} values, got {len(toks)}: \"{s}\"")
    return [parse_float(f, node, t) for t in toks]


def expand_xyz(f: SceneFile, node: Node, default: float) -> np.ndarray:
    """x/y/z attributes (missing ones = ``default``), or ``value`` with 1 or 3 numbers."""
    a = node.attrs
    if "value" in a:
        if any(k in a for k in "xyz"):
            fail(f, node, 'cannot mix "value" with "x"/"y"/"z" attributes')
        v = floats(f, node, a["value"], (1, 3), "value")
        return np.array(v * 3 if len(v) == 1 else v)
    return np.array([parse_float(f, node, a[k]) if k in a else default for k in "xyz"])


def spectrum_value(f: SceneFile, node: Node, s: str):
    """A constant (float) or ``[(wavelength, value), ...]`` from ``<spectrum value="...">``."""
    try:
        v = parse_spectrum_string(s, number=_number)
    except ValueError as e:
        problem = str(e)
    else:
        return v if isinstance(v, float) else list(zip(v[0].tolist(), v[1].tolist()))
    fail(f, node, problem)


def property_value(f: SceneFile, node: Node):
    """The value of a property element; a spectrum's ``filename`` is kept as written."""
    tag, a = node.tag, node.attrs
    if tag in ("point", "vector"):
        v = expand_xyz(f, node, default=math.nan)
        check_attrs(f, node, ["name"], ["value", "x", "y", "z"])
        if "value" not in a and not all(k in a for k in "xyz"):
            missing = next(k for k in "xyz" if k not in a)
            fail(f, node, f'missing required attribute "{missing}"')
        return [float(x) for x in v]
    if tag == "spectrum":
        check_attrs(f, node, ["name"], ["value", "filename"])
        if bool(a.get("value")) == bool(a.get("filename")):
            fail(f, node, '<spectrum> needs either "value" or "filename" (not both)')
        if a.get("filename"):
            return {"type": "spectrum", "filename": a["filename"]}
        return {"type": "spectrum", "value": spectrum_value(f, node, a["value"])}
    check_attrs(f, node, ["name", "value"])
    s = a["value"]
    if tag == "float":
        return parse_float(f, node, s)
    if tag == "integer":
        if not _INT_RE.fullmatch(s.strip()):
            fail(f, node, f'could not parse integer value "{s}"')
        return int(s.strip())
    if tag == "boolean":
        if s.lower() not in ("true", "false"):
            fail(f, node, f'could not parse boolean value "{s}" (must be "true" or "false")')
        return s.lower() == "true"
    if tag == "rgb":
        v = floats(f, node, s, (1, 3), "<rgb>")
        return {"type": "rgb", "value": v * 3 if len(v) == 1 else v}
    return s  # string


def _coordinate_system(n: np.ndarray) -> np.ndarray:
    """First tangent of Duff et al. 2017's orthonormal basis, as Mitsuba's ``coordinate_system``."""
    sign = math.copysign(1.0, n[2])
    a = -1.0 / (sign + n[2])
    b = n[0] * n[1] * a
    return np.array([1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]])


def _transform_op(f: SceneFile, c: Node) -> Transform:
    a = c.attrs
    if c.tag == "translate":
        v = expand_xyz(f, c, 0.0)
        check_attrs(f, c, optional=["value", "x", "y", "z"])
        return translate(v)
    if c.tag == "scale":
        v = expand_xyz(f, c, 1.0)
        check_attrs(f, c, optional=["value", "x", "y", "z"])
        return scale(v)
    if c.tag == "rotate":
        axis = expand_xyz(f, c, 0.0)
        check_attrs(f, c, ["angle"], ["value", "x", "y", "z"])
        if not np.any(axis):
            fail(f, c, "rotation axis cannot be zero")
        return rotate(axis, parse_float(f, c, a["angle"], "angle"))
    if c.tag == "matrix":
        check_attrs(f, c, ["value"])
        v = floats(f, c, a["value"], (16, 9), "<matrix>")
        m = np.eye(4)
        n = 4 if len(v) == 16 else 3
        m[:n, :n] = np.array(v).reshape(n, n)
        return Transform(m)
    if c.tag == "lookat":
        check_attrs(f, c, ["origin", "target"], ["up"])
        o = np.array(floats(f, c, a["origin"], (3,), "origin"))
        tg = np.array(floats(f, c, a["target"], (3,), "target"))
        up = (np.array(floats(f, c, a["up"], (3,), "up"))
              if a.get("up", "").strip() else np.zeros(3))
        if not np.any(up) and np.any(tg - o):
            # Mitsuba picks an up vector perpendicular to the view direction.
            d = tg - o
            up = _coordinate_system(d / np.linalg.norm(d))
        return look_at(o, tg, up)
    fail(f, c, f"unexpected <{c.tag}> inside <transform>")


def transform_value(f: SceneFile, node: Node,
                    substitute: Callable[[SceneFile, Node], None]) -> Transform:
    """The ``Transform`` of a ``<transform>``; ``substitute`` fills the children's ``$name``s."""
    check_attrs(f, node, ["name"])
    t = Transform()
    for c in node.children:
        substitute(f, c)
        try:
            op = _transform_op(f, c)
        except ValueError as e:
            if isinstance(e, SceneError):
                raise
            fail(f, c, f"invalid transform: {e}")
        if c.children:
            fail(f, c.children[0], f"<{c.children[0].tag}> cannot occur inside <{c.tag}>")
        # Each element applies after the ones before it.
        t = op @ t
    return t
