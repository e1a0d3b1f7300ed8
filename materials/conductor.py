"""``conductor``: an ideally smooth metal, the delta reflection ``wo = (-wi.x, -wi.y, wi.z)``.

The sample weight is ``specular_reflectance · F(cos θi, η + i k)``, with the unpolarised
Fresnel reflectance of a conductor per RGB channel (:func:`~.fresnel.fresnel_conductor`);
``eval`` and ``pdf`` are 0, as for every delta lobe. One-sided: nothing is reflected from
behind (``cos θi <= 0``). As Mitsuba's ``src/bsdfs/conductor.cpp``.

The complex index is ``eta`` and ``k`` (unbounded textures; defaults 0 and 1) or a named
``material`` (:data:`~.ior.CONDUCTORS`), never both; ``material="none"`` (the default) is
the ideal mirror, ``F = 1``. A named material is its RGB index in the RGB variant and its
measured spectra in the spectral one (:func:`~.ior.conductor_spectra`). An ``rgb`` eta or
k is, in the spectral variant, an sRGB spectrum of the colour clamped to [0, 1], as
Mitsuba 3.9.1's (:mod:`gptrace.core.spectral_value`): an index above 1 given as rgb
does not survive there. :func:`read_complex_ior` reads them for ``roughconductor`` too.
"""
from __future__ import annotations

from gptrace import param
from gptrace.backend import Bool, Float, dr
from gptrace.core import variant
from gptrace.registry import register
from gptrace.textures.sampled_spectrum import SampledSpectrum
from gptrace.textures.texture import ConstantTexture

from .bsdf import BSDF, BSDFSample
from .fresnel import fresnel_conductor, reflect
from .ior import conductor_ior, conductor_spectra


def read_complex_ior(props):
    """(eta, k) textures of a conductor, from ``eta``/``k`` or ``material``, with Mitsuba's
    rules: either form, not both; an unknown material is an error."""
    material = props.string("material", "none")
    if props.has("eta") or props.has("k") or material == "none":
        # Mitsuba reads eta and k only in this branch, so a `k` given with a material
        # is an error there too (an unused parameter).
        if material != "none":
            raise props.error(f"give either 'eta'/'k' or 'material' ({material!r}), not both")
        return props.texture("eta", 0.0, "unbounded"), props.texture("k", 1.0, "unbounded")
    try:
        eta, k = conductor_ior(material)
    except KeyError as e:
        raise props.error(e.args[0]) from None
    if variant.is_spectral():
        # The measured spectra, interpolated linearly (Mitsuba's irregular spectra).
        return tuple(SampledSpectrum(*s, rgb=rgb)
                     for s, rgb in zip(conductor_spectra(material), (eta, k)))
    return ConstantTexture(eta), ConstantTexture(k)


def conductor_fresnel(bsdf, si, cos_theta, active):
    """``F(cos_theta, η + i k)`` per channel, with the BSDF's ``eta`` and ``k`` at ``si``."""
    return fresnel_conductor(Float(cos_theta), bsdf.eta.eval(si, active), bsdf.k.eval(si, active))


@register("bsdf", "conductor")
class Conductor(BSDF):
    variants = ("rgb", "spectral", "mono")
    eta = param.texture()
    k = param.texture()
    specular_reflectance = param.texture("specular_reflectance", 1.0, "reflectance")
    smooth = False  # a delta lobe only: emitter sampling cannot find its paths

    def __init__(self, props):
        super().__init__(props)
        self.eta, self.k = read_complex_ior(props)

    def eval_pdf(self, si, wo, active=True):
        n = dr.width(wo)
        return dr.zeros(variant.spectrum_type(), n), dr.zeros(Float, n)

    def sample(self, si, u1, u2, active=True):
        ok = Bool(active) & (si.wi.z > 0)
        value = self.specular_reflectance.eval(si, ok) * conductor_fresnel(self, si, si.wi.z, ok)
        # Mitsuba reports pdf 1 on every lane; here a lane that reflects nothing has pdf 0,
        # the convention of every gptrace BSDF for a failed sample.
        bs = BSDFSample(wo=reflect(si.wi), pdf=dr.select(ok, 1.0, 0.0), delta=Bool(True),
                        eta=Float(1.0), null=Bool(False))
        return bs, dr.select(ok, value, 0.0)
