<?xml version="1.0" encoding="utf-8"?>
<!-- Two spot lights (delta lights: NEE only) over a floor and a back wall, a sphere and a
     cube: one with the default cone (cutoff 20, beam 15 degrees) on the sphere, one with a
     wide linear falloff (cutoff 35, beam 10) projecting a checkerboard onto the floor and
     the wall. Their parameters are gathered per lane. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate value="0, 0, -1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="25"/><translate value="0.8, 0.3, 0.1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.3"/></bsdf>
    </shape>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="-1.2, 2.5, 1.5" target="-0.5, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="12, 10, 8"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="1.5, 2.2, 1.0" target="0.2, 0.0, -1.0" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="6, 7, 9"/>
        <float name="cutoff_angle" value="35"/>
        <float name="beam_width" value="10"/>
        <texture type="checkerboard" name="texture">
            <rgb name="color0" value="1, 0.9, 0.6"/>
            <rgb name="color1" value="0.2, 0.3, 0.8"/>
            <transform name="to_uv"><scale x="5" y="5"/></transform>
        </texture>
    </emitter>
</scene>
