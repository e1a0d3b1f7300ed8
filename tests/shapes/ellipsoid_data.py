"""Ellipsoid clouds the ellipsoid tests share: random rows, a PLY writer in Mitsuba's
layout, the same cloud loaded in both renderers, an exact (float64) ray-shell
intersection to check hits against, and the image-mean check of a validation scene."""
import numpy as np

from gptrace.loader import load_dict
from gptrace.shapes.ellipsoids import quat_to_matrix
from gptrace.validation.suite import SCENES

from ..adapters import mi_dict
from ..sensors.helpers import image_means


def random_ellipsoids(n: int, seed: int = 0, spread: float = 1.0) -> np.ndarray:
    """(n, 10) float32 rows: centres in [-spread, spread]³, scales in [0.03, 0.12],
    unit quaternions (x, y, z, w)."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-spread, spread, (n, 3))
    s = rng.uniform(0.03, 0.12, (n, 3))
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return np.concatenate([c, s, q], 1).astype(np.float32)


def write_ply(path, data: np.ndarray, extras: dict | None = None) -> str:
    """A binary PLY of the rows ``data`` in Mitsuba's ellipsoid layout (log scales,
    quaternions as w, x, y, z; normals zero), with ``extras`` name -> (N,) columns
    between the normals and the scales."""
    extras = extras or {}
    n = len(data)
    cols = {"x": data[:, 0], "y": data[:, 1], "z": data[:, 2], "nx": np.zeros(n),
            "ny": np.zeros(n), "nz": np.zeros(n), **extras,
            "scale_0": np.log(data[:, 3]), "scale_1": np.log(data[:, 4]),
            "scale_2": np.log(data[:, 5]), "rot_0": data[:, 9], "rot_1": data[:, 6],
            "rot_2": data[:, 7], "rot_3": data[:, 8]}
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {n}"]
    header += [f"property float {k}" for k in cols] + ["end_header"]
    body = np.stack([np.asarray(v, np.float32) for v in cols.values()], 1).astype("<f4")
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode())
        f.write(body.tobytes())
    return str(path)


def load_cloud_both(mi, plugin: dict):
    """(gptrace scene, Mitsuba scene) of one ellipsoids plugin, keyed ``e``; arrays
    become Mitsuba tensors."""
    theirs = {k: mi.TensorXf(v.astype(np.float32)) if isinstance(v, np.ndarray) else v
              for k, v in plugin.items()}
    return (load_dict({"type": "scene", "e": plugin}),
            mi.load_dict(mi_dict(mi, {"type": "scene", "e": theirs})))


def exact_hits(data: np.ndarray, o: np.ndarray, d: np.ndarray, extent: float = 3.0):
    """(t, prim) of the nearest shell each ray (float32 o, d) meets from outside, in
    float64 (inf and -1 for none)."""
    o = o.astype(np.float32).astype(np.float64)
    d = d.astype(np.float32).astype(np.float64)
    rot = quat_to_matrix(data[:, 6:10].astype(np.float64))
    semi = data[:, 3:6].astype(np.float64) * extent
    t_best = np.full(len(o), np.inf)
    prim = np.full(len(o), -1)
    for k in range(len(data)):
        lo = (o - data[k, :3]) @ rot[k] / semi[k]
        ld = d @ rot[k] / semi[k]
        a = np.sum(ld * ld, 1)
        b = np.sum(lo * ld, 1)
        c = np.sum(lo * lo, 1) - 1
        disc = b * b - a * c
        with np.errstate(invalid="ignore"):
            near = (-b - np.sqrt(disc)) / a
        hit = (disc >= 0) & (near > 0) & (near < t_best)
        t_best[hit], prim[hit] = near[hit], k
    return t_best, prim


def assert_image_mean_matches(mi, scene: str) -> None:
    """The validation scene ``scene`` (in scenes/validation/) at 32 x 32 pixels, 8 passes
    of 4 spp a side: gptrace's and Mitsuba's image means within 5 standard errors."""
    (ours, theirs), (se_ours, se_theirs) = image_means(mi, SCENES / scene, spp=4, passes=8)
    t = (ours - theirs) / np.hypot(se_ours, se_theirs)
    print(f"{scene}: {ours:.5g} vs {theirs:.5g}, t = {t:.2f}")
    assert abs(t) < 5.0, f"mean {ours:.5g} vs Mitsuba's {theirs:.5g} (t = {t:.2f})"
