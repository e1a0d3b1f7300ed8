"""Checkpoints: kill -9 at any point loses at most the pass in flight, --resume is
bit-identical to a render never stopped, and a changed scene, file or parameter is
refused with what differs."""
import glob
import itertools
import json
import math
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np

from gptrace.render.checkpoint import WRITE_SHARE, Checkpoint, Schedule, fingerprint, path_for
from gptrace.cli import main
from gptrace.readers.exr import read_exr
from gptrace.loader import load_dict
from gptrace.render import render
from gptrace.scene_files import read_scene

from .small_scene import LAMP, MESHES, write_scene


def run_render(*args, halt=None):
    """``gptrace render ARGS`` in a subprocess that SIGKILLs itself at ``halt``
    (:func:`kill_at`)."""
    root = str(Path(__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [root] + [p for p in [os.environ.get("PYTHONPATH")] if p]))
    return subprocess.run([sys.executable, "-m", "tests.test_checkpoint", halt or "",
                           *map(str, args)], capture_output=True, text=True, env=env)


def kill():
    os.kill(os.getpid(), signal.SIGKILL)


class HalfWritten:
    """A file that takes what is written to it up to the first large write (an array's
    data, past the archive's headers), the first half of that, then kills the process."""

    def __init__(self, f):
        self.f = f

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.f.close()

    def __getattr__(self, name):   # seek, tell, flush: the archive writer's file calls
        return getattr(self.f, name)

    def write(self, data):
        if len(data) < 1024:
            return self.f.write(data)
        self.f.write(data[:len(data) // 2])
        self.f.flush()
        kill()


def kill_at(halt: str) -> None:
    """Make this process SIGKILL itself at ``halt``: ``checkpoint:N`` halfway through
    writing the archive of its N-th checkpoint, ``pass:N`` after tracing its N-th pass
    and before merging it (N counts from 1)."""
    from gptrace.render.loop import LocalPasses
    where, _, n = halt.partition(":")
    count = itertools.count(1)
    if where == "checkpoint":
        write, fdopen = Checkpoint.write, os.fdopen

        def write_killed(self, arrays, state):
            if next(count) == int(n):   # the archive goes to the temporary file's fdopen
                os.fdopen = lambda *a, **k: HalfWritten(fdopen(*a, **k))
            return write(self, arrays, state)

        Checkpoint.write = write_killed
    elif where == "pass":
        next_done = LocalPasses.next_done

        def next_done_killed(self):
            done = next_done(self)
            if next(count) == int(n):
                kill()
            return done

        LocalPasses.next_done = next_done_killed
    else:
        raise ValueError(f"no such halt: {halt}")


def passes_in(checkpoint: str) -> int:
    with np.load(checkpoint) as z:
        return len(json.loads(bytes(z["meta"]).decode())["state"]["passes"])


def stray(checkpoint: str) -> list:
    return glob.glob(glob.escape(checkpoint) + ".*.tmp")


def assert_same_exr(a, b):
    ca, cb = read_exr(a), read_exr(b)
    assert set(ca) == set(cb)
    for k in ca:
        assert np.array_equal(ca[k], cb[k], equal_nan=True), k


def test01_kill9_anywhere_then_resume_is_bit_identical(tmp_path):
    """SIGKILL halfway through writing the 2nd checkpoint, then, resumed, after tracing
    a pass and before merging it; a second resume completes the render. Each kill loses
    only the pass in flight, and the result equals an uninterrupted render's, bit for
    bit, standard errors included."""
    xml = write_scene(tmp_path)
    args = [xml, "--spp", "8", "--seed", "3", "--no-png", "-q"]
    ref, out = tmp_path / "ref.exr", tmp_path / "out.exr"
    assert main(["render", *map(str, args), "-o", str(ref)]) == 0
    ck = path_for(out)

    r = run_render(*args, "-o", out, halt="checkpoint:2")
    assert r.returncode == -signal.SIGKILL, r.stderr
    assert not out.exists() and passes_in(ck) == 1 and len(stray(ck)) == 1

    r = run_render(*args, "-o", out, "--resume", halt="pass:2")
    assert r.returncode == -signal.SIGKILL, r.stderr
    assert passes_in(ck) == 2 and not stray(ck)

    r = run_render(*args, "-o", out, "--resume")
    assert r.returncode == 0, r.stderr
    assert not os.path.exists(ck)
    assert_same_exr(out, ref)


def test02_resume_refuses_what_changed_and_continues_what_did_not(tmp_path, capsys):
    xml = write_scene(tmp_path)
    out = tmp_path / "out.exr"
    source = read_scene(xml)
    scene = load_dict(source.scene, source=str(xml))

    def stop_after_first_pass(done, total, elapsed):
        if done == 2:
            os.kill(os.getpid(), signal.SIGINT)

    r = render(scene, spp=8, checkpoint=Checkpoint(path_for(out), fingerprint(source)),
               progress=stop_after_first_pass)
    assert r.interrupted and r.passes == 1

    def cli(*extra):
        code = main(["render", str(xml), "-o", str(out), "-q", "--no-png", *extra])
        return code, capsys.readouterr().err

    code, err = cli()
    assert code == 2 and "--resume" in err and "exists" in err
    for extra, expected in ((["--seed", "1"], "seed: 0 -> 1"),
                            (["-D", "res=8"], "-D res: (not set) -> 8"),
                            (["--time", "5"], "budget seconds: (not set) -> 5.0")):
        code, err = cli("--resume", *extra)
        assert code == 2 and "different render" in err and expected in err, err
    (tmp_path / "lamp.xml").write_text(LAMP.format(radiance="7, 6, 6"))
    code, err = cli("--resume")
    assert code == 2 and f"file {tmp_path / 'lamp.xml'} changed" in err, err
    (tmp_path / "lamp.xml").write_text(LAMP.format(radiance="6, 6, 6"))
    shutil.copy(MESHES / "icosphere.ply", tmp_path / "meshes" / "prism.ply")
    code, err = cli("--resume")
    assert code == 2 and f"file {tmp_path / 'meshes' / 'prism.ply'} changed" in err, err
    shutil.copy(MESHES / "prism.ply", tmp_path / "meshes" / "prism.ply")

    code, err = cli("--resume")
    assert code == 0, err
    assert not os.path.exists(path_for(out))
    full = render(scene, spp=8)
    ch = read_exr(out)
    assert np.array_equal(np.stack([ch[c] for c in "RGB"], -1), full.image.astype(np.float32))
    code, err = cli("--resume")
    assert code == 2 and "no checkpoint" in err


def test03_budgeted_render_states_its_errors_in_the_log_and_the_exr(tmp_path, capsys):
    from gptrace.readers.exr import read_exr_metadata
    xml = write_scene(tmp_path)
    out = tmp_path / "out.exr"
    assert main(["render", str(xml), "-o", str(out), "--no-png", "--target-error", "0.2",
                 "--bad-samples-layer"]) == 0
    err = capsys.readouterr().err
    assert "error " in err and "/0.2" in err and "target error 0.2 reached" in err
    meta = read_exr_metadata(out)
    assert max(meta["rel_stderr_mean"], meta["rel_stderr_median_pixel"]) <= 0.2
    assert abs(meta["target_error"] - 0.2) < 1e-6 and meta["bad_samples"] == 0
    ch = read_exr(out)
    assert all(not ch[f"bad.{k}"].any() for k in ("NaN", "Inf", "negative"))
    assert not os.path.exists(path_for(out))



class Clock:
    """Seconds that pass only when told to."""

    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


class SlowWrites:
    """A checkpoint whose writes take ``cost`` seconds of ``clock`` and are recorded."""

    def __init__(self, clock, cost):
        self.clock, self.cost, self.written = clock, cost, []

    def write(self, arrays, state):
        self.clock.t += self.cost
        self.written.append(state["n"])


def test04_writes_take_at_most_their_share_and_the_end_is_always_written():
    """With writes of 1 s and passes of 0.25 s, the first pass is written, then the first
    pass merged (1 - WRITE_SHARE) / WRITE_SHARE s or more after a write ends; flush
    writes the last merged pass, once."""
    clock = Clock()
    ck = SlowWrites(clock, 1.0)
    schedule = Schedule(ck, clock)
    for n in range(1, 501):
        clock.t += 0.25
        schedule.merged(lambda n=n: ({}, {"n": n}))
    gap = (1 - WRITE_SHARE) / WRITE_SHARE   # seconds between writes: 19 write times
    assert ck.written[0] == 1
    assert all(b - a == math.ceil(gap / 0.25) for a, b in zip(ck.written, ck.written[1:]))
    writes = len(ck.written)
    assert writes * 1.0 <= WRITE_SHARE * clock.t + 1.0
    schedule.flush()
    assert ck.written[-1] == 500 and len(ck.written) == writes + (ck.written[-2] != 500)
    schedule.flush()
    assert len(ck.written) == writes + (ck.written[-2] != 500)


def test05_an_error_mid_render_keeps_every_merged_pass(tmp_path, monkeypatch):
    """A failure while tracing pass 4 (after passes the schedule did not write) leaves a
    checkpoint of the three merged passes, from which the render resumes to the
    uninterrupted image, bit for bit."""
    from gptrace.render import loop

    xml = write_scene(tmp_path)
    source = read_scene(xml)
    scene = load_dict(source.scene, source=str(xml))
    ref = render(scene, spp=8, seed=5)
    ck = Checkpoint(tmp_path / "out.exr.checkpoint", fingerprint(source))
    monkeypatch.setattr(Schedule, "__init__", _never_between(Schedule.__init__))
    trace = loop.LocalPasses.next_done
    count = itertools.count(1)

    def failing(self):
        if next(count) == 4:
            raise RuntimeError("pass 4 failed")
        return trace(self)

    monkeypatch.setattr(loop.LocalPasses, "next_done", failing)
    try:
        render(scene, spp=8, seed=5, checkpoint=ck)
    except RuntimeError as e:
        assert "pass 4" in str(e)
    else:
        raise AssertionError("the render did not fail")
    assert passes_in(ck.path) == 3
    monkeypatch.setattr(loop.LocalPasses, "next_done", trace)
    resumed = render(scene, spp=8, seed=5, checkpoint=ck, resume=True)
    assert resumed.resumed_passes == 3
    assert np.array_equal(resumed.image, ref.image)
    assert np.array_equal(resumed.stderr, ref.stderr, equal_nan=True)


def _never_between(init):
    """Schedule.__init__ with a share of 0: after its first write, the schedule writes
    only when flushed."""
    def patched(self, checkpoint, clock, share=WRITE_SHARE):
        init(self, checkpoint, clock, 1e-12)
    return patched

if __name__ == "__main__":   # run_render's subprocess
    halt, *argv = sys.argv[1:]
    if halt:
        kill_at(halt)
    sys.exit(main(["render", *argv]))
