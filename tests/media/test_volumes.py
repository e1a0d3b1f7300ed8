"""Volumes: ``gridvolume`` pointwise against Mitsuba's (filters, wrap modes, one and
three channels, ``to_world`` and ``use_grid_bbox``), the ``.vol`` reader's errors, and
the committed grid of the validation scenes."""
import importlib.util

import numpy as np
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_plugin
from gptrace.readers.vol import read_vol, write_vol
from gptrace.validation.suite import SCENES

from ..adapters import array3, numpy3

RNG = np.random.default_rng(7)
GRID1 = RNG.uniform(0, 2, (3, 4, 5, 1)).astype(np.float32)
GRID3 = RNG.uniform(0, 1, (2, 3, 4, 3)).astype(np.float32)
TO_WORLD = np.array([[0, 2, 0, 0.5], [1, 0, 0, -1], [0, 0, 1.5, 0.25], [0, 0, 0, 1]], float)


@pytest.fixture(scope="module")
def vol_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("vol")
    write_vol(d / "g1.vol", GRID1, (-1, 0, 2), (1, 3, 2.5))
    write_vol(d / "g3.vol", GRID3)
    return d


@pytest.mark.parametrize("grid,params", [
    ("g1", {}), ("g1", {"filter_type": "nearest"}), ("g1", {"wrap_mode": "repeat"}),
    ("g1", {"wrap_mode": "mirror"}), ("g1", {"use_grid_bbox": True}),
    ("g3", {}), ("g3", {"filter_type": "nearest", "wrap_mode": "repeat"})])
def test01_gridvolume_against_mitsuba(mi, vol_files, grid, params):
    """Values at random points in and around the grid (outside it the wrap mode
    decides), transformed by to_world, equal Mitsuba's."""
    d = {"type": "gridvolume", "filename": str(vol_files / f"{grid}.vol"),
         "to_world": TO_WORLD, **params}
    ours = load_plugin(d)
    theirs = mi.load_dict({**d, "to_world": mi.ScalarTransform4f(TO_WORLD)})
    local = RNG.uniform(-0.3, 1.3, (4000, 3))
    if params.get("use_grid_bbox"):
        local = np.array([-1, 0, 2]) + local * np.array([2, 3, 0.5])
    p = local @ TO_WORLD[:3, :3].T + TO_WORLD[:3, 3]
    it = mi.Interaction3f()
    it.p = mi.Point3f(*np.float32(p).T)
    ref = theirs.eval(it) if grid == "g3" else theirs.eval_1(it)
    ref = numpy3(ref) if grid == "g3" else np.asarray(ref)[:, None]
    value = numpy3(ours.eval(array3(p)))
    np.testing.assert_allclose(value, np.broadcast_to(ref, value.shape), atol=2e-5)
    assert ours.max() == pytest.approx(theirs.max())
    lo, hi = ours.bbox()
    np.testing.assert_allclose([lo, hi], [theirs.bbox().min, theirs.bbox().max], atol=1e-5)


def test02_vol_round_trip(vol_files):
    data, lo, hi = read_vol(vol_files / "g1.vol")
    assert np.array_equal(data, GRID1) and list(lo) == [-1, 0, 2] and list(hi) == [1, 3, 2.5]


def test03_bad_vol_files(tmp_path):
    """A missing, foreign, truncated or non-float32 file is an error naming the file and
    the element."""
    good = tmp_path / "good.vol"
    write_vol(good, GRID1)
    raw = good.read_bytes()
    cases = {"missing.vol": None, "foreign.vol": b"PNG\x03" + raw[4:],
             "short.vol": raw[:-4], "tiny.vol": raw[:10],
             "half.vol": raw[:4] + (2).to_bytes(4, "little") + raw[8:]}
    messages = {"missing.vol": "not found", "foreign.vol": "not a .vol file",
                "short.vol": "expected 240", "tiny.vol": "shorter than the 48-byte header",
                "half.vol": "encoding 2 is not supported"}
    for name, content in cases.items():
        path = tmp_path / name
        if content is not None:
            path.write_bytes(content)
        with pytest.raises(SceneError, match=rf"'sigma_t': volume 'gridvolume': .*{name}.*"
                                             rf"{messages[name]}"):
            load_plugin({"type": "heterogeneous", "sigma_t": {
                "type": "gridvolume", "filename": str(path)}})


def test04_committed_grid_is_generated():
    """``volumes/smoke.vol`` and ``volumes/sggx.vol`` are what ``make_volumes.py``
    writes."""
    spec = importlib.util.spec_from_file_location("make_volumes", SCENES / "make_volumes.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    data, lo, hi = read_vol(SCENES / "volumes" / "smoke.vol")
    assert np.array_equal(data[..., 0], module.smoke())
    assert list(lo) == [0, 0, 0] and list(hi) == [1, 1, 1]
    assert np.array_equal(read_vol(SCENES / "volumes" / "sggx.vol")[0], module.sggx())


def test05_constvolume():
    v = load_plugin({"type": "constvolume", "value": {"type": "rgb", "value": [0.1, 0.2, 0.3]}})
    value = numpy3(v.eval(array3(RNG.normal(size=(5, 3)))))
    np.testing.assert_allclose(value, [[0.1, 0.2, 0.3]], rtol=1e-6)
    assert (v.min(), v.max()) == pytest.approx((0.1, 0.3))
