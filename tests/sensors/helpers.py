"""What the sensor tests share: the rays of gptrace's and Mitsuba's sensors for the same
film and aperture samples (the scenes built in both, ``tests/adapters.py``), the error
a scene's XML raises, and image means of both renderers with their standard errors."""
from __future__ import annotations

import numpy as np
import pytest

from gptrace.backend import PCG32, Array2f
from gptrace.errors import SceneError
from gptrace.loader import load_dict
from gptrace.readers.xml import load_xml_string

from ..adapters import load_both, numpy3
from ..agreement import assert_agree


def samples(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(film, aperture): n uniform film and aperture samples, (2, n) each, in float32."""
    rng = PCG32(n, seed)
    u = [np.asarray(rng.next_float32(), np.float64) for _ in range(4)]
    return np.stack(u[:2]), np.stack(u[2:])


def ours(sensor, film, aperture) -> dict:
    """o, d (n, 3), maxt (n,) and weight (n,) of gptrace's ``sensor``."""
    ray, weight = sensor.sample(Array2f(*film), Array2f(*aperture))
    n = film.shape[1]
    w = np.ones(n) if weight is None else np.broadcast_to(np.asarray(weight, np.float64), n)
    return {"o": numpy3(ray.o), "d": numpy3(ray.d), "maxt": np.asarray(ray.maxt, np.float64),
            "weight": w}


def theirs(mi, sensor, film, aperture) -> dict:
    """The same of Mitsuba's ``sensor`` (``sample_ray_differential``, which every
    Mitsuba sensor implements), the weight's first channel."""
    ray, weight = sensor.sample_ray_differential(0.0, 0.5, mi.Point2f(*film),
                                                 mi.Point2f(*aperture))
    n = film.shape[1]   # Mitsuba gives a value that is the same on every lane width 1

    def lanes(v):
        return np.broadcast_to(np.asarray(v, np.float64), (n,) + np.shape(v)[1:])

    return {"o": lanes(numpy3(ray.o)), "d": lanes(numpy3(ray.d)), "maxt": lanes(ray.maxt),
            "weight": lanes(np.asarray(weight, np.float64).reshape(3, -1)[0])}


def both(mi, plugins: dict, n: int = 4096, seed: int = 1, index: int = 0):
    """(ours, theirs, film, aperture): the rays of sensor ``index`` of the scene of
    ``plugins`` on n random film and aperture samples."""
    scene, ref = load_both(mi, plugins)
    film, aperture = samples(n, seed)
    return (ours(scene.sensors[index], film, aperture),
            theirs(mi, ref.sensors()[index], film, aperture), film, aperture)


def assert_rays_agree(a: dict, b: dict, atol: float = 2e-5, maxt_rtol: float = 1e-5,
                      weight_rtol: float = 1e-6) -> None:
    """Origins and directions within ``atol``, lengths and weights within their relative
    tolerances, on every lane (``tests/agreement.py``)."""
    assert_agree(a["o"], b["o"], atol=atol, what="origin")
    assert_agree(a["d"], b["d"], atol=atol, what="direction")
    assert_agree(a["maxt"], b["maxt"], rtol=maxt_rtol, what="maxt")
    assert_agree(a["weight"], b["weight"], rtol=weight_rtol, what="weight")


def largest_differences(a: dict, b: dict) -> dict:
    """The largest |a - b| of each output, over the lanes (for the measured figures)."""
    return {k: float(np.max(np.abs(a[k] - b[k]))) for k in a}


def xml_error(body: str, expected=()) -> str:
    """The message of the SceneError that the scene of XML ``body`` (the elements inside
    ``<scene>``, from line 2 of ``<string>`` on) raises when loaded, which must contain
    each of ``expected`` (the file and line, the element, the value)."""
    with pytest.raises(SceneError) as e:
        load_dict(load_xml_string(f'<scene version="3.0.0">\n{body}\n</scene>'),
                  source="<string>")
    message = str(e.value)
    missing = [part for part in expected if part not in message]
    assert not missing, f"{missing} not in: {message}"
    return message


def image_means(mi, path, spp: int, passes: int, sensor: int = 0, **params):
    """((ours, theirs), (ours' standard error, theirs')): the mean over pixels and channels
    of ``passes`` independent renders (seeds 0, 1, ...) at ``spp`` of the scene file
    ``path``'s sensor ``sensor``, and the standard error of each mean from its passes."""
    from gptrace.loader import load_file
    from gptrace.render import render
    scene = load_file(path, **params).for_sensor(sensor)
    ref = mi.load_file(str(path), **{k: str(v) for k, v in params.items()})
    ours = [render(scene, spp=spp, seed=s, min_passes=1).image.mean() for s in range(passes)]
    theirs = [float(np.mean(np.asarray(mi.render(ref, sensor=sensor, spp=spp, seed=s))))
              for s in range(passes)]
    se = [np.std(x, ddof=1) / np.sqrt(passes) for x in (ours, theirs)]
    return (float(np.mean(ours)), float(np.mean(theirs))), se
