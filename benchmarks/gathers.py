"""Masked gathers per second under two code generation targets: Dr.Jit's host target
(``GPTRACE_LLVM_TARGET=native``) and gptrace's default (``auto``: hardware gathers on a
CPU with AVX2 and without AVX-512, gptrace/backend.py).

The gathers read a small table (L1-resident, as plugin parameters and emitter tables
are) at random indices under a random mask: where LLVM expands a gather into one
branch and load per lane, the branches are unpredictable. Each target runs in a child
process of its own (the target is chosen once per process), alternating, best of
``--repeat``.

    python benchmarks/gathers.py
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time

CHILD = "--child"


def child(table_size: int, lanes: int, repeat: int) -> None:
    import numpy as np

    from gptrace.backend import Float, UInt32, device_array, dr

    rng = np.random.default_rng(1)
    table = device_array(Float, rng.random(table_size))
    idx = UInt32(rng.integers(0, table_size, lanes).astype(np.uint32))
    mask = UInt32(rng.integers(0, 10, lanes).astype(np.uint32)) < 6   # 60% of lanes
    dr.make_opaque(idx, mask)
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        acc = dr.gather(Float, table, idx, mask)
        for k in range(1, 8):
            acc += dr.gather(Float, table, (idx + k * 977) % table_size, mask)
        dr.eval(acc)
        dr.sync_thread()
        best = min(best, time.perf_counter() - t0)
    print(8 * lanes / best / 1e6)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--table", type=int, default=1024, help="table entries")
    ap.add_argument("--lanes", type=int, default=1 << 22)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument(CHILD, action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        child(args.table, args.lanes, args.repeat)
        return 0
    from gptrace.backend import describe
    print(describe())
    print(f"{args.table}-entry table, {args.lanes} lanes, 8 gathers each, 60% of lanes "
          f"active, best of {args.repeat}")
    rates: dict[str, list[float]] = {"native": [], "auto": []}
    for _ in range(2):
        for target in rates:
            env = dict(os.environ, GPTRACE_LLVM_TARGET=target)
            out = subprocess.run([sys.executable, __file__, CHILD, "--table", str(args.table),
                                  "--lanes", str(args.lanes), "--repeat", str(args.repeat)],
                                 env=env, capture_output=True, text=True, check=True)
            rates[target].append(float(out.stdout.split()[-1]))
    native, auto = max(rates["native"]), max(rates["auto"])
    print(f"native {native:8.0f} M gathers/s\nauto   {auto:8.0f} M gathers/s\n"
          f"auto / native {auto / native:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
