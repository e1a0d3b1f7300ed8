"""Write the measured BSDFs of the validation scenes into ``bsdfs/`` (run from anywhere).

An RGL ``.bsdf`` file (Dupuy and Jakob 2018) is a Mitsuba tensor file
(:mod:`gptrace.readers.tensor_file`); :func:`write_tensor_file` writes one as
``mitsuba.tensor_io.write`` lays it out. :func:`ggx_fields` tabulates an analytic
material on the format's grids, as :mod:`gptrace.materials.measured` reads them:

- ``ndf`` (φ, θ): the GGX distribution D(m) (Walter et al. 2007, eq. 33, with the
  anisotropic roughness of Heitz 2014, "Understanding the Masking-Shadowing Function")
  at ``θ = u² π/2``, ``φ = (2v - 1) π`` of the unit square (u, v);
- ``sigma`` (φ, θ): the projected area σ(ω) = ∫ D(m) max(0, m·ω) dm = cos θ / G1(ω) =
  (cos θ + √(cos² θ + α(φ)² sin² θ)) / 2 of GGX (G1: Walter et al. 2007, eq. 34);
- ``vndf`` (φi, θi, φ, θ): the visible normals max(0, ωi·m) D(m) / σ(ωi) (Heitz and
  d'Eon 2014, "Importance Sampling Microfacet-Based BSDFs using the Distribution of
  Visible Normals") times the Jacobian 2π² u sin θ of the square to solid angle;
- ``rgb`` (φi, θi, 3, y, x), or ``spectra`` (φi, θi, λ, y, x) with ``wavelengths``
  (a spectral file, which RGB renderers refuse): a smooth colour over the
  sample square, ``F (1 - 0.4 x²) (0.8 + 0.2 cos θi)``, the value divided by
  D / (4 σ) (``jacobian`` = 1); ``luminance`` its luminance (Rec. 709 weights).

The colour is not GGX's Fresnel-shadowing product (that needs the warp to tabulate): it
is any valid table, what the comparisons with Mitsuba's plugin need. Anisotropic files
(``alpha_x != alpha_y``) tabulate φi over [-π, -π/2] (reduction 4: the material is
symmetric about both tangent axes), or a half or the whole circle; isotropic ones φi = 0
alone, with the NDF's φ relative to φi. The output is deterministic; the files are committed.
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "bsdfs"

#: Mitsuba's Struct type codes of the tensor file's dtypes (``tensor_io.write``).
DTYPES = {np.dtype(t): code for code, t in enumerate(
    (np.uint8, np.int8, np.uint16, np.int16, np.uint32, np.int32, np.uint64, np.int64,
     np.float16, np.float32, np.float64), start=1)}


def write_tensor_file(path, fields: dict, align: int = 8) -> None:
    """Write ``fields`` (name -> array or str) as a tensor file: ``tensor_file\\0``,
    version 1.0, the field count, then per field its name, ndim, dtype code, data
    offset and shape (little endian), then the data, each aligned to ``align`` bytes."""
    arrays = {k: np.frombuffer(v.encode(), np.uint8) if isinstance(v, str)
              else np.ascontiguousarray(v) for k, v in fields.items()}
    header = bytearray(b"tensor_file\0" + struct.pack("<BBI", 1, 0, len(arrays)))
    offsets = []
    for name, a in arrays.items():
        label = name.encode()
        header += struct.pack("<H", len(label)) + label
        header += struct.pack("<HB", a.ndim, DTYPES[a.dtype])
        offsets.append(len(header))
        header += struct.pack("<Q", 0) + struct.pack(f"<{a.ndim}Q", *a.shape)
    body = bytearray()
    for off, a in zip(offsets, arrays.values()):
        pos = -(-(len(header) + len(body)) // align) * align
        body += b"\0" * (pos - len(header) - len(body))
        header[off:off + 8] = struct.pack("<Q", pos)
        body += a.tobytes()
    Path(path).write_bytes(bytes(header + body))


def _square(n):
    """The (θ, φ) of the unit square's n x n grid, indexed [φ, θ]."""
    u = np.linspace(0.0, 1.0, n)
    theta, phi = u ** 2 * (np.pi / 2), (2 * u - 1) * np.pi
    return np.meshgrid(theta, phi)


def _alpha2(ax, ay, phi):
    return ax * ax * np.cos(phi) ** 2 + ay * ay * np.sin(phi) ** 2


def _ndf(theta, phi, ax, ay):
    k = np.cos(theta) ** 2 + np.sin(theta) ** 2 * (np.cos(phi) ** 2 / ax ** 2 +
                                                    np.sin(phi) ** 2 / ay ** 2)
    return 1.0 / (np.pi * ax * ay * k * k)


def _sigma(theta, phi, ax, ay):
    c, s = np.cos(theta), np.sin(theta)
    return 0.5 * (c + np.sqrt(c * c + _alpha2(ax, ay, phi) * s * s))


def ggx_fields(alpha_x=0.3, alpha_y=None, n_theta_i=6, n_phi_i=3, res=16, reduction=4,
               spectral=False, description="gptrace test material: tabulated GGX") -> dict:
    """The fields of a measured GGX-like material (module docstring), float32: an RGB
    file (``rgb``), or a spectral one (``spectra`` and ``wavelengths`` instead); an
    anisotropic one tabulates φi over [-π, -π + 2π / ``reduction``]."""
    alpha_y = alpha_x if alpha_y is None else alpha_y
    iso = alpha_x == alpha_y
    theta_i = np.linspace(0.0, 1.0, n_theta_i) ** 2 * (np.pi / 2)
    phi_i = np.zeros(1) if iso else np.linspace(-np.pi, -np.pi + 2 * np.pi / reduction, n_phi_i)
    theta, phi = _square(res)
    u = np.sqrt(theta * 2 / np.pi)
    m = np.stack([np.cos(phi) * np.sin(theta), np.sin(phi) * np.sin(theta), np.cos(theta)], -1)
    d = _ndf(theta, phi, alpha_x, alpha_y)
    vndf = np.empty((len(phi_i), n_theta_i, res, res))
    for a, pi_ in enumerate(phi_i):
        for b, ti in enumerate(theta_i):
            wi = np.array([np.cos(pi_) * np.sin(ti), np.sin(pi_) * np.sin(ti), np.cos(ti)])
            vis = np.maximum(m @ wi, 0.0) * d / _sigma(ti, pi_, alpha_x, alpha_y)
            vndf[a, b] = vis * 2 * np.pi ** 2 * u * np.sin(theta)
    x = np.linspace(0.0, 1.0, res)[None, :]
    shape = (1 - 0.4 * x * x) * np.ones((res, 1))
    tilt = 0.8 + 0.2 * np.cos(theta_i)
    f_rgb = np.array([0.95, 0.64, 0.54])
    wavelengths = np.array([400.0, 500.0, 600.0, 700.0])
    f_spec = 0.5 + 0.45 * np.sin((wavelengths - 380.0) / 160.0)
    rgb = f_rgb[None, None, :, None, None] * tilt[None, :, None, None, None] * shape
    rgb = np.broadcast_to(rgb, (len(phi_i), n_theta_i, 3, res, res))
    spectra = f_spec[None, None, :, None, None] * tilt[None, :, None, None, None] * shape
    spectra = np.broadcast_to(spectra, (len(phi_i), n_theta_i, len(wavelengths), res, res))
    lum = np.tensordot(rgb, np.array([0.2126, 0.7152, 0.0722]), axes=([2], [0]))
    f32 = np.float32
    colour = ({"wavelengths": wavelengths.astype(f32), "spectra": spectra.astype(f32)}
              if spectral else {"rgb": rgb.astype(f32)})
    return {
        "description": description,
        "jacobian": np.array([1], np.uint8),
        "theta_i": theta_i.astype(f32), "phi_i": phi_i.astype(f32),
        "ndf": d.astype(f32), "sigma": _sigma(theta, phi, alpha_x, alpha_y).astype(f32),
        "vndf": vndf.astype(f32), "luminance": lum.astype(f32), **colour,
    }


def main() -> None:
    OUT.mkdir(exist_ok=True)
    write_tensor_file(OUT / "ggx-iso.bsdf", ggx_fields(0.3))
    write_tensor_file(OUT / "ggx-aniso.bsdf", ggx_fields(0.15, 0.45))


if __name__ == "__main__":
    main()
