"""The files a scene reads, so that a render can name exactly what it depends on.

A scene file reads three kinds of file: itself, the files it ``<include>``\\ s, and the
files its plugins name in ``filename`` values (meshes, images, spectra). :func:`read_scene`
parses the XML once and returns the scene dict with all of them and their SHA-256
digests. Checkpoints fingerprint a render with the digests (:mod:`gptrace.render.checkpoint`);
cluster workers that do not share the file system receive the data files' bytes and
load the dict with its ``filename`` values pointing at their copies
(:func:`relocated`, :mod:`gptrace.render.cluster`).
"""
from __future__ import annotations

import copy
import hashlib
import os
from dataclasses import dataclass, field

from .errors import SceneError
from .readers.xml.document import Document


@dataclass
class SceneFiles:
    """A scene file as read: its dict and every file it read, with their digests."""

    path: str                    # the main scene file, absolute
    params: dict                 # the ``$name`` overrides it was read with
    scene: dict                  # what ``loader.load_dict`` builds the scene from
    sources: list = field(default_factory=list)   # the XML files: main, then includes
    data: list = field(default_factory=list)      # files named by ``filename`` values
    digests: dict = field(default_factory=dict)   # path -> SHA-256 hex, for all of them

    @property
    def files(self) -> list[str]:
        return self.sources + self.data


class _RecordingDocument(Document):
    """The XML reader, noting every scene file it opens (the main file and includes)."""

    def __init__(self, params):
        super().__init__(params)
        self.opened: list[str] = []

    def parse_file(self, path, display, search, depth):
        self.opened.append(os.path.abspath(path))
        return super().parse_file(path, display, search, depth)


def sha256_file(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def named_files(scene: dict) -> list[str]:
    """The existing files named by ``filename`` values anywhere in ``scene``, absolute,
    each once, in document order."""
    found: list[str] = []

    def visit(d):
        for k, v in d.items():
            if isinstance(v, dict):
                visit(v)
            elif k == "filename" and isinstance(v, str) and os.path.isfile(v):
                p = os.path.abspath(v)
                if p not in found:
                    found.append(p)

    visit(scene)
    return found


def read_scene(path, **params) -> SceneFiles:
    """Parse the scene file ``path`` as :func:`gptrace.readers.xml.load_xml` does, noting
    the files it reads. Raises ``SceneError`` as the loader does."""
    display = os.fspath(path)
    if not os.path.isfile(display):
        raise SceneError(f"{display}: scene file not found")
    doc = _RecordingDocument(params)
    scene = doc.load(*doc.parse_file(display, display, [os.path.dirname(display) or "."], 0))
    sources = list(dict.fromkeys(doc.opened))
    data = [p for p in named_files(scene) if p not in sources]
    return SceneFiles(path=os.path.abspath(display), params=dict(params), scene=scene,
                      sources=sources, data=data,
                      digests={p: sha256_file(p) for p in sources + data})


def relocated(scene: dict, where: dict[str, str]) -> dict:
    """A copy of ``scene`` whose ``filename`` values are replaced by ``where[value]``."""
    out = copy.deepcopy(scene)

    def visit(d):
        for k, v in d.items():
            if isinstance(v, dict):
                visit(v)
            elif k == "filename" and isinstance(v, str) and os.path.abspath(v) in where:
                d[k] = where[os.path.abspath(v)]

    visit(out)
    return out
