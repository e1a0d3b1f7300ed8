"""End-to-end renders: analytic expectations, determinism, and agreement with Mitsuba."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from gptrace.loader import load, load_dict, load_plugin
from gptrace.render import plan_passes, render
from gptrace.scenes import default_scene_path
from gptrace.validation.stats import welch_t, t_sf2


def closed_sphere(max_depth, rr_depth=5):
    """Camera inside a sphere that emits radiance 1 inwards and reflects with albedo 0.5:
    a path of N segments sees Σ_{k<N} 0.5^k (Mitsuba's max_depth test scene)."""
    return {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": max_depth, "rr_depth": rr_depth},
        "sensor": {"type": "perspective", "fov": 60,
                   "film": {"type": "hdrfilm", "width": 8, "height": 8,
                            "rfilter": {"type": "box"}},
                   "sampler": {"type": "independent", "sample_count": 64}},
        "sphere": {"type": "sphere", "radius": 2.0, "flip_normals": True,
                   "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": 0.5}},
                   "emitter": {"type": "area", "radiance": {"type": "rgb", "value": 1.0}}},
    }


@pytest.mark.parametrize("max_depth,expected", [(1, 1.0), (2, 1.5), (3, 1.75), (-1, 2.0)])
def test01_max_depth_counts_segments(max_depth, expected):
    img = render(load_dict(closed_sphere(max_depth))).image
    assert abs(img.mean() - expected) < 0.01 * expected


def test02_rr_depth_keeps_expectation():
    img = render(load_dict(closed_sphere(-1, rr_depth=1)), spp=256).image
    assert abs(img.mean() - 2.0) < 0.02


def test03_white_furnace_convex_object():
    """A diffuse sphere of albedo a under a uniform environment of radiance 1 has radiance
    exactly a everywhere (no interreflection on a convex shape); the background is 1."""
    scene = {
        "type": "scene",
        "sensor": {"type": "perspective", "fov": 30,
                   "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 5],
                                         [0, 0, 0, 1.0]]),
                   "film": {"type": "hdrfilm", "width": 16, "height": 16,
                            "rfilter": {"type": "box"}}},
        "env": {"type": "constant", "radiance": {"type": "rgb", "value": 1.0}},
        "ball": {"type": "sphere", "bsdf": {"type": "diffuse",
                                             "reflectance": {"type": "rgb", "value": 0.7}}},
    }
    img = render(load_dict(scene), spp=256).image[..., 0]
    assert abs(img[8, 8] - 0.7) < 0.03 and abs(img[0, 0] - 1.0) < 1e-6
    scene["integrator"] = {"type": "path", "hide_emitters": True}
    img = render(load_dict(scene), spp=16).image[..., 0]
    assert img[0, 0] == 0.0 and img[8, 8] > 0.5


def test04_same_seed_bit_identical_new_seed_independent():
    scene = load(None, res=16, spp=8)
    a, b, c = (render(scene, seed=s).image for s in (5, 5, 6))
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test04b_distinct_seeds_are_uncorrelated():
    """Differences of independent renders are uncorrelated: the rank correlation of
    a - b and c - d has mean 0 and standard deviation about 1/sqrt(pixels) when the four
    seeds give independent images. (Ranks, because a few partly covered pixels at the
    light's edge have most of the variance and would dominate a Pearson correlation.)"""
    scene = load(None, res=48, spp=4)
    a, b, c, d = (render(scene, seed=s, min_passes=1).image[..., 1].ravel() for s in range(4))
    rank = lambda x: np.argsort(np.argsort(x))
    r = np.corrcoef(rank(a - b), rank(c - d))[0, 1]
    assert abs(r) < 4 / np.sqrt(a.size)


def test05_passes_bounded_and_complete():
    assert plan_passes(100, 100, 64, max_lanes=100 * 100 * 16) == [16] * 4
    assert sum(plan_passes(7, 5, 13, max_lanes=35 * 4)) == 13
    assert max(plan_passes(7, 5, 13, max_lanes=35 * 4)) <= 4
    r = render(load(None, res=8, spp=10), max_lanes=64 * 3)
    assert r.spp == 10 and r.passes >= 4 and np.all(np.isfinite(r.stderr))


def test06_cornell_box_mean_agrees_with_mitsuba(mi):
    """The image mean of the built-in Cornell box lies within the Monte Carlo confidence
    interval of Mitsuba's, from independent replicates on both sides."""
    res, spp, reps = 48, 32, 6
    scene = load(None, res=res)
    scene.film.rfilter = load_plugin({"type": "box"})
    ours = [render(scene, spp=spp, seed=s).image.mean(axis=(0, 1)) for s in range(reps)]
    ref_scene = mi.cornell_box()
    ref_scene["sensor"]["film"].update(width=res, height=res, rfilter={"type": "box"})
    ref = mi.load_dict(ref_scene)
    theirs = [np.array(mi.render(ref, spp=spp, seed=s)).mean(axis=(0, 1)) for s in range(reps)]
    ours, theirs = np.array(ours), np.array(theirs)
    t, dof = welch_t(ours.mean(0), ours.var(0, ddof=1), reps,
                     theirs.mean(0), theirs.var(0, ddof=1), reps)
    p = min(t_sf2(float(ti), float(di)) for ti, di in zip(t, dof))
    assert p * 3 > 1e-3, (ours.mean(0), theirs.mean(0), t)


def test07_renderer_never_imports_mitsuba():
    code = textwrap.dedent("""
        import sys, gptrace
        from gptrace.loader import load
        from gptrace.render import render
        render(load(None, res=8, spp=4))
        assert "mitsuba" not in sys.modules, "mitsuba was imported"
        assert "distributed" not in sys.modules, "dask was imported"
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0 and "ok" in out.stdout, out.stderr


def test08_mitsuba_dict_equals_builtin_xml(mi):
    """``mitsuba.cornell_box()`` (with Mitsuba's own Transform objects) and the shipped XML
    describe the same scene: camera, film, geometry, materials and emitters agree."""
    a = load_dict(mi.cornell_box())
    b = load(default_scene_path())
    assert np.allclose(a.camera.to_world, b.camera.to_world, atol=1e-6)
    assert (a.camera.fov_x, a.film.size, a.sampler.sample_count) == \
        (b.camera.fov_x, b.film.size, b.sampler.sample_count)
    assert a.integrator.max_depth == b.integrator.max_depth == 8
    assert len(a.shapes.shapes) == len(b.shapes.shapes) == 8
    for sa, sb in zip(a.shapes.shapes, b.shapes.shapes):
        assert np.allclose(sa.data.positions, sb.data.positions, atol=1e-6)
    for ma, mb in zip(a.bsdfs.bsdfs, b.bsdfs.bsdfs):
        assert np.allclose(ma.reflectance.constant, mb.reflectance.constant)
    assert np.allclose(a.emitters.emitters[0].radiance.constant,
                       b.emitters.emitters[0].radiance.constant)


# -- passes as the unit of work: bad samples, budgets, merge order -------------------------

def flat_scene(res=8):
    """A camera, a box-filtered film and nothing else: integrators below do the work."""
    return load_dict({"type": "scene", "sensor": {
        "type": "perspective", "film": {"type": "hdrfilm", "width": res, "height": res,
                                        "rfilter": {"type": "box"}}}})


class Planted:
    """Radiance 1 everywhere but for ``plants``: {(pixel, sample within the pass): RGB}."""

    def __init__(self, plants, spp):
        self.plants, self.spp = plants, spp

    def sample(self, scene, sampler, ray, active=True):
        from gptrace.backend import Array3f, Bool, UInt32, dr
        lane = dr.arange(UInt32, dr.width(ray.o.x))
        L = Array3f(1.0)
        for (pixel, k), rgb in self.plants.items():
            L = dr.select(lane == pixel * self.spp + k, Array3f(*rgb), L)
        return L, Bool(True)


def test09_bad_samples_are_zeroed_counted_and_located():
    """NaN, Inf and negative samples become 0 (keeping their filter weight), counted per
    pixel by kind, a sample counting once under its first kind."""
    nan, inf = float("nan"), float("inf")
    plants = {(5, 0): (nan, 1, 1), (9, 1): (1, inf, 1), (9, 2): (1, 1, -0.5),
              (20, 3): (nan, 1, -2.0)}
    scene = flat_scene()
    scene.integrator = Planted(plants, 4)
    r = render(scene, spp=4, min_passes=1)
    assert r.bad_samples.shape == (3, 8, 8)
    assert r.bad_samples.sum(axis=(1, 2)).tolist() == [2, 1, 1] and r.bad_count == 4
    assert r.bad_pixels() == [(1, 1, 2), (5, 0, 1), (4, 2, 1)]
    expected = np.ones((8, 8, 3))
    for p, n in ((5, 1), (9, 2), (20, 1)):
        expected[p // 8, p % 8] = (4 - n) / 4
    assert np.array_equal(r.image, expected)


def test10_bad_samples_report_names_count_kinds_and_pixels(capsys):
    import sys
    from gptrace.cli import _report_bad_samples
    scene = flat_scene()
    scene.integrator = Planted({(3, 0): (float("nan"), 0, 0), (3, 1): (-1, 0, 0)}, 2)
    _report_bad_samples(render(scene, spp=2, min_passes=1), sys.stdout)
    out = capsys.readouterr().out
    assert "2 bad radiance samples (1 NaN, 1 negative)" in out and "(3, 0): 2" in out


def test11_target_error_stops_at_the_first_pass_below_it():
    """The render stops at the first merged pass after which both relative errors are at
    most the target; the recorded errors are those of the returned image."""
    from gptrace.render.budget import Budget
    scene = load(None, res=16)
    E = 0.08
    r = render(scene, budget=Budget(target_error=E))
    assert "target error" in r.stop_reason
    assert max(r.error_mean, r.error_median) <= E
    assert r.history[-1][2:] == [r.error_mean, r.error_median]
    assert all(max(h[2:]) > E for h in r.history[3:-1])   # judged from the 4th pass on
    assert r.passes >= 4 and r.spp == sum(r.pass_spp) == r.history[-1][0]


class Clock:
    """Seconds that advance only as lanes are traced: a deterministic time budget test."""

    def __init__(self, per_lane):
        self.t, self.per_lane = 0.0, per_lane

    def __call__(self):
        return self.t


class Timed:
    """Radiance 1, costing ``clock.per_lane`` seconds of ``clock`` per lane."""

    def __init__(self, clock):
        self.clock = clock

    def sample(self, scene, sampler, ray, active=True):
        from gptrace.backend import Array3f, Bool, Float, dr
        n = dr.width(ray.o.x)
        self.clock.t += self.clock.per_lane * n
        return Array3f(dr.full(Float, 1.0, n)), Bool(True)


def test12_time_budget_ends_within_half_a_sample_of_it():
    """Passes are sized from the measured rate to fill the budget: the render stops once
    less than half a sample per pixel would still fit, and never overshoots by more than
    that, and it has at least min_passes passes."""
    from gptrace.render.budget import Budget
    scene = flat_scene(16)
    clock = Clock(per_lane=1e-6)
    scene.integrator = Timed(clock)
    per_spp = 256 * 1e-6
    r = render(scene, budget=Budget(seconds=0.1), clock=clock)
    assert "time budget" in r.stop_reason and r.passes >= 4
    assert abs(r.seconds - 0.1) <= 0.5 * per_spp + 1e-12, (r.seconds, r.pass_spp)
    assert r.spp == round(r.seconds / per_spp) and r.pass_spp[:3] == [1, 1, 2]


class Shuffled:
    """An executor that keeps three passes in flight and finishes them newest first."""

    window = 3

    def __init__(self, scene):
        from gptrace.render import trace_pass
        self.scene, self.trace, self.queue = scene, trace_pass, []

    def submit(self, spec):
        self.queue.append(spec)

    def next_done(self):
        return self.trace(self.scene, self.queue.pop())

    def cancel(self):
        self.queue.clear()


def test13_merge_order_not_completion_order_decides_the_image():
    scene = load(None, res=16)
    a = render(scene, spp=12, seed=7, max_lanes=256 * 2)
    b = render(scene, spp=12, seed=7, max_lanes=256 * 2, executor=Shuffled(scene))
    assert a.pass_spp == b.pass_spp == [2] * 6
    assert np.array_equal(a.image, b.image) and np.array_equal(a.stderr, b.stderr)


@pytest.mark.parametrize("rfilter", ["gaussian", "box"])
def test14_no_kernel_compiles_after_the_first_pass(rfilter):
    """Every pass after the first launches only kernels the first one compiled: nothing
    that changes from pass to pass (seed, sample offset, pass size) is compiled in. The
    scene has a mesh, analytic shapes through their BVH and a sphere light; the passes
    have 2 and 1 spp (at 1 spp a pass has as many lanes as the film has pixels)."""
    from gptrace.backend import dr

    spheres = {f"s{k}": {"type": "sphere", "center": [0.4 * (k % 4) - 0.6, 0.4 * (k // 4) - 0.4,
                                                      0.0], "radius": 0.15} for k in range(10)}
    spheres["s0"]["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": 5.0}}
    scene = load_dict({
        "type": "scene", "integrator": {"type": "path", "max_depth": 3},
        "sensor": {"type": "perspective", "fov": 50,
                   "to_world": np.array([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 3],
                                         [0, 0, 0, 1.0]]),
                   "film": {"type": "hdrfilm", "width": 16, "height": 16,
                            "rfilter": {"type": rfilter}}},
        "env": {"type": "constant", "radiance": {"type": "rgb", "value": 0.3}},
        "floor": {"type": "rectangle", "to_world": np.diag([2.0, 2.0, 1.0, 1.0]) @ np.array(
            [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -0.3], [0, 0, 0, 1.0]])},
        **spheres})
    launched = []
    flag = dr.flag(dr.JitFlag.KernelHistory)
    dr.set_flag(dr.JitFlag.KernelHistory, True)
    try:
        dr.kernel_history()
        r = render(scene, spp=5, seed=3, max_lanes=256 * 2, progress=lambda *_: launched.append(
            {k["hash"] for k in dr.kernel_history((dr.KernelType.JIT,))}))
    finally:
        dr.set_flag(dr.JitFlag.KernelHistory, flag)
    assert r.pass_spp == [2, 1, 1, 1] and len(launched) == 4 and launched[0]
    assert all(later <= launched[0] for later in launched[1:]), \
        [len(later - launched[0]) for later in launched[1:]]


def test15_frozen_passes_replay_bit_identical_to_traced_ones():
    """A pass replayed from a recording (dr.freeze) equals the same pass traced in
    Python, bit for bit, for every pass of a plan with two pass sizes: the sample offset
    and the seed are inputs of the recording, not constants in it (each pass has its own
    samples), and so is the scene state (a changed setting is traced again)."""
    from gptrace.render import loop as R
    from gptrace.backend import dr

    scene = load(None, res=16)
    specs = [R.PassSpec(k, 3 + k // 2, n, o)
             for k, (n, o) in enumerate([(2, 0), (1, 2), (1, 3), (1, 4)])]
    frozen = [R.trace_pass(scene, s) for s in specs * 2]
    traced = [R.trace_pass(scene, s, freeze=False) for s in specs]
    for f, t in zip(frozen, traced * 2):
        assert np.array_equal(f.buffers, t.buffers) and np.array_equal(f.bad, t.bad)
    assert not np.array_equal(traced[2].buffers, traced[3].buffers)
    fn = R._frozen._scenes[id(scene)].fn
    assert fn.n_recordings == 2     # one recording per pass size (the first pass is traced),
    #                                 whatever the seed
    scene.integrator.max_depth = 1   # a setting changed: traced again, not replayed
    spec = specs[2]
    again = R.trace_pass(scene, spec)
    assert np.array_equal(again.buffers, R.trace_pass(scene, spec, freeze=False).buffers)
    assert not np.array_equal(again.buffers, traced[2].buffers) and fn.n_recordings == 3
    # Two kernels a pass: the paths, then the film's sums with the bad-sample counts.
    flag = dr.flag(dr.JitFlag.KernelHistory)
    dr.set_flag(dr.JitFlag.KernelHistory, True)
    try:
        dr.kernel_history()
        R.trace_pass(scene, spec)
        jit = dr.kernel_history((dr.KernelType.JIT,))
    finally:
        dr.set_flag(dr.JitFlag.KernelHistory, flag)
    assert len(jit) == 2, [k["operation_count"] for k in jit]


def test16_the_callers_budget_and_checkpoint_are_inputs(tmp_path):
    """render() changes neither the Budget nor the Checkpoint it is given: the spp cap and
    what the budget saw are the render's own (``budget_progress``), and the checkpoint it
    wrote, fingerprinted with the render's parameters, is the result's."""
    import dataclasses

    from gptrace.render import DEFAULT_MAX_LANES
    from gptrace.render.budget import Budget
    from gptrace.render.checkpoint import Checkpoint
    budget, fp = Budget(seconds=600.0), {"scene": "flat"}
    checkpoint = Checkpoint(tmp_path / "out.exr.checkpoint", dict(fp))
    seen = []
    r = render(flat_scene(), spp=3, seed=2, budget=budget, checkpoint=checkpoint,
               budget_progress=seen.append)
    assert budget == Budget(seconds=600.0) and checkpoint.fingerprint == fp
    assert r.spp == 3 and [s.spp for s in seen] == [h[0] for h in r.history]
    assert r.checkpoint is not checkpoint and r.checkpoint.path == checkpoint.path
    assert r.checkpoint.fingerprint == {
        **fp, "film": [8, 8], "seed": 2, "budget": {"spp": 3, "seconds": 600.0,
                                                   "target_error": None},
        "max_lanes": DEFAULT_MAX_LANES, "min_passes": 4}
    assert len(r.checkpoint.read()[1]["passes"]) == r.passes
    with pytest.raises(dataclasses.FrozenInstanceError):
        budget.spp = 3


GARBAGE_DURING_RECORDING = """
import gc
import gptrace.loader, gptrace.render
from gptrace.render import loop

garbage = []
traced = loop._frozen.trace

def collect_inside(scene, *args):
    # An earlier scene, held only by a reference cycle, becomes garbage, and automatic
    # collections run while this scene's pass is being recorded.
    if garbage:
        garbage.clear()
        gc.set_threshold(1, 1, 1)
        _ = [[] for _ in range(100)]
        gc.set_threshold(700, 10, 10)
    return traced(scene, *args)

loop._frozen.trace = collect_inside      # the recordings of scenes made from now on
a = gptrace.loader.load(None, spp=4)
for seed in range(2):
    gptrace.render.render(a, seed=seed)  # a: traced, then recorded
b = gptrace.loader.load(None, spp=4)
gptrace.render.render(b, seed=0)         # b: its first pass traced
cycle = [a]
cycle.append(cycle)
garbage.append(cycle)
del a, cycle
gptrace.render.render(b, seed=1, spp=8)  # b: recorded, a collected meanwhile
print("rendered")
"""


def test17_garbage_is_not_collected_inside_a_recording():
    """A collection inside a recording that frees an earlier scene's host-backed arrays
    would terminate the process (Dr.Jit cannot record their release): the collector is
    paused while a pass is recorded. Run in a subprocess, which such a failure kills."""
    out = subprocess.run([sys.executable, "-c", GARBAGE_DURING_RECORDING],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0 and "rendered" in out.stdout, out.stderr[-2000:]
