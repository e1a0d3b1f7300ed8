<?xml version="1.0" encoding="utf-8"?>
<!-- Area emitters without a BSDF of their own (a sphere and a rectangle) under a
     constant environment: what they reflect depends on the default BSDF of emitter shapes. -->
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
        <rgb name="radiance" value="0.6, 0.7, 0.9"/>
    </emitter>
    <shape type="cube">
        <transform name="to_world"><scale value="1.5, 0.1, 1.5"/><translate value="0, -0.1, 0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <emitter type="area"><rgb name="radiance" value="1, 0.8, 0.6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><translate value="0.8, 0.6, 0.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="0.5, 0.8, 1"/></emitter>
    </shape>
</scene>
