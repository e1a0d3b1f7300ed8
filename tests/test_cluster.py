"""Rendering on a Dask LocalCluster of 2 worker processes: bit-identical to one process
(scene files shipped, or read from a shared file system), in agreement with Mitsuba, and
complete and correct when a worker is killed mid-render."""
import os
import shutil
import signal

import numpy as np
import pytest

pytest.importorskip("distributed")

from gptrace.render import cluster  # noqa: E402
from gptrace.loader import load_dict  # noqa: E402
from gptrace.render import render  # noqa: E402
from gptrace.scene_files import read_scene  # noqa: E402

from .small_scene import MESHES, write_scene  # noqa: E402

PLAN = dict(spp=12, max_lanes=16 * 16 * 2)    # six passes of 2 spp at 16x16


@pytest.fixture(scope="module")
def client():
    with cluster.connect("local:2") as (c, threads):
        c.threads = threads
        yield c


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """The scene's files, the scene loaded here, and its single-process render."""
    xml = write_scene(tmp_path_factory.mktemp("scene"))
    source = read_scene(xml)
    scene = load_dict(source.scene, source=str(xml))
    return xml, source, scene, render(scene, seed=5, **PLAN)


def on_cluster(client, scene, source, shared_fs=False, progress=None):
    pkg = cluster.package(source, shared_fs=shared_fs, threads=client.threads)
    return render(scene, seed=5, progress=progress,
                  executor=cluster.ClusterPasses(client, pkg), **PLAN)


def assert_same(a, b):
    assert a.pass_spp == b.pass_spp
    assert np.array_equal(a.image, b.image) and np.array_equal(a.stderr, b.stderr)


def test01_shipped_scene_files_bit_identical_to_one_process(client, scene):
    """The workers render from the files' bytes as packaged: a file changed on the client
    afterwards does not reach them. The passes run on the cluster's workers (which of
    the two takes each is the scheduler's choice and does not change the image)."""
    from distributed import get_task_stream
    xml, source, loaded, reference = scene
    pkg = cluster.package(source, threads=client.threads)
    mesh = xml.parent / "meshes" / "prism.ply"
    shutil.copy(MESHES / "icosphere.ply", mesh)
    try:
        with get_task_stream(client) as ts:
            result = render(loaded, seed=5, executor=cluster.ClusterPasses(client, pkg),
                            **PLAN)
    finally:
        shutil.copy(MESHES / "prism.ply", mesh)
    assert_same(result, reference)
    workers = {t["worker"] for t in ts.data if str(t["key"]).startswith("gptrace-pass")}
    assert workers and workers <= set(client.scheduler_info()["workers"])


def test02_shared_file_system_bit_identical_and_checked(client, scene):
    """Workers read the files themselves, and refuse files whose digests differ from
    those the client read (checked when a worker first loads the scene)."""
    xml, source, loaded, reference = scene
    assert_same(on_cluster(client, loaded, source, shared_fs=True), reference)
    lamp = xml.parent / "lamp.xml"
    pkg = cluster.package(read_scene(xml, res="16"), shared_fs=True, threads=client.threads)
    lamp.write_text(lamp.read_text() + " ")
    try:
        with pytest.raises(RuntimeError, match="reads other scene files"):
            render(loaded, seed=5, executor=cluster.ClusterPasses(client, pkg, retries=0),
                   **PLAN)
    finally:
        lamp.write_text(lamp.read_text()[:-1])


class ClusterSide:
    """The validation harness's gptrace side, each pass rendered on the cluster."""

    name = "gptrace"

    def __init__(self, client, scene):
        xml, self.source, self.scene, _ = scene
        self.client, self.size = client, tuple(self.scene.film.size)

    def render(self, spp, seed):
        pkg = cluster.package(self.source, threads=self.client.threads)
        return render(self.scene, spp=spp, seed=seed, min_passes=2,
                      executor=cluster.ClusterPasses(self.client, pkg)).image


def test03_cluster_render_passes_validation_against_mitsuba(client, scene, mi):
    from gptrace.validation.harness import MitsubaSide
    from gptrace.validation.validate import validate
    xml = str(scene[0])
    v = validate(xml, sides=(ClusterSide(client, scene), MitsubaSide(xml)), spp=4, passes=8)
    assert v.passed, v.comparison.summary()


def test04_worker_killed_mid_render_still_gives_the_same_image(client, scene):
    """At the first merged pass, SIGKILL a worker that is tracing a pass, or else (when
    the small passes are all traced by then) one that holds traced passes not merged yet
    or the scene package: what it held is computed again, and the image is unchanged."""
    xml, source, loaded, reference = scene
    killed = []

    def ours(keys):
        return any(str(k).startswith("gptrace-") for k in keys)

    def kill_a_busy_worker(done, total, elapsed):
        if killed:
            return
        busy = [w for w, keys in client.processing().items() if ours(keys)] or \
            [w for w, keys in client.has_what().items() if ours(keys)]
        assert busy, (client.processing(), client.has_what())
        pid = client.run(os.getpid, workers=busy[:1])
        killed.extend(pid.values())
        os.kill(killed[0], signal.SIGKILL)

    assert_same(on_cluster(client, loaded, source, progress=kill_a_busy_worker), reference)
    assert len(killed) == 1
