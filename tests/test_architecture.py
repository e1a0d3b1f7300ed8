"""The walk-through of docs/architecture.md holds: a BSDF defined in one new file of
``materials/``, as shown there, is found by the registry, loads by its name and renders,
its parameters gathered per lane."""
import re
import sys
from pathlib import Path

import numpy as np

import gptrace.materials
from gptrace import registry
from gptrace.loader import load_dict
from gptrace.render import render

DOC = Path(__file__).resolve().parents[1] / "docs" / "architecture.md"


def scene(bsdfs: dict) -> dict:
    """Two spheres with the given BSDFs under a uniform environment."""
    return {"type": "scene",
            "sensor": {"type": "perspective", "fov": 50,
                       "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 4],
                                             [0, 0, 0, 1.0]]),
                       "film": {"type": "hdrfilm", "width": 16, "height": 8,
                                "rfilter": {"type": "box"}}},
            "env": {"type": "constant", "radiance": 1.0},
            "left": {"type": "sphere", "center": [-1.1, 0, 0], "bsdf": bsdfs["left"]},
            "right": {"type": "sphere", "center": [1.1, 0, 0], "bsdf": bsdfs["right"]}}


def test01_documented_bsdf_is_one_new_file(tmp_path, monkeypatch):
    # The file goes into a folder that gptrace.materials spans for this test, and the
    # registry into copies, so that the example leaves no trace in other tests.
    registry.supported()
    monkeypatch.setattr(registry, "_plugins", {k: dict(v) for k, v in registry._plugins.items()})
    monkeypatch.setattr(registry, "_index", dict(registry._index))
    monkeypatch.setattr(gptrace.materials, "__path__", [*gptrace.materials.__path__,
                                                        str(tmp_path)])
    code = re.search(r"## Adding a BSDF.*?```python\n(.*?)```", DOC.read_text(), re.S).group(1)
    (tmp_path / "tinted.py").write_text(code)
    try:
        cls = registry.plugin_class("bsdf", "tinted")   # found by scanning the package
        assert cls.__module__ == "gptrace.materials.tinted" and "tinted" in registry.names("bsdf")
        _render_both()
    finally:
        sys.modules.pop("gptrace.materials.tinted", None)


def _render_both():
    tinted = {"left": {"type": "tinted", "tint": {"type": "rgb", "value": [0.8, 0.4, 0.2]},
                       "strength": 0.5},
              "right": {"type": "tinted", "tint": 0.9, "strength": 0.25}}
    diffuse = {"left": {"type": "diffuse", "reflectance": {"type": "rgb",
                                                            "value": [0.4, 0.2, 0.1]}},
               "right": {"type": "diffuse", "reflectance": 0.225}}
    a = render(load_dict(scene(tinted)), spp=16, seed=3).image
    b = render(load_dict(scene(diffuse)), spp=16, seed=3).image
    # The same estimator with the same samples: equal up to float32 rounding order.
    assert np.allclose(a, b, rtol=1e-5, atol=1e-6)
    assert a[:, :8].mean() != a[:, 8:].mean()  # the two instances kept their own values
    assert len(load_dict(scene(tinted)).bsdfs.table.groups) == 1   # gathered per lane
