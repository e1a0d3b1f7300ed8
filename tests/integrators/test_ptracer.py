"""``ptracer``: what it needs pointwise against Mitsuba (an area emitter's ``sample_ray``
and ``sample_position``, the perspective and thin-lens cameras' and a batch's
``sample_direction``; the
other emitters' ``sample_ray`` in ``tests/lights/test_sample_ray.py``, BSDFs for
importance in ``test_ptracer_bsdfs.py``), splat passes as
deterministic as the others (same seed, resume, passes finished out of order, a cluster
of two worker processes), agreement with ``path`` in expectation and with Mitsuba's
``ptracer``, and what it refuses.
The suite's ``ptracer*`` scenes repeat the last two at larger sizes, with every kind of
emitter, glass and the thin lens (``tests/test_validation.py``)."""
import itertools

import numpy as np
import pytest

from gptrace.core.transform import rotate, scale, translate
from gptrace.loader import load_dict, load_file, load_plugin
from gptrace.render import Accumulator, PassSpec, plan_passes, render, trace_pass
from gptrace.render import loop
from gptrace.render.checkpoint import Checkpoint
from gptrace.validation.suite import SCENES

from ..adapters import array3, load_both, numpy3, uniform
from .ladder import assert_agrees

LAMP = {"type": "rectangle",
        "to_world": translate([0.2, 2.2, -0.3]) @ rotate([1, 0, 0], 70) @ scale(0.4),
        "emitter": {"type": "area", "radiance": {"type": "rgb", "value": [10, 5, 2]}}}
CAMERA = {"type": "perspective", "fov": 50,
          "to_world": np.array([[-1, 0, 0, 0.3], [0, 1, 0, 1.0], [0, 0, -1, 3.5],
                                [0, 0, 0, 1]], np.float64),
          "film": {"type": "hdrfilm", "width": 40, "height": 30}}


def rect_light(integrator: dict, res: int = 16):
    scene = load_file(SCENES / "rect-light.xml", res=res)
    scene.integrator = load_plugin(integrator, "integrator")
    return scene


def test01_area_sample_ray_and_position_equal_mitsubas(mi):
    """A point by area, then a cosine-weighted direction about the normal, weight
    π Le / pdf_A (Mitsuba's area.cpp), within float rounding, on a sphere (gptrace's
    rectangles are meshes, whose points are drawn triangle by triangle, not as
    Mitsuba's rectangle draws them); origins are gptrace's spawned rays', off the
    surface by RayEpsilon."""
    ours, theirs = load_both(mi, {"lamp": {"type": "sphere", "center": [0.2, 1.0, -0.3],
                                           "radius": 0.3, "emitter": LAMP["emitter"]}})
    n = 4096
    _, u_pos = uniform(n, 1)
    _, u_dir = uniform(n, 2)
    ray, w = ours.emitters.emitters[0].sample_ray(u_pos, u_dir)
    mray, mw = theirs.emitters()[0].sample_ray(0.0, 0.5, mi.Point2f(u_pos.x, u_pos.y),
                                               mi.Point2f(u_dir.x, u_dir.y))
    assert np.allclose(numpy3(ray.o), numpy3(mray.o), atol=1e-4)
    assert np.allclose(numpy3(ray.d), numpy3(mray.d), atol=2e-6)
    assert np.allclose(numpy3(w), numpy3(mw), rtol=1e-5)
    p, normal, w = ours.emitters.emitters[0].sample_position(u_pos)
    ps, mw = theirs.emitters()[0].sample_position(0.0, mi.Point2f(u_pos.x, u_pos.y))
    Le = np.array([10, 5, 2])
    assert np.allclose(numpy3(p), numpy3(ps.p), atol=1e-6)
    assert np.allclose(numpy3(normal), numpy3(ps.n), atol=1e-6)
    assert np.allclose(numpy3(w), np.asarray(mw)[:, None] * Le, rtol=1e-5)  # 1 / pdf_A


def test01b_point_sample_ray_equals_mitsubas(mi):
    """From the light's position, a uniform direction, weight 4π I (Mitsuba's
    point.cpp)."""
    ours, theirs = load_both(mi, {"light": {"type": "point", "position": [0.3, 1.0, -0.2],
                                            "intensity": {"type": "rgb",
                                                          "value": [3, 2, 1]}}})
    _, u_pos = uniform(1024, 1)
    _, u_dir = uniform(1024, 2)
    ray, w = ours.emitters.emitters[0].sample_ray(u_pos, u_dir)
    mray, mw = theirs.emitters()[0].sample_ray(0.0, 0.5, mi.Point2f(u_pos.x, u_pos.y),
                                               mi.Point2f(u_dir.x, u_dir.y))
    o, mo = (np.broadcast_to(numpy3(x), (1024, 3)) for x in (ray.o, mray.o))
    assert np.allclose(o, mo, atol=1e-7)
    assert np.allclose(numpy3(ray.d), numpy3(mray.d), atol=2e-6)
    w, mw = (np.broadcast_to(numpy3(x), (1024, 3)) for x in (w, mw))
    assert np.allclose(w, mw, rtol=1e-6)


LENS = {**CAMERA, "type": "thinlens", "aperture_radius": 0.15, "focus_distance": 2.5}
#: A batch of a pinhole, the thin lens and a pinhole facing another way, 20 x 20 each.
BATCH = {"type": "batch", "film": {"type": "hdrfilm", "width": 60, "height": 20},
         **{k: {key: v for key, v in c.items() if key != "film"} for k, c in (
             ("a", CAMERA), ("b", LENS),
             ("c", {**CAMERA, "to_world": np.array([[0, 0, -1, 3.0], [0, 1, 0, 1.0],
                                                    [1, 0, 0, 0.2], [0, 0, 0, 1]])}))}}


@pytest.mark.parametrize("camera", [CAMERA, LENS, BATCH],
                         ids=["perspective", "thinlens", "batch"])
def test02_camera_sample_direction_equals_mitsubas(mi, camera):
    """The image position (pixels), the direction to the camera point, its distance,
    density and We / d² of points in front of, beside and behind the camera, as
    Mitsuba's ``sample_direction`` gives them (its zero-density lanes: zero weight).
    The pinhole: density 1 (a delta); the thin lens: a point of the aperture by the
    sample (uniform), the image position where the line from it through the point meets
    the focal plane, and the pinhole's We / d² (its importance over the lens area, times
    that area over the density); the batch: one of the m sensors that see the point,
    picked by reservoir sampling on the sample's x, its image position in its strip,
    density over and weight times m / n."""
    ours, theirs = load_both(mi, {"camera": camera})
    rng = np.random.default_rng(3)
    pts = rng.uniform([-4, -3, -3], [4, 5, 2], (4096, 3))
    _, u = uniform(4096, 6)
    ds, pos, w = ours.camera.sample_direction(array3(pts), u)
    it = mi.Interaction3f()
    it.p = mi.Point3f(*np.float32(pts).T)
    mds, mw = theirs.sensors()[0].sample_direction(it, mi.Point2f(u.x, u.y))
    seen = np.asarray(mds.pdf) > 0
    assert np.array_equal(np.asarray(ds.pdf) > 0, seen) and 0.1 < seen.mean() < 0.95
    uv = np.stack([np.asarray(mds.uv.x), np.asarray(mds.uv.y)], 1)
    ours_uv = np.stack([np.asarray(pos.x), np.asarray(pos.y)], 1)
    assert np.allclose(ours_uv[seen], uv[seen], atol=2e-4)
    if camera is BATCH:
        assert (uv[seen, 0] > 40).any() and (uv[seen, 0] < 20).any()   # strips 0 and 2
    for a, b in ((numpy3(ds.p), numpy3(mds.p)), (numpy3(ds.d), numpy3(mds.d))):
        a, b = (np.broadcast_to(x, (len(pts), 3)) for x in (a, b))   # p: one lane each
        assert np.allclose(a[seen], b[seen], atol=2e-6)
    for a, b in ((ds.dist, mds.dist), (ds.pdf, mds.pdf)):
        a, b = (np.broadcast_to(np.asarray(x), len(pts)) for x in (a, b))
        assert np.allclose(a[seen], b[seen], rtol=1e-5)
    w, mw = np.asarray(w), numpy3(mw)[:, 0]   # a number a lane; Mitsuba: a grey colour
    assert np.allclose(w[seen], mw[seen], rtol=1e-5) and not w[~seen].any()


def test03_splat_passes_are_bit_identical_run_to_run_resumed_and_out_of_order(tmp_path):
    """Splats reach any pixel from any lane; their fixed-point sums do not depend on the
    order of the atomic adds, so a seed gives one image: rendered twice, resumed from a
    checkpoint of three passes, and merged in pass order from passes traced newest
    first (as a cluster's may finish), with a gaussian filter's footprint too."""
    for rfilter in ("box", "gaussian"):
        scene = rect_light({"type": "ptracer"})
        if rfilter == "gaussian":
            scene.film.rfilter = load_plugin({"type": "gaussian"}, "rfilter")
        a = render(scene, spp=12, seed=5, max_lanes=256 * 2)
        b = render(scene, spp=12, seed=5, max_lanes=256 * 2)
        assert a.pass_spp == [2] * 6 and np.array_equal(a.image, b.image)
        assert np.array_equal(a.stderr, b.stderr)
        assert a.image.mean() > 0.1

        plan = plan_passes(256, 1, 12, 256 * 2, 4)
        acc = Accumulator(scene.film, 1)
        traced = {}
        offsets = itertools.accumulate([0] + plan[:-1])
        for k, (spp, offset) in reversed(list(enumerate(zip(plan, offsets)))):
            traced[k] = trace_pass(scene, PassSpec(k, 5, spp, offset))
        for k in range(len(plan)):
            acc.add(traced[k])
        assert np.array_equal(acc.image(), a.image)

        ck = Checkpoint(tmp_path / f"{rfilter}.exr.checkpoint", {})
        trace, count = loop.LocalPasses.next_done, itertools.count(1)

        def failing(self):
            if next(count) == 4:
                raise RuntimeError("pass 4 failed")
            return trace(self)

        loop.LocalPasses.next_done = failing
        try:
            with pytest.raises(RuntimeError, match="pass 4"):
                render(scene, spp=12, seed=5, max_lanes=256 * 2, checkpoint=ck)
        finally:
            loop.LocalPasses.next_done = trace
        resumed = render(scene, spp=12, seed=5, max_lanes=256 * 2, checkpoint=ck,
                         resume=True)
        assert resumed.resumed_passes == 3
        assert np.array_equal(resumed.image, a.image)
        assert np.array_equal(resumed.stderr, a.stderr)


def test04_agrees_with_path():
    """The same expectation as ``path``: unbounded, up to 3 segments (one bounce), and
    under a point light."""
    assert_agrees("rect-light.xml", {"type": "ptracer"}, {"type": "path"}, spp=32)
    assert_agrees("rect-light.xml", {"type": "ptracer", "max_depth": 3},
                  {"type": "path", "max_depth": 3}, spp=32)
    assert_agrees("point-light.xml", {"type": "ptracer"}, {"type": "path"}, spp=32)


def test04b_agrees_with_path_under_a_rotated_envmap(tmp_path):
    """``ptracer-envmap.xml`` (no directionalarea light) with its map rotated: the light
    paths' disks normal to their rays, the same expectation as ``path`` (Mitsuba
    3.9.1's ptracer is 33% too bright here: docs/validation.md)."""
    xml = (SCENES / "ptracer-envmap.xml").read_text().replace(
        '<string name="filename" value="images/sky.exr"/>',
        f'<string name="filename" value="{SCENES / "images" / "sky.exr"}"/><transform '
        'name="to_world"><rotate x="1" angle="60"/><rotate y="1" angle="40"/></transform>')
    assert 'angle="60"' in xml
    (tmp_path / "scene.xml").write_text(xml)
    assert_agrees(str(tmp_path / "scene.xml"), {"type": "ptracer"}, {"type": "path"},
                  spp=32, darea=0)


@pytest.mark.parametrize("rfilter", ["box", "gaussian"])
def test05_agrees_with_mitsubas_ptracer(tmp_path, rfilter):
    """Against Mitsuba's ``ptracer`` on the same scene, with roulette from the start; the
    gaussian filter's splats normalised over their footprint as Mitsuba's image block
    does (the edge pixels, whose footprints leave the image, would differ otherwise)."""
    from gptrace.validation.validate import validate
    xml = (SCENES / "rect-light.xml").read_text().replace(
        '<rfilter type="box"/>', f'<rfilter type="{rfilter}"/>')
    (tmp_path / "scene.xml").write_text(xml)
    v = validate(str(tmp_path / "scene.xml"), integrator={"type": "ptracer", "rr_depth": 1},
                 res=16, spp=32, passes=8)
    c = v.comparison
    assert v.passed, f"p={c.p_value:.3g}, rel.diff {c.rel_diff:+.3%} ± {c.rel_ci99:.3%}"


def test06_max_depth_and_hidden_emitters():
    """max_depth 1 shows only the emitters the camera sees (the lamp, seen from below:
    some pixels, not all); hiding them leaves nothing; max_depth 0 renders black."""
    seen = render(rect_light({"type": "ptracer", "max_depth": 1}), spp=8).image
    assert 0 < (seen > 0).any(axis=2).mean() < 0.2
    for params in ({"max_depth": 1, "hide_emitters": True}, {"max_depth": 0}):
        assert not render(rect_light({"type": "ptracer", **params}), spp=4).image.any()


@pytest.mark.parametrize("camera", [CAMERA, LENS], ids=["perspective", "thinlens"])
def test06b_visible_environment_is_its_radiance(camera):
    """A constant environment seen directly (a sphere behind the camera gives the scene
    its bounds; a box filter, whose splats stay in their pixel): every pixel's
    expectation is the radiance, so the image mean of the environment's own light
    sample (drawn by direction from the camera, weighed per area of the far sphere) is
    0.7 within its noise (1.1% over seeds at 256 spp), on the edge rows and columns too;
    hidden, the image is black."""
    film = {"type": "hdrfilm", "width": 32, "height": 24, "rfilter": {"type": "box"}}
    scene = {"type": "scene", "camera": {**camera, "film": film},
             "env": {"type": "constant", "radiance": 0.7},
             "ball": {"type": "sphere", "center": [0.3, 1.0, 6.0], "radius": 0.5}}
    image = render(load_dict({**scene, "integrator": {"type": "ptracer"}}), spp=256).image
    assert abs(image.mean() / 0.7 - 1) < 0.025 and np.ptp(image.mean(axis=(0, 1))) < 1e-6
    edges = np.concatenate([image[[0, -1]].ravel(), image[:, [0, -1]].ravel()])
    assert abs(edges.mean() / 0.7 - 1) < 0.06
    hidden = load_dict({**scene, "integrator": {"type": "ptracer", "hide_emitters": True}})
    assert not render(hidden, spp=4).image.any()


@pytest.mark.parametrize("change,message", [
    (lambda d: d.update(camera={**{k: v for k, v in d["camera"].items() if k != "fov"},
                                "type": "orthographic"}), "no sample_direction"),
    (lambda d: d.update(camera={"type": "rectangle", "sensor": {
        "type": "irradiancemeter", "film": {"type": "hdrfilm", "width": 1, "height": 1}}}),
     "no sample_direction"),
    (lambda d: d["camera"].update(film={"type": "hdrfilm", "pixel_format": "rgba"}),
     "alpha"),
    (lambda d: d.update(fog={"type": "homogeneous", "id": "fog"},
                        box={"type": "cube", "interior": {"type": "ref", "id": "fog"}}),
     "media"),
    (lambda d: d["lamp"]["emitter"].update(radiance={"type": "checkerboard"}),
     "checkerboard texture"),
], ids=["orthographic", "irradiancemeter", "rgba", "medium", "checkerboard"])
def test07_refuses_what_it_does_not_handle(change, message):
    """Sensors without sample_direction (Mitsuba's orthographic has none either; its
    irradiancemeter's is wrong), films with alpha, media (which Mitsuba's ptracer
    ignores) and emission textures Mitsuba's ptracer cannot sample are refused by name
    (module docstring)."""
    scene = {"type": "scene", "integrator": {"type": "ptracer"},
             "camera": {**CAMERA, "film": {"type": "hdrfilm", "width": 8, "height": 8}},
             "lamp": {**LAMP, "emitter": dict(LAMP["emitter"])}}
    change(scene)
    with pytest.raises(ValueError, match=message):
        render(load_dict(scene), spp=1)


def test08_samples_per_pass_is_accepted_and_checked():
    assert load_plugin({"type": "ptracer", "samples_per_pass": 4}, "integrator").splats
    with pytest.raises(Exception, match="samples_per_pass"):
        load_plugin({"type": "ptracer", "samples_per_pass": 0}, "integrator")


def test09_cluster_render_is_bit_identical_to_one_process(tmp_path):
    """Splat passes on a Dask LocalCluster of 2 worker processes, merged in pass order:
    the image and its standard errors of one process, bit for bit."""
    pytest.importorskip("distributed")
    from gptrace.render import cluster
    from gptrace.scene_files import read_scene
    xml = tmp_path / "scene.xml"
    xml.write_text((SCENES / "rect-light.xml").read_text().replace(
        '<integrator type="path">', '<integrator type="ptracer">'))
    source = read_scene(xml, res="16")
    scene = load_dict(source.scene, source=str(xml))
    plan = dict(spp=12, seed=5, max_lanes=16 * 16 * 2)
    local = render(scene, **plan)
    with cluster.connect("local:2") as (client, threads):
        pkg = cluster.package(source, threads=threads)
        remote = render(scene, executor=cluster.ClusterPasses(client, pkg), **plan)
    assert local.pass_spp == remote.pass_spp == [2] * 6
    assert np.array_equal(local.image, remote.image)
    assert np.array_equal(local.stderr, remote.stderr)
