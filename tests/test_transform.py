"""Tests of gptrace.core.transform: algebraic identities, then agreement with Mitsuba 3."""
import math

import numpy as np
import pytest

from gptrace.core import transform as T
from gptrace.core.transform import Transform

RNG = np.random.default_rng(1234)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def random_affine(rng):
    """A random composition of all constructors (non-uniform scale included)."""
    return (T.translate(rng.normal(size=3))
            @ T.rotate(unit(rng.normal(size=3)), rng.uniform(-180, 180))
            @ T.scale(rng.uniform(0.2, 3.0, size=3))
            @ T.look_at(rng.normal(size=3), rng.normal(size=3) + 5, [0, 1, 0]))


def rodrigues(v, k, angle_deg):
    th = math.radians(angle_deg)
    return (v * math.cos(th) + np.cross(k, v) * math.sin(th)
            + k * np.dot(k, v) * (1 - math.cos(th)))


# ---------------------------------------------------------------------------
#   Identities
# ---------------------------------------------------------------------------

def test01_identity_and_readonly():
    t = Transform()
    assert np.array_equal(t.matrix, np.eye(4))
    assert np.array_equal(t.inverse_matrix, np.eye(4))
    with pytest.raises(ValueError):
        t.matrix[0, 0] = 2.0


@pytest.mark.parametrize("seed", range(5))
def test02_inverse(seed):
    t = random_affine(np.random.default_rng(seed))
    assert np.allclose(t.matrix @ t.inverse_matrix, np.eye(4), atol=1e-12)
    assert np.allclose(t.inverse().matrix, np.linalg.inv(t.matrix), atol=1e-12)
    p = np.random.default_rng(seed).normal(size=(10, 3))
    assert np.allclose(t.inverse().transform_points(t.transform_points(p)), p, atol=1e-12)


def test03_composition_order():
    # a @ b applies b first: scale, then translate.
    t = T.translate([1, 2, 3]) @ T.scale([2, 3, 4])
    assert np.allclose(t.transform_point([1, 1, 1]), [3, 5, 7])
    assert np.allclose(t.transform_vector([1, 1, 1]), [2, 3, 4])  # no translation
    assert np.allclose(t.translation, [1, 2, 3])


def test04_normals_stay_perpendicular_under_nonuniform_scale():
    t = T.rotate(unit([1, 2, 3]), 37) @ T.scale([1, 5, 0.2])
    rng = np.random.default_rng(7)
    n = rng.normal(size=(50, 3))
    # Two tangents per normal, both perpendicular to it.
    t1 = np.cross(n, rng.normal(size=(50, 3)))
    t2 = np.cross(n, t1)
    n2, a, b = t.transform_normals(n), t.transform_vectors(t1), t.transform_vectors(t2)
    assert np.allclose(np.sum(n2 * a, axis=1), 0, atol=1e-10)
    assert np.allclose(np.sum(n2 * b, axis=1), 0, atol=1e-10)
    # Transforming the normal like a vector breaks this: the identity is not trivial.
    assert not np.allclose(np.sum(t.transform_vectors(n) * a, axis=1), 0, atol=1e-3)


def test05_look_at():
    o, tgt, up = np.array([1.0, 2, 3]), np.array([4.0, -1, 7]), np.array([0.3, 1, 0])
    t = T.look_at(o, tgt, up)
    r = t.matrix[:3, :3]
    d = unit(tgt - o)
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-12)          # orthonormal
    assert np.isclose(np.linalg.det(r), 1.0)                      # right-handed
    assert np.allclose(t.transform_vector([0, 0, 1]), d)          # +z -> view direction
    assert np.allclose(t.transform_point([0, 0, 0]), o)           # origin -> eye
    assert np.allclose(t.transform_vector([1, 0, 0]), unit(np.cross(up, d)))  # +x = left
    assert np.dot(t.transform_vector([0, 1, 0]), up) > 0          # +y leans to up
    assert np.allclose(t.matrix @ t.inverse_matrix, np.eye(4), atol=1e-12)
    with pytest.raises(ValueError):
        T.look_at([0, 0, 0], [0, 0, 1], [0, 0, 2])                # up parallel to view
    with pytest.raises(ValueError):
        T.look_at([1, 1, 1], [1, 1, 1], [0, 1, 0])


@pytest.mark.parametrize("seed", range(5))
def test06_rotate_matches_rodrigues(seed):
    rng = np.random.default_rng(seed)
    k, angle = unit(rng.normal(size=3)), rng.uniform(-360, 360)
    v = rng.normal(size=3)
    t = T.rotate(k, angle)
    assert np.allclose(t.transform_vector(v), rodrigues(v, k, angle), atol=1e-12)
    assert np.allclose(t.matrix[:3, :3].T @ t.matrix[:3, :3], np.eye(3), atol=1e-12)


def test07_rotate_right_handed():
    assert np.allclose(T.rotate([0, 0, 1], 90).transform_vector([1, 0, 0]), [0, 1, 0])
    assert np.allclose(T.rotate([1, 0, 0], 90).transform_vector([0, 1, 0]), [0, 0, 1])
    # The axis is used as given, like Mitsuba: a non-unit axis also scales.
    assert np.allclose(T.rotate([2, 0, 0], 90).matrix[0, 0], 4.0)


def test08_scale_and_singular():
    assert np.allclose(T.scale(2).matrix, np.diag([2, 2, 2, 1]))
    with pytest.raises(ValueError):
        T.scale([1, 0, 1])
    with pytest.raises(ValueError):
        T.from_matrix(np.zeros((4, 4)))
    with pytest.raises(ValueError):
        T.from_matrix(np.eye(3))


def test09_coerce():
    t = T.translate([1, 2, 3])
    assert Transform.coerce(t) is t
    m = t.matrix.tolist()
    assert np.array_equal(Transform.coerce(m).matrix, t.matrix)

    class HasMatrix:                      # duck-typed, like mitsuba.ScalarTransform4f
        matrix = m

    class Lane:                           # a (4, 4, 1) matrix, like vectorized variants
        matrix = np.asarray(m)[..., None]

    assert np.array_equal(Transform.coerce(HasMatrix()).matrix, t.matrix)
    assert np.array_equal(Transform.coerce(Lane()).matrix, t.matrix)
    with pytest.raises(TypeError):
        Transform.coerce("not a matrix")
    with pytest.raises(TypeError):
        Transform.coerce(np.eye(3))


def test10_points_arrays_and_projective_divide():
    t = T.translate([1, 0, 0])
    p = np.zeros((4, 5, 3))
    assert t.transform_points(p).shape == (4, 5, 3)
    m = np.eye(4)
    m[3, 3] = 2.0  # homogeneous w = 2
    assert np.allclose(Transform(m).transform_point([2, 4, 6]), [1, 2, 3])


# ---------------------------------------------------------------------------
#   Agreement with Mitsuba 3 (float32, hence the tolerances)
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def mi():
    import gptrace  # noqa: F401  (picks the libLLVM before Mitsuba loads)
    mi = pytest.importorskip("mitsuba")
    mi.set_variant("llvm_ad_rgb")
    return mi


def mat(t):
    return np.array(t.matrix, dtype=np.float64).reshape(4, 4)


@pytest.mark.parametrize("seed", range(10))
def test11_constructors_match_mitsuba(mi, seed):
    rng = np.random.default_rng(100 + seed)
    S = mi.ScalarTransform4f
    v = rng.normal(size=3) * 3
    s = rng.uniform(0.1, 4, size=3) * rng.choice([-1, 1], size=3)
    axis, angle = unit(rng.normal(size=3)), rng.uniform(-360, 360)
    o, tgt, up = rng.normal(size=3) * 5, rng.normal(size=3) * 5, unit(rng.normal(size=3))
    kw = dict(atol=2e-5, rtol=2e-5)
    assert np.allclose(T.translate(v).matrix, mat(S().translate(v.tolist())), **kw)
    assert np.allclose(T.scale(s).matrix, mat(S().scale(s.tolist())), **kw)
    assert np.allclose(T.rotate(axis, angle).matrix, mat(S().rotate(axis.tolist(), angle)), **kw)
    assert np.allclose(T.look_at(o, tgt, up).matrix,
                       mat(S().look_at(origin=o.tolist(), target=tgt.tolist(), up=up.tolist())),
                       atol=1e-4)
    # Mitsuba's chained calls right-multiply: T().translate(v).rotate(a, x) = T(v) @ R(a, x).
    chained = S().translate(v.tolist()).rotate(axis.tolist(), angle).scale(s.tolist())
    ours = T.translate(v) @ T.rotate(axis, angle) @ T.scale(s)
    assert np.allclose(ours.matrix, mat(chained), atol=1e-4)
    # And Transform.coerce takes Mitsuba's transforms and Dr.Jit matrices as they are.
    assert np.allclose(Transform.coerce(chained).matrix, ours.matrix, atol=1e-4)
    assert np.allclose(Transform.coerce(mi.Transform4f(chained.matrix)).matrix, ours.matrix, atol=1e-4)
    assert np.allclose(Transform.coerce(chained.matrix).matrix, ours.matrix, atol=1e-4)


def test12_application_matches_mitsuba(mi):
    rng = np.random.default_rng(5)
    S = mi.ScalarTransform4f
    ax = unit([1, -2, 0.5])
    mt = S().translate([1, 2, 3]).rotate(ax.tolist(), 33).scale([1, 4, 0.5])
    ours = Transform.coerce(mt)
    for _ in range(5):
        x = rng.normal(size=3)
        assert np.allclose(ours.transform_point(x), np.array(mt @ mi.ScalarPoint3f(x)), atol=1e-4)
        assert np.allclose(ours.transform_vector(x), np.array(mt @ mi.ScalarVector3f(x)), atol=1e-4)
        assert np.allclose(ours.transform_normal(x), np.array(mt @ mi.ScalarNormal3f(x)), atol=1e-4)
