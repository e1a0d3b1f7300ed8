"""``volume`` against Mitsuba's texture at random surface points, and its bad input."""
import numpy as np
import pytest

from gptrace.backend import Array3f, dr
from gptrace.core.interaction import SurfaceInteraction
from gptrace.errors import SceneError
from gptrace.loader import load_plugin

from .volume_grids import TO_WORLD, _grids

# to_world of the grid: translate, rotate about a unit axis, scale (Mitsuba's order).
def _cases(mi, folder):
    """(gptrace dict, Mitsuba dict) of each case: grids of 1 and 3 channels, both filters
    and wrap modes, a placed grid, a constant volume."""
    one, three = _grids(folder)
    t = TO_WORLD
    m = mi.ScalarTransform4f().translate(t["translate"]).rotate(t["axis"], t["angle"]) \
        .scale(t["scale"])
    vols = [{"type": "gridvolume", "filename": one},
            {"type": "gridvolume", "filename": three},
            {"type": "gridvolume", "filename": three, "filter_type": "nearest",
             "wrap_mode": "repeat"},
            {"type": "gridvolume", "filename": one, "wrap_mode": "mirror", "to_world": m},
            {"type": "constvolume", "value": {"type": "rgb", "value": [0.1, 0.2, 0.3]}},
            {"type": "constvolume"}]
    out = []
    for v in vols:
        ours = {k: (np.array(x.matrix) if k == "to_world" else x) for k, x in v.items()}
        out.append(({"type": "volume", "volume": ours}, {"type": "volume", "volume": v}))
    return out


def points(mi, n=4096):
    """Interactions (gptrace's, Mitsuba's) at ``n`` random points of [-0.2, 1.2]³."""
    p = np.random.default_rng(2).uniform(-0.2, 1.2, (3, n))
    si = dr.zeros(SurfaceInteraction, n)
    si.p = Array3f(*p)
    si_mi = dr.zeros(mi.SurfaceInteraction3f, n)
    si_mi.p = mi.Point3f(*p)
    return si, si_mi


def test01_eval_and_eval_1_match_mitsuba(mi, tmp_path):
    """At 4096 random points of [-0.2, 1.2]³ (outside the grid too): ``eval`` and
    ``eval_1`` (a one-channel grid's value, a three-channel grid's luminance, a constant
    volume's channel average) equal Mitsuba's to 2e-6. Largest measured (AMD EPYC, AVX2,
    znver3 code and the forced avx2 target alike):
    1.3e-6, the placed grid, whose inverse transform each computes its own way; 3e-7
    elsewhere."""
    si, si_mi = points(mi)
    n = dr.width(si.p)
    for ours_d, theirs_d in _cases(mi, tmp_path):
        ours, theirs = load_plugin(ours_d, "texture"), mi.load_dict(theirs_d)
        shape = (3, n)
        np.testing.assert_allclose(np.broadcast_to(np.array(ours.eval(si)), shape),
                                   np.broadcast_to(np.array(theirs.eval(si_mi)), shape),
                                   rtol=0, atol=2e-6, err_msg=str(theirs_d))
        np.testing.assert_allclose(np.broadcast_to(np.array(ours.eval_1(si)).ravel(), (n,)),
                                   np.broadcast_to(np.array(theirs.eval_1(si_mi)).ravel(),
                                                   (n,)),
                                   rtol=0, atol=2e-6, err_msg=str(theirs_d))


def test02_mean_is_the_grid_average(tmp_path):
    """Mitsuba's volume texture has no mean; gptrace's is the grid's average value."""
    one, three = _grids(tmp_path)
    from gptrace.readers.vol import read_vol
    for f in (one, three):
        t = load_plugin({"type": "volume", "volume": {"type": "gridvolume", "filename": f}},
                        "texture")
        data = read_vol(f)[0]
        np.testing.assert_allclose(t.mean(), np.broadcast_to(
            data.reshape(-1, data.shape[3]).mean(0), (3,)), rtol=1e-12)


@pytest.mark.parametrize("volume", [0.5, {"type": "rgb", "value": [0.1, 0.2, 0.3]}, None])
def test03_a_value_is_not_a_volume(mi, volume):
    """A float or an rgb is refused, as Mitsuba refuses it ('expected object'); so is a
    texture without a volume (Mitsuba dereferences a null volume then)."""
    d = {"type": "volume"} if volume is None else {"type": "volume", "volume": volume}
    if volume is not None:
        with pytest.raises(Exception, match="expected object"):
            mi.load_dict(d)
    with pytest.raises(SceneError, match=r"texture 'volume': parameter 'volume' must be a "
                                         r"volume plugin \(gridvolume, constvolume; got "):
        load_plugin({"type": "diffuse", "reflectance": d})
