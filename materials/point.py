"""``point``: an isotropic point light of radiant intensity ``I`` (W/sr).

A delta light: it is reached only by emitter sampling, never by a BSDF-sampled ray, and
its irradiance at distance ``d`` is ``I / d²``.
"""
from __future__ import annotations

import numpy as np


class PointLight:
    name = "point"
    delta = True

    def __init__(self, position=(0.0, 0.0, 0.0), intensity=(1.0, 1.0, 1.0)):
        self.position = np.asarray(position, dtype=np.float64).reshape(3)
        self.intensity = np.broadcast_to(np.asarray(intensity, dtype=np.float64), (3,)).copy()
