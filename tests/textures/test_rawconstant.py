"""``rawconstant`` against Mitsuba's: its values taken as given, and its bad input."""
import numpy as np
import pytest

from gptrace.backend import dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.errors import SceneError
from gptrace.loader import load_plugin


#: Values of every kind: a float in and out of [0, 1], 3-vectors in and out of it.
VALUES = [0.3, -2.0, 7.5, [0.3, 0.2, 1.5], [-1.0, 0.0, 4.0]]


@pytest.mark.parametrize("value", VALUES)
@pytest.mark.parametrize("host,param", [("diffuse", "reflectance"), ("area", "radiance"),
                                        ("conductor", "eta")])
def test01_value_as_given_in_every_kind_of_parameter(mi, value, host, param):
    """No bound check, no colour conversion, for a reflectance, a radiance and an index
    of refraction alike: the value Mitsuba holds (``mi.traverse``), to float32 rounding."""
    d = {"type": host, param: {"type": "rawconstant", "value": value}}
    ours = getattr(load_plugin(d), param)
    theirs = np.array(mi.traverse(mi.load_dict(d))[f"{param}.value"]).ravel()
    np.testing.assert_allclose(ours.mean(), np.broadcast_to(theirs, (3,)), rtol=1e-7)


@pytest.mark.parametrize("value", [0.3, [0.3, 0.2, 1.5]])
def test02_eval_and_eval_1_match_mitsuba(mi, value):
    """``eval`` (and ``eval_1`` of a float) equal Mitsuba's at random uv; a 3-vector has
    no ``eval_1`` in either renderer."""
    d = {"type": "rawconstant", "value": value}
    ours, theirs = load_plugin(d, "texture"), mi.load_dict(d)
    uv = np.random.default_rng(0).random((2, 64))
    si = dr.zeros(SurfaceInteraction, 64)
    si_mi = dr.zeros(mi.SurfaceInteraction3f, 64)
    si_mi.uv = mi.Point2f(*uv)
    np.testing.assert_array_equal(np.broadcast_to(np.array(ours.eval(si)), (3, 64)),
                                  np.broadcast_to(np.array(theirs.eval(si_mi)), (3, 64)))
    if np.ndim(value) == 0:
        assert np.array(ours.eval_1(si)).ravel()[0] == np.array(theirs.eval_1(si_mi)).ravel()[0]
    else:
        with pytest.raises(Exception, match="3D-valued"):
            theirs.eval_1(si_mi)
        with pytest.raises(ValueError, match="3-vector value .* no single value"):
            ours.eval_1(si)


@pytest.mark.parametrize("d,message", [
    ({"type": "rawconstant"}, "missing required parameter 'value'"),
    ({"type": "rawconstant", "value": {"type": "rgb", "value": [0.1, 0.2, 0.3]}},
     "parameter 'value' must be a finite float or 3-vector"),
    ({"type": "rawconstant", "value": [0.1, 0.2]},
     r"parameter 'value' must be a finite float or 3-vector \(got \[0.1, 0.2\]\)")])
def test03_bad_value_rejected_as_by_mitsuba(mi, d, message):
    with pytest.raises(Exception):
        mi.load_dict({"type": "diffuse", "reflectance": d})
    with pytest.raises(SceneError, match=r"'reflectance': texture 'rawconstant': " + message):
        load_plugin({"type": "diffuse", "reflectance": d})


@pytest.mark.parametrize("name", ["spectral", "mono"])
@pytest.mark.parametrize("value", [0.3, -2.0, [0.3, 0.2, 1.5]])
def test04_spectral_and_mono_as_mitsuba(name, value):
    """In spectral and mono a float is that value at every wavelength, alone and packed
    with other diffuse BSDFs' constants; a 3-vector's ``eval`` is refused, as Mitsuba
    refuses it ("not defined for 3 channels")."""
    import copy

    from gptrace.backend import Array4f, Float, UInt32
    from gptrace.core import variant
    from gptrace.plugin import PluginTable
    from tests.spectral_mitsuba import mitsuba_in
    with mitsuba_in(name) as mi:
        t = mi.load_dict({"type": "rawconstant", "value": copy.deepcopy(value)})
        si = mi.SurfaceInteraction3f()
        if name == "spectral":
            si.wavelengths = mi.Spectrum([450, 500, 600, 700])
        try:
            theirs = np.array(t.eval(si)).ravel()
        except RuntimeError as e:
            theirs = str(e)
    with variant.using(name):
        d = {"type": "diffuse", "reflectance": {"type": "rawconstant", "value": value}}
        bsdf = load_plugin(d)
        si = dr.zeros(SurfaceInteraction, 1)
        si.wavelengths = Array4f(Float(450), Float(500), Float(600), Float(700))
        if isinstance(theirs, str):
            assert "3 channels" in theirs
            with pytest.raises(ValueError, match="3 channels"):
                bsdf.reflectance.eval(si)
            return
        group = PluginTable([bsdf, load_plugin({"type": "diffuse", "reflectance": 0.5})])
        packed = group.groups[0].view(UInt32(0), True).reflectance.eval(si)
        for ours in (bsdf.reflectance.eval(si), packed):
            np.testing.assert_allclose(np.array(ours).ravel(), theirs, rtol=1e-6)
