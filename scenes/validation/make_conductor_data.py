"""Write the measured complex indices of refraction that ``conductor`` and
``roughconductor`` read in the spectral variant into
``materials/data/conductor_ior.npz`` (run from anywhere, with Mitsuba 3.9.1 installed).

The source is Mitsuba 3.9.1's package folder ``data/ior/`` (found, not imported): for each
named material the pair ``<name>.eta.spd`` and ``<name>.k.spd``, read as Mitsuba's
``spectrum_from_file`` reads them (:func:`gptrace.core.spectrum.read_spd`). Each is kept
as a (2, n) float64 array ``<name>.eta`` / ``<name>.k`` of wavelengths (nm) and values,
as given; Mitsuba's spectral variants make each an ``irregular`` spectrum of them
(``ior_from_file``, ``render/ior.h``). The names are those of
:data:`materials.ior.CONDUCTORS` but ``none``.

The files are distributed with Mitsuba 3 (© Wenzel Jakob, 3-clause BSD licence), whose
notice is written next to them (``LICENSE-mitsuba``).
"""
from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import numpy as np

from gptrace.core.spectrum import read_spd
from gptrace.materials.ior import CONDUCTORS

OUT = Path(__file__).resolve().parents[2] / "materials" / "data"


def mitsuba_package() -> Path:
    """Mitsuba's package folder, found without importing Mitsuba."""
    spec = importlib.util.find_spec("mitsuba")
    if spec is None or spec.origin is None:
        raise SystemExit("Mitsuba 3.9.1 is not installed: its data/ior spectra are the source")
    return Path(spec.origin).parent


def spectra(src: Path) -> dict[str, np.ndarray]:
    out = {}
    for name in CONDUCTORS:
        if name == "none":
            continue
        for part in ("eta", "k"):
            w, v = read_spd(src / f"{name}.{part}.spd")
            if np.any(np.diff(w) <= 0):
                raise SystemExit(f"{name}.{part}.spd: the wavelengths do not increase")
            out[f"{name}.{part}"] = np.stack([w, v])
    return out


def main() -> None:
    package = mitsuba_package()
    OUT.mkdir(exist_ok=True)
    np.savez_compressed(OUT / "conductor_ior.npz", **spectra(package / "data" / "ior"))
    licence = next((package.parent / "mitsuba-3.9.1.dist-info").glob("licenses/LICENSE"))
    shutil.copyfile(licence, OUT / "LICENSE-mitsuba")


if __name__ == "__main__":
    main()
