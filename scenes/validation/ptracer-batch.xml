<?xml version="1.0" encoding="utf-8"?>
<!-- rect-light.xml's room seen by a batch of two sensors side by side (a pinhole and a
     thin lens from another side), light traced: each light path connects to one of the
     sensors that see its vertex, picked by reservoir sampling as Mitsuba's batch does. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="width" value="64"/>
    <default name="max_depth" value="-1"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="batch">
        <sensor type="perspective">
            <float name="fov" value="50"/>
            <transform name="to_world">
                <lookat origin="0, 1, 3.5" target="0, 0.8, 0" up="0, 1, 0"/>
            </transform>
        </sensor>
        <sensor type="thinlens">
            <float name="fov" value="50"/>
            <float name="aperture_radius" value="0.1"/>
            <float name="focus_distance" value="3.2"/>
            <transform name="to_world">
                <lookat origin="1.2, 1.4, 3.2" target="0, 0.6, 0" up="0, 1, 0"/>
            </transform>
        </sensor>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$width"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="1.5"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>
    </shape>
    <shape type="rectangle" id="back">
        <transform name="to_world">
            <scale value="1.5"/><translate value="0, 1.5, -1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.7, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle" id="left">
        <transform name="to_world">
            <scale value="1.5"/><rotate y="1" angle="90"/><translate value="-1.5, 1.5, 0"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.4"/><rotate x="1" angle="90"/><translate value="0.2, 2.2, -0.3"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.35"/><rotate y="1" angle="30"/><translate value="0.4, 0.35, 0.1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.75, 0.4"/></bsdf>
    </shape>
</scene>
