"""An on-disk cache of built BVHs, keyed by the mesh, the build parameters and the code.

A build runs compiled numba kernels, and a process pays about 1 s to import numba and
load them before the first one runs; a render of a small mesh spends most of its time
there. A cached BVH is the build's output (the host arrays of ``bvh_layout``), read back
with numpy, so a scene rendered again (the usual edit-and-render loop) loads without
numba. The key is a BLAKE2 hash of the positions and faces (dtype, shape and bytes), of
the build parameters, and of the source of the modules that make the arrays, so a
changed mesh, parameter or build gets a new entry; an entry is the same arrays a build
would make, bit for bit.

Entries live in ``$GPTRACE_CACHE_DIR/bvh`` (default ``$XDG_CACHE_HOME/gptrace``, else
``~/.cache/gptrace``), one ``.npz`` file each, written atomically. A file that cannot be
read is removed and the BVH rebuilt. After each write the oldest entries (by last use)
are removed while the folder holds more than ``MAX_BYTES``. ``GPTRACE_BVH_CACHE=0``
turns the cache off.
"""
from __future__ import annotations

import hashlib
import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np

from gptrace.core import cache

#: The most bytes the cache folder keeps.
MAX_BYTES = 2 << 30
#: The arrays of an entry (see ``bvh_layout``) and its scalars.
ARRAYS = ("nodes", "tris", "perm")
SCALARS = ("depth", "sah_cost")
_SOURCES = ("bvh.py", "bvh_build.py", "bvh_layout.py", "bvh_cache.py")
_code_hash: str | None = None


def enabled() -> bool:
    return os.environ.get("GPTRACE_BVH_CACHE", "1") != "0"


def folder() -> Path:
    """The cache folder (not created)."""
    return cache.folder("bvh")


def _code() -> str:
    """Hash of the source of the modules whose output is cached."""
    global _code_hash
    if _code_hash is None:
        h = hashlib.blake2b(digest_size=16)
        here = Path(__file__).parent
        for name in _SOURCES:
            h.update((here / name).read_bytes())
        _code_hash = h.hexdigest()
    return _code_hash


def key(arrays: tuple[np.ndarray, ...], params: dict) -> str:
    """The entry name of a build over ``arrays`` with ``params``."""
    h = hashlib.blake2b(digest_size=20)
    h.update(_code().encode())
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(memoryview(a).cast("B"))
    h.update(repr(sorted(params.items())).encode())
    return h.hexdigest()


def load(name: str) -> dict | None:
    """The entry ``name`` (arrays and scalars), or None where there is none or it cannot
    be read (then it is removed)."""
    path = folder() / f"{name}.npz"
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as z:
            entry = {k: z[k] for k in ARRAYS}
            entry.update({k: z[k].item() for k in SCALARS})
        os.utime(path)  # last use, for the eviction order
        return entry
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        path.unlink(missing_ok=True)
        return None


def store(name: str, entry: dict) -> None:
    """Write the entry ``name`` atomically, then evict. A cache that cannot be written
    (read-only or full disk) is skipped: it only saves time."""
    d = folder()
    try:
        d.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp-", suffix=".npz")
        try:
            with os.fdopen(fd, "wb") as f:
                np.savez(f, **{k: entry[k] for k in ARRAYS},
                         **{k: np.asarray(entry[k]) for k in SCALARS})
            os.replace(tmp, d / f"{name}.npz")
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        _evict(d, MAX_BYTES)
    except OSError:
        pass


def _evict(d: Path, max_bytes: int) -> None:
    """Remove the least recently used entries while ``d`` holds more than ``max_bytes``."""
    files = []
    for p in d.glob("*.npz"):
        try:
            s = p.stat()
        except FileNotFoundError:  # removed by another process meanwhile
            continue
        files.append((s.st_mtime, s.st_size, p))
    total = sum(size for _, size, _ in files)
    for _, size, p in sorted(files, key=lambda f: f[0]):
        if total <= max_bytes:
            break
        p.unlink(missing_ok=True)
        total -= size
