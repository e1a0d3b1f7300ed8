<?xml version="1.0" encoding="utf-8"?>
<!-- A chromatic homogeneous medium (extinction differing per channel: scale times an
     RGB in [0, 1], as Mitsuba's RGB variants take it) in a thin-glass cube, whose null
     transmission weighs the shadow rays that leave it, beside an isotropic grey medium
     in a sphere whose BSDF is a mask (half opaque diffuse, half null). A point light
     and a constant environment light them. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="sample_emitters" value="true"/>

    <integrator type="volpath"/>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.6, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.5, 0.5, 0.5"/>
    </emitter>
    <emitter type="point">
        <point name="position" x="1.5" y="2.5" z="1.5"/>
        <rgb name="intensity" value="8, 8, 8"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="cube" id="tank">
        <transform name="to_world"><scale value="0.5"/><rotate y="1" angle="20"/><translate value="-0.5, 0.55, 0"/></transform>
        <bsdf type="thindielectric"/>
        <medium type="homogeneous" name="interior">
            <rgb name="sigma_t" value="1, 0.5, 0.15"/>
            <float name="scale" value="4"/>
            <rgb name="albedo" value="0.9, 0.8, 0.95"/>
            <boolean name="sample_emitters" value="$sample_emitters"/>
        </medium>
    </shape>
    <shape type="sphere" id="puff">
        <point name="center" x="0.8" y="0.45" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="mask">
            <float name="opacity" value="0.5"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
        </bsdf>
        <medium type="homogeneous" name="interior">
            <float name="albedo" value="0.7"/>
            <float name="sigma_t" value="2"/>
            <phase type="isotropic"/>
        </medium>
    </shape>
</scene>
