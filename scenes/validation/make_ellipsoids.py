"""Write ``meshes/ellipsoids.ply`` for ``ellipsoids.xml`` (run from anywhere): 48
ellipsoids in Mitsuba's ellipsoid PLY layout (binary little-endian; vertex properties
``x y z nx ny nz``, a ``tint_0..2`` attribute, ``scale_0..2`` as logarithms and
``rot_0..3``, the quaternion w, x, y, z), scattered over [-1, 1] x [0.2, 1.2] x [-0.6, 0.6].

The output is deterministic; the file is committed so the scene loads without this
script.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parent / "meshes"


def main() -> None:
    rng = np.random.default_rng(19)
    n = 48
    centers = rng.uniform([-1, 0.2, -0.6], [1, 1.2, 0.6], (n, 3))
    # Semi-axes of the shells (extent 3) between 0.06 and 0.24.
    scales = rng.uniform(0.02, 0.08, (n, 3))
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    cols = [centers, np.zeros((n, 3)), rng.uniform(0, 1, (n, 3)), np.log(scales), q]
    names = ["x", "y", "z", "nx", "ny", "nz", "tint_0", "tint_1", "tint_2",
             "scale_0", "scale_1", "scale_2", "rot_0", "rot_1", "rot_2", "rot_3"]
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {n}"]
    header += [f"property float {name}" for name in names] + ["end_header"]
    body = np.concatenate(cols, axis=1).astype("<f4")
    OUT.mkdir(exist_ok=True)
    (OUT / "ellipsoids.ply").write_bytes(("\n".join(header) + "\n").encode() + body.tobytes())


if __name__ == "__main__":
    main()
