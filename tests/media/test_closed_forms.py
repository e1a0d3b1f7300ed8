"""``volpath`` and ``volpathmis`` in media against closed forms, the camera at the centre of a null sphere
of radius R filled with a medium (also the sensor's), under a uniform environment of
radiance 1, so that every camera ray crosses R of medium:

- Beer–Lambert: a purely absorbing (albedo 0) chromatic medium transmits exp(-σt R),
  per channel;
- single scattering: with max_depth 2, an isotropic medium of albedo a adds once-
  scattered light, L = e^{-σt R} + a σt ∫₀^R e^{-σt t} ⟨e^{-σt s(t, μ)}⟩_μ dt with
  s(t, μ) = -tμ + √(R² - t²(1 - μ²)) the distance to the sphere from radius t along a
  direction at cos μ to the radial one (Gauss–Legendre in t and μ); at a = 0 it is
  Beer–Lambert's;
- white furnace: with albedo 1 nothing is absorbed and L = 1 however the light
  scatters (chromatic extinction, hg), also for a heterogeneous grid medium seen from
  outside.
"""
import numpy as np
import pytest

from gptrace.core.transform import scale, translate
from gptrace.validation.compare import one_sample
from gptrace.validation.harness import GptraceSide, render_passes
from gptrace.validation.suite import SCENES

R = 1.0
RES = 8


def fog_sphere(medium: dict, max_depth: int = -1, integrator: str = "volpath") -> dict:
    return {"type": "scene", "integrator": {"type": integrator, "max_depth": max_depth},
            "fog": dict(medium, id="fog"),
            "sensor": {"type": "perspective", "fov": 60, "near_clip": 1e-4,
                       "medium": {"type": "ref", "id": "fog"},
                       "film": {"type": "hdrfilm", "width": RES, "height": RES,
                                "rfilter": {"type": "box"}}},
            "env": {"type": "constant", "radiance": 1.0},
            "shell": {"type": "sphere", "radius": R, "bsdf": {"type": "null"},
                      "interior": {"type": "ref", "id": "fog"}}}


def check(scene: dict, expected, passes: int = 8, spp: int = 32):
    p = render_passes(GptraceSide(scene), passes=passes, spp=spp, seed=0)
    ok, rejected, max_t, rel = one_sample(p.images, np.broadcast_to(expected, p.images.shape[1:]))
    assert ok, f"{rejected} block(s) rejected, max|t| {max_t:.2f}, mean off by {rel:+.3%}"


def single_scattering(sigma_t: float, albedo: float, n: int = 64) -> float:
    x, w = np.polynomial.legendre.leggauss(n)
    t, wt = (x + 1) * R / 2, w * R / 2
    mu, wmu = x, w
    T, M = np.meshgrid(t, mu, indexing="ij")
    s = -T * M + np.sqrt(R * R - T * T * (1 - M * M))
    inner = 0.5 * (np.exp(-sigma_t * s) * wmu).sum(axis=1)
    return float(np.exp(-sigma_t * R) + albedo * sigma_t * (np.exp(-sigma_t * t) * inner * wt).sum())


CHROMATIC = {"type": "rgb", "value": [1.0, 0.5, 0.25]}


INTEGRATORS = pytest.mark.parametrize("integrator", ["volpath", "volpathmis"])


@INTEGRATORS
def test01_beer_lambert(integrator):
    sigma_t = 2.0 * np.array(CHROMATIC["value"])
    check(fog_sphere({"type": "homogeneous", "albedo": 0.0, "sigma_t": CHROMATIC,
                      "scale": 2.0}, integrator=integrator), np.exp(-sigma_t * R))


@pytest.mark.parametrize("albedo, integrator", [(0.0, "volpath"), (0.7, "volpath"),
                                                (0.7, "volpathmis")])
def test02_single_scattering(albedo, integrator):
    sigma_t = 1.5
    expected = single_scattering(sigma_t, albedo)
    if albedo == 0:
        assert expected == pytest.approx(np.exp(-sigma_t * R), rel=1e-12)
    check(fog_sphere({"type": "homogeneous", "albedo": albedo, "sigma_t": sigma_t,
                      "phase": {"type": "isotropic"}}, max_depth=2, integrator=integrator),
          expected)


@INTEGRATORS
def test03_white_furnace_chromatic_hg(integrator):
    check(fog_sphere({"type": "homogeneous", "albedo": 1.0, "sigma_t": CHROMATIC,
                      "scale": 3.0, "phase": {"type": "hg", "g": 0.5}},
                     integrator=integrator), 1.0)


def test04_white_furnace_grid():
    """A heterogeneous medium of albedo 1 (the validation scenes' smoke, dense), seen
    from outside its null box: every pixel is 1."""
    box = (translate([-1, -1, -1]) @ scale(2)).matrix
    scene = {"type": "scene", "integrator": {"type": "volpath"},
             "sensor": {"type": "perspective", "fov": 50,
                        "to_world": translate([0, 0, 4]).matrix @ np.diag([-1, 1, -1, 1]),
                        "film": {"type": "hdrfilm", "width": RES, "height": RES,
                                 "rfilter": {"type": "box"}}},
             "env": {"type": "constant", "radiance": 1.0},
             "box": {"type": "cube", "bsdf": {"type": "null"},
                     "interior": {"type": "heterogeneous", "albedo": 1.0, "scale": 8.0,
                                  "sigma_t": {"type": "gridvolume", "to_world": box,
                                              "filename": str(SCENES / "volumes" / "smoke.vol")}}}}
    check(scene, 1.0)
