"""Closed-form checks that need no reference renderer.

Each check renders K passes of a scene whose pixel expectations are known exactly and
tests every pixel and channel with a one-sample t-test on the pass-to-pass spread
(K − 1 dof), Holm's procedure over all of them (``compare.one_sample``):

- ``furnace_sphere``: a convex diffuse sphere of albedo a inside a uniform environment of
  radiance 1, filling the view: every pixel is a (it sees only the environment).
- ``closed_furnace``: the camera inside a closed sphere that emits Le = 1 inwards and
  reflects with diffuse albedo a: with paths of at most N segments,
  L = Σ_{k<N} a^k = (1 − a^N)/(1 − a), and 1/(1 − a) unbounded.
- ``point_plane``: a diffuse plane of albedo ρ under a point light of intensity I at height
  h: L(p) = ρ/π · I cos θ / d², averaged over each pixel's footprint on the plane (which
  is an affine image of the pixel square) with a 6 × 6 Gauss–Legendre rule.

Every integrator in :data:`INTEGRATORS` runs every check; a new integrator is added there.
"""
from __future__ import annotations

import math

import numpy as np

from gptrace.core.transform import look_at, scale

from .compare import DEFAULT_ALPHA, one_sample
from .harness import GptraceSide, render_passes


def _path(max_depth=-1):
    from gptrace.loader import load_plugin
    return load_plugin({"type": "path", "max_depth": max_depth})


def _volpath(max_depth=-1):
    from gptrace.loader import load_plugin
    return load_plugin({"type": "volpath", "max_depth": max_depth})


#: (name, factory(max_depth) -> gptrace integrator) of every integrator to check.
INTEGRATORS = [("path", _path), ("volpath", _volpath)]


def _sensor(origin, target, fov, res, up=(0, 1, 0)):
    return {"type": "perspective", "fov": fov, "near_clip": 1e-3,
            "to_world": look_at(origin, target, up),
            "film": {"type": "hdrfilm", "width": res, "height": res,
                     "rfilter": {"type": "box"}}}


def furnace_sphere(albedo: float = 0.6, res: int = 16):
    scene = {"type": "scene", "sensor": _sensor((0, 0, 3), (0, 0, 0), 10, res),
             "env": {"type": "constant", "radiance": {"type": "rgb", "value": [1, 1, 1]}},
             "ball": {"type": "sphere", "radius": 1.0,
                      "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb",
                                                                  "value": [albedo] * 3}}}}
    return scene, np.full((res, res, 3), albedo), -1


def closed_furnace(albedo: float = 0.5, max_depth: int = -1, res: int = 8):
    scene = {"type": "scene", "sensor": _sensor((0, 0, 0), (0, 0, 1), 60, res),
             "shell": {"type": "sphere", "radius": 1.0, "flip_normals": True,
                       "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb",
                                                                   "value": [albedo] * 3}},
                       "emitter": {"type": "area", "radiance": {"type": "rgb",
                                                                "value": [1, 1, 1]}}}}
    value = 1.0 / (1.0 - albedo) if max_depth < 0 else (1 - albedo ** max_depth) / (1 - albedo)
    return scene, np.full((res, res, 3), value), max_depth


def point_plane(albedo=(0.8, 0.6, 0.4), intensity=(5.0, 4.0, 3.0), light=(0.3, -0.2, 1.0),
                height: float = 2.0, fov: float = 60.0, res: int = 16):
    """Camera at (0, 0, height) looking down at the plane z = 0 (a large disk, normal +z)."""
    scene = {"type": "scene", "sensor": _sensor((0, 0, height), (0, 0, 0), fov, res),
             "light": {"type": "point", "position": list(light),
                       "intensity": {"type": "rgb", "value": list(intensity)}},
             "plane": {"type": "disk", "to_world": scale([20, 20, 1]),
                       "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb",
                                                                   "value": list(albedo)}}}}
    # Film (u, v) -> camera-local direction ((1-2u) tx, (1-2v) ty, 1) (Mitsuba's mapping);
    # look-at from above with up +y: local x -> world -x, local y -> +y, z -> -z.
    tx = math.tan(math.radians(fov) / 2)
    ty = tx  # square film
    xg, wg = np.polynomial.legendre.leggauss(6)
    xg, wg = (xg + 1) / 2, wg / 2
    expected = np.zeros((res, res, 3))
    lx, ly, lz = light
    for i in range(res):
        for j in range(res):
            u = (j + xg[None, :]) / res
            v = (i + xg[:, None]) / res
            px = -(1 - 2 * u) * tx * height
            py = (1 - 2 * v) * ty * height
            d2 = (px - lx) ** 2 + (py - ly) ** 2 + lz ** 2
            g = lz / d2 ** 1.5                     # cos θ / d²
            expected[i, j] = (wg[:, None] * wg[None, :] * g).sum() * \
                np.asarray(albedo) / math.pi * np.asarray(intensity)
    return scene, expected, -1


CHECKS = {
    "furnace-sphere": lambda: furnace_sphere(),
    "closed-furnace-depth-1": lambda: closed_furnace(max_depth=1),
    "closed-furnace-depth-2": lambda: closed_furnace(max_depth=2),
    "closed-furnace-depth-3": lambda: closed_furnace(max_depth=3),
    "closed-furnace": lambda: closed_furnace(),
    "point-plane": lambda: point_plane(),
}


def run_check(name: str, integrator: str = "path", passes: int = 16, spp: int = 16,
              alpha: float = DEFAULT_ALPHA, seed: int = 0) -> dict:
    """Render check ``name`` with ``integrator`` and test it; returns its figures."""
    scene, expected, max_depth = CHECKS[name]()
    factory = dict(INTEGRATORS)[integrator]
    side = GptraceSide(scene, integrator=factory(max_depth))
    p = render_passes(side, passes, spp, seed)
    ok, rejected, max_t, rel = one_sample(p.images, expected, alpha)
    return {"check": name, "integrator": integrator, "passed": ok, "rejected": rejected,
            "max_abs_t": max_t, "rel_error_of_mean": rel, "expected_mean": float(expected.mean()),
            "mean": float(p.mean.mean()), "passes": passes, "spp": spp}


def run_all(**kw) -> list[dict]:
    return [run_check(c, i, **kw) for i, _ in INTEGRATORS for c in CHECKS]
