"""Test meshes the shape tests share, written as OBJ files."""
import numpy as np

from ..adapters import unit


def write_grid_obj(path, nx=6, ny=5):
    """A bumpy grid over [-1, 1]², with uvs (unevenly spaced in u) and vertex normals that
    differ from the facets'."""
    v, vt, vn, f = [], [], [], []
    for j in range(ny):
        for i in range(nx):
            x, y = 2 * i / (nx - 1) - 1, 2 * j / (ny - 1) - 1
            v.append(f"v {x} {y} {0.2 * np.sin(2 * x) * np.cos(3 * y)}")
            vt.append(f"vt {0.1 + 0.8 * (i / (nx - 1)) ** 1.3} {0.2 + 0.7 * j / (ny - 1)}")
            n = unit([-0.4 * np.cos(2 * x) * np.cos(3 * y), 0.6 * np.sin(2 * x) * np.sin(3 * y), 1])
            vn.append(f"vn {n[0]} {n[1]} {n[2]}")
    for j in range(ny - 1):
        for i in range(nx - 1):
            a = j * nx + i + 1
            for tri in ((a, a + 1, a + nx + 1), (a, a + nx + 1, a + nx)):
                f.append("f " + " ".join(f"{k}/{k}/{k}" for k in tri))
    path.write_text("\n".join(v + vt + vn + f) + "\n")
    return str(path)
