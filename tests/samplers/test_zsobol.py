"""``zsobol``: per-pixel nets and the blue-noise property (the samples of every aligned
2^k x 2^k block of pixels form one net), for every run of sample_count indices; pbrt-v4's
warning for other sample counts; the per-pixel fallback without a film size; the error
slope (the shared properties: test_sequence.py)."""
import numpy as np
import pytest

from gptrace.loader import load_plugin
from gptrace.samplers.zsobol import ZSobolSampler, morton

from .sequences import check_error_slope, draw, is_net, lanes, make

SPEC = {"type": "zsobol"}


def test01_parameters():
    s = load_plugin(SPEC)
    assert isinstance(s, ZSobolSampler) and (s.log2_spp, s.randomization) == (2, "fastowen")
    with pytest.warns(UserWarning, match="non power-of-two sample count 12"):
        s = load_plugin({**SPEC, "sample_count": 12})
    assert (s.sample_count, s.log2_spp) == (12, 4)
    s.set_film_size(800, 600)
    assert s.log2_res == 10
    with pytest.raises(ValueError, match="65536"):
        s.set_film_size(70000, 10)


def test02_morton():
    x, y = np.arange(16) % 4, np.arange(16) // 4
    codes = np.asarray(morton(x.astype(np.uint32), y.astype(np.uint32)))
    assert codes.tolist() == [0, 1, 4, 5, 2, 3, 6, 7, 8, 9, 12, 13, 10, 11, 14, 15]


def pixel_block(u, width, spp, x0, y0, size):
    """The numbers of every sample of the size x size pixels from (x0, y0)."""
    pix = [(y0 + j) * width + x0 + i for j in range(size) for i in range(size)]
    return np.concatenate([u[:, p * spp:(p + 1) * spp] for p in pix], axis=1)


@pytest.mark.parametrize("spp", [1, 2, 4, 8])
def test03_blue_noise_nets(spp):
    """On a 12 x 10 film, for the runs of samples 0..spp-1 and 3 spp..4 spp-1: every
    pixel's samples, and all samples of every aligned 2 x 2 and 4 x 4 block of pixels,
    form (0, m, 2)-nets in each 2D draw (dimensions 0-1 and 3-4, after a 1D draw)."""
    W, H = 12, 10
    l = spp.bit_length() - 1
    s = make({**SPEC, "sample_count": spp}, film=(W, H))
    for offset in (0, 3 * spp):
        u = draw(s, *lanes(W * H, spp, offset), pattern="212")
        for k in (0, 1, 2):
            size = 1 << k
            for y0 in range(0, H - size + 1, size):
                for x0 in range(0, W - size + 1, size):
                    v = pixel_block(u, W, spp, x0, y0, size)
                    for a in (0, 3):
                        assert is_net(v[a], v[a + 1], 2 * k + l), (offset, k, x0, y0, a)


def test04_without_film_size_each_pixel_is_a_sequence():
    """Without a film size, every pixel's samples are a net of their own, and the
    pixels are independent randomisations (neighbours uncorrelated)."""
    s = make(SPEC | {"sample_count": 16})
    pixels, spp = 1024, 16
    u = draw(s, *lanes(pixels, spp), pattern="2")
    for p in range(0, pixels, 97):
        assert is_net(u[0, p * spp:(p + 1) * spp], u[1, p * spp:(p + 1) * spp], 4)
    a, b = u[0].reshape(pixels, spp)[0::2], u[0].reshape(pixels, spp)[1::2]
    assert abs(np.corrcoef(a.ravel(), b.ravel())[0, 1]) < 5 / np.sqrt(a.size)


def test05_error_slope():
    """Measured slope -1.39 per pixel (Owen-scrambled nets, as ``sobol``), on an 8 x 8
    film over 16 seeds (one seed randomises the whole film, so its pixels are not
    independent replicates), and -1.38 without a film size."""
    counts = [4, 16, 64, 256, 1024]
    check_error_slope(SPEC, counts, -1.5, -1.3, film=(8, 8), pixels=64, seeds=16)
    check_error_slope(SPEC, counts, -1.5, -1.3)
