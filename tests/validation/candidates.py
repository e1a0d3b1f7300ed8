"""Candidates for the harness's tests: command templates of ``candidate_renderer.py``
(gptrace in another process) and in-process callables."""
import shlex
import sys
from pathlib import Path

from gptrace.scenes import HERE

#: A smooth scene (one point light, a box filter): at 16 x 16 pixels, 5 passes of 16
#: spp resolve its image mean to about 1%, so a 5% bias is rejected with power ~1.
SCENE = str(HERE / "validation" / "point-light.xml")
PARAMS = {"res": "16"}
SCRIPT = Path(__file__).with_name("candidate_renderer.py")


def command(*flags: str) -> str:
    """The template of ``candidate_renderer.py`` with ``flags`` (``--scale 1.05``, ...)."""
    return " ".join([shlex.quote(sys.executable), shlex.quote(str(SCRIPT)), "{scene}",
                     "--seed {seed} --spp {spp} -o {out} {params}", *flags])


class InProcess:
    """gptrace as a Python candidate ``(scene_path, seed, spp, params) -> image``, the
    scene loaded once, the image scaled per channel by ``scale``."""

    def __init__(self, scale=(1.0, 1.0, 1.0)):
        self.scale, self.side = scale, None

    def __call__(self, scene, seed, spp, params):
        from gptrace.validation.harness import GptraceSide
        if self.side is None:
            self.side = GptraceSide(scene, params=params)
        return self.side.render(spp, seed) * self.scale
