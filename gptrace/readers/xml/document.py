"""One scene being read: the main file and its includes, element by element, into one dict."""
from __future__ import annotations

from ...errors import SceneError
from ...limits import MAX_NESTING
from .files import (add_search_path, included_from, locate_include, read_scene_file, resolve,
                    resolve_filenames)
from .references import References
from .substitution import Parameters
from .tree import Node, SceneFile, check_attrs, fail, parse_tree
from .upgrade import read_version, upgrade
from .values import property_value, transform_value

OBJECT_TAGS = frozenset({
    "scene", "shape", "bsdf", "emitter", "sensor", "film", "sampler", "integrator",
    "rfilter", "texture", "medium", "phase", "volume",
})
PROPERTY_TAGS = frozenset({
    "float", "integer", "boolean", "string", "point", "vector", "rgb", "spectrum",
    "transform",
})
TRANSFORM_TAGS = frozenset({"translate", "rotate", "scale", "lookat", "matrix"})


def _is_object(node: Node) -> bool:
    # <spectrum type="..."> is a texture plugin; without a type it is a property.
    return node.tag in OBJECT_TAGS or (node.tag == "spectrum" and "type" in node.attrs)


def _put(f: SceneFile, node: Node, parent: dict, name: str, value):
    if name in parent:
        fail(f, node, f'duplicate property "{name}"')
    parent[name] = value


class Document:
    def __init__(self, params: dict):
        self.params = Parameters(params)
        self.refs = References()
        self.filenames: list[tuple] = []       # (dict, key, raw value, file), resolved last
        self.root_file: SceneFile | None = None
        self.top_level: dict | None = None
        self.top_pending: list[tuple] = []     # (placeholder key, tag, obj)
        self.depth = 0                         # include nesting
        self.nesting = 0                       # object elements open

    # -- files ----------------------------------------------------------------

    def parse_file(self, path: str, display: str, search: list,
                   depth: int) -> tuple[SceneFile, Node]:
        return self.open_tree(read_scene_file(path, display, depth), display, search)

    def open_tree(self, data, display, search) -> tuple[SceneFile, Node]:
        root = parse_tree(data, display)
        f = SceneFile(display, search, (0, 0, 0))
        self.params.substitute(f, root)
        f.version = read_version(f, root)
        if not _is_object(root):
            fail(f, root, f"the root element must be a <scene> or another object, "
                          f"not <{root.tag}>")
        return f, root

    def load(self, f: SceneFile, root: Node) -> dict:
        """The scene dict of the main file ``f``, whose element tree is ``root``."""
        self.root_file = f
        if root.tag == "scene":
            self.top_level = obj = self.new_object(f, root, is_root=True)
            counter = [0]
            for child in root.children:
                self.element(f, child, obj, counter, root_level=True)
            upgrade(f, obj)
        else:
            holder, counter = {}, [0]
            self.object(f, root, holder, counter, is_root=True)
            obj = next(iter(holder.values()))
        self.finish()
        self.params.check_unused(f.display)
        return obj

    # -- elements -------------------------------------------------------------

    def new_object(self, f, node, is_root=False) -> dict:
        tag = node.tag
        if tag == "scene":
            if not is_root:
                fail(f, node, "<scene> can only be the root element")
            check_attrs(f, node, ["version"], ["type", "id", "name"])
        else:
            check_attrs(f, node, ["type"], ["id", "name"] + (["version"] if is_root else []))
        ptype = node.attrs.get("type", "scene")
        where = f"{f.display}:{node.line} <{tag}"
        if tag != "scene":
            where += f' type="{ptype}"'
        if "id" in node.attrs:
            where += f' id="{node.attrs["id"]}"'
        where += ">"
        obj = {"type": ptype, "__where__": where,
               "__tag__": "texture" if tag == "spectrum" else tag}
        self.refs.register(f, node, obj, where)
        return obj

    def store(self, f, node, parent: dict, counter: list, value, name: str | None):
        if not name:
            name = f"_arg_{counter[0]}"
            counter[0] += 1
        _put(f, node, parent, name, value)

    def store_object(self, f, node, parent, counter, obj, name):
        if parent is self.top_level and not name:
            # Top-level keys double as ids in load_dict; finish() picks them.
            key = f"\0top{len(self.top_pending)}"
            self.top_pending.append((key, obj["__tag__"], obj))
            parent[key] = obj
        else:
            self.store(f, node, parent, counter, obj, name)

    def object(self, f, node, parent, counter, is_root=False, name=None):
        if self.nesting >= MAX_NESTING:
            fail(f, node, f"objects nested deeper than {MAX_NESTING} levels")
        obj = self.new_object(f, node, is_root=is_root)
        self.store_object(f, node, parent, counter, obj, name or node.attrs.get("name"))
        child_counter = [0]
        self.nesting += 1
        try:
            for child in node.children:
                self.element(f, child, obj, child_counter, root_level=False)
        finally:
            self.nesting -= 1
        upgrade(f, obj)

    def element(self, f: SceneFile, node: Node, parent: dict, counter: list, root_level: bool):
        self.params.substitute(f, node)
        tag, a = node.tag, node.attrs
        if _is_object(node):
            return self.object(f, node, parent, counter)
        if tag == "transform":
            t = transform_value(f, node, self.params.substitute)
            return _put(f, node, parent, a["name"], t)
        if tag in PROPERTY_TAGS:
            if node.children:
                fail(f, node.children[0], f"<{node.children[0].tag}> cannot occur inside <{tag}>")
            return self.property(f, node, parent, counter)
        if tag == "ref":
            return self.store(f, node, parent, counter, self.refs.ref(f, node), a.get("name"))
        if tag == "default":
            check_attrs(f, node, ["name", "value"])
            if not a["name"]:
                fail(f, node, "<default> needs a non-empty name")
            return self.params.add_default(a["name"], a["value"])
        if tag == "include":
            return self.include(f, node, parent, counter)
        if tag == "path":
            return add_search_path(f, node, root_level)
        if tag == "alias":
            return self.refs.alias(f, node)
        if tag in TRANSFORM_TAGS:
            fail(f, node, f"<{tag}> can only appear inside a <transform>")
        fail(f, node, f"unknown element <{tag}>")

    def property(self, f, node, parent, counter):
        value = property_value(f, node)
        name = node.attrs["name"]
        if node.tag == "spectrum" and "filename" in value:
            value["filename"] = resolve(value["filename"], f.search)
        elif node.tag == "string" and name == "filename":
            # Resolved last, when the main file's <path> entries are all known.
            self.filenames.append((parent, name, value, f))
        self.store(f, node, parent, counter, value, name)

    def include(self, f, node, parent, counter):
        found, search = locate_include(f, node)
        self.depth += 1
        try:
            try:
                g, root = self.parse_file(found, found, search, self.depth)
            except SceneError as e:
                raise included_from(e, f, node) from None
            if root.tag == "scene":
                check_attrs(g, root, ["version"], ["type", "id", "name"])
                # The included scene's children join the including element.
                for child in root.children:
                    self.element(g, child, parent, counter, root_level=True)
            else:
                self.object(g, root, parent, counter, is_root=True,
                            name=node.attrs.get("name"))
        finally:
            self.depth -= 1

    # -- final passes --------------------------------------------------------

    def finish(self):
        self.refs.resolve()
        resolve_filenames(self.filenames, self.root_file)
        if self.top_level is not None:
            self.refs.name_top_level(self.top_level, self.top_pending)
