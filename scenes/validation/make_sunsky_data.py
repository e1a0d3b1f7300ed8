"""Write the Hošek–Wilkie sky and sun tables that ``sunsky`` and ``timed_sunsky`` read
into ``gptrace/lights/data/sunsky_rgb.npz`` (the RGB variant's) and
``sunsky_spectral.npz`` (the spectral variant's; run from anywhere, with Mitsuba 3.9.1
installed).

The source is the pair of tensor files that Mitsuba 3.9.1 ships in its package folder
``data/sunsky/`` (:mod:`gptrace.readers.tensor_file` reads them; the package is found,
not imported): ``sunsky_datasets.bin``, the fitted coefficients of Hošek and Wilkie 2012
(sky) and 2013 (sun), and ``sampling_data.bin``, the sampling tables Mitsuba fitted to
them. Only what Mitsuba's RGB and spectral variants use is kept, as float32, the
precision Mitsuba loads every table in (``load_field`` converts to its ``TensorXf``).
RGB:

- ``sky_params`` (turbidity 10, albedo 2, Bézier control point 6, channel 3, 9) and
  ``sky_rad`` (10, 2, 6, 3): ``sky_params_rgb`` and ``sky_rad_rgb``;
- ``sun_rad`` (10, elevation segment 45, channel 3, polynomial degree 4, limb-darkening
  degree 6): ``sun_rad_rgb``, the limb darkening folded in (it is the mean over the 11
  wavelengths of the spectral sun times its darkening, mapped to sRGB);
- ``sampling_weights`` (sun elevation 30, turbidity 10, 5): ``weights``, the sky's
  sampling mixture;
- ``sun_irradiance_rgb`` (turbidity 10, sun elevation 30, 3): the sun's spectral
  irradiance at the 11 wavelengths (``sun_irradiance``) averaged and mapped to sRGB as
  the RGB sun table is, ``XYZ_TO_SRGB · Σ x̄ȳz̄(λᵢ) E(λᵢ) / 11`` (checked against
  Mitsuba's non-``complex_sun`` radiance to 1e-7);
- ``sky_luminance``, ``sun_luminance`` (10, 30): ``Σ ȳ(λᵢ) E(λᵢ)`` of ``sky_irradiance``
  and ``sun_irradiance``, whose ratio sets the probability of sampling the sky.

Spectral, at the 11 wavelengths 320, 360, ..., 720 nm (the sampling tables are the RGB
file's; Mitsuba samples alike in both variants):

- ``sky_params`` (10, 2, 6, 11, 9) and ``sky_rad`` (10, 2, 6, 11): ``sky_params_spec``
  and ``sky_rad_spec``;
- ``sun_rad`` (10, 45, 11, 4): ``sun_rad_spec``, the sun's polynomial without its limb
  darkening, and ``sun_ld`` (11, 6): ``sun_ld_spec``, the darkening's polynomial in cos ψ;
- ``sun_irradiance``, ``sky_irradiance`` (10, 30, 11): the sun's and the sky's
  irradiance, unconverted (``sunsky`` draws a light path's wavelengths by their sum).

The data are © 2012–2013 Lukáš Hošek and Alexander Wilkie under the 3-clause BSD
licence, whose notice is written next to them (``LICENSE-hosek-wilkie``).
"""
from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import numpy as np

from gptrace.core.spectrum import XYZ_TO_SRGB, cie1931_xyz
from gptrace.readers.tensor_file import read_tensor_file

OUT = Path(__file__).resolve().parents[2] / "gptrace" / "lights" / "data"
WAVELENGTHS = 320.0 + 40.0 * np.arange(11)   # the models' 11 spectral channels (nm)


def mitsuba_data() -> Path:
    """Mitsuba's ``data/sunsky`` folder, found without importing Mitsuba."""
    spec = importlib.util.find_spec("mitsuba")
    if spec is None or spec.origin is None:
        raise SystemExit("Mitsuba 3.9.1 is not installed: its data/sunsky tables are the source")
    return Path(spec.origin).parent / "data" / "sunsky"


def tables(src: Path) -> dict[str, np.ndarray]:
    data = read_tensor_file(src / "sunsky_datasets.bin")
    sampling = read_tensor_file(src / "sampling_data.bin")
    xyz = cie1931_xyz(WAVELENGTHS)                       # (3, 11)
    sun_irr = sampling["sun_irradiance"].astype(np.float64)
    f32 = np.float32
    return {
        "sky_params": data["sky_params_rgb"].astype(f32),
        "sky_rad": data["sky_rad_rgb"].astype(f32),
        "sun_rad": data["sun_rad_rgb"].astype(f32),
        "sampling_weights": sampling["weights"].astype(f32),
        "sun_irradiance_rgb": np.einsum("cw,tew->tec", XYZ_TO_SRGB @ xyz, sun_irr / 11).astype(f32),
        "sky_luminance": (sampling["sky_irradiance"].astype(np.float64) @ xyz[1]).astype(f32),
        "sun_luminance": (sun_irr @ xyz[1]).astype(f32),
    }


#: The spectral file's tables: (its name, the source file's, the field there).
SPECTRAL = [("sky_params", "sunsky_datasets.bin", "sky_params_spec"),
            ("sky_rad", "sunsky_datasets.bin", "sky_rad_spec"),
            ("sun_rad", "sunsky_datasets.bin", "sun_rad_spec"),
            ("sun_ld", "sunsky_datasets.bin", "sun_ld_spec"),
            ("sun_irradiance", "sampling_data.bin", "sun_irradiance"),
            ("sky_irradiance", "sampling_data.bin", "sky_irradiance")]


def spectral_tables(src: Path) -> dict[str, np.ndarray]:
    files = {f: read_tensor_file(src / f) for f in {f for _, f, _ in SPECTRAL}}
    return {name: files[f][field].astype(np.float32) for name, f, field in SPECTRAL}


def main() -> None:
    src = mitsuba_data()
    OUT.mkdir(exist_ok=True)
    np.savez_compressed(OUT / "sunsky_rgb.npz", **tables(src))
    np.savez_compressed(OUT / "sunsky_spectral.npz", **spectral_tables(src))
    shutil.copyfile(src / "LICENSE", OUT / "LICENSE-hosek-wilkie")


if __name__ == "__main__":
    main()
