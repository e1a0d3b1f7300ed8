"""Fresnel equations, reflection and refraction in the local shading frame.

Formulas and conventions of Mitsuba's ``include/mitsuba/render/fresnel.h``: ``eta`` is
the relative index of refraction of the interface, interior over exterior, with the
normal pointing to the exterior; ``cos_theta_i < 0`` means the light arrives from the
interior, and the relative index is then inverted.
"""
from __future__ import annotations

from gptrace.backend import Array3f, Float, dr


def fresnel(cos_theta_i: Float, eta) -> tuple[Float, Float, Float, Float]:
    """Unpolarised Fresnel reflectance of a dielectric interface, ``(r_s² + r_p²) / 2``
    from the amplitude coefficients (Born and Wolf, §1.5.2).

    Returns ``(F, cos_theta_t, eta_it, eta_ti)``: the reflectance (1 under total internal
    reflection, 0 for an index-matched interface), the cosine of the transmitted
    direction (signed opposite to ``cos_theta_i``), and the relative index along the
    direction of travel and its reciprocal (the scale of the refracted x and y)."""
    cos_theta_i, eta = Float(cos_theta_i), Float(eta)
    outside = cos_theta_i >= 0
    rcp_eta = dr.rcp(eta)
    eta_it = dr.select(outside, eta, rcp_eta)
    eta_ti = dr.select(outside, rcp_eta, eta)
    # Snell's law: the squared cosine of the transmitted direction.
    cos_theta_t_sqr = dr.fma(-dr.fma(-cos_theta_i, cos_theta_i, 1.0), eta_ti * eta_ti, 1.0)
    cos_i = dr.abs(cos_theta_i)
    cos_t = dr.safe_sqrt(cos_theta_t_sqr)
    index_matched = eta == 1.0
    special = index_matched | (cos_i == 0)
    a_s = dr.fma(-eta_it, cos_t, cos_i) / dr.fma(eta_it, cos_t, cos_i)
    a_p = dr.fma(-eta_it, cos_i, cos_t) / dr.fma(eta_it, cos_i, cos_t)
    r = 0.5 * (dr.square(a_s) + dr.square(a_p))
    r = dr.select(special, dr.select(index_matched, 0.0, 1.0), r)
    return r, dr.select(cos_theta_i >= 0, -cos_t, cos_t), eta_it, eta_ti


def fresnel_conductor(cos_theta_i: Float, eta, k):
    """Unpolarised Fresnel reflectance of a conductor of complex index ``eta + i k``
    (per channel), for light arriving from outside (``cos_theta_i > 0``); after K. D.
    Möller, "Optics" (1988), as in Mitsuba."""
    cos2 = cos_theta_i * cos_theta_i
    sin2 = 1.0 - cos2
    sin4 = sin2 * sin2
    temp_1 = eta * eta - k * k - sin2
    a2_b2 = dr.safe_sqrt(temp_1 * temp_1 + 4.0 * k * k * eta * eta)
    a = dr.safe_sqrt(0.5 * (a2_b2 + temp_1))
    term_1 = a2_b2 + cos2
    term_2 = 2.0 * cos_theta_i * a
    r_s = (term_1 - term_2) / (term_1 + term_2)
    term_3 = a2_b2 * cos2 + sin4
    term_4 = term_2 * sin2
    r_p = r_s * (term_3 - term_4) / (term_3 + term_4)
    return 0.5 * (r_s + r_p)


def fresnel_diffuse_reflectance(eta: float) -> float:
    """The hemispherically averaged Fresnel reflectance of a dielectric ("Fdr"), by the
    fits Mitsuba uses: Egan and Hilgeman (1973) for ``eta < 1``, d'Eon and Irving (2011)
    otherwise."""
    if eta < 1:
        return -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta
    x = 1.0 / eta
    return (0.919317 - 3.4793 * x + 6.75335 * x ** 2 - 7.80989 * x ** 3
            + 4.98554 * x ** 4 - 1.36881 * x ** 5)


def reflect(wi: Array3f, m: Array3f | None = None) -> Array3f:
    """``wi`` mirrored about the normal ``m`` (the shading normal +z when omitted)."""
    if m is None:
        return Array3f(-wi.x, -wi.y, wi.z)
    return dr.fma(m, 2.0 * dr.dot(wi, m), -wi)


def refract(wi: Array3f, cos_theta_t: Float, eta_ti: Float, m: Array3f | None = None) -> Array3f:
    """``wi`` refracted through the interface of normal ``m`` (+z when omitted), with
    ``cos_theta_t`` and ``eta_ti`` as :func:`fresnel` returns them."""
    if m is None:
        return Array3f(-eta_ti * wi.x, -eta_ti * wi.y, cos_theta_t)
    return dr.fma(m, dr.fma(dr.dot(wi, m), eta_ti, cos_theta_t), -wi * eta_ti)
