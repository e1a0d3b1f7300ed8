"""What the tests of the teaching ladder of integrators share: closed-form checks,
agreement in expectation (gptrace against itself), ``path``'s parameters, hidden
emitters, and gptrace's and Mitsuba's integrators on the same rays."""
import numpy as np
import pytest

from gptrace.backend import Float, dr
from gptrace.core.ray import Ray
from gptrace.core.transform import rotate, scale, translate
from gptrace.errors import SceneError
from gptrace.integrators.common import UINT32_MAX
from gptrace.loader import load_dict, load_plugin
from gptrace.render import render
from gptrace.scenes import HERE
from gptrace.validation import analytic
from gptrace.validation.compare import one_sample
from gptrace.validation.harness import GptraceSide, render_passes
from gptrace.validation.validate import validate
from gptrace.validation.suite import SCENES

from ..adapters import array3

ICOSPHERE = str(HERE / "validation" / "meshes" / "icosphere.obj")

#: Every kind of shape, for gptrace and Mitsuba on the same rays: analytic (sphere,
#: disk) and meshes (rectangle, cube, two obj, so that triangle indices within a mesh
#: differ from those of the scene's merged triangle buffer).
SHAPES = {
    "ball": {"type": "sphere", "center": [0.3, 0.2, 0.0], "radius": 0.4},
    "coaster": {"type": "disk", "to_world": translate([-0.5, 0.0, 0.4]) @ scale(0.5)},
    "floor": {"type": "rectangle",
              "to_world": translate([0, -0.5, 0]) @ rotate([1, 0, 0], -90)},
    "block": {"type": "cube", "to_world": translate([-0.5, 0.1, -0.5]) @ scale(0.2)},
    "gem": {"type": "obj", "filename": ICOSPHERE,
            "to_world": translate([0.5, 0.3, -0.6]) @ scale(0.3)},
    "gem2": {"type": "obj", "filename": ICOSPHERE, "face_normals": True,
             "to_world": translate([-0.1, 0.6, 0.5]) @ scale(0.25)},
}


def assert_closed_form(integrator: dict, scene, expected, passes: int = 8, spp: int = 8):
    """``integrator`` renders ``scene`` (a dict) with pixel expectations ``expected``:
    a one-sample t-test of every pixel over the passes (``compare.one_sample``)."""
    side = GptraceSide(scene, integrator=integrator)
    p = render_passes(side, passes=passes, spp=spp, seed=0)
    ok, rejected, max_t, rel = one_sample(p.images, expected)
    assert ok, f"{rejected} block(s) rejected, max|t| {max_t:.2f}, mean off by {rel:+.3%}"


def assert_check(integrator: dict, check: str, **kw):
    """:func:`assert_closed_form` on ``analytic.CHECKS[check]``, with its ``max_depth``."""
    scene, expected, max_depth = analytic.CHECKS[check]()
    assert_closed_form(dict(integrator, max_depth=max_depth), scene, expected, **kw)


def assert_agrees(scene, integrator: dict, ref_integrator: dict, res: int = 16,
                  spp: int = 16, passes: int = 8, **params):
    """``scene`` (a validation scene's file name, or a scene dict) renders to the same
    image in expectation with ``integrator`` and ``ref_integrator``: gptrace against
    itself, disjoint seeds."""
    scene = str(SCENES / scene) if isinstance(scene, str) else scene
    v = validate(scene, integrator=integrator, ref_integrator=ref_integrator,
                 renderer="gptrace", reference="gptrace", params=params, res=res, spp=spp,
                 passes=passes)
    c = v.comparison
    assert v.passed, f"p={c.p_value:.3g}, rel.diff {c.rel_diff:+.3%} ± {c.rel_ci99:.3%}"


def sample_both(mi, ours, theirs, o, d):
    """The integrators of the gptrace scene ``ours`` and of the Mitsuba scene ``theirs``
    on the rays (o, d): (ours, theirs), each the tuple ``sample`` returns (Mitsuba's
    with its AOVs; gptrace's ``sample_aovs`` where the integrator has it)."""
    n = len(o)
    ray = Ray(array3(o), array3(d), dr.full(Float, dr.inf, n))
    integrator = ours.integrator
    ours_out = (integrator.sample_aovs if hasattr(integrator, "sample_aovs")
                else integrator.sample)(ours, None, ray)
    sampler = mi.load_dict({"type": "independent"})
    sampler.seed(0, n)
    ref = theirs.integrator().sample(theirs, sampler, mi.RayDifferential3f(
        mi.Point3f(*np.float32(o).T), mi.Vector3f(*np.float32(d).T)))
    return ours_out, ref


def assert_hides_emitters(integrator: str, spp: int = 256, tol: float = 0.04):
    """Hidden emitters: the environment seen directly is black (0 exactly) and the
    sphere it lights keeps its radiance, the albedo 0.6 (the mean of the 4 x 4 pixels at
    the centre, within ``tol``: the default is 4 standard errors of the noisiest
    estimator, the random walk); from inside an emitting sphere nothing is hit."""
    scene, expected, _ = analytic.furnace_sphere(res=16)
    scene = dict(scene, integrator={"type": integrator, "hide_emitters": True},
                 sensor=dict(scene["sensor"], fov=60))  # the environment in the corners
    img = render(load_dict(scene), spp=spp).image
    assert np.all(img[0, 0] == 0)
    assert abs(img[6:10, 6:10].mean() - expected[8, 8, 0]) < tol, img[6:10, 6:10].mean()
    shell, _, _ = analytic.closed_furnace(res=8)
    shell = dict(shell, integrator={"type": integrator, "hide_emitters": True})
    assert np.all(render(load_dict(shell), spp=4).image == 0)


def assert_path_parameters(name: str):
    """``path``'s parameters but ``mis``, with Mitsuba's defaults, meaning and errors:
    ``max_depth`` -1 (unbounded), ``rr_depth`` 5, ``hide_emitters`` false."""
    def make(**params):
        return load_plugin({"type": name, **params})

    p = make()
    assert (p.max_depth, p.rr_depth, p.hide_emitters) == (UINT32_MAX, 5, False)
    p = make(max_depth=3, rr_depth=1, hide_emitters=True)
    assert (p.max_depth, p.rr_depth, p.hide_emitters) == (3, 1, True)
    with pytest.raises(SceneError, match="max_depth must be -1"):
        make(max_depth=-2)
    with pytest.raises(SceneError, match="rr_depth must be >= 1"):
        make(rr_depth=0)
    with pytest.raises(SceneError, match="unsupported parameter.*'mis'"):
        make(mis="power")
