r"""``sggx``: the specular SGGX microflake phase function (Mitsuba's
``src/phase/sggx.cpp`` and ``include/mitsuba/render/microflake.h``; Heitz, Dupuy, Crassin
and Dachsbacher, "The SGGX microflake distribution", SIGGRAPH 2015).

``S`` (required) is a six-channel ``gridvolume`` holding, per cell, the entries
``S_xx, S_yy, S_zz, S_xy, S_xz, S_yz`` of a symmetric positive semi-definite matrix
``S`` (an ellipsoid whose normals are the flakes'), looked up at the scattering point
``mei.p``. In terms of ``S``, with ``ωh = normalize(wi + wo)``:

- the distribution of normals (eq. 9), ``D(ωm) = 1 / (π √|S| (ωmᵀ S⁻¹ ωm)²)``, computed
  with the adjugate as ``|S|^{3/2} / (π (ωmᵀ adj(S) ωm)²)``;
- the flakes' projected area towards ``wi`` (eq. 10), ``σ(wi) = √(wiᵀ S wi)``, by which
  Mitsuba's homogeneous and heterogeneous media scale their ``σt``
  (:meth:`gptrace.media.medium.Medium.microflake_extinction`; a homogeneous medium's
  majorant takes ``S`` at the origin, as Mitsuba's, so ``S`` should be the same
  throughout one);
- the specular phase function (eq. 15), ``p(wi, wo) = D(ωh) / (4 σ(wi))``, which is also
  the density of :meth:`sample`.

Sampling (§4.3 and Appendix B): a visible normal ``ωm = normalize(u m_k + v m_j +
w m_i)`` from ``S_kji = Rᵀ S R``, ``S`` in the frame ``R = (k, j, i)`` whose ``i`` is
``wi`` (Mitsuba's ``Frame3f(wi)``), with ``(u, v, w)`` the cosine-weighted hemisphere
point of ``u2`` (Malley's method on the concentric disk, as Mitsuba draws it) and
``m_k, m_j, m_i`` the columns of eq. 22; ``wo`` is ``wi`` mirrored about ``ωm``, of
weight 1 and pdf ``D(ωm) / (4 σ(wi))``. Mitsuba 3.9.1's ``sggx_sample`` forms
``R S Rᵀ`` instead, which is ``S_kji`` only where ``R`` is symmetric, for ``wi = ±z``
(``Frame3f`` of ±z is diagonal): elsewhere its samples do not follow its density
(docs/validation.md, "Disagreements found"; ``tests/media/test_phase_sggx.py``).

Mitsuba 3.9.1 has no diffuse SGGX (its ``diffuse`` flag is commented out and the
parameter unread), so ``diffuse`` is an unsupported parameter here too; it reads ``S``
only with ``eval_6``, which its constant volume lacks (it fails when rendering), so a
constant ``S`` is refused. A cell whose matrix has a negative eigenvalue (beyond rounding)
is refused: no ellipsoid has it. So is, in a heterogeneous medium, a largest eigenvalue
above 1 (:meth:`max_projected_area`): its σt would exceed the majorant, which Mitsuba
does not scale by the projected area.
"""
from __future__ import annotations

import numpy as np

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.frame import Frame
from gptrace.core.warp import square_to_cosine_hemisphere
from gptrace.registry import register
from gptrace.volumes.volume import check_channels

from .phase import PhaseFunction

XX, YY, ZZ, XY, XZ, YZ = range(6)


def eigenvalues(props, data: np.ndarray) -> np.ndarray:
    """The eigenvalues (cells, 3), ascending, of every cell of ``data`` (..., 6); an error
    where a cell is no positive semi-definite matrix (to rounding)."""
    s = data.reshape(-1, 6).astype(np.float64)
    m = s[:, [XX, XY, XZ, XY, YY, YZ, XZ, YZ, ZZ]].reshape(-1, 3, 3)
    eig = np.linalg.eigvalsh(m)
    bad = np.flatnonzero(eig[:, 0] < -1e-6 * np.maximum(np.abs(eig[:, 2]), 1e-30))
    if bad.size:
        k = bad[0]
        raise props.error(f"'S': cell {k} ({s[k].tolist()}) is no positive semi-definite "
                          f"matrix (eigenvalues {eig[k].round(6).tolist()})")
    return eig


def ndf(wm: Array3f, s: list) -> Float:
    """``D(ωm)``, Heitz et al. 2015 eq. 9, with ``S⁻¹ = adj(S) / |S|``."""
    det = dr.abs(s[XX] * s[YY] * s[ZZ] - s[XX] * s[YZ] * s[YZ] - s[YY] * s[XZ] * s[XZ]
                 - s[ZZ] * s[XY] * s[XY] + 2.0 * s[XY] * s[XZ] * s[YZ])
    den = (wm.x * wm.x * (s[YY] * s[ZZ] - s[YZ] * s[YZ])
           + wm.y * wm.y * (s[XX] * s[ZZ] - s[XZ] * s[XZ])
           + wm.z * wm.z * (s[XX] * s[YY] - s[XY] * s[XY])
           + 2.0 * (wm.x * wm.y * (s[XZ] * s[YZ] - s[ZZ] * s[XY])
                    + wm.x * wm.z * (s[XY] * s[YZ] - s[YY] * s[XZ])
                    + wm.y * wm.z * (s[XY] * s[XZ] - s[XX] * s[YZ])))
    return dr.maximum(det, 0.0) * dr.safe_sqrt(det) / (dr.pi * den * den)


def projected_area(wi: Array3f, s: list) -> Float:
    """``σ(wi) = √(wiᵀ S wi)``, Heitz et al. 2015 eq. 10."""
    sigma2 = (wi.x * wi.x * s[XX] + wi.y * wi.y * s[YY] + wi.z * wi.z * s[ZZ]
              + 2.0 * (wi.x * wi.y * s[XY] + wi.x * wi.z * s[XZ] + wi.y * wi.z * s[YZ]))
    return dr.safe_sqrt(sigma2)


def sample_visible_normal(frame: Frame, u2, s: list) -> Array3f:
    """A normal drawn from the distribution of normals visible from ``frame.n``
    (Heitz et al. 2015, Appendix B, eq. 22), in world space."""
    e = (frame.s, frame.t, frame.n)   # the axes k, j, i
    full = [[s[XX], s[XY], s[XZ]], [s[XY], s[YY], s[YZ]], [s[XZ], s[YZ], s[ZZ]]]
    # S in the frame: the entries e_aᵀ S e_b.
    se = [[full[c][0] * e[b].x + full[c][1] * e[b].y + full[c][2] * e[b].z for c in range(3)]
          for b in range(3)]
    m = [[e[a].x * se[b][0] + e[a].y * se[b][1] + e[a].z * se[b][2] for b in range(3)]
         for a in range(3)]
    k, j, i = 0, 1, 2
    det = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
           - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
           + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    inv_sqrt_s_ii = dr.rsqrt(dr.maximum(m[i][i], 0.0))
    tmp = dr.safe_sqrt(m[j][j] * m[i][i] - m[j][i] * m[j][i])
    m_k = Array3f(dr.safe_sqrt(dr.abs(det)) / tmp, 0.0, 0.0)
    m_j = Array3f(-inv_sqrt_s_ii * (m[k][i] * m[j][i] - m[k][j] * m[i][i]) / tmp,
                  inv_sqrt_s_ii * tmp, 0.0)
    m_i = inv_sqrt_s_ii * Array3f(m[k][i], m[j][i], m[i][i])
    uvw = square_to_cosine_hemisphere(u2)
    return frame.to_world(dr.normalize(uvw.x * m_k + uvw.y * m_j + uvw.z * m_i))


@register("phase", "sggx")
class SGGXPhaseFunction(PhaseFunction):
    microflake = True

    def __init__(self, props):
        if not props.has("S"):
            raise props.error("missing required parameter 'S' (a six-channel gridvolume)")
        v = props.ctx.resolve(props.raw("S")) if isinstance(props.raw("S"), dict) else None
        if v is None or v.get("type") != "gridvolume":
            raise props.error("'S' must be a six-channel gridvolume (Mitsuba 3.9.1 reads "
                              f"it only with eval_6, which no other volume has; got "
                              f"{props.raw('S')!r})")
        self.S = check_channels(props, "S", props.ctx.build(v, "volume", "S"), (6,))
        self.largest = float(eigenvalues(props, self.S.data)[:, 2].max())

    def max_projected_area(self) -> float:
        """The largest ``σ(wi)`` anywhere: √ of the largest eigenvalue of any cell (the
        grid interpolates the cells' matrices, whose largest eigenvalue is convex)."""
        return float(np.sqrt(self.largest))

    def static_key(self):
        return (id(self),)   # its grid is compiled in

    def _s(self, mei, active) -> list:
        return self.S.eval_6(mei.p, active)

    def projected_area(self, mei, active=True):
        return projected_area(mei.wi, self._s(mei, Bool(active)))

    def eval_pdf(self, mei, wo, active=True):
        active = Bool(active)
        s = self._s(mei, active)
        p = 0.25 * ndf(dr.normalize(wo + mei.wi), s) / projected_area(mei.wi, s)
        p = dr.select(active, p, 0.0)
        return p, p

    def sample(self, mei, u1, u2, active=True):
        active = Bool(active)
        s = self._s(mei, active)
        wm = sample_visible_normal(Frame.from_normal(mei.wi), u2, s)
        pdf = dr.select(active, 0.25 * ndf(wm, s) / projected_area(mei.wi, s), 0.0)
        wo = dr.normalize(wm * (2.0 * dr.dot(mei.wi, wm)) - mei.wi)   # wi mirrored about wm
        return wo, dr.select(active, dr.full(Float, 1.0, dr.width(wo)), 0.0), pdf
