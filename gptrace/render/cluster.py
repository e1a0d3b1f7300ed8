"""Rendering on a Dask distributed cluster: every pass is a task.

The client plans the passes as a local render does (:func:`gptrace.render.render` with a
:class:`ClusterPasses` executor) and keeps a few more in flight than there are worker
threads. A worker traces a pass (:func:`gptrace.render.trace_pass`) and returns its film
sums; the client merges them in pass order, so a given seed and plan give the same image,
bit for bit, for any number of workers and any completion order. Progress, budgets and
checkpoints are the client's, as in a local render. A worker lost mid-pass costs that
pass: the scheduler runs it again elsewhere (Dask reschedules the tasks of a lost
worker; ``retries`` also re-runs a pass that raised).

How the scene reaches the workers (:class:`ScenePackage`):

- *shipped* (the default): the client sends the parsed scene dict and the bytes of every
  file the scene names (:mod:`gptrace.scene_files`) once, as a task of its own that every
  pass depends on; each worker writes the files into a temporary folder, points the
  dict's ``filename`` values at them and loads the scene. Nothing is assumed about the
  workers' file systems.
- *shared* (``shared_fs=True``): each worker reads the scene file from the client's path
  itself, on a file system all machines share, and refuses to render if any file it
  reads has another SHA-256 than the client's.

Each worker process loads a scene once and keeps it (and Dr.Jit its compiled kernels)
for all the passes it traces. Dask is imported here only, when a cluster is used.
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import os
import socket
import tempfile
import uuid
from dataclasses import dataclass, field

LOCAL_PREFIX = "local:"


class ClusterError(RuntimeError):
    """No cluster to render on, or a pass that failed on it."""


@dataclass
class ScenePackage:
    """What a worker needs to load the scene of a render."""

    digest: str                # identifies the scene and its files on the workers
    path: str                  # the client's scene file
    params: dict               # its ``$name`` overrides
    digests: dict              # path -> SHA-256 of every file the scene read
    scene: dict | None = None  # the parsed scene dict (shipped)
    files: dict = field(default_factory=dict)   # client path -> bytes (shipped)
    shared_fs: bool = False
    threads: int | None = None  # Dr.Jit threads per worker process (None: Dr.Jit's default)
    variant: str = "rgb"        # the variant the scene renders in (gptrace.core.variant)


def package(scene_files, shared_fs: bool = False, threads: int | None = None,
            variant: str = "rgb") -> ScenePackage:
    """The package of the scene read as ``scene_files`` (:func:`gptrace.scene_files.read_scene`),
    rendered in ``variant``."""
    digest = hashlib.sha256(json.dumps(
        [scene_files.path, sorted(scene_files.params.items()), scene_files.digests,
         shared_fs] + ([variant] if variant != "rgb" else []),
        default=str).encode()).hexdigest()
    pkg = ScenePackage(digest, scene_files.path, dict(scene_files.params),
                       dict(scene_files.digests), shared_fs=shared_fs, threads=threads,
                       variant=variant)
    if not shared_fs:
        pkg.scene = scene_files.scene
        for p in scene_files.data:
            with open(p, "rb") as f:
                pkg.files[p] = f.read()
    return pkg


_scenes: dict = {}   # digest -> Scene, in each worker process


def worker_scene(pkg: ScenePackage):
    """The scene of ``pkg``, loaded once per process."""
    if pkg.digest in _scenes:
        return _scenes[pkg.digest]
    from ..backend import dr
    from .checkpoint import differences
    from ..loader import load_dict
    from ..scene_files import read_scene, relocated

    if pkg.threads:
        dr.set_thread_count(pkg.threads)
    if pkg.shared_fs:
        now = read_scene(pkg.path, **pkg.params)
        diff = differences({"files": pkg.digests}, {"files": now.digests})
        if diff:
            raise RuntimeError(f"worker on {socket.gethostname()} reads other scene files "
                               "than the client:\n  " + "\n  ".join(diff))
        scene_dict = now.scene
    else:
        folder = tempfile.mkdtemp(prefix="gptrace-scene-")
        where = {}
        for k, (p, data) in enumerate(pkg.files.items()):
            sub = os.path.join(folder, str(k))
            os.makedirs(sub)
            where[p] = os.path.join(sub, os.path.basename(p))
            with open(where[p], "wb") as f:
                f.write(data)
        scene_dict = relocated(pkg.scene, where)
    _scenes[pkg.digest] = scene = load_dict(scene_dict, source=pkg.path, variant=pkg.variant)
    return scene


def trace_on_worker(pkg: ScenePackage, spec):
    """The task of one pass: trace ``spec`` of the scene in ``pkg``."""
    from .loop import trace_pass
    return trace_pass(worker_scene(pkg), spec)


def _package_task(pkg: ScenePackage) -> ScenePackage:
    return pkg


class ClusterPasses:
    """Passes traced as tasks of the Dask ``client``, ``window`` of them in flight
    (default: twice the workers' threads); an executor for :func:`gptrace.render.render`."""

    def __init__(self, client, pkg: ScenePackage, window: int | None = None,
                 retries: int = 2):
        from distributed import as_completed

        self.client, self.retries = client, retries
        self.token = uuid.uuid4().hex[:12]
        # A task of its own (not scattered data): the scheduler keeps its spec, so the
        # package is rebuilt even if every worker that held it is lost.
        self.pkg = client.submit(_package_task, pkg, key=f"gptrace-scene-{self.token}",
                                 pure=False)
        threads = sum(client.nthreads().values()) or 1
        self.window = window or max(2, 2 * threads)
        self.running = as_completed()
        self.futures = {}

    def submit(self, spec) -> None:
        fut = self.client.submit(trace_on_worker, self.pkg, spec, pure=False,
                                 key=f"gptrace-pass-{self.token}-{spec.index}",
                                 retries=self.retries)
        self.futures[fut.key] = fut
        self.running.add(fut)

    def next_done(self):
        fut = next(self.running)
        del self.futures[fut.key]
        try:
            return fut.result()
        except Exception as e:
            raise ClusterError(f"a pass failed on the cluster: {type(e).__name__}: {e}") \
                from e

    def cancel(self) -> None:
        if self.futures:
            self.client.cancel(list(self.futures.values()))
        self.futures.clear()
        self.running.clear()
        self.pkg.release()


def local_threads(workers: int) -> int:
    """Dr.Jit threads for each of ``workers`` local worker processes: the cores shared."""
    return max(1, (os.cpu_count() or 1) // workers)


@contextlib.contextmanager
def connect(address: str):
    """A Dask client for ``address``: a scheduler's address (``tcp://host:8786``), or
    ``local:N`` for a :class:`distributed.LocalCluster` of N single-threaded worker
    processes started here. Yields ``(client, threads)``, ``threads`` being the Dr.Jit
    thread count for the workers (None: leave it to Dr.Jit)."""
    import logging

    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ClusterError("rendering on a cluster needs Dask: "
                           'pip install -e ".[cluster]"') from None
    if address.startswith(LOCAL_PREFIX):
        n = address[len(LOCAL_PREFIX):]
        if not n.isdigit() or int(n) < 1:
            raise ClusterError(f"expected local:N with N >= 1 workers (got {address})")
        with LocalCluster(n_workers=int(n), threads_per_worker=1, processes=True,
                          dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
                Client(cluster) as client:
            yield client, local_threads(int(n))
    else:
        try:
            client = Client(address)
        except (OSError, ValueError) as e:
            raise ClusterError(f"cannot reach a Dask scheduler at {address}: {e}") from None
        with client:
            yield client, None
