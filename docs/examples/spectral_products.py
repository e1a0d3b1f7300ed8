"""One bounce of light in RGB and in spectra: why an RGB renderer gets coloured walls wrong.

Light of spectral radiance Le(λ) reflected once by a diffuse wall of reflectance ρ(λ)
leaves it with ρ(λ) Le(λ) at each wavelength (times a geometric factor, the same at
every wavelength). Its colour is the integral of that product against the colour
matching functions. An RGB renderer reduces ρ and Le to three numbers
each first and multiplies those: rgb(ρ) · rgb(Le), channel by channel. The two agree only
where one of the spectra is flat across each channel's band (a grey wall, a white
light); the integral of a product is not the product of integrals.

Run from the repository root, with the shared scenes beside it::

    python docs/examples/spectral_products.py

It prints, for the walls of Mitsuba's spectral Cornell box (``mi-cbox``'s
``cbox-spectral.xml``) under its light, both colours and their ratio, using gptrace's
reduction of spectra to linear sRGB (Mitsuba's RGB variants'). docs/teaching.md,
"Colour: RGB and spectral", compares them with the rendered images.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from gptrace.core.spectrum import spectrum_to_rgb

SCENE = (Path(__file__).resolve().parents[3] / "shared" / "scenes" / "mi-cbox" / "scenes" /
         "cbox" / "fragments")


def spectra() -> dict[str, np.ndarray]:
    """The box's reflectances by BSDF id, (N, 2) wavelength:value pairs."""
    text = (SCENE / "bsdfs-spectral.xml").read_text()
    found = re.findall(r'id="(\w+)">\s*<spectrum name="reflectance" value="([^"]+)"', text)
    return {name: np.array([[float(x) for x in pair.split(":")] for pair in value.split(",")])
            for name, value in found}


def main() -> None:
    light = np.array([[400, 0.0], [500, 8.0], [600, 15.6], [700, 18.4]])  # its radiance
    lam = np.linspace(400.0, 700.0, 3001)
    le = np.interp(lam, *light.T)
    rgb_le = spectrum_to_rgb(*light.T, "emission")
    print(f"light: rgb(Le) = {np.round(rgb_le, 3)}")
    for name, pairs in spectra().items():
        if name == "light":
            continue
        rgb_rho = spectrum_to_rgb(*pairs.T, "reflectance")
        product = spectrum_to_rgb(lam, np.interp(lam, *pairs.T) * le, "emission")
        print(f"{name:6s} rgb(rho) rgb(Le) = {np.round(rgb_rho * rgb_le, 3)}   "
              f"rgb(rho Le) = {np.round(product, 3)}   ratio "
              f"{np.round(product / (rgb_rho * rgb_le), 3)}")


if __name__ == "__main__":
    main()
