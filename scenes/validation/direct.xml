<?xml version="1.0" encoding="utf-8"?>
<!-- Direct illumination from every kind of light: a one-sided rectangle light, a sphere
     light (cone sampling), a point light and a constant environment, on a floor with a
     sphere and a cube. The sample counts of both strategies and hide_emitters are
     parameters. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="emitter_samples" value="1"/>
    <default name="bsdf_samples" value="1"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="$emitter_samples"/>
        <integer name="bsdf_samples" value="$bsdf_samples"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.2, 0.25, 0.3"/>
    </emitter>
    <emitter type="point">
        <point name="position" x="-1.2" y="1.8" z="1.2"/>
        <rgb name="intensity" value="3, 2.5, 2"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.7, 0.6"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="30"/><translate value="0.7, 0.3, 0.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="0.3, 2.0, -0.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.1" y="1.0" z="-0.8"/>
        <float name="radius" value="0.2"/>
        <emitter type="area"><rgb name="radiance" value="3, 4, 6"/></emitter>
    </shape>
</scene>
