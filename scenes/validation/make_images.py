"""Write the small images of the validation scenes into ``images/`` (run from anywhere).

- ``tiles.png``: 8-bit sRGB RGB, 24x16 texels: coloured tiles with a diagonal ramp, so
  that a wrong orientation, filter or sRGB decoding shows.
- ``marks.png``: 8-bit grey + alpha, 8x8: a grey ramp with a dark cross (read ``raw``;
  the alpha channel, which Mitsuba drops, is a different ramp).
- ``sky.exr``: a 64x32 latitude-longitude environment, float32 RGB: a sky from pale blue
  at the horizon to deep blue at the zenith, a darker ground, and a small sun (80 times
  the sky) off the seam, so that importance sampling matters.
- ``sky.hdr``: the same map in Radiance RGBE.
- ``normalmap-waves.png``: 8-bit RGB, 64x64: the normals of the height field
  0.08 sin 4πu sin 2πv + 0.05 sin 6π(u + v), encoded as (n + 1) / 2 (read ``raw``).
- ``bumpmap-dimples.png``: 8-bit grey, 64x64: the height 0.5 + 0.5 cos 8πu cos 8πv
  (read ``raw``).

The output is deterministic; the files are committed so the scenes load without this
script.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from gptrace.image_io import write_exr, write_png, write_rgbe

OUT = Path(__file__).resolve().parent / "images"


def tiles() -> np.ndarray:
    """(16, 24, 3) uint8."""
    y, x = np.mgrid[0:16, 0:24]
    palette = np.array([[200, 60, 40], [240, 200, 60], [60, 140, 200], [90, 190, 100]])
    rgb = palette[(x // 6 + 2 * (y // 8)) % 4].astype(np.float64)
    rgb *= (0.55 + 0.45 * ((x + y) % 12) / 11.0)[..., None]  # a ramp inside each tile
    return np.round(rgb).astype(np.uint8)


def marks() -> np.ndarray:
    """(8, 8, 2) uint8: grey and alpha."""
    y, x = np.mgrid[0:8, 0:8]
    grey = 40 + 25 * x
    grey[(x == y) | (x == 7 - y)] = 15
    alpha = 255 - 20 * y
    return np.stack([grey, alpha], axis=-1).astype(np.uint8)


def sky(width: int = 64, height: int = 32) -> np.ndarray:
    """(height, width, 3) float32 radiance on the emitter's lat-long grid."""
    v = np.arange(height) / (height - 1)           # rows at the poles and between
    u = (np.arange(width) + 0.5) / width           # columns at texel centres
    theta, phi = np.meshgrid(v * np.pi, u * 2 * np.pi, indexing="ij")
    d = np.stack([np.sin(phi) * np.sin(theta), np.cos(theta), -np.cos(phi) * np.sin(theta)], -1)
    up = np.clip(d[..., 1], 0.0, 1.0)[..., None]
    horizon, zenith = np.array([0.75, 0.85, 1.0]), np.array([0.15, 0.3, 0.8])
    rgb = np.where(d[..., 1:2] > 0, horizon + (zenith - horizon) * up, [0.25, 0.2, 0.15])
    elevation, azimuth = np.radians(35.0), 0.3 * 2 * np.pi  # u = 0.3
    sun = np.array([np.sin(azimuth) * np.cos(elevation), np.sin(elevation),
                    -np.cos(azimuth) * np.cos(elevation)])
    glow = np.exp((np.sum(d * sun, -1) - 1.0) / 0.004)[..., None]
    return (rgb + 80.0 * glow * np.array([1.0, 0.9, 0.7])).astype(np.float32)


def _texel_uv(n: int):
    """(v, u) at the centres of n x n texels: u along a row, v down the image."""
    return (np.mgrid[0:n, 0:n] + 0.5) / n


def normal_waves(n: int = 64) -> np.ndarray:
    """(n, n, 3) uint8: the normals (-h_u, -h_v, 1), normalised, of the height
    h = 0.08 sin 4πu sin 2πv + 0.05 sin 6π(u + v), encoded as (n + 1) / 2."""
    v, u = _texel_uv(n)
    diagonal = 0.3 * np.pi * np.cos(6 * np.pi * (u + v))
    h_u = 0.32 * np.pi * np.cos(4 * np.pi * u) * np.sin(2 * np.pi * v) + diagonal
    h_v = 0.16 * np.pi * np.sin(4 * np.pi * u) * np.cos(2 * np.pi * v) + diagonal
    normal = np.stack([-h_u, -h_v, np.ones_like(u)], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return np.round((normal + 1) / 2 * 255).astype(np.uint8)


def dimples(n: int = 64) -> np.ndarray:
    """(n, n) uint8: the height 0.5 + 0.5 cos 8πu cos 8πv."""
    v, u = _texel_uv(n)
    h = 0.5 + 0.5 * np.cos(8 * np.pi * u) * np.cos(8 * np.pi * v)
    return np.round(h * 255).astype(np.uint8)


def main():
    OUT.mkdir(exist_ok=True)
    write_png(OUT / "tiles.png", tiles())
    write_png(OUT / "marks.png", marks())
    write_png(OUT / "normalmap-waves.png", normal_waves())
    write_png(OUT / "bumpmap-dimples.png", dimples())
    env = sky()
    write_exr(OUT / "sky.exr", {c: env[..., i] for i, c in enumerate("RGB")})
    write_rgbe(OUT / "sky.hdr", env)


if __name__ == "__main__":
    main()
