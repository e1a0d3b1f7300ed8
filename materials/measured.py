"""``measured``: a measured material of the RGL database, the adaptive parameterization of
Dupuy and Jakob, "An Adaptive Parameterization for Efficient Material Acquisition and
Rendering" (SIGGRAPH Asia 2018), as Mitsuba 3.9.1's ``src/bsdfs/measured.cpp`` reads and
evaluates it.

``filename`` names an RGB ``.bsdf`` file, a tensor file
(:mod:`gptrace.readers.tensor_file`) with the fields ``description`` (uint8 text),
``jacobian`` (one uint8), ``theta_i`` and ``phi_i`` (the incident grid, radians),
``ndf`` and ``sigma`` (2D: the microfacet distribution D and the projected area σ),
``vndf`` and ``luminance`` (4D: φi, θi, then y, x) and ``rgb`` (5D: φi, θi, 3 channels,
y, x), float32. A spectral file has ``wavelengths`` (nm, 1D) and ``spectra`` (5D: φi,
θi, wavelength, y, x) instead of ``rgb``; as Mitsuba 3.9.1's, the RGB variant reads only
RGB files and the spectral variant only spectral ones, whose value at each of a path's
wavelengths is the ``spectra`` table interpolated linearly in the wavelength (clamped to
the file's range) as in φi and θi. Mitsuba's mono variant reads neither, and gptrace's
has no ``measured``. A direction ``ω`` maps to the square by ``u = √(2θ / π)``,
``v = (φ + π) / 2π`` (Mitsuba's ``theta2u``, ``phi2u``), where D and σ are bilinear tables
(:class:`~gptrace.core.marginal2d.Marginal2D`, unnormalised). The visible normals
``vndf``, normalised per (φi, θi) and interpolated between them, map a uniform to the
half vector ``m``; isotropic files (``phi_i`` of one or two entries) give its azimuth
relative to φi. With ``s`` the uniform that the ``vndf`` warp maps to ``m``
(``invert``), the value (cosine included) is::

    f |cos θo| = rgb(s; φi, θi) [ D(m) / (4 σ(ωi)) if jacobian ]

and sampling draws ``s`` from ``luminance`` (a second warp over the same square, before
the ``vndf`` one), ``m`` from ``vndf``, and reflects ``ωi`` about it, so
the density is::

    p(ωo) = p_vndf(m) p_lum(s) / (max(2π² u sin θm, 1e-6) 4 (ωi·m))

(2π² u sin θ the Jacobian of the square to solid angle, 4 ωi·m the reflection's).
Anisotropic files may tabulate φi over a half or quarter of the circle (``reduction``
2π / (φi's range), rounded): ωi and ωo are then mirrored, by ωi's signs, into that range.
For isotropic files gptrace uses no reduction, where Mitsuba leaves it undefined; one-sided
(zero below the surface), as Mitsuba's.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace import param
from gptrace.backend import Array2f, Array3f, Array4f, Bool, Float, dr
from gptrace.core import variant
from gptrace.core.marginal2d import Marginal2D, pack
from gptrace.errors import VariantError
from gptrace.readers.tensor_file import read_tensor_file
from gptrace.registry import register

from .bsdf import BSDF, BSDFSample

#: The fields of an RGB file: (ndim, dtype).
FIELDS = {"description": (1, np.uint8), "jacobian": (1, np.uint8), "theta_i": (1, np.float32),
          "phi_i": (1, np.float32), "ndf": (2, np.float32), "sigma": (2, np.float32),
          "vndf": (4, np.float32), "luminance": (4, np.float32), "rgb": (5, np.float32)}
#: Those of a spectral file.
SPECTRAL_FIELDS = {**{k: v for k, v in FIELDS.items() if k != "rgb"},
                   "wavelengths": (1, np.float32), "spectra": (5, np.float32)}


class FormatError(ValueError):
    """A file of the other format than the variant reads (RGB or spectral)."""


def read_measured(path, spectral: bool = False) -> dict[str, np.ndarray]:
    """The fields of an RGB ``.bsdf`` file (a spectral one if ``spectral``), checked
    against each other as Mitsuba checks them, the colour table as ``colour``; ValueError
    naming the file, the field and what is wrong, FormatError for the other format."""
    fields = read_tensor_file(path)
    if "wavelengths" in fields and not spectral:
        raise FormatError(f"{path}: a spectral measured file (it has 'wavelengths'), which "
                          "Mitsuba's RGB variants refuse too: use the material's RGB .bsdf "
                          "file, or the spectral variant")
    if "wavelengths" not in fields and spectral:
        raise FormatError(f"{path}: an RGB measured file (it has no 'wavelengths'), which "
                          "Mitsuba's spectral variant refuses too: use the material's "
                          "spectral .bsdf file, or the RGB variant")
    colour, channels = ("spectra", "wavelengths") if spectral else ("rgb", None)
    for name, (ndim, dtype) in (SPECTRAL_FIELDS if spectral else FIELDS).items():
        if name not in fields:
            raise ValueError(f"{path}: field '{name}' is missing")
        a = fields[name]
        if a.ndim != ndim or a.dtype != dtype:
            raise ValueError(f"{path}: field '{name}' is {a.dtype} of shape {a.shape}, "
                             f"expected {np.dtype(dtype)} with {ndim} dimension(s)")
    n_phi, n_theta = len(fields["phi_i"]), len(fields["theta_i"])
    res = fields[colour].shape[3:]
    count = 3 if channels is None else len(fields[channels])
    want = {"vndf": (n_phi, n_theta), "luminance": (n_phi, n_theta, *res),
            colour: (n_phi, n_theta, count, res[0], res[0]), "jacobian": (1,)}
    for name, shape in want.items():
        got = fields[name].shape[:len(shape)]
        if got != shape:
            raise ValueError(f"{path}: field '{name}' has shape {fields[name].shape}, which "
                             f"does not begin with {shape} (phi_i {n_phi}, theta_i {n_theta}, "
                             f"rgb's square {res[0]} x {res[1]})")
    for name, a in fields.items():
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            raise ValueError(f"{path}: field '{name}' holds non-finite values")
    for name in ("vndf", "luminance", colour, "ndf", "sigma"):
        if np.any(fields[name] < 0):
            raise ValueError(f"{path}: field '{name}' holds negative values (minimum "
                             f"{fields[name].min():g})")
    if fields["phi_i"].size > 2 and not fields["phi_i"][-1] > fields["phi_i"][0]:
        raise ValueError(f"{path}: field 'phi_i' does not increase ({fields['phi_i']})")
    if channels is not None and not np.all(np.diff(fields[channels]) > 0):
        raise ValueError(f"{path}: field 'wavelengths' does not increase "
                         f"({fields[channels]})")
    fields["colour"] = fields.pop(colour)
    return fields


def elevation(d: Array3f) -> Float:
    """θ of a unit vector, ``2 asin(|d - z| / 2)``: accurate near the pole, where acos
    is not (Mitsuba's ``elevation``)."""
    dist = dr.sqrt(dr.square(d.x) + dr.square(d.y) + dr.square(d.z - 1.0))
    return 2.0 * dr.safe_asin(0.5 * dist)


def theta2u(theta):
    return dr.sqrt(theta * (2.0 / math.pi))


def phi2u(phi):
    return (phi + math.pi) * (0.5 / math.pi)


def _mirror(w: Array3f, sx, sy) -> Array3f:
    """``w`` with x and y negated where ``sx``, ``sy`` are positive (Mitsuba's
    ``mulsign_neg``: the product's sign is minus the sign's)."""
    return Array3f(dr.select(sx >= 0, -w.x, w.x), dr.select(sy >= 0, -w.y, w.y), w.z)


@register("bsdf", "measured")
class Measured(BSDF):
    variants = ("rgb", "spectral")
    mitsuba_refuses = {"mono": "its measured reads RGB files only in RGB variants and "
                               "spectral files only in spectral ones"}
    smooth = True
    tables = param.table()   # the five warps' arrays (core/marginal2d.pack)
    description = param.host()

    def __init__(self, props):
        super().__init__(props)
        filename = props.string("filename")
        try:
            f = read_measured(filename, variant.is_spectral())
            self.isotropic = len(f["phi_i"]) <= 2
            phi_i = f["phi_i"]
            self.reduction = 1 if self.isotropic else int(
                np.rint(2 * np.pi / (float(phi_i[-1]) - float(phi_i[0]))))
            self.jacobian = bool(f["jacobian"][0])
            grid = [phi_i, f["theta_i"]]

            def warp(name, params=(), normalize=True, label=None):
                try:
                    return Marginal2D(f[name], params, normalize)
                except ValueError as e:
                    raise ValueError(f"{filename}: field '{label or name}': {e}") from None

            self.ndf = warp("ndf", normalize=False)
            self.sigma = warp("sigma", normalize=False)
            self.vndf = warp("vndf", grid)
            self.luminance = warp("luminance", grid)
            # The colour's table: 3 channels, or the file's wavelengths, as a parameter.
            spectral = "wavelengths" in f
            channels = f["wavelengths"] if spectral else np.arange(3)
            self.colour = warp("colour", [*grid, channels], False,
                               "spectra" if spectral else "rgb")
        except FormatError as e:
            raise props.error(str(e), VariantError) from None
        except ValueError as e:
            raise props.error(str(e)) from None
        self.tables = param.Table(v=(Float, pack([self.ndf, self.sigma, self.vndf,
                                                  self.luminance, self.colour])))
        self.description = bytes(f["description"]).decode(errors="replace")

    def static_key(self):
        # The tables' sizes and where each begins are compiled in.
        layout = tuple((m.nx, m.ny, tuple(m.param_sizes), tuple(sorted(m.base.items())))
                       for m in (self.ndf, self.sigma, self.vndf, self.luminance, self.colour))
        return (self.isotropic, self.reduction, self.jacobian, layout)

    def _reduce(self, wi, wo=None):
        """(ωi, ωo mirrored into the tabulated range of φi, the signs that undo it)."""
        if self.reduction < 2:
            return wi, wo, None
        sy = wi.y
        sx = wi.x if self.reduction == 4 else sy
        return _mirror(wi, sx, sy), None if wo is None else _mirror(wo, sx, sy), (sx, sy)

    def _incident(self, wi):
        theta_i, phi_i = elevation(wi), dr.atan2(wi.y, wi.x)
        return theta_i, phi_i, Array2f(theta2u(theta_i), phi2u(phi_i))

    def _value(self, s, m_u, params, u_wi, wavelengths, active):
        """``rgb(s)`` (in spectral the spectra at ``wavelengths``) times D(m) / (4 σ(ωi))
        where the file asks for it."""
        t = self.tables
        if variant.is_spectral():
            value = Array4f(*(self.colour.eval(t, s, (*params, wavelengths[k]), active)
                              for k in range(4)))
        else:
            value = Array3f(*(self.colour.eval(t, s, (*params, c), active) for c in range(3)))
        if self.jacobian:
            value *= (self.ndf.eval(t, m_u, (), active) /
                      (4.0 * self.sigma.eval(t, u_wi, (), active)))
        return value

    def eval_pdf(self, si, wo, active=True):
        wi, wo, _ = self._reduce(si.wi, wo)
        ok = Bool(active) & (si.wi.z > 0) & (wo.z > 0)
        m = dr.normalize(wo + wi)
        theta_i, phi_i, u_wi = self._incident(wi)
        theta_m, phi_m = elevation(m), dr.atan2(m.y, m.x)
        v = phi2u(phi_m - phi_i if self.isotropic else phi_m)
        m_u = Array2f(theta2u(theta_m), v - dr.floor(v))
        params = (phi_i, theta_i)
        s, vndf_pdf = self.vndf.invert(self.tables, m_u, params, ok)
        value = self._value(s, m_u, params, u_wi, si.wavelengths, ok)
        sin_theta_m = dr.safe_sqrt(1.0 - dr.square(m.z))
        jac = dr.maximum(2.0 * math.pi ** 2 * m_u.x * sin_theta_m, 1e-6) * 4.0 * dr.dot(wi, m)
        pdf = vndf_pdf * self.luminance.eval(self.tables, s, params, ok) / jac
        return dr.select(ok, value, 0.0), dr.select(ok, pdf, 0.0)

    def sample(self, si, u1, u2, active=True):
        wi, _, signs = self._reduce(si.wi)
        ok = Bool(active) & (si.wi.z > 0)
        theta_i, phi_i, u_wi = self._incident(wi)
        params = (phi_i, theta_i)
        s, lum_pdf = self.luminance.sample(self.tables, Array2f(u2.y, u2.x), params, ok)
        m_u, vndf_pdf = self.vndf.sample(self.tables, s, params, ok)
        phi_m = (2.0 * m_u.y - 1.0) * math.pi
        if self.isotropic:
            phi_m += phi_i
        sin_phi, cos_phi = dr.sincos(phi_m)
        sin_theta, cos_theta = dr.sincos(dr.square(m_u.x) * (math.pi / 2))
        m = Array3f(cos_phi * sin_theta, sin_phi * sin_theta, cos_theta)
        jac = dr.maximum(2.0 * math.pi ** 2 * m_u.x * sin_theta, 1e-6) * 4.0 * dr.dot(wi, m)
        wo = dr.fma(m, 2.0 * dr.dot(m, wi), -wi)
        pdf = vndf_pdf * lum_pdf / jac
        value = self._value(s, m_u, params, u_wi, si.wavelengths, ok)
        if signs is not None:
            wo = _mirror(wo, *signs)
        ok &= (wo.z > 0) & (pdf > 0)
        bs = BSDFSample(wo=wo, pdf=dr.select(ok, pdf, 0.0), delta=Bool(False), eta=Float(1.0),
                        null=Bool(False))
        return bs, dr.select(ok, value / pdf, 0.0)
