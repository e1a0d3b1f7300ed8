"""Shading frames: orthonormal, right-handed, and exact inverses of each other."""
import numpy as np

from gptrace.backend import Array3f, dr
from gptrace.core.frame import Frame

from .chi2 import uniform_2d
from gptrace.core.warp import square_to_uniform_sphere


def test01_orthonormal_right_handed():
    n = square_to_uniform_sphere(uniform_2d(20000, seed=3))
    n = Array3f(n.x, n.y, dr.select(dr.abs(n.z) < 1e-3, 1.0, n.z))  # include near-poles
    n = dr.normalize(Array3f(n.x, n.y, n.z))
    f = Frame.from_normal(n)
    for a, b in ((f.s, f.t), (f.s, f.n), (f.t, f.n)):
        assert np.abs(np.asarray(dr.dot(a, b))).max() < 1e-5
    for v in (f.s, f.t):
        assert np.abs(np.asarray(dr.norm(v)) - 1).max() < 1e-5
    assert np.abs(np.asarray(dr.dot(dr.cross(f.s, f.t), f.n)) - 1).max() < 1e-5


def test02_to_local_inverts_to_world():
    n = dr.normalize(square_to_uniform_sphere(uniform_2d(1000, seed=4)))
    f = Frame.from_normal(n)
    v = square_to_uniform_sphere(uniform_2d(1000, seed=5))
    back = f.to_world(f.to_local(v))
    assert np.abs(np.asarray(back - v)).max() < 1e-5
    assert np.allclose(np.asarray(f.to_local(n).z), 1.0, atol=1e-5)
