<?xml version="1.0" encoding="utf-8"?>
<!-- Light tracing (ptracer) under an environment map (images/sky.exr) with a
     directionalarea emitter: a disk above the floor that emits straight down along its
     normal (radiance $darea), lighting a patch of the floor that only light paths find.
     A rough plastic sphere and a principled sphere with specular transmission (its
     refraction in importance mode) stand on the floor. With darea 0, path has the same
     expectation. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>
    <default name="darea" value="3"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.8, 4" target="0, 0.4, 0" up="0, 1, 0"/>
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
    <shape type="rectangle">
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughplastic">
            <float name="alpha" value="0.15"/>
            <rgb name="diffuse_reflectance" value="0.7, 0.3, 0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="0.45" z="0.2"/>
        <float name="radius" value="0.45"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.9, 0.9, 0.8"/>
            <float name="spec_trans" value="0.8"/>
            <float name="roughness" value="0.5"/>
        </bsdf>
    </shape>
    <shape type="disk">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="90"/><translate value="0.1, 1.6, 1.0"/></transform>
        <emitter type="directionalarea"><rgb name="radiance" value="$darea"/></emitter>
    </shape>
    <emitter type="envmap">
        <string name="filename" value="images/sky.exr"/>
        <float name="scale" value="0.8"/>
    </emitter>
</scene>
