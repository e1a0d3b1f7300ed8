"""Scenes that ship with gptrace, and the one rule that turns a scene argument into a
file.

- ``cornell-box.xml``: the Cornell box that ``mitsuba.cornell_box()`` builds, in the same
  units and with the same parameters; the default scene of ``gptrace render``.
"""
from __future__ import annotations

import os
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


def resolve(scene):
    """What a scene argument names: a dict as it is; None, the default scene; an
    existing file; the name of a built-in scene (``cornell-box``, ``validation/cbox``);
    or else, if it looks like a path (it ends in ``.xml`` or holds a separator), that
    path, which the loader then reports missing."""
    if scene is None:
        return str(default_scene_path())
    if isinstance(scene, dict):
        return scene
    if isinstance(scene, os.PathLike):
        scene = os.fspath(scene)
    if not isinstance(scene, str):
        raise TypeError(f"scene must be a path, a name or a dict (got {type(scene).__name__})")
    if os.path.isfile(scene):
        return scene
    try:
        return str(path(scene))
    except FileNotFoundError:
        if scene.endswith(".xml") or os.sep in scene:
            return scene
        raise
