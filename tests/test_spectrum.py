"""Spectrum-to-RGB reduction against Mitsuba 3's RGB variant."""
from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import gptrace  # noqa: F401  (sets up the LLVM library path before mitsuba loads)
from gptrace.core.spectrum import (XYZ_TO_SRGB, cie1931_table, cie1931_xyz, cie_d65,
                              constant_spectrum_to_rgb, d65_to_rgb, parse_spectrum_string,
                              read_spd, spectrum_to_rgb, unsupported_spectrum)

mi = pytest.importorskip("mitsuba")
mi.set_variant("llvm_ad_rgb")

REPO = Path(__file__).resolve().parents[1]


def _scenes_root() -> Path | None:
    for c in (os.environ.get("GPTRACE_SCENES"), REPO / "shared" / "scenes",
              REPO.parent / "shared" / "scenes"):
        if c and Path(c).is_dir():
            return Path(c)
    return None


SCENES = _scenes_root()
CBOX_DIR = SCENES / "mi-cbox" / "scenes" / "cbox" if SCENES else None


def _xml_spectra():
    """(id, text, kind) for every <spectrum> in cbox.xml and bsdfs-spectral.xml."""
    if CBOX_DIR is None:
        return []
    out = []
    for name in ("cbox.xml", "fragments/bsdfs-spectral.xml"):
        root = ET.parse(CBOX_DIR / name).getroot()
        for parent in root.iter():
            for child in parent:
                if child.tag == "spectrum":
                    kind = "emission" if parent.tag == "emitter" else "reflectance"
                    out.append((f"{name}:{parent.get('id') or parent.tag}:{child.get('name')}",
                                child.get("value"), kind))
    return out


XML_SPECTRA = _xml_spectra()


def _mi_value(params, key):
    return np.array(params[key], dtype=np.float64).ravel()


def _mi_rgb(pairs, kind):
    spec = {"type": "spectrum", "value": pairs}
    if kind == "emission":
        obj = mi.load_dict({"type": "area", "radiance": spec})
        return _mi_value(mi.traverse(obj), "radiance.value")
    if kind == "unbounded":
        obj = mi.load_dict({"type": "conductor", "eta": spec})
        return _mi_value(mi.traverse(obj), "eta.value")
    obj = mi.load_dict({"type": "diffuse", "reflectance": spec})
    return _mi_value(mi.traverse(obj), "reflectance.value")


def _close(ours, ref, rtol=1e-6, atol=1e-7):
    np.testing.assert_allclose(ours, np.broadcast_to(ref, (3,)), rtol=rtol, atol=atol)


@pytest.mark.skipif(not XML_SPECTRA, reason="cbox scene not found")
@pytest.mark.parametrize("ident,text,kind", XML_SPECTRA, ids=[s[0] for s in XML_SPECTRA])
def test_cbox_spectra_match_mitsuba(ident, text, kind):
    wl, val = parse_spectrum_string(text)
    ours = spectrum_to_rgb(wl, val, kind)
    _close(ours, _mi_rgb(list(zip(wl.tolist(), val.tolist())), kind))


@pytest.mark.skipif(not XML_SPECTRA, reason="cbox scene not found")
def test_xml_path_equals_dict_path():
    ident, text, kind = next(s for s in XML_SPECTRA if s[2] == "reflectance")
    bsdf = mi.load_string(f'<bsdf version="3.0.0" type="diffuse">'
                          f'<spectrum name="reflectance" value="{text}"/></bsdf>')
    wl, val = parse_spectrum_string(text)
    _close(spectrum_to_rgb(wl, val), _mi_value(mi.traverse(bsdf), "reflectance.value"))


RANDOM = np.random.default_rng(7)
RANDOM_SPECTRA = []
for _ in range(6):
    n = int(RANDOM.integers(2, 40))
    wl = np.sort(RANDOM.uniform(330.0, 880.0, n))
    RANDOM_SPECTRA.append((wl, RANDOM.uniform(0.0, 0.9, n)))
RANDOM_SPECTRA.append((np.array([360.0, 830.0]), np.array([1.0, 1.0])))
RANDOM_SPECTRA.append((np.array([500.0, 501.0, 620.0]), np.array([0.2, 0.9, 0.1])))


@pytest.mark.parametrize("kind", ["reflectance", "unbounded", "emission"])
@pytest.mark.parametrize("i", range(len(RANDOM_SPECTRA)))
def test_random_spectra_match_mitsuba(kind, i):
    wl, val = RANDOM_SPECTRA[i]
    if kind != "reflectance":
        val = val * 7.0  # exercise values above 1
    ours = spectrum_to_rgb(wl, val, kind)
    _close(ours, _mi_rgb(list(zip(wl.tolist(), val.tolist())), kind))


def test_clamping_matches_mitsuba():
    wl = [400.0, 550.0, 700.0]
    _close(spectrum_to_rgb(wl, [3.0, 4.0, 0.0]), _mi_rgb(list(zip(wl, [3.0, 4.0, 0.0])),
                                                        "reflectance"))
    # negative channels are clamped to 0 for unbounded kinds
    vals = [-3.0, 0.0, 4.0]
    _close(spectrum_to_rgb(wl, vals, "emission"), _mi_rgb(list(zip(wl, vals)), "emission"))


@pytest.mark.parametrize("kind", ["reflectance", "emission", "unbounded"])
@pytest.mark.parametrize("c", [0.0, 0.5, 1.0, 2.5])
def test_constant_spectrum(kind, c):
    _close(constant_spectrum_to_rgb(c, kind), _mi_rgb(c, kind))


def test_constant_emitter_value():
    np.testing.assert_allclose(constant_spectrum_to_rgb(1.0, "emission"),
                               [1.204794, 0.948291, 0.908916], atol=1e-6)


def test_cie_tables_match_mitsuba():
    w = np.linspace(350.0, 840.0, 491)
    ref = np.array([list(mi.cie1931_xyz(mi.Float(float(x)))) for x in w])
    ref = ref.reshape(len(w), 3).T
    np.testing.assert_allclose(cie1931_xyz(w), ref, rtol=1e-5, atol=1e-9)
    ref_d65 = np.array([float(mi.cie_d65(mi.Float(float(x)))[0]) for x in w])
    np.testing.assert_allclose(cie_d65(w), ref_d65, rtol=1e-5, atol=1e-9)
    assert cie1931_table().shape == (3, 95)
    np.testing.assert_allclose(XYZ_TO_SRGB @ np.ones(3), [1.204794, 0.948291, 0.908916],
                               atol=1e-6)


def test_cie1931_table_is_colour_sciences():
    """The stored table is colour-science's CIE 1931 2-degree observer at 5 nm, cast to
    float32 (and, by the test above, Mitsuba's)."""
    import colour
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    wl = 360.0 + 5.0 * np.arange(95)
    expected = np.asarray(cmfs[wl], dtype=np.float64).T.astype(np.float32)
    assert np.array_equal(cie1931_table(), expected)


def test_spd_file(tmp_path):
    p = tmp_path / "s.spd"
    p.write_text("# measured\n400 0.3\n500 0.5\n\n600 0.7\n700 0.2\n")
    wl, val = read_spd(p)
    np.testing.assert_array_equal(wl, [400, 500, 600, 700])
    for kind in ("reflectance", "emission"):
        spec = {"type": "spectrum", "filename": str(p)}
        if kind == "emission":
            ref = _mi_value(mi.traverse(mi.load_dict({"type": "area", "radiance": spec})),
                            "radiance.value")
        else:
            ref = _mi_value(mi.traverse(mi.load_dict({"type": "diffuse", "reflectance": spec})),
                            "reflectance.value")
        _close(spectrum_to_rgb(wl, val, kind), ref)


def test_spd_errors(tmp_path):
    with pytest.raises(OSError, match="missing.spd"):
        read_spd(tmp_path / "missing.spd")
    p = tmp_path / "bad.spd"
    p.write_text("400 0.3\n500 abc\n")
    with pytest.raises(ValueError, match=r"bad\.spd:2"):
        read_spd(p)
    p.write_text("500 0.3\n400 0.2\n")
    with pytest.raises(ValueError, match="increasing"):
        read_spd(p)


def test_parse_spectrum_string():
    assert parse_spectrum_string("0.25") == 0.25
    wl, val = parse_spectrum_string("400:0.1, 500:0.2 600:0.3")
    np.testing.assert_array_equal(wl, [400, 500, 600])
    np.testing.assert_array_equal(val, [0.1, 0.2, 0.3])
    for bad in ("400:0.1", "400-0.1, 500:2", "500:0.1, 400:0.2"):
        with pytest.raises(ValueError):
            parse_spectrum_string(bad)


def test_bad_input():
    with pytest.raises(ValueError, match="kind"):
        spectrum_to_rgb([400, 500], [1, 1], "radiance")
    with pytest.raises(ValueError, match="increasing"):
        spectrum_to_rgb([500, 400], [1, 1])
    with pytest.raises(ValueError, match="two"):
        spectrum_to_rgb([500], [1])


def test_d65_and_unsupported_plugins():
    ref = mi.traverse(mi.load_dict({"type": "area", "radiance": {"type": "d65", "scale": 2.0}}))
    _close(d65_to_rgb(2.0), _mi_value(ref, "radiance.value"))
    ref = mi.traverse(mi.load_dict({"type": "area",
                                    "radiance": {"type": "d65", "color": [0.5, 0.2, 0.1]}}))
    _close(d65_to_rgb(1.0, [0.5, 0.2, 0.1]), _mi_value(ref, "radiance.value"))
    ref = mi.traverse(mi.load_dict({"type": "area", "radiance": {
        "type": "d65", "color": [0.5, 0.2, 0.1], "scale": 2.0}}))
    _close(d65_to_rgb(2.0, [0.5, 0.2, 0.1]), _mi_value(ref, "radiance.value"))
    assert "blackbody" in str(unsupported_spectrum("blackbody"))


@pytest.mark.parametrize("material", ["Au", "Cu"])
def test_conductor_presets_use_no_d65(material):
    # Named IOR presets skip D65 weighting, unlike spectrum-valued eta/k.
    data = Path(mi.__file__).parent / "data" / "ior"
    if not (data / f"{material}.eta.spd").exists():
        pytest.skip("mitsuba's IOR data not installed")
    ref = mi.traverse(mi.load_dict({"type": "conductor", "material": material}))
    for part in ("eta", "k"):
        wl, val = read_spd(data / f"{material}.{part}.spd")
        _close(spectrum_to_rgb(wl, val, "emission"), _mi_value(ref, f"{part}.value"))


def _ours(d, key):
    from gptrace.loader import load_plugin
    return getattr(load_plugin(d), key).constant


# The three kinds of property a spectrum plugin meets: an emitter's radiance, a bounded
# reflectance, an unbounded conductor eta (plugin dict, its parameter, Mitsuba's key).
_KINDS = [("area", "radiance"), ("diffuse", "reflectance"), ("conductor", "eta")]


@pytest.mark.parametrize("plugin,param", _KINDS)
def test_uniform_and_srgb_plugins_match_mitsuba(plugin, param):
    """``uniform`` is its grey value for every kind of property (an emitter's too, unlike
    a constant ``spectrum``), unchecked; ``srgb`` is its colour, in [0, 1] unless
    ``unbounded``: on 20 random values each, equal to Mitsuba's to float32 rounding."""
    rng = np.random.default_rng(7)
    specs = [{"type": "uniform", "value": float(x)} for x in rng.uniform(0, 4, 10)]
    specs += [{"type": "srgb", "color": c.tolist()} for c in rng.random((10, 3))]
    specs += [{"type": "srgb", "color": c.tolist(), "unbounded": True}
              for c in rng.uniform(0, 5, (10, 3))]
    specs += [{"type": "srgb", "color": {"type": "rgb", "value": [0.1, 0.2, 0.3]}}]
    for spec in specs:
        d = {"type": plugin, param: spec}
        _close(_ours(d, param), _mi_value(mi.traverse(mi.load_dict(d)), f"{param}.value"))


@pytest.mark.parametrize("spec,message", [
    ({"type": "srgb", "color": [1.5, 0.2, 0.1]}, r"color must lie in \[0, 1\] unless unbounded"),
    ({"type": "srgb"}, "needs a 'color'"),
    ({"type": "uniform"}, "needs a 'value'"),
    ({"type": "uniform", "value": 1.0, "lambda_min": 400}, r"unsupported parameter\(s\) \['lambda_min'\]")])
def test_uniform_and_srgb_bad_input_rejected_as_by_mitsuba(spec, message):
    from gptrace.errors import SceneError
    from gptrace.loader import load_plugin
    d = {"type": "area", "radiance": spec}
    with pytest.raises(Exception):
        mi.load_dict(d)
    with pytest.raises(SceneError, match=r"emitter 'area': parameter 'radiance': .*" + message):
        load_plugin(d)


@pytest.mark.parametrize("spec", [
    {"type": "blackbody", "temperature": 5000.0},
    {"type": "regular", "wavelength_min": 400.0, "wavelength_max": 700.0,
     "values": "0.1, 0.5, 0.9"},
    {"type": "irregular", "wavelengths": "400, 500, 700", "values": "0.1, 0.5, 0.9"}],
    ids=lambda s: s["type"])
def test_spectral_only_plugins_refused_where_mitsuba_cannot_evaluate_them(tmp_path, spec):
    """Mitsuba's RGB variant loads ``blackbody``, ``regular`` and ``irregular`` and fails
    when it evaluates them; gptrace refuses them on loading, naming file, element and
    parameter."""
    from gptrace.errors import SceneError
    from gptrace.loader import load_file
    emitter = mi.load_dict({"type": "area", "radiance": spec})
    si = mi.SurfaceInteraction3f()
    si.wi, si.uv = mi.Vector3f(0, 0, 1), mi.Point2f(0.5, 0.5)
    with pytest.raises(Exception, match="[Nn]ot implemented"):
        emitter.eval(si)
    params = "".join(f'<{"float" if isinstance(v, float) else "string"} name="{k}" value="{v}"/>'
                     for k, v in spec.items() if k != "type")
    path = tmp_path / "spectral.xml"
    path.write_text(f'<scene version="3.0.0"><shape type="sphere"><emitter type="area">'
                    f'<spectrum name="radiance" type="{spec["type"]}">{params}</spectrum>'
                    '</emitter></shape></scene>')
    with pytest.raises(SceneError, match=rf"spectral.xml:1 .*emitter 'area': parameter "
                                         rf"'radiance': spectrum plugin '{spec['type']}' "
                                         "cannot be evaluated in an RGB variant"):
        load_file(path)
