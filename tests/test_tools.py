"""``gptrace diff`` and ``gptrace info``: figures against their definitions, images
written, clear errors, and a scene gptrace cannot render still described."""
import json
import sys

import numpy as np
import pytest

from gptrace.cli import main
from gptrace.image_io import write_exr
from gptrace.tools.diff import RELMSE_EPSILON, diff_files

RNG = np.random.default_rng(7)
B = RNG.uniform(0.0, 2.0, (6, 5, 3))
A = B + RNG.normal(0.0, 0.05, B.shape)
SIGMA = np.full(B.shape, 0.02)


def exr(path, rgb, sigma=None, names="RGB"):
    ch = {n: rgb[..., i] for i, n in enumerate(names)}
    if sigma is not None:
        ch.update({f"stderr.{c}": sigma[..., i] for i, c in enumerate("RGB")})
    write_exr(path, ch)
    return str(path)


def run(capsys, *argv):
    rc = main([str(a) for a in argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


def test01_diff_figures_match_their_definitions(tmp_path, capsys):
    """MAE, MSE, RMSE, pbrt-v4's relMSE and the z fraction, pixel by pixel from the
    float32 values written; the JSON output carries the same figures."""
    pa, pb = exr(tmp_path / "a.exr", A, SIGMA), exr(tmp_path / "b.exr", B, SIGMA)
    a, b = A.astype(np.float32).astype(np.float64), B.astype(np.float32).astype(np.float64)
    s = SIGMA.astype(np.float32).astype(np.float64)
    rc, out, _ = run(capsys, "diff", pa, pb, "--json")
    assert rc == 0
    r = json.loads(out)
    d = a - b
    assert r["mae"] == pytest.approx(np.abs(d).mean(), rel=1e-12)
    assert r["mse"] == pytest.approx((d ** 2).mean(), rel=1e-12)
    assert r["rmse"] == pytest.approx(np.sqrt((d ** 2).mean()), rel=1e-12)
    assert r["relmse"] == pytest.approx(np.mean(d ** 2 / (b + RELMSE_EPSILON) ** 2), rel=1e-12)
    z = d / np.sqrt(2 * s ** 2)
    assert r["z_channels"] == A.size
    assert r["outside_3sigma"] == pytest.approx(np.mean(np.abs(z) > 3))
    assert 0 < r["outside_3sigma"] < 1
    # Identical images: every figure 0.
    same = diff_files(pb, pb)
    assert same["mae"] == same["mse"] == same["relmse"] == same["outside_3sigma"] == 0


def test02_diff_writes_difference_z_map_and_previews(tmp_path, capsys):
    from PIL import Image

    pa, pb = exr(tmp_path / "a.exr", A, SIGMA), exr(tmp_path / "b.exr", B, SIGMA)
    rc, out, _ = run(capsys, "diff", pa, pb, "-o", tmp_path / "d.png", "--previews",
                     "--tonemap", "reinhard", "--exposure", "-1")
    assert rc == 0 and "relMSE" in out and "|z| > 3" in out
    for name in ("d.png", "d-z.png", "d-a.png", "d-b.png"):
        assert np.asarray(Image.open(tmp_path / name)).shape == (6, 5, 3), name
    # Without standard errors: no z map, no z line.
    pc = exr(tmp_path / "c.exr", B)
    rc, out, _ = run(capsys, "diff", pa, pc, "-o", tmp_path / "e.png")
    assert rc == 0 and "|z|" not in out and not (tmp_path / "e-z.png").exists()


def test03_diff_errors_name_the_file(tmp_path, capsys):
    pb = exr(tmp_path / "b.exr", B)
    small = exr(tmp_path / "small.exr", B[:3])
    xyz = exr(tmp_path / "xyz.exr", B, names="XUV")
    junk = tmp_path / "junk.exr"
    junk.write_bytes(b"v/1\x01" + bytes(40))
    cases = [(tmp_path / "missing.exr", "missing.exr: file not found"),
             (small, "small.exr is 5x3 pixels"),
             (xyz, "xyz.exr: no R, G, B (or Y) channels (it has: U, V, X)"),
             (junk, "junk.exr: truncated or corrupt OpenEXR file")]
    for path, message in cases:
        rc, _, err = run(capsys, "diff", path, pb)
        assert rc == 2 and message in err, err
    rc, _, err = run(capsys, "diff", pb, pb, "-o", tmp_path / "d.exr")
    assert rc == 2 and "must end in .png" in err


def test04_flip_when_the_package_is_installed(tmp_path, monkeypatch):
    """Without ``flip-evaluator`` FLIP is left out; with it, identical images score 0
    and different ones more."""
    pa, pb = exr(tmp_path / "a.exr", A), exr(tmp_path / "b.exr", B)
    monkeypatch.setitem(sys.modules, "flip_evaluator", None)
    assert diff_files(pa, pb)["flip"] is None
    monkeypatch.delitem(sys.modules, "flip_evaluator")
    pytest.importorskip("flip_evaluator")
    assert diff_files(pb, pb)["flip"] == 0 and diff_files(pa, pb)["flip"] > 0


SCENE = """<scene version="3.0.0">
  <sensor type="thinlens">
    <float name="fov" value="40"/><float name="aperture_radius" value="0.1"/>
    <transform name="to_world"><lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
    <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="32"/></film>
  </sensor>
  <shape type="sphere"><float name="radius" value="2"/><bsdf type="pplastic"/></shape>
  <shape type="teapot"/>
  <shape type="cube">
    <transform name="to_world"><translate x="5"/></transform>
  </shape>
  <shape type="cube"><float name="radius" value="1"/></shape>
</scene>
"""


def test05_info_describes_a_scene_gptrace_cannot_render(tmp_path, capsys):
    """Plugin counts; what is unsupported, with file:line; the triangles and bounds of
    what can be built; the camera."""
    path = tmp_path / "s.xml"
    path.write_text(SCENE)
    rc, out, _ = run(capsys, "info", path, "--json")
    assert rc == 0
    info = json.loads(out)
    assert info["plugins"] == {"bsdf pplastic": 1, "film hdrfilm": 1, "sensor thinlens": 1,
                               "shape cube": 2, "shape sphere": 1, "shape teapot": 1}
    assert info["unsupported"] == [f"{path}:7 <bsdf type=\"pplastic\">: bsdf 'pplastic'",
                                   f"{path}:8 <shape type=\"teapot\">: shape 'teapot'"]
    assert info["triangles"] == 12 and info["analytic_shapes"] == 1
    assert np.allclose(info["bbox"], [[-2, -2, -2], [6, 2, 2]])
    cam = info["camera"]
    assert np.allclose(cam["position"], [0, 0, 5]) and np.allclose(cam["direction"], [0, 0, -1])
    assert cam["fov"] == 40 and cam["film"] == [64, 32]
    assert len(info["errors"]) == 1 and "s.xml:12" in info["errors"][0]
    assert "'radius'" in info["errors"][0]
    rc, out, _ = run(capsys, "info", path)
    assert rc == 0 and "not supported by gptrace yet" in out and "s.xml:8" in out


def test06_info_on_a_real_scene_counts_its_mesh(capsys, shared_scenes):
    """The teapot tutorial scene: the PLY's triangles, the built perspective camera."""
    from gptrace.readers.ply import read_ply

    path = shared_scenes / "mi-tut-teapot" / "scenes" / "simple.xml"
    rc, out, _ = run(capsys, "info", path, "--json")
    info = json.loads(out)
    ply = path.parent / "meshes" / "teapot.ply"
    assert rc == 0 and info["unsupported"] == [] and info["errors"] == []
    assert info["triangles"] == read_ply(ply).face_count
    assert info["camera"]["type"] == "perspective" and info["camera"]["fov_axis"] == "x"
    rc, _, err = run(capsys, "info", path.parent / "nope.xml")
    assert rc == 2 and "nope.xml" in err
