"""Write the volume grids of the validation scenes into ``volumes/`` (run from anywhere).

- ``smoke.vol``: a 12³ one-channel density in Mitsuba's ``.vol`` format
  (:mod:`gptrace.readers.vol`): a soft ball, ``(1 - r²)²`` for ``r < 1`` about the grid's
  centre, carved by two sine waves so that neighbouring cells differ, and 0 in the
  corners; values in [0, 1], bounding box [0, 1]³.
- ``torus.vol``: a 24³ one-channel signed distance for ``sdfgrid``, samples at
  ``i / 23`` of [0, 1]³ (cubic: Mitsuba 3.9.1 reads only cubic grids right): a torus
  of radii 0.3 and 0.1 about the vertical axis through the centre, carved by a sine
  wave so that the trilinear surface has bumps and saddles.
- ``sggx.vol``: an 8³ six-channel grid of SGGX matrices (``S_xx, S_yy, S_zz, S_xy, S_xz,
  S_yz``, :mod:`gptrace.phase.sggx`), largest eigenvalue 1: in the upper half (y > 0.5)
  surface-like flakes ``n nᵀ + σ² (I - n nᵀ)`` whose normal ``n`` turns about y with x,
  in the lower half fibre-like ones ``(I - t tᵀ) + σ² t tᵀ`` along a direction ``t``
  turning in the xy plane with z; σ = 0.3.

The output is deterministic; the files are committed so the scenes load without this
script.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "volumes"


def smoke(res: int = 12) -> np.ndarray:
    """The density (z, y, x) of ``smoke.vol``."""
    c = (np.arange(res) + 0.5) / res * 2.0 - 1.0          # cell centres in [-1, 1]
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    r2 = x * x + y * y + z * z
    ball = np.clip(1.0 - r2, 0.0, None) ** 2
    waves = 0.75 + 0.25 * np.sin(5.0 * x + 2.0) * np.cos(4.0 * y - 1.0 + 3.0 * z)
    return (ball * waves).astype(np.float32)


def sggx(res: int = 8, sigma: float = 0.3) -> np.ndarray:
    """The SGGX matrices (z, y, x, 6) of ``sggx.vol``."""
    c = (np.arange(res) + 0.5) / res                      # cell centres in [0, 1]
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    a, b = np.pi * x, 0.25 * np.pi + np.pi * z
    n = np.stack([np.sin(a), np.zeros_like(a), np.cos(a)], axis=-1)
    t = np.stack([np.cos(b), np.sin(b), np.zeros_like(b)], axis=-1)
    eye = np.eye(3)
    surface = n[..., :, None] * n[..., None, :] * (1 - sigma ** 2) + sigma ** 2 * eye
    fibre = eye - t[..., :, None] * t[..., None, :] * (1 - sigma ** 2)
    m = np.where((y > 0.5)[..., None, None], surface, fibre)
    return np.stack([m[..., 0, 0], m[..., 1, 1], m[..., 2, 2], m[..., 0, 1], m[..., 0, 2],
                     m[..., 1, 2]], axis=-1).astype(np.float32)


def torus(res: int = 24) -> np.ndarray:
    """The signed distance (z, y, x) of ``torus.vol``: negative inside."""
    c = np.linspace(0.0, 1.0, res) - 0.5
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    ring = np.sqrt(x * x + z * z) - 0.3
    bumps = 0.02 * np.sin(12.0 * np.arctan2(z, x))
    return (np.sqrt(ring * ring + y * y) - 0.1 + bumps).astype(np.float32)


def main() -> None:
    from gptrace.readers.vol import write_vol
    OUT.mkdir(exist_ok=True)
    write_vol(OUT / "smoke.vol", smoke())
    write_vol(OUT / "torus.vol", torus())
    write_vol(OUT / "sggx.vol", sggx())


if __name__ == "__main__":
    main()
