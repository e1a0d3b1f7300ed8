<?xml version="1.0" encoding="utf-8"?>
<!-- Light tracing (ptracer) from delta lights only: a spot projecting images/tiles.png, a
     directional light, and a projector, over a floor and a back wall, with a glossy
     (rough conductor) sphere, a glass (dielectric) sphere casting a caustic on the floor
     and a plastic cube. The caustic is reachable only from the light side (a camera
     path's shadow rays stop at the glass), so it is checked against Mitsuba's ptracer. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>

    <integrator type="ptracer">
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
        <point name="center" x="-0.6" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.35" y="0.4" z="0.5"/>
        <float name="radius" value="0.4"/>
        <bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="25"/><translate value="0.9, 0.3, -0.6"/></transform>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.2, 0.5, 0.3"/></bsdf>
    </shape>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0.8, 2.6, 1.8" target="0.2, 0.0, 0.2" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="14, 12, 10"/>
        <float name="cutoff_angle" value="30"/>
        <float name="beam_width" value="15"/>
        <texture type="bitmap" name="texture">
            <string name="filename" value="images/tiles.png"/>
        </texture>
    </emitter>
    <emitter type="directional">
        <vector name="direction" x="-0.5" y="-1" z="-0.4"/>
        <rgb name="irradiance" value="0.6, 0.55, 0.5"/>
    </emitter>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="-1.6, 2.0, 2.0" target="-0.6, 0.4, 0.0" up="0, 1, 0"/>
        </transform>
        <rgb name="irradiance" value="0.3, 0.5, 0.9"/>
        <float name="fov" value="25"/>
        <float name="scale" value="4"/>
    </emitter>
</scene>
