<?xml version="1.0" encoding="utf-8"?>
<!-- Two tilted panels seen from their back sides: twosided diffuse (lit on both sides) and plain one-sided diffuse (black from behind); lit by a rectangle behind the camera. -->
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
            <lookat origin="0, 1, 4" target="0, 1, 0" up="0, 1, 0"/>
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
            <scale value="3"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle" id="panel-twosided">
        <transform name="to_world">
            <scale value="0.7"/><rotate y="1" angle="160"/><translate value="-0.8, 1, 0"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.2"/></bsdf></bsdf>
    </shape>
    <shape type="rectangle" id="panel-onesided">
        <transform name="to_world">
            <scale value="0.7"/><rotate y="1" angle="200"/><translate value="0.8, 1, 0"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="1, 0.5, 1"/><rotate y="1" angle="180"/><translate value="0, 2, 5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="4, 4, 4"/></emitter>
    </shape>
    <shape type="rectangle" id="lamp-back">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="0, 2.8, -1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="5, 5, 5"/></emitter>
    </shape>
</scene>
