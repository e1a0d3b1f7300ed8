r"""The reference image of ``gptrace compare``: read, or rendered and cached.

The reference is ``--reference`` (an EXR), or rendered with ``path`` at ``--ref-spp``
and cached in the output folder under a key of the scene file, its parameters, the
resolution, the integrator and the spp. A rendered reference is the mean of two
independent halves h1, h2 (``sobol``), so its own error is estimated by that of one
half against it, ``h1 - ref = (h1 - h2) / 2``: its MSE ``mean (h1 - h2)^2 / 4`` is
the variance of the mean of two halves. A render x independent of it has ``E (x -
ref)^2 = MSE(x) + MSE(ref)`` (and relMSE likewise), so the reference's own RMSE and
relMSE are the floor under which the raw figures cannot fall.
"""
from __future__ import annotations

import hashlib
import json
import os

import numpy as np

from .bench import Bench
from .specs import label, spec_dict

#: Seeds of the reference's two halves: far from those of the compared renders
#: (``seed + repeat``).
REF_SEED = 40000
DEFAULT_REF_SPP = 4096
#: Part of the cache key: references cached before their own relMSE was recorded are
#: rendered again.
CACHE_FORMAT = 2


def reference_key(bench: Bench, integrator, spp: int) -> str:
    """The cache key: the scene file's path and bytes, parameters, size, integrator, spp."""
    h = hashlib.sha256()
    if os.path.isfile(bench.source):
        h.update(os.path.abspath(bench.source).encode())
        with open(bench.source, "rb") as f:
            h.update(f.read())
    else:
        h.update(bench.source.encode())
    h.update(json.dumps({"params": {k: str(v) for k, v in sorted(bench.params.items())},
                         "size": bench.size, "integrator": spec_dict(integrator),
                         "spp": spp, "format": CACHE_FORMAT},
                        sort_keys=True, default=str).encode())
    return h.hexdigest()[:16]


def make_reference(bench: Bench, outdir: str, integrator=None, spp: int = DEFAULT_REF_SPP,
                   log=None):
    """(image, info): the cached reference for ``bench`` in ``outdir``, rendered (two
    halves of ``spp / 2`` with the ``sobol`` sampler) if it is not there yet; ``info``
    holds its own ``rmse`` and ``relmse``."""
    from gptrace.image_io import write_exr
    from gptrace.tools.diff import metrics, read_layers
    if integrator is None:
        integrator = (bench.scene_integrator if bench.scene_integrator["type"] == "path"
                      else {"type": "path"})
    key = reference_key(bench, integrator, spp)
    path = os.path.join(outdir, f"reference-{key}.exr")
    meta = os.path.join(outdir, f"reference-{key}.json")
    if os.path.isfile(path) and os.path.isfile(meta):
        with open(meta) as f:
            info = json.load(f)
        return read_layers(path)[0], info
    half = max(1, spp // 2)
    if log:
        log(f"reference: {label(integrator)} at {2 * half} spp -> {path}")
    bench.use(integrator, "sobol", half)
    h1, t1 = bench.render(half, REF_SEED)
    h2, t2 = bench.render(half, REF_SEED + 1)
    image = (h1 + h2) / 2
    own = metrics(h1, image)
    info = {"file": os.path.basename(path), "integrator": spec_dict(integrator),
            "sampler": "sobol", "spp": 2 * half, "seconds": t1 + t2,
            "rmse": own["rmse"], "relmse": own["relmse"]}
    write_exr(path, {c: image[..., i] for i, c in enumerate("RGB")})
    with open(meta, "w") as f:
        json.dump(info, f, indent=1)
    return image, info


def read_reference(path: str, size) -> np.ndarray:
    """The RGB of ``--reference`` (an EXR, as ``gptrace diff`` reads it), which must have
    ``size`` (W, H) pixels."""
    from gptrace.tools.diff import read_layers
    image = read_layers(path)[0]
    if image.shape[:2] != (size[1], size[0]):
        raise ValueError(f"--reference {path}: {image.shape[1]}x{image.shape[0]} pixels, "
                         f"the renders have {size[0]}x{size[1]}")
    return image
