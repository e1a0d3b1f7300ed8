"""Write the curve file of the validation scenes into ``curves/`` (run from anywhere).

- ``helix.txt``: three curves in Mitsuba's ``linearcurve`` format (one control point
  ``x y z radius`` a line, a blank line between curves): a helix of 40 control points
  about +z, of radius 0.5 and 1.5 turns, its tube thinning from 0.09 to 0.03; a bent
  strand of 5 control points whose radius grows from 0.02 to 0.12; and one segment of
  constant radius 0.06, both end caps showing.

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


def curve_text(parts: list[np.ndarray]) -> str:
    """The curve file of ``parts``: six decimals a number, a blank line between curves."""
    return "\n\n".join("\n".join(" ".join(f"{x:.6f}" for x in row) for row in c)
                       for c in parts) + "\n"


def files() -> dict[str, str]:
    """File name -> text of every file this script writes."""
    return {"helix.txt": curve_text(curves())}


def main():
    OUT.mkdir(exist_ok=True)
    for name, text in files().items():
        (OUT / name).write_text(text)


if __name__ == "__main__":
    main()
