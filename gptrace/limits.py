"""Limits that protect the machine from absurd inputs, checked before anything of that
size is allocated; each can be raised (or lowered) by an environment variable.

=================  ===========================  ============  ==================================
limit              environment variable         default       what it bounds
=================  ===========================  ============  ==================================
film_pixels        GPTRACE_MAX_FILM_PIXELS      2^28          pixels of a film; a render pass
                                                              traces at least one lane per
                                                              pixel, so also its lane count
image_pixels       GPTRACE_MAX_IMAGE_PIXELS     2^28          pixels of a texture or envmap file
mesh_elements      GPTRACE_MAX_MESH_ELEMENTS    2^31 - 1      vertices or faces of a mesh file
file_bytes         GPTRACE_MAX_FILE_BYTES       2^34 (16 GiB) size of a scene, mesh or image file
include_depth      GPTRACE_MAX_INCLUDE_DEPTH    15            nesting of ``<include>`` (Mitsuba's
                                                              ``max_include_depth``)
=================  ===========================  ============  ==================================
"""
from __future__ import annotations

import os

#: The deepest nesting of plugins (XML elements, dicts) accepted: far beyond any real
#: scene, and short of Python's recursion limit in the passes that recurse into a scene,
#: so it is fixed rather than configurable.
MAX_NESTING = 64

#: name -> (environment variable, default, what is counted)
LIMITS = {
    "film_pixels": ("GPTRACE_MAX_FILM_PIXELS", 2 ** 28, "pixels in a film"),
    "image_pixels": ("GPTRACE_MAX_IMAGE_PIXELS", 2 ** 28, "pixels in an image file"),
    "mesh_elements": ("GPTRACE_MAX_MESH_ELEMENTS", 2 ** 31 - 1, "vertices or faces of a mesh"),
    "file_bytes": ("GPTRACE_MAX_FILE_BYTES", 2 ** 34, "bytes in a file"),
    "include_depth": ("GPTRACE_MAX_INCLUDE_DEPTH", 15, "levels of nested includes"),
}


def limit(name: str) -> int:
    """The current value of limit ``name`` (its environment variable, else the default)."""
    env, default, _ = LIMITS[name]
    raw = os.environ.get(env)
    if raw is None or not raw.strip():
        return default
    try:
        value = int(float(raw))
    except (ValueError, OverflowError):
        raise ValueError(f"environment variable {env}={raw!r} is not a number") from None
    return max(value, 0)


def check(name: str, value: int, what: str) -> None:
    """``ValueError`` naming ``what`` when ``value`` exceeds limit ``name``."""
    lim = limit(name)
    if value > lim:
        env, _, unit = LIMITS[name]
        raise ValueError(f"{what}: {value} {unit} is more than the limit of {lim} "
                         f"(set {env} to allow more)")


def check_file_size(path, what: str) -> None:
    """``ValueError`` when the file at ``path`` is larger than the ``file_bytes`` limit."""
    try:
        size = os.path.getsize(path)
    except OSError:
        return  # reported by the reader that opens it
    check("file_bytes", size, f"{what} {os.fspath(path)!r}")
