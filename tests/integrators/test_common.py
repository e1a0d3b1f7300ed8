"""The pieces the integrators share (integrators/common.py): Russian roulette keeps the
estimator unbiased, and the path parameters read as Mitsuba reads them."""
import numpy as np
import pytest

from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.errors import SceneError
from gptrace.integrators.common import UINT32_MAX, path_options, russian_roulette
from gptrace.properties import Properties, SceneContext


@pytest.mark.parametrize("eta", [None, 1.0, 1.5, 1 / 1.5])
def test_russian_roulette_is_unbiased(eta):
    """E[β' · 1(survived)] = β over u uniform: at the midpoints of m strata of [0, 1) the
    mean is β to float32 rounding, for β whose q = min(max(β) η², 0.95) is below and
    at the cap; β = 0 never survives, and lanes outside ``rr_active`` keep β."""
    m = 1 << 16
    betas = np.array([[0.3, 0.1, 0.05], [0.9, 1.2, 0.4], [0.01, 0.02, 0.0], [0.0, 0.0, 0.0]])
    u = (np.arange(m) + 0.5) / m
    for beta in betas:
        b = Array3f(*[Float(np.full(m, c, np.float32)) for c in beta])
        e = None if eta is None else Float(eta)
        out, survived = russian_roulette(b, Float(u.astype(np.float32)), Bool(True), e)
        kept = np.where(np.asarray(survived)[:, None],
                        np.stack([np.asarray(c) for c in (out.x, out.y, out.z)], 1), 0.0)
        assert np.allclose(kept.mean(0), beta, rtol=1e-3, atol=0)
        if not beta.any():
            assert not np.asarray(survived).any()
        same, alive = russian_roulette(b, Float(u.astype(np.float32)), Bool(False), e)
        assert np.array_equal(np.asarray(same.x), np.asarray(b.x))
        assert np.asarray(alive).all() == bool(beta.any())


def test_russian_roulette_caps_survival():
    """A path of throughput 10 survives with probability 0.95, never 1."""
    u = Float(np.linspace(0, 1, 1001, endpoint=False).astype(np.float32))
    _, survived = russian_roulette(Array3f(10.0), u, Bool(True))
    assert np.mean(np.asarray(survived)) == pytest.approx(0.95, abs=1e-3)


def props(**d) -> Properties:
    return Properties({"type": "path", **d}, "integrator", SceneContext({}, "<test>"),
                      "integrator")


def test_path_options():
    """Mitsuba's defaults (-1: unbounded, 5, false), its values, and its range errors."""
    assert path_options(props()) == (UINT32_MAX, 5, False)
    assert path_options(props(max_depth=3, rr_depth=2, hide_emitters=True)) == (3, 2, True)
    for bad in ({"max_depth": -2}, {"rr_depth": 0}):
        with pytest.raises(SceneError, match=next(iter(bad))):
            path_options(props(**bad))
