"""A small scene of three files on disk (a main file, an included lamp, a PLY mesh), for
the tests of what reads scene files again: checkpoints and the cluster."""
import shutil
from pathlib import Path


MESHES = Path(__file__).resolve().parents[1] / "scenes" / "validation" / "meshes"


SCENE = """<scene version="3.0.0">
    <default name="res" value="16"/>
    <default name="spp" value="8"/>
    <include filename="lamp.xml"/>
    <integrator type="path"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.5, 4" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="meshes/prism.ply"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.7"/></bsdf>
    </shape>
</scene>
"""


LAMP = """<scene version="3.0.0">
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.8"/><rotate x="1" angle="90"/><translate value="0, 2.5, 0.5"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="{radiance}"/></emitter>
    </shape>
</scene>
"""


def write_scene(folder: Path, radiance: str = "6, 6, 6") -> Path:
    """A small scene of three files: the main file, an included lamp and a PLY mesh."""
    (folder / "meshes").mkdir(exist_ok=True)
    shutil.copy(MESHES / "prism.ply", folder / "meshes" / "prism.ply")
    (folder / "lamp.xml").write_text(LAMP.format(radiance=radiance))
    (folder / "scene.xml").write_text(SCENE)
    return folder / "scene.xml"
