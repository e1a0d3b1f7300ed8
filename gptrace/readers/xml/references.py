"""Object ids, ``<alias>`` and ``<ref>``: resolved after the whole scene is read, so that a
reference may point forward, then checked for cycles."""
from __future__ import annotations

from ...errors import SceneError
from .tree import Node, SceneFile, check_attrs, fail


class References:
    def __init__(self):
        self.ids: dict[str, tuple] = {}        # id -> (object dict, where)
        self.aliases: dict[str, str] = {}      # alias -> id
        self.refs: list[tuple] = []            # (ref dict, file, node)

    def register(self, f: SceneFile, node: Node, obj: dict, where: str):
        """Record the ``id`` of the object element ``node`` (if it has one) for ``obj``."""
        if "id" in node.attrs:
            oid = node.attrs["id"]
            if not oid:
                fail(f, node, "empty id")
            if oid in self.ids or oid in self.aliases:
                prev = self.ids[oid][1] if oid in self.ids else "an <alias>"
                fail(f, node, f'duplicate id "{oid}" (previous: {prev})')
            self.ids[oid] = (obj, where)
            obj["id"] = oid

    def ref(self, f: SceneFile, node: Node) -> dict:
        """The value of a ``<ref>``; its id is checked and resolved by ``resolve``."""
        check_attrs(f, node, ["id"], ["name"])
        ref = {"type": "ref", "id": node.attrs["id"]}
        self.refs.append((ref, f, node))
        return ref

    def alias(self, f: SceneFile, node: Node):
        check_attrs(f, node, ["id", "as"])
        src, dst = node.attrs["id"], node.attrs["as"]
        if dst in self.ids or dst in self.aliases:
            fail(f, node, f'alias target id "{dst}" already exists')
        src = self.aliases.get(src, src)
        if src not in self.ids:
            fail(f, node, f'alias source id "{src}" not found (it must come first)')
        self.aliases[dst] = src

    def resolve(self):
        """Point every reference at an id (not an alias), then reject cycles."""
        for ref, f, node in self.refs:
            rid = self.aliases.get(ref["id"], ref["id"])
            if rid not in self.ids:
                fail(f, node, f'unresolved reference to id "{ref["id"]}"')
            ref["id"] = rid
        self.check_cycles()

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

    def name_top_level(self, top_level: dict, pending: list):
        """Rename ``top_level``'s placeholder keys, ``(key, tag, obj)`` in ``pending``, to
        the object's id or ``'sensor'``, ``'integrator'``, ``'<tag>_<n>'``, in place.

        Top-level keys double as ids in ``load_dict``, so a new name avoids every id and
        alias as well as the other keys.
        """
        taken = set(top_level) | set(self.ids) | set(self.aliases)
        counts: dict[str, int] = {}
        renamed = {}
        for key, tag, obj in pending:
            new = obj.get("id")
            if new is None or new in top_level:
                new = None
                if tag in ("sensor", "integrator") and tag not in taken:
                    new = tag
                while new is None or new in taken:
                    n = counts.get(tag, 0)
                    counts[tag] = n + 1
                    new = f"{tag}_{n}"
            taken.add(new)
            renamed[key] = new
        items = list(top_level.items())
        top_level.clear()
        for k, v in items:
            top_level[renamed.get(k, k)] = v
