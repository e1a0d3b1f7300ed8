"""gptrace's folder of on-disk caches: ``$GPTRACE_CACHE_DIR`` (default
``$XDG_CACHE_HOME/gptrace``, else ``~/.cache/gptrace``), one subfolder per cache (built
BVHs, the sRGB model's coefficient table). A cache only saves time: what cannot be read
from it is computed again."""
from __future__ import annotations

import os
from pathlib import Path


def folder(name: str) -> Path:
    """The folder of the cache ``name`` (not created)."""
    root = os.environ.get("GPTRACE_CACHE_DIR")
    if not root:
        base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
        root = Path(base) / "gptrace"
    return Path(root) / name
