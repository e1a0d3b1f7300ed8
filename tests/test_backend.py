"""The code generation target (``GPTRACE_LLVM_TARGET``, gptrace/backend.py): named and
explicit targets reach Dr.Jit, and kernels compiled for them compute the same values."""
import os
import subprocess
import sys

import pytest

from gptrace import backend

PROBE = """
import numpy as np
from gptrace import backend
from gptrace.backend import Float, dr
x = dr.arange(Float, 1, 1001) * 0.37
y = dr.rcp(x) + dr.sqrt(x) + dr.exp(-x)
print(*backend.llvm_target()[::2], np.asarray(y, np.float64).tobytes().hex())
"""


def probe(target: str) -> list[str]:
    env = dict(os.environ, GPTRACE_LLVM_TARGET=target)
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    return out.stdout.split()


def host_has_avx2() -> bool:
    try:
        with open("/proc/cpuinfo") as f:
            return any(line.startswith("flags") and " avx2" in line for line in f)
    except OSError:
        return False


pytestmark = [pytest.mark.skipif(backend.NAME != "llvm", reason="the LLVM backend's setting"),
              pytest.mark.skipif(not host_has_avx2(), reason="the targets need AVX2")]


def test_named_and_explicit_targets():
    """``avx2`` is x86-64-v3 at 8 lanes; an explicit target at 4 lanes is taken as given;
    both agree with the native code to within an ulp per operation."""
    import numpy as np
    native = probe("native")
    avx2 = probe("avx2")
    four = probe("x86-64-v3:+avx,+avx2,+fma:4")
    assert avx2[:2] == ["x86-64-v3", "8"] and four[:2] == ["x86-64-v3", "4"]
    values = [np.frombuffer(bytes.fromhex(p[2]), np.float64) for p in (native, avx2, four)]
    for v in values[1:]:
        assert np.allclose(v, values[0], rtol=1e-6, atol=0)


def test_bad_target_names_the_variable():
    env = dict(os.environ, GPTRACE_LLVM_TARGET="avx3")
    out = subprocess.run([sys.executable, "-c", "import gptrace.backend"], env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode != 0 and "GPTRACE_LLVM_TARGET='avx3'" in out.stderr
