"""Checkpoints: a render's merged passes on disk, so that a stopped render can resume.

While ``gptrace render ... -o out.exr`` runs, ``out.exr.checkpoint`` holds everything
the render loop has accumulated (:class:`gptrace.render.Accumulator`) after the last
merged pass. Resuming loads it and renders the remaining passes; the accumulator's
arrays are stored bit for bit, so a resumed render is bit-identical to one that was
never stopped (same seed, same plan).

Format 3 (:data:`FORMAT`): an uncompressed NumPy ``.npz`` archive of

- ``meta``: UTF-8 JSON as a uint8 array: ``{"format": 3, "fingerprint": {...},
  "state": {...}}``, the state holding the plan, the passes merged (seed, spp, first
  sample index), the per-pass image means, the seconds spent and the per-pass history;
- the accumulator's arrays (:data:`ARRAYS`): ``sums`` (film and AOV filtered sums,
  float64), ``resid``, ``cross`` and ``wsq`` (the sums of the passes' squared residuals,
  of their products with the passes' weights and of the squared weights, from which the
  standard errors come, float32) and ``bad`` (bad samples per kind and pixel,
  uint32).

The *fingerprint* names what the image depends on: gptrace's and Dr.Jit's versions, the
backend, the scene file and the SHA-256 of every file it read (itself, its includes and
the files its plugins name, :mod:`gptrace.scene_files`), the ``-D`` parameters, the film
size, the seed, the budget, the lane budget and ``min_passes``. A checkpoint whose
fingerprint differs in anything is refused with a list of the differences.

Writing is atomic: the archive goes to a temporary file in the same folder, is flushed
and fsync'ed, renamed over the checkpoint (``os.replace``), and the folder is fsync'ed.
A crash at any moment leaves either the previous checkpoint or the new one, never a
partial file under the checkpoint's name; stray temporary files are removed on resume.

When (:class:`Schedule`): after the first pass a run merges, then after a merged pass
whenever writing would take at most :data:`WRITE_SHARE` of the time (a 1920 x 1080
checkpoint is 150 MB, written and fsync'ed in about 0.5 s), and, whatever the schedule
skipped, when the render stops or fails. So Ctrl-C and errors lose nothing merged, and
``kill -9`` loses at most the passes merged in the last 1 / WRITE_SHARE write times.
"""
from __future__ import annotations

import glob
import json
import os
import tempfile

import numpy as np

from ..image_io import plain_file_mode

FORMAT = 3
SUFFIX = ".checkpoint"
ARRAYS = ("sums", "resid", "cross", "wsq", "bad")


#: The most of a render's time that checkpoint writes may take (:class:`Schedule`).
WRITE_SHARE = 0.05


class CheckpointError(ValueError):
    """A checkpoint that is missing, unreadable, or from another render."""


def path_for(output) -> str:
    """The checkpoint kept beside the output file ``output``."""
    return os.fspath(output) + SUFFIX


def fingerprint(scene_files=None, params: dict | None = None) -> dict:
    """The scene part of a fingerprint: the scene file and the digest of every file it
    read (a :class:`gptrace.scene_files.SceneFiles`), the ``-D`` parameters and the
    renderer's versions. :func:`gptrace.render.render` adds its own parameters."""
    import drjit

    from .. import __version__
    from ..backend import NAME

    fp = {"gptrace": __version__, "drjit": drjit.__version__, "backend": NAME}
    if scene_files is not None:
        fp["scene"] = scene_files.path
        fp["files"] = dict(scene_files.digests)
        params = scene_files.params if params is None else params
    fp["defines"] = {str(k): str(v) for k, v in (params or {}).items()}
    return fp


def differences(old: dict, new: dict) -> list[str]:
    """What differs between the fingerprint ``old`` (the checkpoint's) and ``new``."""
    out = []
    old_files, new_files = old.get("files", {}), new.get("files", {})
    for p in old_files:
        if p not in new_files:
            out.append(f"file {p} is no longer read by the scene")
        elif old_files[p] != new_files[p]:
            out.append(f"file {p} changed (SHA-256 {old_files[p][:12]}... -> "
                       f"{new_files[p][:12]}...)")
    for p in new_files:
        if p not in old_files:
            out.append(f"file {p} is read now but was not then")
    old_d, new_d = old.get("defines", {}), new.get("defines", {})
    for k in sorted(set(old_d) | set(new_d)):
        if old_d.get(k) != new_d.get(k):
            out.append(f"-D {k}: {_show(old_d.get(k))} -> {_show(new_d.get(k))}")
    for k in sorted(set(old) | set(new)):
        a, b = old.get(k), new.get(k)
        if k in ("files", "defines") or a == b:
            continue
        if isinstance(a, dict) and isinstance(b, dict):
            out += [f"{k} {j}: {_show(a.get(j))} -> {_show(b.get(j))}"
                    for j in sorted(set(a) | set(b)) if a.get(j) != b.get(j)]
        else:
            out.append(f"{k}: {_show(a)} -> {_show(b)}")
    return out


def _show(v) -> str:
    return "(not set)" if v is None else json.dumps(v) if not isinstance(v, str) else v


class Checkpoint:
    """The checkpoint file at ``path`` for the render fingerprinted by ``fingerprint``."""

    def __init__(self, path, fingerprint: dict):
        self.path = os.fspath(path)
        self.fingerprint = fingerprint

    def extended(self, params: dict) -> Checkpoint:
        """A checkpoint at the same path whose fingerprint adds ``params`` to this one's."""
        return Checkpoint(self.path, {**self.fingerprint, **params})

    def exists(self) -> bool:
        return os.path.exists(self.path)

    def write(self, arrays: dict[str, np.ndarray], state: dict) -> None:
        """Replace the checkpoint atomically by ``arrays`` (:data:`ARRAYS`) and ``state``."""
        meta = json.dumps({"format": FORMAT, "fingerprint": self.fingerprint,
                           "state": state}).encode()
        folder = os.path.dirname(os.path.abspath(self.path))
        fd, tmp = tempfile.mkstemp(prefix=os.path.basename(self.path) + ".", suffix=".tmp",
                                   dir=folder)
        try:
            with os.fdopen(fd, "wb") as f:
                # Straight to the file: an archive built in memory first would hold a
                # second copy of the accumulator (150 MB at 1920 x 1080).
                np.savez(f, meta=np.frombuffer(meta, dtype=np.uint8),
                         **{k: np.ascontiguousarray(arrays[k]) for k in ARRAYS})
                f.flush()
                os.fsync(f.fileno())
            os.chmod(tmp, plain_file_mode())
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
        _fsync_folder(folder)

    def read(self) -> tuple[dict[str, np.ndarray], dict]:
        """The arrays and state of the checkpoint; raises :class:`CheckpointError` if it
        is missing, unreadable or from a render with another fingerprint."""
        self.remove_stray()
        if not os.path.exists(self.path):
            raise CheckpointError(f"{self.path}: no checkpoint to resume from")
        try:
            with np.load(self.path, allow_pickle=False) as z:
                meta = json.loads(bytes(z["meta"]).decode())
                if meta.get("format") != FORMAT:
                    raise CheckpointError(f"{self.path}: checkpoint format "
                                          f"{meta.get('format')}, this gptrace reads "
                                          f"format {FORMAT}")
                arrays = {k: z[k] for k in ARRAYS}
        except (OSError, ValueError, KeyError) as e:
            if isinstance(e, CheckpointError):
                raise
            raise CheckpointError(f"{self.path}: not a readable gptrace checkpoint ({e})") \
                from None
        diff = differences(meta["fingerprint"], self.fingerprint)
        if diff:
            raise CheckpointError(f"{self.path} is from a different render; nothing was "
                                  "mixed. What differs (checkpoint -> now):\n  "
                                  + "\n  ".join(diff))
        return arrays, meta["state"]

    def remove(self) -> None:
        """Delete the checkpoint (the render it belongs to is complete and written)."""
        if os.path.exists(self.path):
            os.unlink(self.path)
        self.remove_stray()

    def remove_stray(self) -> None:
        """Delete temporary files left by a write that was interrupted."""
        for tmp in glob.glob(glob.escape(self.path) + ".*.tmp"):
            os.unlink(tmp)


class Schedule:
    """When the render loop writes ``checkpoint``: :meth:`merged` after every merged pass,
    :meth:`flush` when the render ends, however (see the module docstring). ``clock``
    gives seconds."""

    def __init__(self, checkpoint: Checkpoint, clock, share: float = WRITE_SHARE):
        self.checkpoint, self.clock, self.share = checkpoint, clock, share
        self.last_end = None     # when the last write ended (None: none in this run)
        self.last_cost = 0.0     # how long it took
        self.pending = None      # snapshot() of the last merged pass, if not written
        self.writes = 0

    def merged(self, snapshot) -> None:
        """A pass was merged; ``snapshot()`` gives the (arrays, state) to write."""
        self.pending = snapshot
        if self.last_end is None or (self.clock() - self.last_end
                                     >= self.last_cost * (1 - self.share) / self.share):
            self.flush()

    def flush(self) -> None:
        """Write what was merged since the last write, if anything."""
        if self.pending is None:
            return
        t = self.clock()
        self.checkpoint.write(*self.pending())
        self.pending = None
        self.last_end = self.clock()
        self.last_cost = self.last_end - t
        self.writes += 1


def _fsync_folder(folder: str) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
