r"""``moment``: the first and second moments of nested integrators, as AOV layers.

Mitsuba's ``moment`` integrator (``src/integrators/moment.cpp``), which its render tests
wrap around the integrator under test to get per-pixel variances. Each nested
integrator (any key, at least one) estimates the radiance L of the camera ray; its
sample is recorded in CIE XYZ (Mitsuba's ``srgb_to_xyz``,
:data:`gptrace.core.color.SRGB_TO_XYZ`, of its linear sRGB: a spectral sample's
through :func:`integrators.common.layer_rgb`) and squared, per channel, so that the film's
filtered means of the layers

    ``key.X/Y/Z``      m₁ ≈ E[XYZ(L)]      (the first moment)
    ``m2_key.X/Y/Z``   m₂ ≈ E[XYZ(L)²]     (the second moment)

give the pixel's variance of one sample as m₂ - m₁² (with the box filter, the plain
means over the pixel's samples). A nested integrator's own AOVs come first, as
``key.<name>``, and have ``m2_key.<name>`` squares too. The layers of all nested
integrators come in their order, then all the ``m2_`` layers in the same order, as
Mitsuba lists them. The nested integrators draw their samples one after the other from
the path's sampler; the first one's (L, valid) is the integrator's own, which the film
records as its image. A radiance sample that the render loop zeroes as bad (NaN,
infinite or negative, ``gptrace/render/loop.py``) is zero in both moments, so that m₁ is
the image's. No parameters: Mitsuba reads ``hide_emitters`` on it and ignores it,
gptrace refuses it.
"""
from __future__ import annotations

from gptrace import registry
from gptrace.backend import dr
from gptrace.core import variant
from gptrace.core.color import SRGB_TO_XYZ
from gptrace.registry import register

from .common import Integrator, layer_rgb, sample_with_aovs


@register("integrator", "moment")
class MomentIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        self.integrators = []          # (key, integrator)
        for key, child in props.children():
            kind = registry.kind_of(child["type"])
            if kind != "integrator":
                at = child.get("__where__", child["type"])
                raise props.error(f"nested plugin '{key}' ({at}) is a {kind or 'unknown'} "
                                  "plugin, not an integrator: moment nests integrators only")
            self.integrators.append((key, props.ctx.build(child, "integrator", key)))
        if not self.integrators:
            raise props.error("no nested integrator: nothing to take the moments of")

    def aov_names(self) -> list[str]:
        """The channel names of :meth:`sample_aovs`, Mitsuba's, in its order: per nested
        integrator its AOVs and ``X, Y, Z``, then the ``m2_`` squares of them all."""
        m1 = []
        for key, integrator in self.integrators:
            m1 += [f"{key}.{c}" for c in getattr(integrator, "aov_names", list)()]
            m1 += [f"{key}.{c}" for c in "XYZ"]
        return m1 + [f"m2_{name}" for name in m1]

    def sample(self, scene, sampler, ray, active=True):
        """The first nested integrator's (L, valid)."""
        L, valid, _ = self.sample_aovs(scene, sampler, ray, active)
        return L, valid

    def sample_aovs(self, scene, sampler, ray, active=True):
        """(L, valid, channels): the channels as Floats, in :meth:`aov_names` order."""
        m1 = []                        # the sample of each first-moment layer
        for k, (_, integrator) in enumerate(self.integrators):
            L_k, valid_k, nested = sample_with_aovs(integrator, scene, sampler, ray, active)
            L_k = variant.spectrum_type()(L_k)
            # The render loop's bad samples (gptrace/render/loop.py) count as 0: judged
            # on the spectrum, as the loop judges them.
            good = dr.all(dr.isfinite(L_k) & (L_k >= 0))
            if variant.is_mono():      # Mitsuba's moment: the one value in X, Y and Z
                xyz = [L_k.x] * 3
            else:
                rgb = layer_rgb(L_k, ray.wavelengths)
                xyz = [rgb.x * r[0] + rgb.y * r[1] + rgb.z * r[2] for r in SRGB_TO_XYZ]
            m1 += nested + [dr.select(good, v, 0.0) for v in xyz]
            if k == 0:
                L, valid = L_k, valid_k
        m2 = [v * v for v in m1]       # and of each second-moment layer
        return L, valid, m1 + m2
