"""Mutations of real inputs for the fuzz tests and ``benchmarks/fuzz.py``, and small files
of the formats the committed corpus lacks.

Every input, however broken, must end in a correct load or in gptrace's own
:class:`~gptrace.errors.SceneError`, whose message says what is wrong with the input rather
than pass on a parser's exception text; any other exception, a hang or an absurd allocation
is a failure. The mutators draw their choices from a ``random.Random`` so that
hypothesis (``st.randoms``) can drive, replay and shrink them.
"""
from __future__ import annotations

import copy
import functools
import os
import signal
import warnings
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from pathlib import Path

from gptrace.errors import SceneError

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared" / "scenes"

#: Scenes whose loads are quick (small meshes): the fuzz corpus.
XML_SCENES = sorted((ROOT / "scenes" / "validation").glob("*.xml")) + [
    p for p in (SHARED / "mi-cbox/scenes/cbox/cbox.xml",
                SHARED / "mi-docs-veach-mis/docs/scenes/integrator_direct_both.xml",
                SHARED / "mi-tut-teapot/scenes/simple.xml",
                SHARED / "bitterli-cornell-box/scenes/cornell-box/scene.xml") if p.is_file()]
MESHES = sorted((ROOT / "scenes" / "validation" / "meshes").iterdir()) + [
    p for p in (SHARED / "mi-tut-teapot/scenes/meshes/teapot.ply",) if p.is_file()]
IMAGES = sorted((ROOT / "scenes" / "validation" / "images").iterdir())
VOLUMES = sorted((ROOT / "scenes" / "validation" / "volumes").glob("*.vol"))

#: Phrases of the exceptions raised inside parsers (Python's, numpy's, zlib's, Pillow's,
#: OpenEXR's) that a reader must not pass on as its message: it says what is wrong with
#: the file instead.
INTERNAL_TEXT = ("index out of range", "codec can't decode", "unpack requires",
                 "cannot reshape", "while decompressing", "Unable to open",
                 "cannot identify image file", "Truncated File Read", "broken data stream",
                 "image file is truncated", "broken PNG file", "cannot load this image")

#: Attribute values that break parsers and constructors.
BAD_TEXT = ["nan", "inf", "-inf", "1e39", "-1e39", "-1", "0", "-0", "1e308", "1e-45",
            "99999999999999999999", "2147483648", "4294967297", "100000", "", " ", "abc",
            "1,2", "1 2 3 4", "0x10", "$undefined", "\\$", "true", "1e", ".", "+", "--1"]
BAD_PY = [float("nan"), float("inf"), float("-inf"), 1e39, -1.0, -1, 0, 2 ** 31, 2 ** 63,
          10 ** 30, 1e-320, True, None, "", "abc", "nan", [], [1.0, 2.0], [float("nan")] * 3,
          [1e39] * 3, {}, {"type": "ref", "id": "nowhere"}, {"type": "rgb", "value": [1e39] * 3},
          {"type": "spectrum", "value": [(400.0, 1.0)]}, b"bytes", (1, 2, 3), object()]
TAGS = ["scene", "shape", "bsdf", "emitter", "sensor", "film", "sampler", "integrator",
        "rfilter", "texture", "medium", "float", "integer", "boolean", "string", "point",
        "vector", "rgb", "spectrum", "transform", "translate", "rotate", "scale", "lookat",
        "matrix", "ref", "default", "include", "path", "alias", "unknown"]
TYPES = ["diffuse", "obj", "ply", "serialized", "sphere", "rectangle", "area", "point",
         "perspective", "hdrfilm", "independent", "path", "box", "bitmap", "checkerboard",
         "twosided", "blendbsdf", "mask", "envmap", "constant", "", "nonexistent"]


class Hang(Exception):
    """An input that ran past its time limit."""


@contextmanager
def time_limit(seconds: float):
    """Raise :class:`Hang` if the block runs longer than ``seconds`` (main thread)."""
    def alarm(signum, frame):
        raise Hang(f"ran past {seconds} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def must_load_or_refuse(fn, seconds: float = 60.0):
    """Run ``fn()``: a result or a :class:`SceneError` pass; anything else propagates, as
    does a message that passes on a parser's own exception text."""
    with warnings.catch_warnings(), time_limit(seconds):
        warnings.simplefilter("ignore")
        try:
            return fn()
        except SceneError as e:
            assert str(e), "a SceneError without a message"
            leaked = [t for t in INTERNAL_TEXT if t in str(e)]
            assert not leaked, f"a parser's own message passed on: {e}"
            return e


# --- XML ---------------------------------------------------------------------------------

def _elements(root):
    return [e for e in root.iter()]


def _parent_map(root):
    return {c: p for p in root.iter() for c in p}


def mutate_xml(text: str, rng, self_name: str | None = None, steps: int | None = None) -> str:
    """``text`` with 1-3 structural mutations (or a truncation / byte change), chosen by
    ``rng``; ``self_name`` is the file's own name, for include loops."""
    if rng.random() < 0.15:
        cut = rng.randrange(len(text) + 1)
        if rng.random() < 0.5:
            return text[:cut]
        return text[:cut] + chr(rng.randrange(1, 0x3000)) + text[cut + 1:]
    root = ET.fromstring(text)
    for _ in range(steps or rng.randint(1, 3)):
        elems = _elements(root)
        parents = _parent_map(root)
        e = rng.choice(elems)
        op = rng.choice(["drop_attr", "bad_value", "bad_value", "renest", "duplicate",
                         "delete", "ref_cycle", "retag", "retype", "include_self", "deepen"])
        if op == "drop_attr" and e.attrib:
            del e.attrib[rng.choice(sorted(e.attrib))]
        elif op == "bad_value":
            keys = sorted(e.attrib) or ["value"]
            e.set(rng.choice(keys), rng.choice(BAD_TEXT))
        elif op == "renest" and e in parents:
            target = rng.choice(elems)
            if not any(t is target for t in e.iter()):  # not into its own subtree
                parents[e].remove(e)
                target.append(e)
        elif op == "duplicate" and e in parents:
            parents[e].append(copy.deepcopy(e))
        elif op == "delete" and e in parents:
            parents[e].remove(e)
        elif op == "ref_cycle":
            objects = [x for x in elems if x.tag in ("bsdf", "texture", "shape", "emitter")]
            if objects:
                obj = rng.choice(objects)
                oid = obj.get("id") or "fuzz_cycle"
                obj.set("id", oid)
                inner = rng.choice(list(obj.iter()))
                ET.SubElement(inner, "ref", {"id": oid, "name": f"cycle{rng.randrange(9)}"})
        elif op == "retag":
            e.tag = rng.choice(TAGS)
        elif op == "retype":
            e.set("type", rng.choice(TYPES))
        elif op == "include_self" and self_name:
            ET.SubElement(rng.choice(elems), "include", {"filename": self_name})
        elif op == "deepen" and e in parents:
            # The element wrapped in many levels of itself: deep nesting.
            node = e
            for _ in range(rng.choice([2, 50, 400])):
                wrapper = ET.Element(e.tag, dict(e.attrib))
                wrapper.append(node)
                node = wrapper
            parents[e].remove(e)
            parents[e].append(node)
    return ET.tostring(root, encoding="unicode")


def write_mutated_scene(scene: Path, text: str, folder: Path) -> Path:
    """``text`` as ``folder/fuzz.xml``, with the original scene's folder on its search
    path so that its meshes and includes resolve."""
    head, sep, tail = text.partition(">")
    if sep and head.lstrip().startswith("<scene") and not head.endswith("/"):
        text = f'{head}><path value="{scene.parent}"/>{tail}'
    out = folder / "fuzz.xml"
    out.write_text(text, encoding="utf-8", errors="surrogatepass")
    return out


# --- dicts -------------------------------------------------------------------------------

def _slots(d, seen=None):
    """(container, key) of every entry of the nested dict ``d`` (metadata skipped; a
    dict that contains itself is visited once)."""
    seen = set() if seen is None else seen
    seen.add(id(d))
    for k, v in list(d.items()):
        if isinstance(k, str) and k.startswith("__"):
            continue
        yield d, k
        if isinstance(v, dict) and id(v) not in seen:
            yield from _slots(v, seen)
        elif isinstance(v, list):
            for i in range(len(v)):
                yield v, i


def mutate_dict(scene: dict, rng) -> dict:
    """A deep copy of ``scene`` with 1-3 mutations chosen by ``rng``."""
    d = copy.deepcopy(scene)
    for _ in range(rng.randint(1, 3)):
        slots = list(_slots(d))
        if not slots:
            break
        container, key = rng.choice(slots)
        op = rng.choice(["bad_value", "bad_value", "delete", "retype", "renest", "ref_cycle",
                         "self_cycle", "bad_key"])
        plugins = [(c, k) for c, k in slots if isinstance(c[k], dict) and "type" in c[k]]
        if op == "bad_value":
            container[key] = copy.copy(rng.choice(BAD_PY))
        elif op == "delete" and isinstance(container, dict):
            del container[key]
        elif op == "retype" and plugins:
            c, k = rng.choice(plugins)
            c[k]["type"] = rng.choice(TYPES + [None, 3, ("a",)])
        elif op == "renest" and len(plugins) > 1:
            (c1, k1), (c2, k2) = rng.sample(plugins, 2)
            if c1 is not c2[k2] and c2[k2] is not c1[k1]:
                c2[k2][f"moved{rng.randrange(9)}"] = c1[k1]
                if isinstance(c1, dict):
                    c1.pop(k1, None)
        elif op == "ref_cycle" and plugins:
            c, k = rng.choice(plugins)
            target = c[k]
            if not isinstance(target.get("id"), str):
                target["id"] = f"cyc{rng.randrange(9)}"
            inner = rng.choice([target] + [v for v in target.values() if isinstance(v, dict)])
            inner[f"r{rng.randrange(9)}"] = {"type": "ref", "id": target["id"]}
            d.setdefault(target["id"], target)
        elif op == "self_cycle" and plugins:
            c, k = rng.choice(plugins)
            c[k][f"self{rng.randrange(9)}"] = c[k]  # the dict contains itself
        elif op == "bad_key" and isinstance(container, dict):
            container[rng.choice([3, None, ("t",), "", "__where__", "type"])] = container.pop(key)
    return d


# --- binary files ------------------------------------------------------------------------

def mutate_bytes(data: bytes, rng) -> bytes:
    """``data`` truncated, with bytes changed, inserted or a number token replaced."""
    op = rng.choice(["truncate", "truncate", "flip", "insert", "number", "zero_tail"])
    if op == "truncate":
        return data[:rng.randrange(len(data) + 1)]
    if op == "flip":
        b = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            if b:
                b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b)
    if op == "insert":
        at = rng.randrange(len(data) + 1)
        return data[:at] + bytes(rng.randrange(256) for _ in range(rng.randint(1, 16))) + data[at:]
    if op == "zero_tail":
        at = rng.randrange(len(data) + 1)
        return data[:at] + bytes(len(data) - at)
    # A decimal number in the file (a PLY or OBJ header count, a coordinate) replaced.
    import re
    numbers = list(re.finditer(rb"-?\d+(\.\d+)?", data[:4096]))
    if not numbers:
        return data
    m = rng.choice(numbers)
    new = rng.choice([b"nan", b"inf", b"1e39", b"-1", b"0", b"4294967296", b"99999999999",
                      b"2147483647", b"1000000000"])
    return data[:m.start()] + new + data[m.end():]


def _rgbe_run_length(rgbe) -> bytes:
    """(H, W, 4) RGBE bytes (8 <= W <= 128) as run-length encoded scanlines: each
    component of a row one literal run."""
    return b"".join(b"\x02\x02" + len(row).to_bytes(2, "big")
                    + b"".join(bytes([len(row)]) + row[:, c].tobytes() for c in range(4))
                    for row in rgbe)


@functools.cache
def generated_files() -> dict[str, bytes]:
    """Small files of the formats and encodings the committed corpus lacks, by name: JPEG,
    BMP and TGA (Pillow), a run-length encoded RGBE file, a half-float RGBA OpenEXR file of
    several chunks and a render with a standard-error layer (gptrace's writers)."""
    import io
    import tempfile

    import numpy as np
    from PIL import Image

    from gptrace.image_io import save_render, write_exr

    rng = np.random.default_rng(5)
    rgb = rng.integers(0, 256, (24, 40, 3), dtype=np.uint8)
    out = {}
    for name, fmt in (("noise.jpg", "JPEG"), ("noise.bmp", "BMP"), ("noise.tga", "TGA")):
        buf = io.BytesIO()
        Image.fromarray(rgb).save(buf, fmt)
        out[name] = buf.getvalue()
    rgbe = rng.integers(1, 256, (6, 20, 4), dtype=np.uint8)
    out["rle.hdr"] = (b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 6 +X 20\n"
                      + _rgbe_run_length(rgbe))
    values = rng.uniform(0, 2, (40, 24, 4))
    with tempfile.TemporaryDirectory() as tmp:
        write_exr(Path(tmp) / "half.exr", {c: values[..., i] for i, c in enumerate("RGBA")},
                  half=True)
        save_render(Path(tmp) / "render.exr", values[..., :3], values[..., 1:], png=False)
        for name in ("half.exr", "render.exr"):
            out[name] = (Path(tmp) / name).read_bytes()
    return out


def write_bytes(folder: Path, name: str, data: bytes) -> Path:
    p = folder / name
    p.write_bytes(data)
    return p


def cleanup(folder: Path) -> None:
    for p in folder.iterdir():
        if p.is_file():
            os.remove(p)


def fuzz(examples: int):
    """Hypothesis settings of the CI budget: derandomized, so every run tries the same
    inputs."""
    from hypothesis import HealthCheck, settings
    return settings(max_examples=examples, derandomize=True, database=None, deadline=None,
                    print_blob=True, suppress_health_check=[
                        HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
