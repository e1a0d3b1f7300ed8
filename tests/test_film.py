"""Film splatting and normalisation against Mitsuba's ImageBlock, filter by filter."""
import numpy as np
import pytest

from gptrace.backend import Array2f, Array3f
from gptrace.errors import SceneError
from gptrace.loader import load_plugin


def _film(w, h, rfilter):
    return load_plugin({"type": "hdrfilm", "width": w, "height": h, "rfilter": rfilter})


@pytest.mark.parametrize("rfilter,tol", [
    ({"type": "box"}, 1e-5), ({"type": "tent"}, 1e-5), ({"type": "tent", "radius": 1.5}, 1e-5),
    # Filters with negative lobes: the weight sums and the ratio stay Mitsuba's.
    ({"type": "mitchell"}, 1e-5), ({"type": "mitchell", "B": 0.2, "C": 0.7}, 1e-5),
    ({"type": "catmullrom"}, 1e-5), ({"type": "lanczos"}, 1e-5),
    ({"type": "lanczos", "lobes": 2}, 1e-5),
    # Mitsuba evaluates the Gaussian's exponential with a polynomial on the CPU.
    ({"type": "gaussian", "stddev": 0.5}, 2e-3)])
def test01_splat_matches_mitsuba(mi, rfilter, tol):
    W, H, spp = 13, 9, 160
    rng = np.random.default_rng(2)
    # Lane i is sample i % spp of pixel i // spp (row-major), as the render loop lays out.
    pixel = np.arange(W * H * spp) // spp
    pos = np.stack([pixel % W, pixel // W]) + rng.random((2, W * H * spp))
    n = pos.shape[1]
    val = rng.random((3, n))
    block = mi.ImageBlock([W, H], [0, 0], 4, mi.load_dict(rfilter), border=False)
    block.put(mi.Point2f(pos[0], pos[1]), [mi.Float(v) for v in val] + [mi.Float(1.0)])
    ref = np.array(block.tensor()).reshape(H, W, 4)
    ref = ref[..., :3] / ref[..., 3:]

    film = _film(W, H, rfilter)
    buf = film.accumulate(Array2f(pos[0], pos[1]), Array3f(val[0], val[1], val[2]), spp)
    img = film.develop(np.array(buf))
    assert np.abs(img - ref).max() < tol


def test02_box_is_plain_pixel_mean():
    film = _film(2, 1, {"type": "box"})
    pos = Array2f([0.5, 0.9, 1.2, 1.7], [0.5, 0.1, 0.2, 0.9])
    buf = film.accumulate(pos, Array3f([1.0, 3.0, 5.0, 7.0], 0.0, 0.0), 2)
    img = film.develop(np.array(buf))
    assert img[0, 0, 0] == 2.0 and img[0, 1, 0] == 6.0


def test03_huge_film_rejected_before_allocation():
    """A film too large for the device buffers is refused by name and size."""
    with pytest.raises(SceneError, match=r"film 'hdrfilm': 1000000000x576"):
        load_plugin({"type": "hdrfilm", "width": 10 ** 9, "height": 576})
