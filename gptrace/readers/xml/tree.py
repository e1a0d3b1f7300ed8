"""Scene XML parsed with expat into a light element tree, and errors that point into it."""
from __future__ import annotations

from dataclasses import dataclass, field
from xml.parsers import expat

from ...errors import SceneError


@dataclass
class Node:
    tag: str
    attrs: dict
    line: int
    children: list = field(default_factory=list)


@dataclass
class SceneFile:
    display: str          # the path as given (or as found), for messages
    search: list          # folders for relative paths, first match wins
    version: tuple


def parse_tree(data, filename: str) -> Node:
    """The element tree of ``data`` (bytes or str); character data and comments are dropped."""
    parser = expat.ParserCreate()
    # Never read external DTDs or parameter entities.
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    stack: list[Node] = []
    root: list[Node] = []

    def refuse(what):
        raise SceneError(f"{what} are not allowed in scene files", filename,
                         parser.CurrentLineNumber)

    def start(tag, attrs):
        node = Node(tag, attrs, parser.CurrentLineNumber)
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


def describe(node: Node) -> str:
    """``<tag name=".." type=".." id="..">``, the attributes that identify an element."""
    parts = [node.tag] + [f'{k}="{node.attrs[k]}"' for k in ("name", "type", "id")
                          if k in node.attrs]
    return "<" + " ".join(parts) + ">"


def fail(f: SceneFile, node: Node, msg: str):
    raise SceneError(msg, f.display, node.line, describe(node))


def check_attrs(f: SceneFile, node: Node, required=(), optional=()):
    allowed = set(required) | set(optional)
    for k in node.attrs:
        if k not in allowed:
            fail(f, node, f'unexpected attribute "{k}"')
    for k in required:
        if k not in node.attrs:
            fail(f, node, f'missing required attribute "{k}"')
