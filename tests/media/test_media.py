"""Media: tentative collisions and coefficients pointwise against Mitsuba's
``sample_interaction`` (homogeneous chromatic, heterogeneous grid) on random rays and
channels; how shapes and the sensor bind media; bad input."""
import numpy as np
import pytest

from gptrace.backend import Float, UInt32, dr
from gptrace.core.ray import Ray
from gptrace.errors import SceneError
from gptrace.loader import load_dict, load_file, load_plugin
from gptrace.media.medium import NO_MEDIUM
from gptrace.validation.suite import SCENES

from ..adapters import array3, numpy3, random_directions

GRID = str(SCENES / "volumes" / "smoke.vol")
MEDIA = {
    "chromatic": {"type": "homogeneous", "scale": 3.0,
                  "sigma_t": {"type": "rgb", "value": [1.0, 0.5, 0.2]},
                  "albedo": {"type": "rgb", "value": [0.9, 0.6, 0.3]}},
    "grid": {"type": "heterogeneous", "scale": 4.0, "albedo": 0.8,
             "sigma_t": {"type": "gridvolume", "filename": GRID,
                         "to_world": np.diag([2.0, 1.0, 1.5, 1.0])}},
}
FIELDS = ("t", "p", "mint", "sigma_s", "sigma_n", "sigma_t", "combined_extinction")


@pytest.mark.parametrize("name", list(MEDIA))
def test01_sample_interaction_against_mitsuba(mi, name):
    """Random rays (many starting outside the grid's box, some missing it), uniform
    numbers and channels: the same collision distance, point and coefficients."""
    d = MEDIA[name]
    theirs_d = dict(d)
    if name == "grid":
        theirs_d["sigma_t"] = dict(d["sigma_t"], to_world=mi.ScalarTransform4f(
            d["sigma_t"]["to_world"]))
    ours, theirs = load_plugin(d), mi.load_dict(theirs_d)
    n = 4000
    rng = np.random.default_rng(3)
    o = rng.uniform(-1, 3, (n, 3))
    dirs = random_directions(n, 4)
    u = rng.uniform(0, 1, n).astype(np.float32)
    ch = rng.integers(0, 3, n).astype(np.uint32)
    maxt = np.where(rng.uniform(size=n) < 0.3, rng.uniform(0.1, 2, n), 3.4e38).astype(np.float32)
    mei = ours.sample_interaction(Ray(array3(o), array3(dirs), Float(maxt)), Float(u),
                                  UInt32(ch), True)
    ray = mi.Ray3f(mi.Point3f(*np.float32(o).T), mi.Vector3f(*np.float32(dirs).T))
    ray.maxt = mi.Float(maxt)
    ref = theirs.sample_interaction(ray, mi.Float(u), mi.UInt32(ch), True)
    valid = np.isfinite(np.asarray(ref.t))
    assert np.array_equal(np.isfinite(np.asarray(mei.t)), valid) and 0.05 < valid.mean() < 1
    for f in FIELDS:
        a, b = getattr(mei, f), getattr(ref, f)
        a, b = (np.asarray(a), np.asarray(b)) if f in ("t", "mint") else (numpy3(a), numpy3(b))
        a, b = (np.broadcast_to(x, (n,) + np.shape(x)[1:])[valid] for x in (a, b))
        np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-5, err_msg=f)


FOG = """<scene version="3.0.0">
    <integrator type="volpath"/>
    <medium type="homogeneous" id="fog">
        {params}
    </medium>
    <shape type="sphere"><bsdf type="null"/><ref name="interior" id="fog"/></shape>
</scene>
"""


@pytest.mark.parametrize("params,message", [
    ('<float name="sigma_t" value="-1"/>', r"'sigma_t' must lie in \[0, ∞\) \(got values in \[-1, -1\]\)"),
    ('<float name="albedo" value="1.5"/>', r"'albedo' must lie in \[0, 1\] \(got values in \[1.5, 1.5\]\)"),
    ('<rgb name="albedo" value="0.5, 1.2, 0.5"/>', r"'albedo' is a reflectance and must lie in \[0, 1\]"),
    ('<float name="scale" value="-2"/>', r"scale must be non-negative"),
    ('<phase type="hg"><float name="g" value="1"/></phase>', r"g must lie in \(-1, 1\)"),
    ('<volume type="gridvolume" name="sigma_t"><string name="filename" value="{grid}"/></volume>',
     "must be constant"),
    ('<float name="sigma_a" value="1"/>', "unsupported parameter"),
])
def test02_bad_media(tmp_path, params, message):
    """Bad input to a medium is an error naming the file, the line and the element."""
    path = tmp_path / "fog.xml"
    path.write_text(FOG.format(params=params.format(grid=GRID)))
    with pytest.raises(SceneError, match=rf"fog.xml:\d+.*{message}"):
        load_file(path)


def test03_bad_grids(tmp_path):
    """A heterogeneous medium with a negative or too bright grid is refused, naming it."""
    from gptrace.readers.vol import write_vol
    for name, values, message in (("neg.vol", -0.5, "'sigma_t' must lie"),
                                  ("bright.vol", 2.0, "'albedo' must lie in \\[0, 1\\]")):
        write_vol(tmp_path / name, np.full((2, 2, 2), values))
        which = "sigma_t" if values < 0 else "albedo"
        with pytest.raises(SceneError, match=rf"medium 'heterogeneous': {message}"):
            load_plugin({"type": "heterogeneous", which: {
                "type": "gridvolume", "filename": str(tmp_path / name)}})


def test04_binding():
    """Shapes bind interior and exterior media, references share one medium, the sensor
    has its own; a medium under another name is an error."""
    fog = {"type": "homogeneous", "id": "fog"}
    scene = load_dict({"type": "scene", "fog": fog,
                       "sensor": {"type": "perspective", "medium": {"type": "ref", "id": "fog"}},
                       "a": {"type": "sphere", "interior": {"type": "ref", "id": "fog"}},
                       "b": {"type": "cube", "exterior": {"type": "ref", "id": "fog"},
                             "interior": {"type": "heterogeneous"}},
                       "c": {"type": "disk"}})
    media = scene.media
    assert media.count == 2 and media.camera == 0
    assert np.asarray(media.interior).tolist() == [0, 1, NO_MEDIUM]
    assert np.asarray(media.exterior).tolist() == [NO_MEDIUM, 0, NO_MEDIUM]
    with pytest.raises(SceneError, match="bound as 'interior' or 'exterior' \\(got 'inside'\\)"):
        load_dict({"type": "scene", "a": {"type": "sphere", "inside": {"type": "homogeneous"}}})
