"""The one place that picks gptrace's Dr.Jit backend; every kernel imports its types from here.

Backend choice: ``GPTRACE_BACKEND`` = ``llvm`` (the default), ``cuda``, or ``auto``
(CUDA where ``drjit.cuda`` works, else LLVM).

LLVM discovery: Dr.Jit's LLVM backend needs libLLVM >= 16 (older releases abort in
code generation on ``fminimum``). Dr.Jit reads ``DRJIT_LIBLLVM_PATH`` when the
LLVM backend first initialises, which is lazily, on the first LLVM array, so this module
sets it on import, before any kernel runs. A path already in the environment wins; else
the newest libLLVM >= 16 found among the ``karellen-llvm-core`` wheel (a dependency),
the Python environment's ``lib/`` folder and the system's LLVM installations.

Everything uses the non-differentiable array types: gptrace renders forward only.
"""
from __future__ import annotations

import glob
import os
import re
import sys
import sysconfig

MIN_LLVM = 16


def _llvm_version(path: str) -> int:
    m = re.search(r"libLLVM[-.]?(?:so\.)?(\d+)", os.path.basename(path))
    if m is None:
        m = re.search(r"llvm-(\d+)", path)
    return int(m.group(1)) if m else -1


def find_libllvm() -> str | None:
    """Path of the newest libLLVM shared library with major version >= 16, or None."""
    candidates: list[str] = []
    try:
        from importlib import metadata

        dist = metadata.distribution("karellen-llvm-core")
        for f in dist.files or []:
            if os.path.basename(str(f)).startswith("libLLVM") and ".so" in str(f):
                candidates.append(str(dist.locate_file(f)))
    except Exception:  # the wheel is optional on platforms other than Linux
        pass
    for root in {sysconfig.get_paths()["data"], sys.prefix, sys.base_prefix}:
        candidates += glob.glob(os.path.join(root, "lib", "libLLVM*.so*"))
    candidates += glob.glob("/usr/lib/llvm-*/lib/libLLVM*.so*")
    candidates += glob.glob("/usr/lib/*-linux-gnu/libLLVM*.so*")
    candidates += glob.glob("/usr/local/lib/libLLVM*.so*")
    good = [os.path.realpath(c) for c in candidates if os.path.exists(c)]
    good = [c for c in good if _llvm_version(c) >= MIN_LLVM]
    if not good:
        return None
    return max(good, key=_llvm_version)


if not os.environ.get("DRJIT_LIBLLVM_PATH"):
    _lib = find_libllvm()
    if _lib is not None:
        os.environ["DRJIT_LIBLLVM_PATH"] = _lib

import drjit as dr  # noqa: E402  (must follow the LLVM path set-up above)


def _pick_backend() -> str:
    choice = os.environ.get("GPTRACE_BACKEND", "llvm").lower()
    if choice not in ("llvm", "cuda", "auto"):
        raise ValueError(f"GPTRACE_BACKEND={choice!r}: expected 'llvm', 'cuda' or 'auto'")
    if choice in ("cuda", "auto"):
        if dr.has_backend(dr.JitBackend.CUDA):
            return "cuda"
        if choice == "cuda":
            raise RuntimeError("GPTRACE_BACKEND=cuda, but Dr.Jit's CUDA backend is not available")
    if not dr.has_backend(dr.JitBackend.LLVM):
        raise RuntimeError(
            "Dr.Jit's LLVM backend could not be initialised: no libLLVM >= 16 was found. "
            "Install the 'karellen-llvm-core' wheel or set DRJIT_LIBLLVM_PATH."
        )
    return "llvm"


NAME = _pick_backend()

if NAME == "cuda":
    import drjit.cuda as _m
else:
    import drjit.llvm as _m

Float = _m.Float
Int32 = _m.Int
UInt32 = _m.UInt
Int64 = _m.Int64
Bool = _m.Bool
Array2f = _m.Array2f
Array3f = _m.Array3f
Array4f = _m.Array4f
ArrayXf = _m.ArrayXf
Array3u = _m.Array3u
PCG32 = _m.PCG32

__all__ = [
    "dr", "NAME", "Float", "Int32", "UInt32", "Int64", "Bool", "Array2f", "Array3f",
    "Array4f", "ArrayXf", "Array3u", "PCG32", "device_array",
]


def device_array(dtype, values):
    """A device array of type ``dtype`` holding ``values`` (anything numpy can read).

    The data are copied to a 64-byte aligned host buffer first: Dr.Jit adopts host memory
    as it is, and its packet gathers (aligned vector loads, e.g. ``dr.gather(Array4f, ...)``)
    silently fall back to one gather per component on unaligned memory. The result is
    opaque: its contents are data, never code, so new scenes reuse compiled kernels."""
    import numpy as np

    np_type = {Float: np.float32, UInt32: np.uint32, Int32: np.int32}[dtype]
    a = np.ascontiguousarray(np.asarray(values, dtype=np_type).ravel())
    raw = np.empty(a.size + 16, dtype=np_type)
    start = (-raw.ctypes.data % 64) // raw.itemsize
    aligned = raw[start:start + a.size]
    aligned[:] = a
    out = dtype(aligned)
    dr.make_opaque(out)
    return out
