"""The record a BSDF returns when it samples a direction."""
from __future__ import annotations

from dataclasses import dataclass, field

from gptrace.backend import Array3f, Bool, Float


@dataclass
class BSDFSample:
    wo: Array3f = field(default_factory=Array3f)       # sampled direction (local)
    pdf: Float = field(default_factory=Float)        # its density (solid angle), 1 for a delta lobe
    delta: Bool = field(default_factory=Bool)       # sampled from a delta lobe (no NEE/MIS at the next emitter hit)
    eta: Float = field(default_factory=Float)        # relative IOR along the sampled direction (1 for reflection)
    DRJIT_STRUCT = {"wo": Array3f, "pdf": Float, "delta": Bool, "eta": Float}
