"""Every warp against its own density (χ²), plus the identities they rest on."""
import numpy as np
import pytest

from gptrace.core import warp
from gptrace.backend import Array3f, dr

from .chi2 import chi2_directions, chi2_planar, uniform_2d

ALPHA = 1e-3


def test01_cosine_hemisphere_chi2():
    assert chi2_directions(warp.square_to_cosine_hemisphere,
                           warp.square_to_cosine_hemisphere_pdf) > ALPHA


def test02_uniform_sphere_chi2():
    assert chi2_directions(warp.square_to_uniform_sphere,
                           warp.square_to_uniform_sphere_pdf) > ALPHA


@pytest.mark.parametrize("cos_cutoff", [0.3, 0.95])
def test03_uniform_cone_chi2(cos_cutoff):
    assert chi2_directions(lambda u: warp.square_to_uniform_cone(u, cos_cutoff),
                           lambda w: warp.square_to_uniform_cone_pdf(w, cos_cutoff),
                           res=(24, 40)) > ALPHA


def test04_concentric_disk_chi2():
    assert chi2_planar(warp.square_to_uniform_disk_concentric,
                       warp.square_to_uniform_disk_concentric_pdf,
                       ((-1.0, 1.0), (-1.0, 1.0))) > ALPHA


def test05_uniform_triangle_chi2():
    assert chi2_planar(warp.square_to_uniform_triangle, warp.square_to_uniform_triangle_pdf,
                       ((0.0, 1.0), (0.0, 1.0))) > ALPHA


def test06_chi2_rejects_a_wrong_pdf():
    """The test has power: uniform hemisphere samples are not cosine distributed."""
    def uniform_hemisphere(u):
        w = warp.square_to_uniform_sphere(u)
        return Array3f(w.x, w.y, dr.abs(w.z))
    assert chi2_directions(uniform_hemisphere, warp.square_to_cosine_hemisphere_pdf) < 1e-6


def test07_outputs_on_their_domains():
    u = uniform_2d(10000)
    for w in (warp.square_to_cosine_hemisphere(u), warp.square_to_uniform_sphere(u)):
        assert np.allclose(np.asarray(dr.norm(w)), 1.0, atol=1e-5)
    assert np.all(np.asarray(warp.square_to_cosine_hemisphere(u).z) >= 0)
    b = warp.square_to_uniform_triangle(u)
    assert np.all(np.asarray(b.x + b.y) <= 1 + 1e-6)


def test08_pdfs_integrate_to_one():
    # Monte Carlo over the uniform sphere: E[pdf / (1/4π)] = 1 for any density on S².
    w = warp.square_to_uniform_sphere(uniform_2d(400_000, seed=7))
    for pdf in (warp.square_to_cosine_hemisphere_pdf(w),
                warp.square_to_uniform_cone_pdf(w, 0.5)):
        assert abs(float(dr.mean(pdf)[0]) * 4 * np.pi - 1) < 0.01
