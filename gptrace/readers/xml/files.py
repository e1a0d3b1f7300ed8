"""Files a scene names: search paths, ``<path>``, ``<include>`` and ``filename`` values."""
from __future__ import annotations

import os
import warnings

from ...errors import SceneError
from ...limits import check_file_size, limit
from .tree import Node, SceneFile, check_attrs, fail



def find(raw: str, search) -> str | None:
    """``dir/raw`` for the first folder in ``search`` where it exists (Mitsuba's FileResolver)."""
    if os.path.isabs(raw):
        return raw if os.path.exists(raw) else None
    for d in search:
        cand = os.path.normpath(os.path.join(d, raw))
        if os.path.exists(cand):
            return cand
    return None


def resolve(raw: str, search) -> str:
    """The absolute path of ``raw`` found on ``search``; ``raw`` itself if it is nowhere."""
    found = find(raw, search)
    return os.path.abspath(found) if found else raw


def resolve_filenames(filenames: list, root: SceneFile):
    """Replace each ``(dict, key, raw value, file)`` entry's value by its resolved path."""
    for d, key, raw, f in filenames:
        # Mitsuba resolves every filename with the main file's search path, also
        # for elements from included files; their own folder is gptrace's fallback.
        d[key] = resolve(raw, root.search + f.search)


def read_scene_file(path: str, display: str, depth: int) -> bytes:
    # Mitsuba's limit (ParserConfig::max_include_depth); it also stops include cycles.
    max_depth = limit("include_depth")
    if depth >= max_depth:
        raise SceneError(f"includes nested deeper than {max_depth} (an include cycle?; "
                         "GPTRACE_MAX_INCLUDE_DEPTH raises the limit)", display)
    try:
        check_file_size(path, "scene file")
    except ValueError as e:
        raise SceneError(str(e), display) from None
    try:
        with open(path, "rb") as fh:
            return fh.read()
    except OSError as e:
        raise SceneError(f"cannot read scene file: {e.strerror}", display) from None


def add_search_path(f: SceneFile, node: Node, root_level: bool):
    """A ``<path>`` element: its folder goes first on the search path of ``f``."""
    check_attrs(f, node, ["value"])
    if not root_level:
        fail(f, node, "<path> can only be a child of the root element")
    raw = node.attrs["value"]
    found = find(raw, f.search)
    if found is None or not os.path.isdir(found):
        # Mitsuba rejects the file here; a folder that does not exist cannot
        # change how any filename resolves, so gptrace only warns.
        warnings.warn(f'{f.display}:{node.line}: <path> folder "{raw}" not found; ignored',
                      stacklevel=2)
        return
    f.search.insert(0, found)


def locate_include(f: SceneFile, node: Node) -> tuple[str, list]:
    """The file an ``<include>`` names, and the search path for the files it names in turn."""
    check_attrs(f, node, ["filename"], ["name"])
    raw = node.attrs["filename"]
    found = find(raw, f.search)
    if found is None:
        fail(f, node, f'included file "{raw}" not found (searched: {", ".join(f.search)})')
    return found, [os.path.dirname(found) or "."] + f.search


def included_from(e: SceneError, f: SceneFile, node: Node) -> SceneError:
    """``e``, raised while opening an included file, with the ``<include>`` that named it."""
    err = SceneError(f"{e}\n  (included from {f.display}:{node.line})")
    err.file, err.line, err.element = e.file, e.line, e.element
    return err
