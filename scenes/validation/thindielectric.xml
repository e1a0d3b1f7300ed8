<?xml version="1.0" encoding="utf-8"?>
<!-- A thin pane of dense, blue-tinted glass (thindielectric, a single rectangle) standing on a checkerboard
     floor, turned towards the camera: a diffuse ball and a small lamp seen straight
     through it, the area light and the environment reflected in it from both sides.
     Lit by a rectangle light and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="8"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 3.2" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <texture type="checkerboard" id="tiles">
        <rgb name="color0" value="0.8, 0.75, 0.7"/>
        <rgb name="color1" value="0.1, 0.15, 0.3"/>
        <transform name="to_uv"><scale x="6" y="6"/></transform>
    </texture>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="2"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><ref name="reflectance" id="tiles"/></bsdf>
    </shape>
    <shape type="rectangle" id="pane">
        <transform name="to_world">
            <scale x="0.7" y="0.5"/><rotate y="1" angle="35"/><translate value="0, 0.5, 0.3"/>
        </transform>
        <bsdf type="thindielectric">
            <float name="int_ior" value="2.0"/>
            <rgb name="specular_transmittance" value="0.8, 0.9, 1.0"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.3" y="0.35" z="-0.5"/>
        <float name="radius" value="0.35"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="sphere" id="lamp-behind">
        <point name="center" x="0.15" y="0.65" z="-0.6"/>
        <float name="radius" value="0.08"/>
        <emitter type="area"><rgb name="radiance" value="6, 4, 2"/></emitter>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.4"/><rotate x="1" angle="90"/><translate value="0.6, 2.0, 0.3"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.3, 0.35, 0.4"/></emitter>
</scene>
