"""The render subsystem: a render as a sum of passes (docs/passes.md).

- :mod:`.passes`: what a pass is, and the plan of passes of a number of spp;
- :mod:`.loop`: :func:`render`, the progressive render loop, and :func:`trace_pass`;
- :mod:`.accumulator`: the passes merged in pass order, the image and its standard errors;
- :mod:`.budget`: when a render stops and how large its next pass is;
- :mod:`.checkpoint`: the merged passes on disk, for a resume;
- :mod:`.frozen_pass`: passes replayed from a recording instead of traced;
- :mod:`.cluster`: passes as tasks of a Dask cluster.
"""
from .accumulator import Accumulator
from .loop import LocalPasses, RenderResult, render, trace_pass
from .passes import BAD_KINDS, DEFAULT_MAX_LANES, PassSpec, PassSums, plan_passes

__all__ = ["BAD_KINDS", "DEFAULT_MAX_LANES", "Accumulator", "LocalPasses", "PassSpec",
           "PassSums", "RenderResult", "plan_passes", "render", "trace_pass"]
