"""Fuzz campaign: mutated scene files, scene dicts, mesh and image files, loaded (never
rendered); every input must end in a correct load or a ``SceneError``.

The mutators are those of the CI fuzz tests (``tests/readers/fuzzing.py``); this script
runs many more inputs from a fixed seed and reports the inputs tried per target and
every distinct failure (exception type and the innermost gptrace frame), with one
reproducing input saved under ``--out``.

    python benchmarks/fuzz.py [--inputs 2000] [--seed 0] [--target xml,dict,mesh,image]
"""
from __future__ import annotations

import argparse
import random
import sys
import tempfile
import time
import traceback
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import gptrace  # noqa: E402,F401  (sets up the LLVM backend)
from tests.readers import fuzzing  # noqa: E402


def _xml_case(rng, folder):
    from gptrace.loader import load_file
    scene = rng.choice(fuzzing.XML_SCENES)
    text = fuzzing.mutate_xml(scene.read_text(), rng, self_name="fuzz.xml")
    path = fuzzing.write_mutated_scene(scene, text, folder)
    return path.read_bytes(), lambda: load_file(path)


_DICTS: dict = {}


def _dict_case(rng, folder):
    from gptrace.loader import load_dict
    from gptrace.readers.xml import load_xml
    scene = rng.choice(fuzzing.XML_SCENES)
    if scene not in _DICTS:
        _DICTS[scene] = load_xml(scene)
    d = fuzzing.mutate_dict(_DICTS[scene], rng)
    return repr(d)[:20000].encode(), lambda: load_dict(d)


def _mesh_case(rng, folder):
    from gptrace.loader import load_plugin
    mesh = rng.choice(fuzzing.MESHES)
    data = fuzzing.mutate_bytes(mesh.read_bytes(), rng)
    path = fuzzing.write_bytes(folder, "fuzz" + mesh.suffix, data)
    kind = mesh.suffix[1:]
    return data, lambda: load_plugin({"type": kind, "filename": str(path)}, "shape")


def _image_case(rng, folder):
    from gptrace.loader import load_plugin
    image = rng.choice(fuzzing.IMAGES)
    data = fuzzing.mutate_bytes(image.read_bytes(), rng)
    path = fuzzing.write_bytes(folder, "fuzz" + image.suffix, data)
    return data, lambda: load_plugin({"type": "bitmap", "filename": str(path)}, "texture")


TARGETS = {"xml": _xml_case, "dict": _dict_case, "mesh": _mesh_case, "image": _image_case}


def signature(e: BaseException) -> str:
    """The exception type and its innermost frame inside gptrace."""
    frames = [f for f in traceback.extract_tb(e.__traceback__) if "/tests/" not in f.filename
              and "benchmarks" not in f.filename]
    ours = [f for f in frames if "gptrace" in f.filename or "/main/" in f.filename]
    f = (ours or frames or [None])[-1]
    where = f"{Path(f.filename).name}:{f.lineno}" if f else "?"
    return f"{type(e).__name__} at {where}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--inputs", type=int, default=2000, help="inputs per target")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--target", default=",".join(TARGETS))
    ap.add_argument("--out", default=None, help="folder for reproducing inputs")
    args = ap.parse_args(argv)
    from gptrace.backend import describe
    print(describe())
    out = Path(args.out or tempfile.mkdtemp(prefix="gptrace-fuzz-"))
    out.mkdir(parents=True, exist_ok=True)
    failures: dict[str, tuple[str, int]] = {}
    total = 0
    for target in args.target.split(","):
        rng = random.Random(f"{args.seed}:{target}")
        loaded = refused = 0
        t0 = time.perf_counter()
        with tempfile.TemporaryDirectory() as tmp:
            for i in range(args.inputs):
                data, load = TARGETS[target](rng, Path(tmp))
                try:
                    result = fuzzing.must_load_or_refuse(load)
                except BaseException as e:  # noqa: BLE001  (every other outcome is a failure)
                    if isinstance(e, KeyboardInterrupt):
                        raise
                    sig = f"{target}: {signature(e)}"
                    if sig not in failures:
                        name = f"{target}-{len(failures)}.bin"
                        (out / name).write_bytes(data)
                        failures[sig] = (f"{str(e)[:160]} -> {name}", 0)
                    failures[sig] = (failures[sig][0], failures[sig][1] + 1)
                    continue
                if isinstance(result, gptrace.errors.SceneError):
                    refused += 1
                else:
                    loaded += 1
        total += args.inputs
        print(f"{target:6} {args.inputs} inputs: {loaded} loaded, {refused} refused with "
              f"SceneError, {args.inputs - loaded - refused} failed "
              f"({time.perf_counter() - t0:.1f} s)")
    print(f"{total} inputs, {len(failures)} distinct failures")
    for sig, (msg, n) in sorted(failures.items()):
        print(f"  {sig} ({n}x): {msg}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
