<?xml version="1.0" encoding="utf-8"?>
<!-- A sphere area light above a floor, a diffuse sphere, a cube and a disk; box filter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 2.5, 4" target="0, 0.4, 0" up="0, 1, 0"/>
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
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="sphere" id="lamp">
        <point name="center" x="-0.8" y="1.6" z="-0.3"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0.4" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.25"/><rotate y="1" angle="40"/><translate value="1.2, 0.25, -0.8"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.3"/></bsdf>
    </shape>
    <shape type="disk" id="coaster">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="-90"/><translate value="-0.7, 0.01, 0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
</scene>
