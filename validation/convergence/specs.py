"""The plugin lists and budgets of ``gptrace compare``'s command line, and their labels.

A plugin is given by its type name (``path``) or a JSON dict (``{"type": "path", "mis":
"balance"}``); a plugin object (a test's integrator) passes through and is labelled by
its class.
"""
from __future__ import annotations

import json
import re


def parse_specs(text: str, option: str) -> list:
    """A comma-separated list of plugin names and JSON dicts (commas inside a dict's
    braces do not split): ``'path,{"type": "path", "mis": "balance"}'``."""
    items, depth, start = [], 0, 0
    for i, c in enumerate(text + ","):
        depth += (c == "{") - (c == "}")
        if c == "," and depth == 0:
            item = text[start:i].strip()
            start = i + 1
            if not item:
                continue
            if item.startswith("{"):
                try:
                    spec = json.loads(item)
                except json.JSONDecodeError as e:
                    raise ValueError(f"{option}: {item!r} is not valid JSON ({e})") from None
                if not isinstance(spec, dict) or "type" not in spec:
                    raise ValueError(f"{option}: {item!r} needs a \"type\"")
                items.append(spec)
            else:
                items.append(item)
    if not items:
        raise ValueError(f"{option}: no plugin given")
    return items


def parse_numbers(text: str, kind, option: str) -> list:
    """The sorted distinct positive numbers of a comma-separated list, as ``kind``."""
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ValueError(f"{option}: expected comma-separated numbers (got {text!r})") from None
    if not values or any(v <= 0 for v in values):
        raise ValueError(f"{option}: expected positive numbers (got {text!r})")
    return sorted(set(values))


def is_spec(spec) -> bool:
    """A type name or a plugin dict, as opposed to a plugin object."""
    return isinstance(spec, (str, dict))


def spec_dict(spec) -> dict:
    return {"type": spec} if isinstance(spec, str) else dict(spec)


def label(spec) -> str:
    """``path`` or ``path(mis=balance)``: the type and the parameters given."""
    if not is_spec(spec):
        return type(spec).__name__
    d = spec_dict(spec)
    rest = ",".join(f"{k}={v}" for k, v in d.items() if k != "type")
    return f"{d['type']}({rest})" if rest else d["type"]


def slug(text: str) -> str:
    """``text`` as a file name: runs of other characters than ``A-Za-z0-9_.=-`` as ``_``."""
    return re.sub(r"[^A-Za-z0-9_.=-]+", "_", text).strip("_")
