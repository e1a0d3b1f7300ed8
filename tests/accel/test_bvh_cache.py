"""The BVH cache: an entry is the build's output bit for bit, any change of the mesh or
the parameters misses, a damaged entry is rebuilt, and eviction keeps the newest."""
import os

import numpy as np
import pytest

from gptrace.accel import BVH, bvh_cache


def _mesh(seed=0, n=300):
    rng = np.random.default_rng(seed)
    pos = rng.uniform(-1, 1, (3 * n, 3)).astype(np.float32)
    return pos, np.arange(3 * n).reshape(n, 3)


def _arrays(bvh):
    """What a BVH holds, as bytes (NaN boxes and bit-cast refs compare bit for bit)."""
    return [np.asarray(a).tobytes() for a in (bvh.nodes, bvh.tris, bvh.perm)] + [
        bvh.depth, bvh.sah_cost, bvh.n_nodes, bvh.n_tris]


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GPTRACE_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("GPTRACE_BVH_CACHE", raising=False)
    return tmp_path / "bvh"


def _no_build(monkeypatch):
    def fail(*a, **k):
        raise AssertionError("built although the cache holds this BVH")
    monkeypatch.setattr(BVH, "_build_mesh", fail)


def test01_a_cached_bvh_is_the_built_one(cache, monkeypatch):
    pos, faces = _mesh()
    monkeypatch.setenv("GPTRACE_BVH_CACHE", "0")
    fresh = _arrays(BVH.from_mesh(pos, faces))
    assert not cache.exists()
    monkeypatch.delenv("GPTRACE_BVH_CACHE")
    first = _arrays(BVH.from_mesh(pos, faces))
    assert len(list(cache.glob("*.npz"))) == 1
    with monkeypatch.context() as m:
        _no_build(m)
        again = _arrays(BVH.from_mesh(pos, faces))
    for a, b, c in zip(fresh, first, again):
        assert a == b == c


def test02_a_changed_mesh_or_parameter_misses(cache):
    pos, faces = _mesh()
    BVH.from_mesh(pos, faces)
    moved = pos.copy()
    moved[17, 1] = np.nextafter(moved[17, 1], np.float32(2))
    BVH.from_mesh(moved, faces)
    BVH.from_mesh(pos, faces[:, [0, 2, 1]])
    BVH.from_mesh(pos, faces, max_leaf=2)
    assert len(list(cache.glob("*.npz"))) == 4


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty"])
def test03_a_damaged_entry_is_rebuilt(cache, damage):
    pos, faces = _mesh(1)
    want = _arrays(BVH.from_mesh(pos, faces))
    (entry,) = cache.glob("*.npz")
    data = entry.read_bytes()
    entry.write_bytes({"truncate": data[: len(data) // 2], "garbage": b"not a zip" * 50,
                       "empty": b""}[damage])
    got = _arrays(BVH.from_mesh(pos, faces))
    assert got == want
    assert entry.read_bytes() == data  # rewritten whole


def test04_eviction_removes_the_least_recently_used(cache):
    for seed in range(3):
        BVH.from_mesh(*_mesh(seed))
    files = sorted(cache.glob("*.npz"), key=lambda p: p.stat().st_mtime)
    for k, p in enumerate(files):
        os.utime(p, (1000 + k, 1000 + k))
    keep = files[-1].stat().st_size + 1
    bvh_cache._evict(cache, keep)
    assert list(cache.glob("*.npz")) == [files[-1]]


def test05_an_unwritable_cache_only_costs_the_build(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("GPTRACE_CACHE_DIR", str(blocker))  # a file: mkdir fails
    pos, faces = _mesh(2)
    assert BVH.from_mesh(pos, faces).n_tris == len(faces)
