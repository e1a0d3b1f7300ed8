<?xml version="1.0" encoding="utf-8"?>
<!-- A latitude-longitude environment map (EXR or RGBE: a parameter) rotated by to_world
     and scaled, lighting diffuse spheres on a disk: its small sun casts the shadows that
     only importance sampling of the map resolves; the map is seen directly behind. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="envmap" value="images/sky.exr"/>
    <default name="mis_compensation" value="false"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.0, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <emitter type="envmap">
        <string name="filename" value="$envmap"/>
        <float name="scale" value="0.8"/>
        <boolean name="mis_compensation" value="$mis_compensation"/>
        <transform name="to_world"><rotate y="1" angle="150"/><rotate x="1" angle="10"/></transform>
    </emitter>
    <shape type="disk">
        <transform name="to_world"><scale value="1.6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="0.3" z="0.5"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.8"/></bsdf>
    </shape>
</scene>
