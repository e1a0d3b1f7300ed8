"""The accumulator's merge on the device: the same sums from a pass's device arrays as
from its host copy (a cluster's), a pickled pass without its device arrays, pass means
that do not depend on Dr.Jit's thread count, and a resumed state that merges on as the
uninterrupted one."""
import pickle

import numpy as np

from gptrace.backend import Float, dr
from gptrace.loader import load_plugin
from gptrace.render.accumulator import Accumulator
from gptrace.render.passes import PassSpec, PassSums


def _passes(W=37, H=11, spp=(2, 3, 1, 4), seed=4):
    rng = np.random.default_rng(seed)
    out, offset = [], 0
    for k, n in enumerate(spp):
        w = rng.normal(0.5 * n, 0.6, (H * W, 1)) * (rng.random((H * W, 1)) > 0.1)
        a = w * rng.uniform(0.2, 3.0, (H * W, 3)) + rng.normal(0, 0.3, (H * W, 3))
        buf = np.concatenate([a, w], 1).astype(np.float32).reshape(1, -1)
        out.append(PassSums(PassSpec(k, 0, n, offset), buf, np.zeros((3, H * W), np.uint32)))
        offset += n
    return out


def _film(W=37, H=11):
    return load_plugin({"type": "hdrfilm", "width": W, "height": H,
                        "rfilter": {"type": "gaussian"}})


def _state(acc):
    return [np.asarray(v).tobytes() for v in acc.arrays().values()] + [acc.means]


def test01_device_and_host_passes_merge_alike_and_pickle_without_device_arrays():
    host, dev = Accumulator(_film(), 1), Accumulator(_film(), 1)
    for p in _passes():
        p_dev = PassSums(p.spec, p.buffers, p.bad, device=[Float(p.buffers[0])])
        sent = pickle.loads(pickle.dumps(p_dev))
        assert sent.device is None and np.array_equal(sent.buffers, p.buffers)
        host.add(sent)
        dev.add(p_dev)
    assert _state(host) == _state(dev)


def test02_pass_means_do_not_depend_on_the_thread_count():
    states = []
    threads = dr.thread_count()
    try:
        for n in (1, max(2, threads)):
            dr.set_thread_count(n)
            acc = Accumulator(_film(), 1)
            for p in _passes():
                acc.add(p)
            states.append(_state(acc))
    finally:
        dr.set_thread_count(threads)
    assert states[0] == states[1]
    # Each mean is the pass image's mean over pixels and channels (of float32 pixel
    # values, summed over channels, then over pixels in float64).
    p = _passes()[0]
    ab = p.buffers[0].reshape(-1, 4).astype(np.float64)
    img = np.divide(ab[:, :3], ab[:, 3:], out=np.zeros((len(ab), 3)), where=ab[:, 3:] != 0)
    assert abs(acc.means[0] - img.mean()) <= 1e-7 * abs(img).mean()


def test03_a_loaded_state_merges_on_bit_for_bit():
    passes = _passes()
    whole = Accumulator(_film(), 1)
    for p in passes:
        whole.add(p)
    first = Accumulator(_film(), 1)
    for p in passes[:2]:
        first.add(p)
    resumed = Accumulator(_film(), 1)
    resumed.load({k: np.array(v) for k, v in first.arrays().items()}, first.state())
    for p in passes[2:]:
        resumed.add(p)
    assert _state(resumed) == _state(whole)
    assert np.array_equal(resumed.image(), whole.image())
    assert np.array_equal(resumed.stderr(), whole.stderr(), equal_nan=True)
