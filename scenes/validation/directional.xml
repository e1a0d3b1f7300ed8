<?xml version="1.0" encoding="utf-8"?>
<!-- Sun and sky: a directional light given by 'direction', a second one oriented by
     'to_world', a constant environment and a small visible area light, over a disk with a
     sphere and a cube; the integrator (path or volpath), max_depth, rr_depth and
     hide_emitters are parameters. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="integrator" value="path"/>
    <default name="max_depth" value="-1"/>
    <default name="rr_depth" value="5"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="$integrator">
        <integer name="max_depth" value="$max_depth"/>
        <integer name="rr_depth" value="$rr_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4" target="0, 0.4, 0" up="0, 1, 0"/>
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
    <emitter type="directional">
        <vector name="direction" x="-0.4" y="-1" z="-0.3"/>
        <rgb name="irradiance" value="2.5, 2.3, 2"/>
    </emitter>
    <emitter type="directional">
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="1, -0.5, -1" up="0, 1, 0"/>
        </transform>
        <rgb name="irradiance" value="0.3, 0.4, 0.8"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.4, 0.5"/>
    </emitter>
    <shape type="disk">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="-20"/><translate value="0.7, 0.3, 0.3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.7"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.25"/><rotate y="1" angle="-30"/><translate value="0.9, 1.1, -0.6"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="5, 4, 3"/></emitter>
    </shape>
</scene>
