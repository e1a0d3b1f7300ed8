"""Write the Hošek–Wilkie sky and sun tables that ``sunsky`` reads into
``gptrace/lights/data/sunsky_rgb.npz`` (run from anywhere, with Mitsuba 3.9.1 installed).

The source is the pair of tensor files that Mitsuba 3.9.1 ships in its package folder
``data/sunsky/`` (:mod:`gptrace.readers.tensor_file` reads them; the package is found,
not imported): ``sunsky_datasets.bin``, the fitted coefficients of Hošek and Wilkie 2012
(sky) and 2013 (sun), and ``sampling_data.bin``, the sampling tables Mitsuba fitted to
them. Only what Mitsuba's RGB variants use is kept, as float32, the precision Mitsuba
loads every table in (``load_field`` converts to its ``TensorXf``):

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


def main() -> None:
    src = mitsuba_data()
    OUT.mkdir(exist_ok=True)
    np.savez_compressed(OUT / "sunsky_rgb.npz", **tables(src))
    shutil.copyfile(src / "LICENSE", OUT / "LICENSE-hosek-wilkie")


if __name__ == "__main__":
    main()
