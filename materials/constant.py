"""``constant``: an environment of uniform radiance ``L`` in every direction.

Sampled uniformly over the sphere of directions (pdf ``1 / 4π``); the sampled emitter
point lies at twice the scene's bounding radius, beyond all geometry.
"""
from __future__ import annotations

import numpy as np


class ConstantLight:
    name = "constant"
    delta = False

    def __init__(self, radiance=(1.0, 1.0, 1.0)):
        self.radiance = np.broadcast_to(np.asarray(radiance, dtype=np.float64), (3,)).copy()
