"""The code generation target (``GPTRACE_LLVM_TARGET``, gptrace/backend.py): named and
explicit targets reach Dr.Jit, kernels compiled for them compute the same values, and
the default adds hardware gathers exactly where the host has AVX2 and no AVX-512."""
import os
import subprocess
import sys

import pytest

from gptrace import backend

PROBE = """
import numpy as np
from gptrace import backend
from gptrace.backend import Float, dr
from gptrace.backend import UInt32, device_array
x = dr.arange(Float, 1, 1001) * 0.37
table = device_array(Float, np.random.default_rng(1).normal(size=4096))
i = UInt32(np.random.default_rng(2).integers(0, 4096, 1000).astype(np.uint32))
y = dr.rcp(x) + dr.sqrt(x) + dr.exp(-x) + dr.gather(Float, table, i, x < 200)
cpu, features, width = backend.llvm_target()
print(cpu, width, "+fast-gather" in features.split(","), "+avx512f" in features.split(","),
      "+avx2" in features.split(","), np.asarray(y, np.float64).tobytes().hex())
"""


def probe(target: str) -> list[str]:
    env = dict(os.environ, GPTRACE_LLVM_TARGET=target)
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    return out.stdout.split()


pytestmark = [pytest.mark.skipif(backend.NAME != "llvm", reason="the LLVM backend's setting"),
              pytest.mark.skipif(backend.NAME == "llvm" and "+avx2" not in
                                 backend.HOST[1].split(","), reason="the targets need AVX2")]


def test_named_and_explicit_targets():
    """``avx2`` is x86-64-v3 at 8 lanes; an explicit target at 4 lanes is taken as given;
    both agree with the native code to within an ulp per operation."""
    import numpy as np
    native = probe("native")
    avx2 = probe("avx2")
    four = probe("x86-64-v3:+avx,+avx2,+fma:4")
    assert avx2[:2] == ["x86-64-v3", "8"] and four[:2] == ["x86-64-v3", "4"]
    values = [np.frombuffer(bytes.fromhex(p[-1]), np.float64) for p in (native, avx2, four)]
    for v in values[1:]:
        assert np.allclose(v, values[0], rtol=1e-6, atol=0)


def test_bad_target_names_the_variable():
    env = dict(os.environ, GPTRACE_LLVM_TARGET="avx3")
    out = subprocess.run([sys.executable, "-c", "import gptrace.backend"], env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode != 0 and "GPTRACE_LLVM_TARGET='avx3'" in out.stderr


def test_auto_adds_hardware_gathers_where_llvm_would_expand_them():
    """``auto`` (the default) is Dr.Jit's host target plus ``+fast-gather`` on a host
    with AVX2 and no AVX-512, else the host target itself; gathers, reciprocals and
    square roots give bit-identical values either way."""
    auto, native = probe("auto"), probe("native")
    assert auto[:2] == native[:2]
    fast, avx512, avx2 = (v == "True" for v in native[2:5])
    assert auto[2] == str(fast or (avx2 and not avx512))
    assert auto[-1] == native[-1]


def test_libllvm_search_prefers_the_library_folders_and_falls_back_to_the_wheel(monkeypatch):
    """A libLLVM >= 16 found in a library folder is taken without reading the wheel's file
    list; with the folders empty the wheel's library is found through its metadata."""
    from importlib import metadata

    found = backend.find_libllvm()
    assert found and os.path.exists(found) and backend._llvm_version(found) >= backend.MIN_LLVM
    read = []
    real = metadata.distribution
    monkeypatch.setattr(metadata, "distribution", lambda name: read.append(name) or real(name))
    assert backend.find_libllvm() == found and read == []
    monkeypatch.setattr(backend.glob, "glob", lambda pattern: [])
    try:
        real("karellen-llvm-core")
    except metadata.PackageNotFoundError:
        pytest.skip("the karellen-llvm-core wheel is not installed")
    wheel = backend.find_libllvm()
    assert read == ["karellen-llvm-core"]
    assert wheel and backend._llvm_version(wheel) >= backend.MIN_LLVM
