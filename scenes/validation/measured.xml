<?xml version="1.0" encoding="utf-8"?>
<!-- measured: RGL .bsdf files written by make_bsdfs.py (a tabulated GGX): an isotropic
     sphere, an anisotropic one (reduction 4) whose tangents turn about its tilted axis,
     and an isotropic sphere inside twosided, on a diffuse floor under a rectangle light
     and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 4" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.4, 0.5, 0.7"/>
    </emitter>
    <shape type="rectangle" id="light">
        <transform name="to_world">
            <scale value="0.7"/><rotate x="1" angle="110"/><translate value="-0.8, 2.6, 1.6"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="8, 7.5, 7"/></emitter>
    </shape>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="iso">
        <point name="center" x="-0.75" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="measured">
            <string name="filename" value="bsdfs/ggx-iso.bsdf"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="aniso">
        <transform name="to_world">
            <scale value="0.45"/><rotate x="1" angle="-60"/><translate value="0.5, 0.45, -0.2"/>
        </transform>
        <bsdf type="measured">
            <string name="filename" value="bsdfs/ggx-aniso.bsdf"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="twosided">
        <point name="center" x="0.3" y="0.25" z="0.9"/>
        <float name="radius" value="0.25"/>
        <bsdf type="twosided">
            <bsdf type="measured">
                <string name="filename" value="bsdfs/ggx-iso.bsdf"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
