"""Scenes that ship with gptrace.

- ``cornell-box.xml``: the Cornell box that ``mitsuba.cornell_box()`` builds, in the same
  units and with the same parameters; the default scene of ``gptrace render``.
"""
from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).resolve().parent


def path(name: str) -> Path:
    """Path of a built-in scene file by name (with or without ``.xml``)."""
    p = HERE / (name if name.endswith(".xml") else name + ".xml")
    if not p.is_file():
        available = ", ".join(sorted(q.stem for q in HERE.glob("*.xml")))
        raise FileNotFoundError(f"no built-in scene {name!r} (available: {available})")
    return p


def default_scene_path() -> Path:
    return path("cornell-box")
