"""``moment``: Mitsuba's layer names, in its order and in the EXR files both write; the
first moment is the nested integrator's image and its second moment is exact where the
radiance is deterministic, never below the first's square, and equal in expectation to
Mitsuba's; the variance they give is what gptrace's standard errors estimate; several
nested integrators; errors that name the file, the element and the value. The image of the three media scenes of Mitsuba's render tests, each inside
``moment``, is compared with Mitsuba's on the suite's ``mi-tests-media-*`` entries
(``tests/test_validation.py``), of ``moment.xml`` on its ``moment`` entry."""
import numpy as np
import pytest

from gptrace.cli import main
from gptrace.core.color import SRGB_TO_XYZ
from gptrace.core.transform import rotate, translate
from gptrace.errors import SceneError
from gptrace.films.hdrfilm import ALPHA
from gptrace.loader import load_dict, load_file, load_plugin
from gptrace.readers.exr import read_exr
from gptrace.render import render
from gptrace.validation.compare import two_sample
from gptrace.validation.suite import SCENES

from ..adapters import mi_dict

SCENE = SCENES / "moment.xml"
XYZ = np.asarray(SRGB_TO_XYZ)
#: The dict layers of a moment of every kind of integrator Mitsuba has beside it: one
#: without AOVs, one with (aov), and a moment nested in it.
NESTED = {"type": "moment", "zz": {"type": "path"}, "aa": {"type": "direct"},
          "mm": {"type": "aov", "aovs": "dd:depth"},
          "inner": {"type": "moment", "p": {"type": "path", "max_depth": 2}}}


def sphere_scene(integrator: dict, res: int = 12, shapes: bool = True, **film) -> dict:
    """A diffuse sphere under a constant environment, seen with a box filter."""
    scene = {"type": "scene", "integrator": integrator,
             "env": {"type": "constant", "radiance": {"type": "rgb",
                                                      "value": [0.6, 0.7, 0.9]}},
             "sensor": {"type": "perspective", "fov": 45,
                        "to_world": translate([0, 0, 4]) @ rotate([0, 1, 0], 180),
                        "film": {"type": "hdrfilm", "width": res, "height": res,
                                 "rfilter": {"type": "box"}, **film}}}
    if shapes:
        scene["ball"] = {"type": "sphere", "bsdf": {
            "type": "diffuse", "reflectance": {"type": "rgb", "value": [0.8, 0.5, 0.3]}}}
    return scene


def layers(result, names) -> np.ndarray:
    """The AOV channels ``names`` of a gptrace render, as (H, W, len(names))."""
    return np.stack([result.aovs[n] for n in names], axis=-1).astype(np.float64)


def test01_layer_names_are_mitsubas(mi):
    """For nested integrators without AOVs, with AOVs and a moment in a moment, the
    layers are Mitsuba's, in its order; unnamed nested integrators of a scene file are
    ``_arg_N`` as in Mitsuba."""
    assert load_plugin(NESTED).aov_names() == mi.load_dict(NESTED).aov_names()
    ours = load_file(SCENE).integrator.aov_names()
    assert ours == mi.load_file(str(SCENE)).integrator().aov_names()
    assert ours[:3] == ["_arg_0.X", "_arg_0.Y", "_arg_0.Z"] and ours[-1] == "m2_direct.Z"


@pytest.mark.parametrize("pixel_format", ["rgb", "rgba"])
def test02_film_channels_are_mitsubas(mi, tmp_path, pixel_format):
    """``moment.xml`` rendered by both: the film's channels are Mitsuba's, in its
    order (its colour channels, alpha, the layers), and the EXR files both write have
    the same channels, gptrace's with its standard errors besides."""
    text = SCENE.read_text().replace(
        '<rfilter type="box"/>',
        f'<rfilter type="box"/><string name="pixel_format" value="{pixel_format}"/>')
    path = tmp_path / "moment.xml"
    path.write_text(text)
    theirs = mi.load_file(str(path), res="4", spp="2")
    mi.render(theirs)
    film = theirs.sensors()[0].film()
    fields = film.bitmap().struct_()
    ref = [fields[i].name for i in range(len(fields))]
    scene = load_file(path, res=4, spp=2)
    colour = list(scene.film.color_channels) + ([ALPHA] if scene.film.alpha else [])
    assert colour + scene.integrator.aov_names() == ref
    assert set(render(scene).aovs) == set(ref) - set(scene.film.color_channels)
    film.write(str(tmp_path / "theirs.exr"))
    assert main(["render", str(path), "-D", "res=4", "--spp", "2", "--quiet", "--no-png",
                 "-o", str(tmp_path / "ours.exr")]) == 0
    ours = set(read_exr(tmp_path / "ours.exr"))
    assert {c for c in ours if not c.startswith("stderr.")} == set(read_exr(
        tmp_path / "theirs.exr")) and {"stderr.R", "stderr.G", "stderr.B"} < ours


def test03_first_moment_is_the_image():
    """The image through ``moment`` is its nested integrator's, bit for bit (same
    seed); the first moment is that image in XYZ: equal to the image of an ``xyz`` film
    (the same products, summed alike) and to the ``rgb`` image times Mitsuba's matrix
    within float32 rounding."""
    nested = {"type": "path", "max_depth": 3}
    wrapped = load_dict(sphere_scene({"type": "moment", "p": nested}))
    through = render(wrapped, spp=8, seed=4)
    alone = render(load_dict(sphere_scene(nested)), spp=8, seed=4).image
    assert through.image.max() > 0 and np.array_equal(through.image, alone)
    m1 = layers(through, ["p.X", "p.Y", "p.Z"])
    assert np.allclose(m1, through.image @ XYZ.T, rtol=1e-5, atol=1e-7)
    xyz = render(load_dict(sphere_scene({"type": "moment", "p": nested},
                                        pixel_format="xyz")), spp=8, seed=4)
    assert np.array_equal(layers(xyz, ["p.X", "p.Y", "p.Z"]), xyz.image)


def test04_second_moment_where_the_radiance_is_known():
    """Seen directly, the constant environment gives every sample its radiance c: the
    first moment is XYZ(c) and the second its square, to float32 rounding. Over the
    diffuse sphere, where the samples vary, no pixel's mean square is below its squared
    mean (the box filter's plain means; rounding aside), and most are above it."""
    c = np.array([0.6, 0.7, 0.9])
    sky = render(load_dict(sphere_scene({"type": "moment", "p": {"type": "path"}},
                                        shapes=False)), spp=4, seed=1)
    m1 = layers(sky, ["p.X", "p.Y", "p.Z"])
    m2 = layers(sky, ["m2_p.X", "m2_p.Y", "m2_p.Z"])
    assert np.allclose(m1, XYZ @ c, rtol=1e-6) and np.allclose(m2, (XYZ @ c) ** 2, rtol=2e-6)
    ball = render(load_dict(sphere_scene({"type": "moment", "p": {"type": "path"}})),
                  spp=16, seed=2)
    m1 = layers(ball, ["p.X", "p.Y", "p.Z"])
    m2 = layers(ball, ["m2_p.X", "m2_p.Y", "m2_p.Z"])
    assert np.all(m2 >= m1 ** 2 * (1 - 1e-5))
    assert np.mean(m2 > m1 ** 2 * 1.01) > 0.3


def test05_several_nested_integrators():
    """Two nested path tracers draw their samples one after the other: their layers
    differ pixel by pixel (not the same samples twice) and agree in expectation (the
    whole-image means of 16 passes, Welch's test at α = 0.001); the image is the first
    one's."""
    scene = load_dict(sphere_scene({"type": "moment", "a": {"type": "path"},
                                    "b": {"type": "path"}}, res=8))
    results = [render(scene, spp=8, seed=s) for s in range(16)]
    a = np.stack([layers(r, ["a.X", "a.Y", "a.Z"]) for r in results])
    b = np.stack([layers(r, ["b.X", "b.Y", "b.Z"]) for r in results])
    assert not np.allclose(a, b, rtol=1e-3)
    assert two_sample(a, b, block=8).p_image > 0.001
    assert np.allclose(a[0], results[0].image @ XYZ.T, rtol=1e-5, atol=1e-7)


def test06_moments_agree_with_mitsubas(mi):
    """The first and second moments of ``path`` on the diffuse sphere, 16 passes of 16
    spp each side, agree with Mitsuba's in expectation: block Welch tests with Holm's
    control and the whole-image mean (``validation.compare.two_sample`` at α = 0.001,
    which still rejects m₁² for m₂, 1.2% off, at p < 1e-6)."""
    d = sphere_scene({"type": "moment", "p": {"type": "path"}}, res=16)
    ours = load_dict(d)
    theirs = mi.load_dict(mi_dict(mi, d))
    names = ours.integrator.aov_names()
    assert names == theirs.integrator().aov_names()
    a = np.stack([layers(render(ours, spp=16, seed=s), names) for s in range(16)])
    b = np.stack([np.asarray(mi.render(theirs, spp=16, seed=s), np.float64)[..., 3:]
                  for s in range(16)])
    for k, moment in ((0, "first"), (3, "second")):
        c = two_sample(a[..., k:k + 3], b[..., k:k + 3], block=4, alpha=1e-3)
        assert c.passed, (moment, c.p_value, c.rel_diff, c.rel_ci99)


def test07_variance_is_the_standard_error_of_the_passes():
    """In a grey scene (every sample's R = G = B = Y), the pixel variance the layers give,
    (m₂ - m₁²) n / (n - 1) over n samples, divided by n, is what gptrace's standard error
    of the pixel (the spread of 16 passes) estimates: their sums over the image agree
    within 20% (their ratio over four seeds: 0.94 to 1.05)."""
    d = sphere_scene({"type": "moment", "p": {"type": "path"}}, res=16)
    d["env"]["radiance"], d["ball"]["bsdf"]["reflectance"] = 1.0, 0.6
    r = render(load_dict(d), spp=256, seed=0, min_passes=16, max_lanes=16 * 16 * 16)
    assert r.passes == 16 and np.allclose(r.image[..., 0], r.image[..., 1])
    m1, m2 = layers(r, ["p.Y"])[..., 0], layers(r, ["m2_p.Y"])[..., 0]
    variance = (m2 - m1 ** 2) / (r.spp - 1)
    assert abs(variance.sum() / (r.stderr[..., 0] ** 2).sum() - 1) < 0.2


def test08_errors(tmp_path):
    """Without a nested integrator, with a nested plugin of another kind, with a
    parameter: errors that name the file and line, the element and the value."""
    def load(body: str):
        path = tmp_path / "s.xml"
        path.write_text(f'<scene version="3.0.0">\n  <integrator type="moment">\n{body}'
                        '  </integrator>\n</scene>\n')
        return path

    path = load("")
    with pytest.raises(SceneError, match=f"^{path}:2 <integrator type=\"moment\">: "
                                         "integrator 'moment': no nested integrator"):
        load_file(path)
    path = load('    <bsdf type="diffuse"/>\n')
    with pytest.raises(SceneError, match=f"^{path}:2 .*nested plugin '_arg_0' \\({path}:3 "
                                         "<bsdf type=\"diffuse\">\\) is a bsdf plugin, "
                                         "not an integrator"):
        load_file(path)
    path = load('    <integrator type="path"/>\n    <boolean name="hide_emitters" '
                'value="true"/>\n')
    with pytest.raises(SceneError, match=f"^{path}:2 .*unsupported parameter\\(s\\) "
                                         "'hide_emitters'"):
        load_file(path)
    path = load('    <integrator type="path"><integer name="max_depth" value="-3"/>'
                '</integrator>\n')
    with pytest.raises(SceneError, match=f"^{path}:3 <integrator type=\"path\">: .*"
                                         "max_depth .*got -3"):
        load_file(path)


def test09_media_scenes_of_mitsubas_tests_load(shared_scenes, capsys):
    """The three scenes of Mitsuba's media render tests load as they are (``moment``
    around ``volpath`` or ``volpathmis``), and ``gptrace info`` finds nothing
    unsupported in them."""
    import json
    folder = shared_scenes / "mi-tests-media" / "tests" / "scenes" / "participating_media"
    files = sorted(folder.glob("test_*.xml"))
    assert len(files) == 3
    for path in files:
        scene = load_file(path)
        assert type(scene.integrator).__name__ == "MomentIntegrator"
        assert scene.integrator.aov_names()[0] == "_arg_0.X"
        assert main(["info", str(path), "--json"]) == 0
        info = json.loads(capsys.readouterr().out)
        assert info["unsupported"] == [] and info["errors"] == []
