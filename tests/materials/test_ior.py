"""Named indices of refraction (materials/ior.py) against Mitsuba's own values.

Run as a script, prints the conductor table from Mitsuba, to regenerate it:
``python tests/materials/test_ior.py``."""
import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.materials.ior import CONDUCTORS, DIELECTRICS, dielectric_ior
from gptrace.properties import Properties, SceneContext


def _props(d):
    return Properties(d, "bsdf", SceneContext({}, "<test>"), "bsdf")


def test01_dielectrics_match_mitsuba(mi):
    for name, value in DIELECTRICS.items():
        bsdf = mi.load_dict({"type": "dielectric", "int_ior": name, "ext_ior": 1.0})
        assert np.float32(value) == np.float32(mi.traverse(bsdf)["eta"]), name


def test02_conductors_match_mitsuba(mi):
    for name, (eta, k) in CONDUCTORS.items():
        p = mi.traverse(mi.load_dict({"type": "conductor", "material": name}))
        assert np.allclose(eta, np.ravel(p["eta.value"]), rtol=1e-6), name
        assert np.allclose(k, np.ravel(p["k.value"]), rtol=1e-6), name


def test03_names_numbers_and_errors():
    assert dielectric_ior(_props({"int_ior": "Water"}), "int_ior", "bk7") == 1.333
    assert dielectric_ior(_props({"int_ior": 1.7}), "int_ior", "bk7") == 1.7
    assert dielectric_ior(_props({}), "int_ior", "bk7") == 1.5046
    with pytest.raises(SceneError, match="unknown material 'glas'"):
        dielectric_ior(_props({"int_ior": "glas"}), "int_ior", "bk7")
    with pytest.raises(SceneError, match="must be a positive number"):
        dielectric_ior(_props({"int_ior": -1.0}), "int_ior", "bk7")


if __name__ == "__main__":
    import os

    import gptrace  # noqa: F401  (before mitsuba)
    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")
    folder = os.path.join(os.path.dirname(mi.__file__), "data", "ior")
    for m in sorted({f.split(".")[0] for f in os.listdir(folder) if f.endswith(".eta.spd")}):
        p = mi.traverse(mi.load_dict({"type": "conductor", "material": m}))
        eta, k = (np.ravel(p[key]) for key in ("eta.value", "k.value"))
        print(f'    "{m}": (({", ".join("%.9g" % x for x in eta)}), '
              f'({", ".join("%.9g" % x for x in k)})),')
