"""The scenes and scripts of docs/mitsuba-findings.md: every scene loads in gptrace and in
Mitsuba, every script compiles, and the cheapest findings still hold in the installed
Mitsuba (where one fails, Mitsuba has changed and the page must be rerun)."""
import py_compile

import numpy as np
import pytest

import gptrace.loader
import gptrace.render
from gptrace.scenes import HERE

FINDINGS = HERE / "findings"
SCENES = sorted(FINDINGS.glob("*.xml"))
SCRIPTS = sorted(FINDINGS.glob("*.py"))


def test01_every_finding_has_a_script():
    """Each scene has its script (the page's command), and there is something to test."""
    assert len(SCENES) >= 6 and len(SCRIPTS) >= 12
    assert {s.stem for s in SCENES} <= {s.stem for s in SCRIPTS}


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.name)
def test02_scenes_load_in_both(mi, path):
    """gptrace's loader and Mitsuba's take every shipped scene as it stands."""
    assert gptrace.loader.load_file(path).sensors
    assert mi.load_file(str(path)).sensors()


@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: p.name)
def test03_scripts_compile(path, tmp_path):
    py_compile.compile(str(path), cfile=str(tmp_path / "x.pyc"), doraise=True)


def test04_direct_counts_a_delta_light_per_emitter_sample(mi):
    """direct-delta-emitter-samples.xml: radiance 0.5 everywhere whatever emitter_samples
    is; Mitsuba 3.9.1 renders 0.5 n (exactly: a directional light on a diffuse plane),
    gptrace 0.5."""
    path = FINDINGS / "direct-delta-emitter-samples.xml"
    for n in (1, 3):
        theirs = np.asarray(mi.render(mi.load_file(str(path), emitter_samples=str(n)), seed=0))
        ours = gptrace.render.render(gptrace.loader.load_file(path, emitter_samples=n), seed=0)
        assert np.allclose(theirs, 0.5 * n, rtol=1e-5)
        assert np.allclose(np.asarray(ours.image), 0.5, rtol=1e-5)


def test05_blendbsdf_delta_sample(mi):
    """blendbsdf-delta-lobe.xml's BSDF at normal incidence, the sample that picks the
    mirror: weight 1 and density 0.5 are right; Mitsuba 3.9.1 reports 0.5 + 0.5 / pi and
    (0.5 + 0.25 / pi) / that, the diffuse lobe's density and value at the mirror
    direction added."""
    bsdf = mi.load_file(str(FINDINGS / "blendbsdf-delta-lobe.xml")).shapes()[0].bsdf()
    si = mi.SurfaceInteraction3f()
    si.wi, si.sh_frame = mi.Vector3f(0, 0, 1), mi.Frame3f(mi.Vector3f(0, 0, 1))
    bs, weight = bsdf.sample(mi.BSDFContext(), si, 0.75, mi.Point2f(0.3, 0.3))
    pdf = 0.5 + 0.5 / np.pi
    assert bs.pdf[0] == pytest.approx(pdf, rel=1e-5)
    assert np.asarray(weight)[0, 0] == pytest.approx((0.5 + 0.25 / np.pi) / pdf, rel=1e-5)


def test06_distant_sensor_in_a_batch(mi):
    """distant-in-batch.xml: the sphere's top, radiance 0.5, as gptrace renders it (8 sigma
    at 256 spp); Mitsuba 3.9.1's rays start inside the sphere and see 0."""
    path = FINDINGS / "distant-in-batch.xml"
    assert np.asarray(mi.render(mi.load_file(str(path), spp="64"), seed=0)).max() == 0
    ours = gptrace.render.render(gptrace.loader.load_file(path, spp=256), seed=0)
    assert abs(float(np.asarray(ours.image).mean()) - 0.5) < 8 * float(np.asarray(ours.stderr).mean())
