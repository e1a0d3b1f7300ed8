"""Curve files and both renderers' scenes of them, for the curve shapes' tests."""
import numpy as np

from gptrace.loader import load_dict

from ..adapters import mi_dict

#: The interaction fields compared with Mitsuba's.
FIELDS = ("t", "p", "n", "sh_frame.n", "sh_frame.s", "sh_frame.t", "wi", "uv", "dp_du",
          "dp_dv")


def write_curves(path, parts: list[np.ndarray]) -> str:
    """Write the curves ``parts`` ((N, 4) ``x y z radius`` each) as Mitsuba's ``.txt``."""
    path.write_text("\n\n".join("\n".join(" ".join(f"{x:.7g}" for x in row) for row in c)
                                for c in parts) + "\n")
    return str(path)


def load_curves_both(mi, plugin: dict):
    """gptrace's and Mitsuba's scene of the one curve shape ``plugin``."""
    scene = {"type": "scene", "c": plugin}
    return load_dict(scene), mi.load_dict(mi_dict(mi, scene))
