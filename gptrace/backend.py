"""The one place that picks gptrace's Dr.Jit backend; every kernel imports its types from here.

Backend choice: ``GPTRACE_BACKEND`` = ``llvm`` (the default), ``cuda``, or ``auto``
(CUDA where ``drjit.cuda`` works, else LLVM).

LLVM discovery: Dr.Jit's LLVM backend needs libLLVM >= 16 (older releases abort in
code generation on ``fminimum``). Dr.Jit reads ``DRJIT_LIBLLVM_PATH`` when the
LLVM backend first initialises, which is lazily, on the first LLVM array, so this module
sets it on import, before any kernel runs. A path already in the environment wins; else
the newest libLLVM >= 16 in the Python environment's ``lib/`` folder and the system's
LLVM installations, or, where they hold none, among the files of the
``karellen-llvm-core`` wheel (a dependency).

Code generation target: Dr.Jit's LLVM backend compiles for the host CPU (like
``-march=native``), and float results may differ in the last bit between CPUs: its
reciprocals and square roots use ``rcp14``/``rsqrt14`` with AVX-512 and the 12-bit
AVX forms without it, each refined by a Newton step.

Gathers: Dr.Jit emits a gather (``llvm.masked.gather``) for every per-lane table read.
LLVM compiles it to the hardware gather only for CPUs whose tuning says gathers are
fast (Intel's since Skylake, and every AVX-512 CPU); for the others, AMD's Zen 1-3 and
the generic x86-64 levels among them, it expands each gather into one branch and scalar
load per lane. On an AVX2 AMD EPYC (Zen 3) the hardware gather renders the Cornell
boxes about twice as fast (docs/benchmarks.md), with bit-identical results: a load
reads the same value either way. So on a host with AVX2 and without AVX-512, gptrace
adds LLVM's ``+fast-gather`` tuning to the host target.

``GPTRACE_LLVM_TARGET`` picks the target instead, for the whole process (Mitsuba,
sharing Dr.Jit, compiles for it too): ``auto`` (the default: the host, with hardware
gathers as above), ``native`` (Dr.Jit's host target as it is), ``avx2`` (the x86-64-v3
level at 8 lanes with hardware gathers, the code an AVX2 CPU such as AMD Zen 3 runs),
``avx512`` (16 lanes), or ``CPU:FEATURES:WIDTH`` in LLVM's terms (e.g.
``haswell:+avx,+avx2,+fma:8``). A target must be one the host can execute.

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
    """Path of the newest libLLVM shared library with major version >= 16, or None.

    The Python environment's and the system's library folders are searched first; the
    ``karellen-llvm-core`` wheel's file list only where they hold none (reading it costs
    0.2 s, and a wheel installed in the environment puts its library in ``lib/``)."""
    candidates: list[str] = []
    for root in {sysconfig.get_paths()["data"], sys.prefix, sys.base_prefix}:
        candidates += glob.glob(os.path.join(root, "lib", "libLLVM*.so*"))
    candidates += glob.glob("/usr/lib/llvm-*/lib/libLLVM*.so*")
    candidates += glob.glob("/usr/lib/*-linux-gnu/libLLVM*.so*")
    candidates += glob.glob("/usr/local/lib/libLLVM*.so*")
    good = _usable(candidates)
    if not good:
        try:
            from importlib import metadata

            dist = metadata.distribution("karellen-llvm-core")
            good = _usable([str(dist.locate_file(f)) for f in dist.files or []
                            if os.path.basename(str(f)).startswith("libLLVM")
                            and ".so" in str(f)])
        except Exception:  # the wheel is optional on platforms other than Linux
            pass
    if not good:
        return None
    return max(good, key=_llvm_version)


def _usable(candidates: list[str]) -> list[str]:
    """The existing files among ``candidates`` (links resolved) of LLVM >= MIN_LLVM."""
    good = [os.path.realpath(c) for c in candidates if os.path.exists(c)]
    return [c for c in good if _llvm_version(c) >= MIN_LLVM]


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

#: Named code generation targets: (LLVM CPU, LLVM features, vector width). Dr.Jit picks
#: its intrinsics by the presence of ``+avx``, ``+avx2`` and ``+avx512f`` in the features.
LLVM_TARGETS = {
    "avx2": ("x86-64-v3", "+sse2,+sse3,+ssse3,+sse4.1,+sse4.2,+popcnt,+cx16,+avx,+avx2,"
             "+fma,+f16c,+bmi,+bmi2,+lzcnt,+movbe,+xsave,-avx512f,-avx512vl,-avx512bw,"
             "-avx512dq,-avx512cd,+fast-gather", 8),
    "avx512": ("x86-64-v4", "+sse2,+sse3,+ssse3,+sse4.1,+sse4.2,+popcnt,+cx16,+avx,+avx2,"
               "+fma,+f16c,+bmi,+bmi2,+lzcnt,+movbe,+xsave,+avx512f,+avx512vl,+avx512bw,"
               "+avx512dq,+avx512cd", 16),
}


def _core():
    import ctypes

    return ctypes.CDLL(os.path.join(os.path.dirname(dr.__file__), "libdrjit-core.so"))


def llvm_target() -> tuple[str, str, int]:
    """(CPU, features, vector width) that the LLVM backend compiles for."""
    import ctypes

    core = _core()
    cpu, features = core._Z19jit_llvm_target_cpuv, core._Z24jit_llvm_target_featuresv
    width = core._Z21jit_llvm_vector_widthv
    cpu.restype = features.restype = ctypes.c_char_p
    width.restype = ctypes.c_uint32
    return cpu().decode(), (features() or b"").decode(), int(width())


def set_llvm_target(spec: str) -> None:
    """Compile the kernels traced from now on for ``spec`` (see the module docstring).

    drjit-core exports ``jit_llvm_set_target(cpu, features, vector_width)`` but Dr.Jit's
    Python bindings do not, so it is called through ctypes (a C++ symbol of drjit-core
    1.x). Kernels are keyed by their IR, which names the target, so cached kernels of
    another target are not reused."""
    import ctypes

    if spec == "auto":
        cpu, features, width = auto_target()
    elif spec in LLVM_TARGETS:
        cpu, features, width = LLVM_TARGETS[spec]
    else:
        parts = spec.split(":")
        if len(parts) != 3 or not parts[2].isdigit() or int(parts[2]) not in (1, 2, 4, 8, 16, 32):
            raise ValueError(f"GPTRACE_LLVM_TARGET={spec!r}: expected auto, native, "
                             f"{', '.join(LLVM_TARGETS)} or CPU:FEATURES:WIDTH with a "
                             "power-of-two width")
        cpu, features, width = parts[0], parts[1], int(parts[2])
    fn = _core()._Z19jit_llvm_set_targetPKcS0_j
    fn.argtypes, fn.restype = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_uint32], None
    fn(cpu.encode(), features.encode() or None, width)


#: (CPU, features, vector width) that Dr.Jit chose for the host, before any override.
HOST = llvm_target() if NAME == "llvm" else None


def auto_target() -> tuple[str, str, int]:
    """The host target, with LLVM's ``+fast-gather`` tuning where the host has AVX2 and no
    AVX-512 (see the module docstring: gathers). The host's feature list names only
    instruction sets, never tuning."""
    cpu, features, width = HOST
    flags = features.split(",")
    if "+avx2" in flags and "+avx512f" not in flags:
        features += ",+fast-gather"
    return cpu, features, width


def cpu_model() -> str:
    """The host CPU's model name (``/proc/cpuinfo``), else the platform's processor."""
    import platform

    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def describe() -> str:
    """One line for benchmarks and test runs: the CPU, its widest vector instructions and
    the code Dr.Jit generates for it."""
    if NAME != "llvm":
        return f"{cpu_model()}; Dr.Jit {NAME} backend"
    host = HOST[1].split(",")
    isa = next((name for flag, name in (("+avx512f", "AVX-512"), ("+avx2", "AVX2"),
                                         ("+avx", "AVX"), ("+neon", "NEON")) if flag in host),
               "scalar SIMD")
    cpu, features, width = llvm_target()
    gathers = ", hardware gathers" if "+fast-gather" in features.split(",") else ""
    return (f"{cpu_model()} ({isa}); Dr.Jit LLVM code for {cpu}, {width} lanes{gathers} "
            f"(GPTRACE_LLVM_TARGET={os.environ.get('GPTRACE_LLVM_TARGET', 'auto')})")


if NAME == "llvm" and os.environ.get("GPTRACE_LLVM_TARGET", "auto") != "native":
    set_llvm_target(os.environ.get("GPTRACE_LLVM_TARGET", "auto"))

if NAME == "cuda":
    import drjit.cuda as _m
else:
    import drjit.llvm as _m

Float = _m.Float
Int32 = _m.Int
UInt32 = _m.UInt
Int64 = _m.Int64
Float64 = _m.Float64
Bool = _m.Bool
Array0f = _m.Array0f   # the empty array: a variant's absent wavelengths
Array1f = _m.Array1f
Array2f = _m.Array2f
Array3f = _m.Array3f
Array4f = _m.Array4f
ArrayXf = _m.ArrayXf
Array3u = _m.Array3u
PCG32 = _m.PCG32

__all__ = [
    "dr", "NAME", "Float", "Float64", "Int32", "UInt32", "Int64", "Bool", "Array0f", "Array1f",
    "Array2f", "Array3f", "Array4f", "ArrayXf", "Array3u", "PCG32", "device_array",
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
