<?xml version="1.0" encoding="utf-8"?>
<!-- A non-square film for the fov_axis parameter (x, y, diagonal, smaller, larger); asymmetric content so a mirrored or stretched image shows. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>
    <default name="max_depth" value="3"/>
    <default name="fov_axis" value="x"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="35"/>
        <string name="fov_axis" value="$fov_axis"/>
        <transform name="to_world">
            <lookat origin="0, 1, 4" target="0, 0.7, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$width"/>
            <integer name="height" value="$height"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="-0.8, 2.2, 0"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="35"/><translate value="-1.1, 0.3, 0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.4" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.9"/></bsdf>
    </shape>
</scene>
