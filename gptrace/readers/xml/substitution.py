"""Scene parameters: keyword arguments and ``<default>`` values filling ``$name`` in attributes."""
from __future__ import annotations

import re
from dataclasses import dataclass

from ...errors import SceneError
from .tree import Node, SceneFile, fail

_PARAM_NAME_RE = re.compile(r"[A-Za-z0-9_]*")


@dataclass
class _Param:
    key: str              # with the leading '$'
    value: str
    used: bool


class Parameters:
    def __init__(self, params: dict):
        self.params: list[_Param] = []
        for k, v in params.items():
            if isinstance(v, bool):
                v = "true" if v else "false"
            elif not isinstance(v, (str, int, float)):
                raise TypeError(f"scene parameter {k!r} must be str, int or float, "
                                f"got {type(v).__name__}")
            self.params.append(_Param("$" + k, str(v), False))
        self._sort()

    def _sort(self):
        # Longest first, so "$res" never eats the start of "$resx" (Mitsuba does the same).
        self.params.sort(key=lambda p: -len(p.key))

    def add_default(self, name: str, value: str):
        if any(p.key == "$" + name for p in self.params):
            return  # keyword parameters and earlier defaults win
        self.params.append(_Param("$" + name, value, True))
        self._sort()

    def substitute(self, f: SceneFile, node: Node):
        """Replace ``$name`` in every attribute of ``node``; ``\\$`` stands for a plain ``$``."""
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
                fail(f, node, f"undefined parameter ${name} in attribute {k}= "
                              f"(declare <default name=\"{name}\" .../> or pass {name}=...)")
            node.attrs[k] = value.replace("\\$", "$")

    def check_unused(self, display: str):
        # Mitsuba's default (ParserConfig.unused_parameters = Error): a parameter that no
        # "$name" uses is most likely a typo.
        unused = [f"{p.key[1:]}={p.value}" for p in self.params if not p.used]
        if unused:
            raise SceneError("parameters not used by the scene: " + ", ".join(unused), display)
