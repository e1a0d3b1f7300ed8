<?xml version="1.0" encoding="utf-8"?>
<!-- A null-BSDF sphere in front of a diffuse sphere and a cube on a floor, between them
     and the camera but not the lamp: it must be invisible, and camera rays that pass
     through it still count it as a path vertex. A null rectangle hides part of the
     environment behind the objects (with hide_emitters, what is seen through nulls
     only stays invalid, alpha 0). A rectangle lamp and a constant environment light
     the scene. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="path">
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.3, 0.4, 0.6"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="1.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.5" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="25"/><translate value="0.6, 0.3, -0.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="sphere" id="veil">
        <point name="center" x="0" y="0.7" z="2"/>
        <float name="radius" value="0.8"/>
        <bsdf type="null"/>
    </shape>
    <shape type="rectangle" id="pane">
        <transform name="to_world"><scale value="1.2, 0.6, 1"/><translate value="0.8, 1.4, -1"/></transform>
        <bsdf type="null"/>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.8"/><rotate x="1" angle="90"/><translate value="0, 2.5, -0.3"/></transform>
        <emitter type="area"><rgb name="radiance" value="5, 5, 5"/></emitter>
    </shape>
</scene>
