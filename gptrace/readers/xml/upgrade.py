"""The ``version`` of a scene file, and the renaming that files older than 2.0 need."""
from __future__ import annotations

import re

from ...core.transform import scale, translate
from .tree import Node, SceneFile, fail


def read_version(f: SceneFile, root: Node) -> tuple:
    """``(major, minor, patch)`` from the root element's ``version`` attribute."""
    if "version" not in root.attrs:
        fail(f, root, "missing required attribute \"version\" on the root element")
    ver = root.attrs["version"].strip()
    if not re.fullmatch(r"\d+(\.\d+){0,2}", ver):
        fail(f, root, f'invalid version number "{ver}"')
    return tuple(int(x) for x in (ver.split(".") + ["0", "0"])[:3])


def _camel_to_underscore(name: str) -> str:
    # Mitsuba's camel_to_underscore_case: "intIOR" -> "int_ior", "toWorld" -> "to_world".
    out, i = [], 0
    while i < len(name):
        c = name[i]
        if i > 0 and name[i - 1].islower() and c.isupper():
            out.append("_" + c.lower())
            while i + 1 < len(name) and name[i + 1].isupper():
                i += 1
                out.append(name[i].lower())
        else:
            out.append(c)
        i += 1
    return "".join(out)


def upgrade_v1(obj: dict):
    """Mitsuba's ``upgrade_from_v1``: camelCase names, diffuse_reflectance, uv offsets."""
    for k in list(obj):
        if k in ("type", "id") or k.startswith("_"):
            continue
        nk = _camel_to_underscore(k)
        if nk != k:
            obj[nk] = obj.pop(k)
    if obj["type"] == "diffuse" and "diffuse_reflectance" in obj:
        obj["reflectance"] = obj.pop("diffuse_reflectance")
    uv = {k: obj.pop(k) for k in ("uoffset", "voffset", "uscale", "vscale") if k in obj}
    if uv:
        obj["to_uv"] = (scale([uv.get("uscale", 1.0), uv.get("vscale", 1.0), 1.0])
                        @ translate([uv.get("uoffset", 0.0), uv.get("voffset", 0.0), 0.0]))


def upgrade(f: SceneFile, obj: dict):
    """Bring ``obj``, read from ``f``, to the current format."""
    if f.version < (2, 0, 0):
        upgrade_v1(obj)
