"""Mitsuba's curve files (``.txt``), read by ``linearcurve`` and ``bsplinecurve``.

The format (Mitsuba's ``src/shapes/linearcurve.cpp``): one control point per line, four
numbers ``x y z radius`` separated by spaces or tabs; a line that holds only whitespace
ends the curve before it, and the next control point begins a new one. A curve needs at
least two control points (``linearcurve``) or four (``bsplinecurve``). Mitsuba also
refuses a file without control points, a line of 1024 characters or more, and numbers
that do not parse or are not finite; gptrace
refuses, besides, a line of other than four numbers (Mitsuba ignores what follows the
fourth), a negative radius, and a control point at its predecessor's position (a
segment without an axis).
"""
from __future__ import annotations

import math
import os

import numpy as np

from .mesh import read_bytes

#: Mitsuba's line buffer: a line must be shorter.
MAX_LINE = 1024


def read_curves(path, min_points: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """(control points (N, 4) float32 of ``x y z radius``, index of each curve's first
    control point (C,) int64) of the curve file ``path``; a ``ValueError`` naming the
    file and the line where it is malformed."""
    path = os.fspath(path)
    text = read_bytes(path, "curve").decode("utf-8", errors="replace")
    points, firsts = [], []
    new_curve, first_line = True, 0

    def finish() -> None:
        n = len(points) - firsts[-1]
        if n < min_points:
            raise ValueError(f"{path}:{first_line}: the curve beginning here has {n} "
                             f"control point{'s' * (n != 1)}; a curve needs at least "
                             f"{min_points}")

    lines = text.split("\n")
    for lineno, line in enumerate(lines, 1):
        if len(line) >= MAX_LINE - 1:
            raise ValueError(f"{path}:{lineno}: line of {len(line)} characters (at most "
                             f"{MAX_LINE - 2})")
        parts = line.replace("\r", " ").split()
        if not parts:
            if not new_curve:
                finish()
            new_curve = True
            continue
        if new_curve:
            firsts.append(len(points))
            first_line, new_curve = lineno, False
        if len(parts) != 4:
            raise ValueError(f"{path}:{lineno}: a control point is 4 numbers 'x y z radius' "
                             f"(got {len(parts)}: {line.strip()!r})")
        try:
            v = [float(x) for x in parts]
        except ValueError:
            raise ValueError(f"{path}:{lineno}: could not parse control point "
                             f"{line.strip()!r}") from None
        if not all(math.isfinite(x) for x in v):
            raise ValueError(f"{path}:{lineno}: control point {line.strip()!r} is not finite")
        if v[3] < 0:
            raise ValueError(f"{path}:{lineno}: control point radius {parts[3]} is negative")
        if len(points) > firsts[-1] and points[-1][:3] == v[:3]:
            raise ValueError(f"{path}:{lineno}: control point {line.strip()!r} is where the "
                             f"one before it is (a segment needs a length)")
        points.append(v)
    if not firsts:
        raise ValueError(f"{path}: empty curve file: no control points")
    if not new_curve:
        finish()
    return np.array(points, np.float32), np.array(firsts, np.int64)
