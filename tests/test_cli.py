"""The command line: renders, writes EXR + PNG, explains itself, fails clearly."""
import os
import signal
import subprocess
import sys

import numpy as np

from gptrace.readers.exr import read_exr
from gptrace.loader import load
from gptrace.render import render


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "gptrace.cli", *args], capture_output=True,
                          text=True, cwd=cwd)


def test01_render_default_scene_writes_exr_and_png(tmp_path):
    out = tmp_path / "box.exr"
    r = run_cli("render", "-D", "res=16", "--spp", "4", "-o", str(out))
    assert r.returncode == 0, r.stderr
    ch = read_exr(out)
    assert {"R", "G", "B", "stderr.R", "stderr.G", "stderr.B"} <= set(ch)
    assert ch["R"].shape == (16, 16) and ch["R"].mean() > 0.01
    assert (tmp_path / "box.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Msamples/s" in r.stderr and "ETA" in r.stderr


def test02_help_for_every_command():
    for args in (["--help"], ["render", "--help"]):
        r = run_cli(*args)
        assert r.returncode == 0 and "usage: gptrace" in r.stdout
    assert "--spp" in run_cli("render", "--help").stdout


def test03_bad_scene_is_a_clear_error(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<scene version="3.0.0"><shape type="teapot"/></scene>')
    r = run_cli("render", str(bad), "-o", str(tmp_path / "x.exr"))
    assert r.returncode == 2 and "bad.xml" in r.stderr and "teapot" in r.stderr
    assert not (tmp_path / "x.exr").exists()
    r = run_cli("render", "-D", "oops")
    assert r.returncode != 0 and "name=value" in r.stderr
    r = run_cli("render", "-o", str(tmp_path / "missing" / "x.exr"))
    assert r.returncode == 2 and "does not exist" in r.stderr
    r = run_cli("render", "-o", str(tmp_path / "x.png"))
    assert r.returncode == 2 and ".exr" in r.stderr


def test04_interrupt_stops_after_the_pass_and_keeps_the_result():
    scene = load(None, res=8)
    calls = []

    def progress(done, total, elapsed):
        calls.append(done)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGINT)   # as if Ctrl-C were pressed mid-render

    r = render(scene, spp=16, progress=progress)
    assert r.interrupted and r.spp == calls[0] < 16
    assert np.all(np.isfinite(r.image)) and r.image.mean() > 0


def test05_variants_render_and_refuse_what_they_lack(tmp_path):
    out = tmp_path / "mono.exr"
    r = run_cli("render", "-D", "res=16", "--spp", "4", "--variant", "mono", "-o", str(out))
    assert r.returncode == 0, r.stderr
    ch = read_exr(out)
    assert {"Y", "stderr.Y"} <= set(ch) and "R" not in ch and ch["Y"].mean() > 0.01
    r = run_cli("render", "-D", "res=16", "--spp", "4", "--variant", "spectral",
                "-o", str(tmp_path / "spectral.exr"))
    assert r.returncode == 0, r.stderr
    assert "spectral variant" in r.stderr
    scene = tmp_path / "s.xml"
    scene.write_text('<scene version="3.0.0"><emitter type="sunsky"/></scene>')
    r = run_cli("render", str(scene), "--variant", "mono", "-o", str(tmp_path / "x.exr"))
    assert r.returncode == 2 and "does not render in the mono variant" in r.stderr
