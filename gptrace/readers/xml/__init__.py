"""Mitsuba 3 scene files (XML) to scene dicts in the format ``mitsuba.load_dict`` accepts.

``load_xml(path, **params)`` and ``load_xml_string(text, base_dir, **params)`` parse a
file and return one nested dict, so a single builder serves XML scenes and Python
dicts. The format:

- An object element (``<shape type="obj">``...) becomes
  ``{'type': 'obj', '__where__': 'file.xml:12 <shape type="obj">', '__tag__': 'shape', ...}``,
  plus ``'id'`` when the element has one. ``__tag__`` is the object category
  (``<spectrum type=...>`` counts as a texture, as in Mitsuba). Keys starting with
  ``__`` are metadata for error messages; consumers strip them.
- Inside an object, a child is stored under its ``name`` attribute, or under
  ``_arg_N`` (Mitsuba's naming, counted per parent) when it has none. At the top
  level an unnamed object is stored under its ``id``; without one, the first
  sensor and integrator under ``'sensor'`` and ``'integrator'``, everything else
  under ``'<tag>_<n>'`` (``'shape_0'``, ``'shape_1'``...). Document order is kept.
- Values: ``float`` -> float, ``integer`` -> int, ``boolean`` -> bool, ``string`` ->
  str (a ``filename`` becomes an absolute path where the file exists),
  ``point``/``vector`` -> ``[x, y, z]``, ``rgb`` -> ``{'type': 'rgb', 'value': [r, g, b]}``,
  ``spectrum`` -> ``{'type': 'spectrum', 'value': v}``, ``{'type': 'spectrum',
  'value': [(wavelength, v), ...]}`` or ``{'type': 'spectrum', 'filename': path}``,
  ``transform`` -> ``gptrace.core.transform.Transform``, ``<ref id="x"/>`` ->
  ``{'type': 'ref', 'id': 'x'}``.

Semantics follow Mitsuba 3.9's parser (``src/core/parser.cpp``): ``$name``
substitution in every attribute (longest name first, ``\\$`` escapes), ``<default>``
values that keyword parameters override, parameters that nothing uses are an
error, ``<include>`` merges an included ``<scene>``'s children into the including
element, ``<path>`` prepends a search directory, ``<alias id as>``, references may
point forward, and files with ``version`` < 2.0 get their camelCase names
upgraded. Relative filenames resolve as Mitsuba does: against the main file's
search path (its ``<path>`` entries, then its folder); gptrace then also tries
the search path of the file that names them.

Parsing uses ``xml.parsers.expat`` and rejects any DOCTYPE or entity declaration,
so no entity is ever expanded and no external resource is read.
"""
from __future__ import annotations

import os

from ...errors import SceneError
from .document import Document

__all__ = ["SceneError", "load_xml", "load_xml_string"]


def load_xml(path, **params) -> dict:
    """Parse the Mitsuba 3 scene file ``path`` into a scene dict (see the module docstring).

    ``params`` override ``<default>`` values and fill ``$name`` references; values may
    be str, int or float. Raises ``SceneError`` on any problem in the file.
    """
    display = os.fspath(path)
    doc = Document(params)
    return doc.load(*doc.parse_file(display, display, [os.path.dirname(display) or "."], 0))


def load_xml_string(text, base_dir=".", **params) -> dict:
    """Parse scene XML held in ``text``; relative filenames resolve against ``base_dir``.

    Messages name the file ``<string>``. Otherwise the same as ``load_xml``.
    """
    doc = Document(params)
    return doc.load(*doc.open_tree(text, "<string>", [os.fspath(base_dir)]))
