"""Scenes with several sensors: the order they are numbered in (Mitsuba's), the one
``Scene.for_sensor``, ``render(sensor=N)`` and ``gptrace render --sensor N`` render,
out-of-range numbers, and checkpoints that remember the sensor."""
import os
import signal
import warnings

import numpy as np
import pytest

from gptrace import cli
from gptrace.loader import load_file
from gptrace.readers.exr import read_exr
from gptrace.render import render
from gptrace.render.checkpoint import Checkpoint, fingerprint, path_for
from gptrace.scene_files import read_scene

SCENE = """<scene version="3.0.0">
    <sensor type="perspective">
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="6"/></film>
    </sensor>
    <shape type="sphere">
        <sensor type="irradiancemeter">
            <film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/></film>
        </sensor>
    </shape>
    <sensor type="orthographic">
        <sampler type="independent"><integer name="sample_count" value="3"/></sampler>
        <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="5"/></film>
    </sensor>
    <emitter type="constant"/>
</scene>
"""


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "sensors.xml"
    path.write_text(SCENE)
    return path


def test01_sensors_in_mitsubas_order(mi, scene_file):
    """A shape's sensor counts where the shape is, as in Mitsuba's ``scene.sensors()``."""
    ours = load_file(scene_file)
    ref = mi.load_file(str(scene_file))
    assert [tuple(s.film.size) for s in ours.sensors] == \
        [tuple(int(x) for x in s.film().size()) for s in ref.sensors()] == [(8, 6), (1, 1), (4, 5)]


def test02_for_sensor(scene_file):
    scene = load_file(scene_file)
    assert scene.film.size == (8, 6)           # sensor 0 by default
    third = scene.for_sensor(2)
    assert third.film.size == (4, 5) and third.sampler.sample_count == 3
    assert third.camera is scene.sensors[2] and scene.camera is scene.sensors[0]
    assert scene.for_sensor(-2).film.size == (1, 1)   # from the end, as Python indexes
    for bad in (3, -4, 1.0, True):
        with pytest.raises(IndexError, match=f"sensor {bad!r} does not exist: the scene "
                                             r"has 3 sensors \(0 to 2\)"):
            scene.for_sensor(bad)


def test03_render_takes_a_sensor_number(scene_file):
    """As ``mi.render(scene, sensor=N)``."""
    scene = load_file(scene_file)
    assert render(scene, spp=1, sensor=2, min_passes=1).image.shape == (5, 4, 3)
    with pytest.raises(IndexError, match="sensor 3 does not exist"):
        render(scene, spp=1, sensor=3)


def run_cli(*args) -> int:
    formatwarning = warnings.formatwarning   # the command line sets its own
    try:
        return cli.main(list(args))
    finally:
        warnings.formatwarning = formatwarning


def test04_cli_renders_the_chosen_sensor(scene_file, tmp_path, capsys):
    out = tmp_path / "one.exr"
    assert run_cli("render", str(scene_file), "--sensor", "2", "-o", str(out), "-q",
                   "--no-png") == 0
    assert read_exr(out)["R"].shape == (5, 4)
    assert run_cli("render", str(scene_file), "-o", str(tmp_path / "zero.exr"), "-q",
                   "--no-png", "--spp", "2") == 0
    assert read_exr(tmp_path / "zero.exr")["R"].shape == (6, 8)
    meter = tmp_path / "meter.exr"
    assert run_cli("render", str(scene_file), "--sensor", "1", "--spp", "64", "-o",
                   str(meter), "-q", "--no-png") == 0
    # Under a constant radiance of 1 (the sphere hides nothing from itself) the
    # irradiance on its outside is π.
    assert np.allclose(read_exr(meter)["R"], np.pi, rtol=1e-5)


def test05_cli_out_of_range_sensor(scene_file, tmp_path, capsys):
    assert run_cli("render", str(scene_file), "--sensor", "3", "-o",
                   str(tmp_path / "x.exr")) == 2
    err = capsys.readouterr().err
    assert "--sensor 3" in err and "has 3 sensors (0 to 2)" in err and str(scene_file) in err
    assert not (tmp_path / "x.exr").exists()


def test06_resume_needs_the_same_sensor(scene_file, tmp_path, capsys):
    """A checkpoint of sensor 2's render resumes with ``--sensor 2`` only."""
    out = tmp_path / "two.exr"
    source = read_scene(scene_file)
    scene = load_file(scene_file)

    def stop_after_first_pass(done, total, elapsed):
        if done == 2:
            os.kill(os.getpid(), signal.SIGINT)   # as Ctrl-C would

    fp = {**fingerprint(source), "sensor": 2}
    r = render(scene, spp=8, sensor=2, checkpoint=Checkpoint(path_for(out), fp),
               progress=stop_after_first_pass)
    assert r.interrupted
    capsys.readouterr()
    assert run_cli("render", str(scene_file), "-o", str(out), "-q", "--no-png", "--spp", "8",
                   "--resume") == 2
    assert "sensor: 2 -> (not set)" in capsys.readouterr().err
    assert run_cli("render", str(scene_file), "-o", str(out), "-q", "--no-png", "--spp", "8",
                   "--resume", "--sensor", "2") == 0
    assert read_exr(out)["R"].shape == (5, 4) and not os.path.exists(path_for(out))
