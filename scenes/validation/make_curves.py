"""Write the curve files of the validation scenes into ``curves/`` (run from anywhere).

- ``helix.txt``: three curves in Mitsuba's ``linearcurve`` format (one control point
  ``x y z radius`` a line, a blank line between curves): a helix of 40 control points
  about +z, of radius 0.5 and 1.5 turns, its tube thinning from 0.09 to 0.03; a bent
  strand of 5 control points whose radius grows from 0.02 to 0.12; and one segment of
  constant radius 0.06, both end caps showing.
- ``strands.txt``: three curves for ``bsplinecurve`` (the same format, four control points
  at least): a loose spiral of 14 control points about +z, of radius 0.45 and 1.25 turns,
  its tube thinning from 0.08 to 0.04; a wave of 7 control points of radius 0.05 growing
  to 0.09; and one segment (four control points) of constant radius 0.07, its open ends
  showing.

The output is deterministic; the file is committed so the scenes load without this
script.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "curves"


def curves() -> list[np.ndarray]:
    """The three curves, each (N, 4) ``x y z radius``."""
    s = np.linspace(0.0, 1.0, 40)
    angle = 3 * np.pi * s
    helix = np.stack([0.5 * np.cos(angle), 0.5 * np.sin(angle), 1.2 * s,
                      0.09 - 0.06 * s], 1)
    k = np.linspace(0.0, 1.0, 5)
    strand = np.stack([-0.9 + 0.3 * k, 0.6 * k ** 2 - 0.3, 0.2 + 0.7 * k,
                       0.02 + 0.1 * k], 1)
    segment = np.array([[0.6, -0.7, 0.1, 0.06], [1.0, -0.2, 0.5, 0.06]])
    return [helix, strand, segment]


def strands() -> list[np.ndarray]:
    """The three B-spline curves of ``strands.txt``, each (N, 4) ``x y z radius``."""
    s = np.linspace(0.0, 1.0, 14)
    angle = 2.5 * np.pi * s
    spiral = np.stack([0.45 * np.cos(angle), 0.45 * np.sin(angle), 1.3 * s - 0.05,
                       0.08 - 0.04 * s], 1)
    k = np.linspace(0.0, 1.0, 7)
    wave = np.stack([-1.0 + 0.4 * k, -0.4 + 0.15 * np.sin(3 * np.pi * k), 0.1 + 0.9 * k,
                     0.05 + 0.04 * k], 1)
    segment = np.array([[0.5, -0.8, 0.1, 0.07], [0.7, -0.6, 0.2, 0.07],
                        [0.9, -0.4, 0.45, 0.07], [1.1, -0.2, 0.6, 0.07]])
    return [spiral, wave, segment]


def curve_text(parts: list[np.ndarray]) -> str:
    """The curve file of ``parts``: six decimals a number, a blank line between curves."""
    return "\n\n".join("\n".join(" ".join(f"{x:.6f}" for x in row) for row in c)
                       for c in parts) + "\n"


def files() -> dict[str, str]:
    """File name -> text of every file this script writes."""
    return {"helix.txt": curve_text(curves()), "strands.txt": curve_text(strands())}


def main():
    OUT.mkdir(exist_ok=True)
    for name, text in files().items():
        (OUT / name).write_text(text)


if __name__ == "__main__":
    main()
