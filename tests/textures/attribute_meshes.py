"""PLY files with vertex and face attributes of every kind Mitsuba reads, for the
``mesh_attribute`` tests and the pointwise table."""
import numpy as np

_NP = {"float": "f4", "double": "f8", "uchar": "u1", "int": "i4", "ushort": "u2"}


def write_ply(path, fmt, vertex, face_props, faces):
    """A PLY file: ``vertex`` and ``face_props`` are lists of (name, type, column); the
    faces' index list comes first in each face row."""
    head = [f"ply\nformat {fmt} 1.0\nelement vertex {len(vertex[0][2])}"]
    head += [f"property {t} {n}" for n, t, _ in vertex]
    head += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
    head += [f"property {t} {n}" for n, t, _ in face_props]
    head = ("\n".join(head) + "\nend_header\n").encode()
    if fmt == "ascii":
        rows = [" ".join(repr(c[2][i].item()) for c in vertex) for i in range(len(vertex[0][2]))]
        rows += [" ".join([str(len(f))] + [str(i) for i in f] +
                          [repr(c[2][k].item()) for c in face_props])
                 for k, f in enumerate(faces)]
        path.write_bytes(head + ("\n".join(rows) + "\n").encode())
        return path
    vt = np.dtype([(n, "<" + _NP[t]) for n, t, _ in vertex])
    v = np.empty(len(vertex[0][2]), vt)
    for n, _, c in vertex:
        v[n] = c
    ft = np.dtype([("n", "u1"), ("i", "<i4", 3)] + [(n, "<" + _NP[t]) for n, t, _ in face_props])
    f = np.empty(len(faces), ft)
    f["n"], f["i"] = 3, faces
    for n, _, c in face_props:
        f[n] = c
    path.write_bytes(head + v.tobytes() + f.tobytes())
    return path


def grid_mesh(folder, fmt="binary_little_endian", seed=0):
    """A bumpy 5 x 5 vertex grid over [-1, 1]² (32 triangles) with attributes of every
    kind Mitsuba reads: colours (red green blue), a 1-channel and an ``_r _g _b`` vertex
    attribute, a 2-channel one and an unpostfixed property (both left out), face colours
    (r g b, uchar) and a 1-channel face attribute."""
    rng = np.random.default_rng(seed)
    g = np.linspace(-1.0, 1.0, 5)
    x, y = [a.ravel() for a in np.meshgrid(g, g)]
    z = 0.1 * rng.standard_normal(x.size)
    faces = []
    for j in range(4):
        for i in range(4):
            a, b, c, d = j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i, (j + 1) * 5 + i + 1
            faces += [[a, b, d], [a, d, c]]
    n, m = x.size, len(faces)
    vertex = [("x", "float", x), ("y", "float", y), ("z", "float", z),
              ("red", "float", rng.random(n)), ("green", "float", rng.random(n)),
              ("blue", "float", rng.random(n)), ("density_x", "float", rng.random(n)),
              ("flow_x", "float", rng.random(n)), ("flow_y", "float", rng.random(n)),
              ("tint_r", "double", rng.random(n)), ("tint_g", "double", rng.random(n)),
              ("tint_b", "double", rng.random(n)), ("quality", "float", rng.random(n))]
    face = [("r", "uchar", rng.integers(0, 256, m)), ("g", "uchar", rng.integers(0, 256, m)),
            ("b", "uchar", rng.integers(0, 256, m)), ("id_0", "float", rng.random(m))]
    return write_ply(folder / f"grid-{fmt}.ply", fmt, vertex, face, np.array(faces))


#: The attributes the test meshes carry.
NAMES = ["vertex_color", "vertex_density", "vertex_tint_color", "face_color", "face_id"]


def _scene(path, texture, mi=None):
    shape = {"type": "ply", "filename": str(path),
             "bsdf": {"type": "diffuse", "reflectance": texture}}
    if mi is not None:
        shape["to_world"] = mi.ScalarTransform4f().rotate([1, 0, 0], -20).scale(1.5)
    else:
        shape["to_world"] = np.array([[1.5, 0, 0, 0], [0, 1.5 * np.cos(np.radians(-20)),
                                       -1.5 * np.sin(np.radians(-20)), 0],
                                      [0, 1.5 * np.sin(np.radians(-20)),
                                       1.5 * np.cos(np.radians(-20)), 0], [0, 0, 0, 1]])
    return {"type": "scene", "mesh": shape,
            "ball": {"type": "sphere", "center": [0.0, 0.0, 1.5], "radius": 0.3,
                     "bsdf": {"type": "diffuse", "reflectance": texture}}}
