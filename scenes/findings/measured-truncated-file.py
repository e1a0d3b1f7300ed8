"""Mitsuba 3.9.1: the ``measured`` BSDF accepts a ``.bsdf`` file cut off inside its data
and reads past its end.

``scenes/validation/bsdfs/ggx-iso.bsdf`` (an RGL-format tabulated GGX that
``make_bsdfs.py`` writes) whole and cut to 90% and 50% of its bytes, each loaded in a
child process (so a crash cannot take this script with it) and sampled at one wi: a
file shorter than its header says must be refused when loaded.

    python scenes/findings/measured-truncated-file.py
"""
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

CHILD = """
try:
    import gptrace  # noqa: F401  (gptrace, where installed, finds Dr.Jit a libLLVM)
except ImportError:
    pass
import sys
import drjit as dr
import mitsuba as mi
import numpy as np
mi.set_variant("llvm_ad_rgb")
bsdf = mi.load_dict({"type": "measured", "filename": sys.argv[1]})
si = dr.zeros(mi.SurfaceInteraction3f, 100_000)
si.wi, si.sh_frame = mi.Vector3f(0.3, 0.2, 0.93), mi.Frame3f(mi.Vector3f(0, 0, 1))
u = np.random.default_rng(0).random((3, 100_000), np.float32)
_, weight = bsdf.sample(mi.BSDFContext(), si, mi.Float(u[0]), mi.Point2f(u[1:]))
w = np.asarray(weight, np.float64)
bad = ~np.isfinite(w) | (np.abs(w) > 1)   # a passive BSDF's weight lies in [0, 1] here
print(f"loaded; sample weights not finite or outside [-1, 1]: {np.mean(bad):.1%}; "
      f"median {np.median(w):.4f}")
"""
FILE = Path(__file__).resolve().parents[1] / "validation" / "bsdfs" / "ggx-iso.bsdf"

print("Mitsuba 3.9.1, llvm_ad_rgb; mi.load_dict of a measured BSDF in a child process")
data = FILE.read_bytes()
with tempfile.TemporaryDirectory() as folder:
    for share in (1.0, 0.9, 0.5):
        path = Path(folder) / f"cut-{share}.bsdf"
        path.write_bytes(data[:int(len(data) * share)])
        run = subprocess.run([sys.executable, "-c", CHILD, str(path)], capture_output=True,
                             text=True, timeout=120)
        outcome = (f"killed by {signal.Signals(-run.returncode).name}" if run.returncode < 0
                   else (run.stdout.strip() or run.stderr.strip().splitlines()[-1]))
        print(f"{share:4.0%} of {len(data)} bytes: {outcome}")
