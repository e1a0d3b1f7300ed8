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
  ``transform`` -> ``gptrace.transform.Transform``, ``<ref id="x"/>`` ->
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

import math
import os
import re
import warnings
from dataclasses import dataclass, field
from xml.parsers import expat

import numpy as np

from .transform import Transform, look_at, rotate, scale, translate
from .errors import SceneError  # noqa: F401  (part of this module's interface)

__all__ = ["SceneError", "load_xml", "load_xml_string"]

OBJECT_TAGS = frozenset({
    "scene", "shape", "bsdf", "emitter", "sensor", "film", "sampler", "integrator",
    "rfilter", "texture", "medium", "phase", "volume",
})
PROPERTY_TAGS = frozenset({
    "float", "integer", "boolean", "string", "point", "vector", "rgb", "spectrum",
    "transform",
})
TRANSFORM_TAGS = frozenset({"translate", "rotate", "scale", "lookat", "matrix"})

# Mitsuba's limit (ParserConfig::max_include_depth); it also stops include cycles.
MAX_INCLUDE_DEPTH = 15

_FLOAT_RE = re.compile(
    r"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf(?:inity)?|nan)", re.IGNORECASE)
_INT_RE = re.compile(r"-?\d+")
_PARAM_NAME_RE = re.compile(r"[A-Za-z0-9_]*")
_TOKEN_SPLIT_RE = re.compile(r"[,\s]+")


# ----------------------------------------------------------------------------
#   Light XML tree, built with expat
# ----------------------------------------------------------------------------

@dataclass
class _Node:
    tag: str
    attrs: dict
    line: int
    children: list = field(default_factory=list)


def _parse_tree(data, filename: str) -> _Node:
    """The element tree of ``data`` (bytes or str); character data and comments are dropped."""
    parser = expat.ParserCreate()
    # Never read external DTDs or parameter entities.
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    stack: list[_Node] = []
    root: list[_Node] = []

    def refuse(what):
        raise SceneError(f"{what} are not allowed in scene files", filename,
                         parser.CurrentLineNumber)

    def start(tag, attrs):
        node = _Node(tag, attrs, parser.CurrentLineNumber)
        (stack[-1].children if stack else root).append(node)
        stack.append(node)

    def end(tag):
        stack.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.StartDoctypeDeclHandler = lambda *a: refuse("DOCTYPE declarations")
    parser.EntityDeclHandler = lambda *a: refuse("ENTITY declarations")
    parser.ExternalEntityRefHandler = lambda *a: refuse("external entities")
    try:
        parser.Parse(data, True)
    except expat.ExpatError as e:
        raise SceneError(f"malformed XML: {expat.errors.messages[e.code]} (column {e.offset + 1})",
                         filename, e.lineno) from None
    return root[0]


# ----------------------------------------------------------------------------
#   Parser state
# ----------------------------------------------------------------------------

@dataclass
class _File:
    display: str          # the path as given (or as found), for messages
    search: list          # folders for relative paths, first match wins
    version: tuple


@dataclass
class _Param:
    key: str              # with the leading '$'
    value: str
    used: bool


def _describe(node: _Node) -> str:
    """``<tag name=".." type=".." id="..">``, the attributes that identify an element."""
    parts = [node.tag] + [f'{k}="{node.attrs[k]}"' for k in ("name", "type", "id")
                          if k in node.attrs]
    return "<" + " ".join(parts) + ">"


def _tokens(s: str) -> list[str]:
    return [t for t in _TOKEN_SPLIT_RE.split(s.strip()) if t]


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


def _coordinate_system(n: np.ndarray) -> np.ndarray:
    """First tangent of Duff et al. 2017's orthonormal basis, as Mitsuba's ``coordinate_system``."""
    sign = math.copysign(1.0, n[2])
    a = -1.0 / (sign + n[2])
    b = n[0] * n[1] * a
    return np.array([1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]])


class _Loader:
    def __init__(self, params: dict):
        self.params: list[_Param] = []
        for k, v in params.items():
            if isinstance(v, bool):
                v = "true" if v else "false"
            elif not isinstance(v, (str, int, float)):
                raise TypeError(f"scene parameter {k!r} must be str, int or float, "
                                f"got {type(v).__name__}")
            self.params.append(_Param("$" + k, str(v), False))
        self._sort_params()
        self.ids: dict[str, tuple] = {}        # id -> (object dict, where)
        self.aliases: dict[str, str] = {}      # alias -> id
        self.refs: list[tuple] = []            # (ref dict, file, node)
        self.filenames: list[tuple] = []       # (dict, key, raw value, file)
        self.root_file: _File | None = None
        self.top_level: dict | None = None
        self.top_pending: list[tuple] = []     # (placeholder key, tag, obj)
        self.depth = 0                         # include nesting

    # -- errors and parameters ------------------------------------------------

    @staticmethod
    def fail(f: _File, node: _Node, msg: str):
        raise SceneError(msg, f.display, node.line, _describe(node))

    def _sort_params(self):
        # Longest first, so "$res" never eats the start of "$resx" (Mitsuba does the same).
        self.params.sort(key=lambda p: -len(p.key))

    def substitute(self, f: _File, node: _Node):
        for k, value in node.attrs.items():
            if "$" not in value:
                continue
            for p in self.params:
                pos = 0
                while (pos := value.find(p.key, pos)) != -1:
                    if pos > 0 and value[pos - 1] == "\\":
                        pos += len(p.key)
                    else:
                        value = value[:pos] + p.value + value[pos + len(p.key):]
                        p.used = True
                        pos += len(p.value)
            pos = 0
            while (pos := value.find("$", pos)) != -1:
                if pos > 0 and value[pos - 1] == "\\":
                    pos += 1
                    continue
                name = _PARAM_NAME_RE.match(value, pos + 1).group(0)
                self.fail(f, node, f"undefined parameter ${name} in attribute {k}= "
                                   f"(declare <default name=\"{name}\" .../> or pass {name}=...)")
            node.attrs[k] = value.replace("\\$", "$")

    def add_default(self, name: str, value: str):
        if any(p.key == "$" + name for p in self.params):
            return  # keyword parameters and earlier defaults win
        self.params.append(_Param("$" + name, value, True))
        self._sort_params()

    # -- attribute and number helpers ----------------------------------------

    def check_attrs(self, f, node, required=(), optional=()):
        allowed = set(required) | set(optional)
        for k in node.attrs:
            if k not in allowed:
                self.fail(f, node, f'unexpected attribute "{k}"')
        for k in required:
            if k not in node.attrs:
                self.fail(f, node, f'missing required attribute "{k}"')

    def float_(self, f, node, s: str, what="floating point value") -> float:
        s2 = s.strip()
        if not _FLOAT_RE.fullmatch(s2):
            self.fail(f, node, f'could not parse {what} "{s}"')
        return float(s2)

    def floats(self, f, node, s: str, counts, what) -> list[float]:
        toks = _tokens(s)
        if len(toks) not in counts:
            want = " or ".join(str(c) for c in counts)
            self.fail(f, node, f"{what} needs {want} values, got {len(toks)}: \"{s}\"")
        return [self.float_(f, node, t) for t in toks]

    def expand_xyz(self, f, node, default: float) -> np.ndarray:
        """x/y/z attributes (missing ones = ``default``), or ``value`` with 1 or 3 numbers."""
        a = node.attrs
        if "value" in a:
            if any(k in a for k in "xyz"):
                self.fail(f, node, 'cannot mix "value" with "x"/"y"/"z" attributes')
            v = self.floats(f, node, a["value"], (1, 3), "value")
            return np.array(v * 3 if len(v) == 1 else v)
        return np.array([self.float_(f, node, a[k]) if k in a else default for k in "xyz"])

    # -- filenames ----------------------------------------------------------

    @staticmethod
    def find(raw: str, search) -> str | None:
        """``dir/raw`` for the first folder in ``search`` where it exists (Mitsuba's FileResolver)."""
        if os.path.isabs(raw):
            return raw if os.path.exists(raw) else None
        for d in search:
            cand = os.path.normpath(os.path.join(d, raw))
            if os.path.exists(cand):
                return cand
        return None

    def resolve_filenames(self):
        for d, key, raw, f in self.filenames:
            # Mitsuba resolves every filename with the main file's search path, also
            # for elements from included files; their own folder is gptrace's fallback.
            found = self.find(raw, self.root_file.search + f.search)
            d[key] = os.path.abspath(found) if found else raw

    # -- elements -------------------------------------------------------------

    def parse_file(self, path: str, display: str, search: list, depth: int) -> tuple[_File, _Node]:
        if depth >= MAX_INCLUDE_DEPTH:
            raise SceneError(f"includes nested deeper than {MAX_INCLUDE_DEPTH} (an include cycle?)",
                             display)
        try:
            with open(path, "rb") as fh:
                data = fh.read()
        except OSError as e:
            raise SceneError(f"cannot read scene file: {e.strerror}", display) from None
        return self.open_tree(data, display, search)

    def open_tree(self, data, display, search) -> tuple[_File, _Node]:
        root = _parse_tree(data, display)
        f = _File(display, search, (0, 0, 0))
        self.substitute(f, root)
        if "version" not in root.attrs:
            self.fail(f, root, "missing required attribute \"version\" on the root element")
        ver = root.attrs["version"].strip()
        if not re.fullmatch(r"\d+(\.\d+){0,2}", ver):
            self.fail(f, root, f'invalid version number "{ver}"')
        f.version = tuple(int(x) for x in (ver.split(".") + ["0", "0"])[:3])
        if root.tag not in OBJECT_TAGS and not (root.tag == "spectrum" and "type" in root.attrs):
            self.fail(f, root, f"the root element must be a <scene> or another object, "
                               f"not <{root.tag}>")
        return f, root

    def load_root(self, f: _File, root: _Node) -> dict:
        self.root_file = f
        if root.tag == "scene":
            self.top_level = obj = self.new_object(f, root, is_root=True)
            counter = [0]
            for child in root.children:
                self.element(f, child, obj, counter, root_level=True)
            self.finish_object(f, obj)
        else:
            holder, counter = {}, [0]
            self.object(f, root, holder, counter, is_root=True)
            obj = next(iter(holder.values()))
        self.finish()
        return obj

    def new_object(self, f, node, is_root=False) -> dict:
        tag = node.tag
        if tag == "scene":
            if not is_root:
                self.fail(f, node, "<scene> can only be the root element")
            self.check_attrs(f, node, ["version"], ["type", "id", "name"])
        else:
            self.check_attrs(f, node, ["type"], ["id", "name"] + (["version"] if is_root else []))
        ptype = node.attrs.get("type", "scene")
        where = f"{f.display}:{node.line} <{tag}"
        if tag != "scene":
            where += f' type="{ptype}"'
        if "id" in node.attrs:
            where += f' id="{node.attrs["id"]}"'
        obj = {"type": ptype, "__where__": where + ">",
               "__tag__": "texture" if tag == "spectrum" else tag}
        if "id" in node.attrs:
            oid = node.attrs["id"]
            if not oid:
                self.fail(f, node, "empty id")
            if oid in self.ids or oid in self.aliases:
                prev = self.ids[oid][1] if oid in self.ids else "an <alias>"
                self.fail(f, node, f'duplicate id "{oid}" (previous: {prev})')
            self.ids[oid] = (obj, where + ">")
            obj["id"] = oid
        return obj

    def store(self, f, node, parent: dict, counter: list, value, name: str | None):
        if not name:
            name = f"_arg_{counter[0]}"
            counter[0] += 1
        if name in parent:
            self.fail(f, node, f'duplicate property "{name}"')
        parent[name] = value

    def store_object(self, f, node, parent, counter, obj, name):
        if parent is self.top_level and not name:
            # Top-level keys double as ids in load_dict; finish() picks them.
            key = f"\0top{len(self.top_pending)}"
            self.top_pending.append((key, obj["__tag__"], obj))
            parent[key] = obj
        else:
            self.store(f, node, parent, counter, obj, name)

    def object(self, f, node, parent, counter, is_root=False, name=None):
        obj = self.new_object(f, node, is_root=is_root)
        self.store_object(f, node, parent, counter, obj, name or node.attrs.get("name"))
        child_counter = [0]
        for child in node.children:
            self.element(f, child, obj, child_counter, root_level=False)
        self.finish_object(f, obj)

    def finish_object(self, f: _File, obj: dict):
        if f.version < (2, 0, 0):
            self.upgrade_v1(obj)

    @staticmethod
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

    def element(self, f: _File, node: _Node, parent: dict, counter: list, root_level: bool):
        self.substitute(f, node)
        tag, a = node.tag, node.attrs
        if tag in OBJECT_TAGS or (tag == "spectrum" and "type" in a):
            return self.object(f, node, parent, counter)
        if tag == "transform":
            return self.transform(f, node, parent)
        if tag in PROPERTY_TAGS:
            if node.children:
                self.fail(f, node.children[0],
                          f"<{node.children[0].tag}> cannot occur inside <{tag}>")
            return self.property(f, node, parent, counter)
        if tag == "ref":
            self.check_attrs(f, node, ["id"], ["name"])
            ref = {"type": "ref", "id": a["id"]}
            self.refs.append((ref, f, node))
            return self.store(f, node, parent, counter, ref, a.get("name"))
        if tag == "default":
            self.check_attrs(f, node, ["name", "value"])
            if not a["name"]:
                self.fail(f, node, "<default> needs a non-empty name")
            return self.add_default(a["name"], a["value"])
        if tag == "include":
            return self.include(f, node, parent, counter)
        if tag == "path":
            return self.path(f, node, root_level)
        if tag == "alias":
            self.check_attrs(f, node, ["id", "as"])
            src, dst = a["id"], a["as"]
            if dst in self.ids or dst in self.aliases:
                self.fail(f, node, f'alias target id "{dst}" already exists')
            src = self.aliases.get(src, src)
            if src not in self.ids:
                self.fail(f, node, f'alias source id "{src}" not found (it must come first)')
            self.aliases[dst] = src
            return
        if tag in TRANSFORM_TAGS:
            self.fail(f, node, f"<{tag}> can only appear inside a <transform>")
        self.fail(f, node, f"unknown element <{tag}>")

    def property(self, f, node, parent, counter):
        tag, a = node.tag, node.attrs
        if tag in ("point", "vector"):
            v = self.expand_xyz(f, node, default=math.nan)
            self.check_attrs(f, node, ["name"], ["value", "x", "y", "z"])
            if "value" not in a and not all(k in a for k in "xyz"):
                missing = next(k for k in "xyz" if k not in a)
                self.fail(f, node, f'missing required attribute "{missing}"')
            value = [float(x) for x in v]
        elif tag == "spectrum":
            self.check_attrs(f, node, ["name"], ["value", "filename"])
            if bool(a.get("value")) == bool(a.get("filename")):
                self.fail(f, node, '<spectrum> needs either "value" or "filename" (not both)')
            if a.get("filename"):
                found = self.find(a["filename"], f.search)
                value = {"type": "spectrum",
                         "filename": os.path.abspath(found) if found else a["filename"]}
            else:
                value = {"type": "spectrum", "value": self.spectrum(f, node, a["value"])}
        else:
            self.check_attrs(f, node, ["name", "value"])
            s = a["value"]
            if tag == "float":
                value = self.float_(f, node, s)
            elif tag == "integer":
                if not _INT_RE.fullmatch(s.strip()):
                    self.fail(f, node, f'could not parse integer value "{s}"')
                value = int(s.strip())
            elif tag == "boolean":
                if s.lower() not in ("true", "false"):
                    self.fail(f, node, f'could not parse boolean value "{s}" (must be "true" or "false")')
                value = s.lower() == "true"
            elif tag == "rgb":
                v = self.floats(f, node, s, (1, 3), "<rgb>")
                value = {"type": "rgb", "value": v * 3 if len(v) == 1 else v}
            else:  # string
                value = s
                if a["name"] == "filename":
                    self.filenames.append((parent, a["name"], s, f))
        self.store(f, node, parent, counter, value, a["name"])

    def spectrum(self, f, node, s: str):
        toks = _tokens(s)
        if len(toks) == 1 and ":" not in toks[0]:
            return self.float_(f, node, toks[0], "spectrum value")
        pairs = []
        for t in toks:
            wv = t.split(":")
            if len(wv) != 2:
                self.fail(f, node, f'invalid spectrum entry "{t}" (expected wavelength:value)')
            pairs.append((self.float_(f, node, wv[0], "wavelength"),
                          self.float_(f, node, wv[1], "spectrum value")))
        if len(pairs) < 2:
            self.fail(f, node, "a sampled spectrum needs at least two wavelength:value pairs")
        if any(b[0] <= p[0] for p, b in zip(pairs, pairs[1:])):
            self.fail(f, node, "spectrum wavelengths must increase strictly")
        return pairs

    def transform(self, f, node, parent):
        self.check_attrs(f, node, ["name"])
        t = Transform()
        for c in node.children:
            self.substitute(f, c)
            a = c.attrs
            try:
                if c.tag == "translate":
                    v = self.expand_xyz(f, c, 0.0)
                    self.check_attrs(f, c, optional=["value", "x", "y", "z"])
                    op = translate(v)
                elif c.tag == "scale":
                    v = self.expand_xyz(f, c, 1.0)
                    self.check_attrs(f, c, optional=["value", "x", "y", "z"])
                    op = scale(v)
                elif c.tag == "rotate":
                    axis = self.expand_xyz(f, c, 0.0)
                    self.check_attrs(f, c, ["angle"], ["value", "x", "y", "z"])
                    if not np.any(axis):
                        self.fail(f, c, "rotation axis cannot be zero")
                    op = rotate(axis, self.float_(f, c, a["angle"], "angle"))
                elif c.tag == "matrix":
                    self.check_attrs(f, c, ["value"])
                    v = self.floats(f, c, a["value"], (16, 9), "<matrix>")
                    m = np.eye(4)
                    n = 4 if len(v) == 16 else 3
                    m[:n, :n] = np.array(v).reshape(n, n)
                    op = Transform(m)
                elif c.tag == "lookat":
                    self.check_attrs(f, c, ["origin", "target"], ["up"])
                    o = np.array(self.floats(f, c, a["origin"], (3,), "origin"))
                    tg = np.array(self.floats(f, c, a["target"], (3,), "target"))
                    up = (np.array(self.floats(f, c, a["up"], (3,), "up"))
                          if a.get("up", "").strip() else np.zeros(3))
                    if not np.any(up) and np.any(tg - o):
                        # Mitsuba picks an up vector perpendicular to the view direction.
                        d = tg - o
                        up = _coordinate_system(d / np.linalg.norm(d))
                    op = look_at(o, tg, up)
                else:
                    self.fail(f, c, f"unexpected <{c.tag}> inside <transform>")
            except ValueError as e:
                if isinstance(e, SceneError):
                    raise
                self.fail(f, c, f"invalid transform: {e}")
            if c.children:
                self.fail(f, c.children[0], f"<{c.children[0].tag}> cannot occur inside <{c.tag}>")
            # Each element applies after the ones before it.
            t = op @ t
        parent_key = node.attrs["name"]
        if parent_key in parent:
            self.fail(f, node, f'duplicate property "{parent_key}"')
        parent[parent_key] = t

    def include(self, f, node, parent, counter):
        self.check_attrs(f, node, ["filename"], ["name"])
        raw = node.attrs["filename"]
        found = self.find(raw, f.search)
        if found is None:
            self.fail(f, node, f'included file "{raw}" not found (searched: {", ".join(f.search)})')
        inc_search = [os.path.dirname(found) or "."] + f.search
        self.depth += 1
        try:
            try:
                g, root = self.parse_file(found, found, inc_search, self.depth)
            except SceneError as e:
                err = SceneError(f"{e}\n  (included from {f.display}:{node.line})")
                err.file, err.line, err.element = e.file, e.line, e.element
                raise err from None
            if root.tag == "scene":
                self.check_attrs(g, root, ["version"], ["type", "id", "name"])
                # The included scene's children join the including element.
                for child in root.children:
                    self.element(g, child, parent, counter, root_level=True)
            else:
                self.object(g, root, parent, counter, is_root=True,
                            name=node.attrs.get("name"))
        finally:
            self.depth -= 1

    def path(self, f, node, root_level):
        self.check_attrs(f, node, ["value"])
        if not root_level:
            self.fail(f, node, "<path> can only be a child of the root element")
        raw = node.attrs["value"]
        found = self.find(raw, f.search)
        if found is None or not os.path.isdir(found):
            # Mitsuba rejects the file here; a folder that does not exist cannot
            # change how any filename resolves, so gptrace only warns.
            warnings.warn(f'{f.display}:{node.line}: <path> folder "{raw}" not found; ignored',
                          stacklevel=2)
            return
        f.search.insert(0, found)

    # -- final passes --------------------------------------------------------

    def finish(self):
        for ref, f, node in self.refs:
            rid = self.aliases.get(ref["id"], ref["id"])
            if rid not in self.ids:
                self.fail(f, node, f'unresolved reference to id "{ref["id"]}"')
            ref["id"] = rid
        self.check_cycles()
        self.resolve_filenames()
        if self.top_level is not None:
            self.name_top_level()

    def check_cycles(self):
        state: dict[int, int] = {}  # 1 = on the current path, 2 = done

        def visit(obj):
            state[id(obj)] = 1
            for k, v in obj.items():
                if not isinstance(v, dict) or k.startswith("__"):
                    continue
                if v.get("type") == "ref":
                    v = self.ids[v["id"]][0]
                elif "__tag__" not in v:
                    continue
                s = state.get(id(v))
                if s == 1:
                    raise SceneError(f'circular reference through {v["__where__"]}')
                if s is None:
                    visit(v)
            state[id(obj)] = 2

        for obj, _ in self.ids.values():
            if id(obj) not in state:
                visit(obj)

    def name_top_level(self):
        taken = set(self.top_level) | set(self.ids) | set(self.aliases)
        counts: dict[str, int] = {}
        renamed = {}
        for key, tag, obj in self.top_pending:
            new = obj.get("id")
            if new is None or new in self.top_level:
                new = None
                if tag in ("sensor", "integrator") and tag not in taken:
                    new = tag
                while new is None or new in taken:
                    n = counts.get(tag, 0)
                    counts[tag] = n + 1
                    new = f"{tag}_{n}"
            taken.add(new)
            renamed[key] = new
        items = list(self.top_level.items())
        self.top_level.clear()
        for k, v in items:
            self.top_level[renamed.get(k, k)] = v


def load_xml(path, **params) -> dict:
    """Parse the Mitsuba 3 scene file ``path`` into a scene dict (see the module docstring).

    ``params`` override ``<default>`` values and fill ``$name`` references; values may
    be str, int or float. Raises ``SceneError`` on any problem in the file.
    """
    display = os.fspath(path)
    loader = _Loader(params)
    f, root = loader.parse_file(display, display, [os.path.dirname(display) or "."], 0)
    obj = loader.load_root(f, root)
    _check_unused(loader, display)
    return obj


def load_xml_string(text, base_dir=".", **params) -> dict:
    """Parse scene XML held in ``text``; relative filenames resolve against ``base_dir``.

    Messages name the file ``<string>``. Otherwise the same as ``load_xml``.
    """
    loader = _Loader(params)
    f, root = loader.open_tree(text, "<string>", [os.fspath(base_dir)])
    obj = loader.load_root(f, root)
    _check_unused(loader, "<string>")
    return obj


def _check_unused(loader: _Loader, display: str):
    # Mitsuba's default (ParserConfig.unused_parameters = Error): a parameter that no
    # "$name" uses is most likely a typo.
    unused = [f"{p.key[1:]}={p.value}" for p in loader.params if not p.used]
    if unused:
        raise SceneError("parameters not used by the scene: " + ", ".join(unused), display)
