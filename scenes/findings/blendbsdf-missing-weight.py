"""Mitsuba 3.9.1: a ``blendbsdf`` without ``weight`` reads outside its property list.

Each case runs in a child process, so a crash cannot take this script with it: a
blendbsdf without ``weight`` loaded once, and with its two nested BSDFs 1000 times,
against the control of a ``weight`` of the wrong type (a string) 1000 times. Every
load must raise a Python exception and nothing else.

    python scenes/findings/blendbsdf-missing-weight.py
"""
import signal
import subprocess
import sys

CHILD = """
try:
    import gptrace  # noqa: F401  (gptrace, where installed, finds Dr.Jit a libLLVM)
except ImportError:
    pass
import mitsuba as mi
mi.set_variant("llvm_ad_rgb")
first = None
for _ in range({n}):
    try:
        mi.load_dict({d})
    except Exception as e:
        first = first or str(e)
print(first)
"""
NESTED = '"a": {"type": "diffuse"}, "b": {"type": "diffuse"}'
CASES = {
    "no weight, no nested BSDFs, 1 load": (1, '{"type": "blendbsdf"}'),
    "no weight, 2 nested BSDFs, 1000 loads": (1000, '{"type": "blendbsdf", %s}' % NESTED),
    "weight 'x' (control), 1000 loads": (1000, '{"type": "blendbsdf", "weight": "x", %s}' % NESTED),
}

print("Mitsuba 3.9.1, llvm_ad_rgb; mi.load_dict in a child process")
for name, (n, d) in CASES.items():
    run = subprocess.run([sys.executable, "-c", CHILD.format(n=n, d=d)],
                         capture_output=True, text=True, timeout=300)
    if run.returncode < 0:
        outcome = f"killed by {signal.Signals(-run.returncode).name}"
    else:
        outcome = f"exit {run.returncode}; the exception: {run.stdout.strip()[-110:]}"
    print(f"{name:40s} {outcome}")
