<?xml version="1.0" encoding="utf-8"?>
<!-- Normal maps from an 8-bit PNG (images/normalmap-waves.png, read raw: the normals of
     the height 0.08 sin 4πu sin 2πv + 0.05 sin 6π(u + v), encoded as (n + 1) / 2) on a
     diffuse panel standing on the floor and, repeated 2 x 1 times, on a rough-gold
     sphere; under a rectangle area light and a dim constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 4" target="0, 0.6, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.15, 0.15, 0.2"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle" id="panel">
        <transform name="to_world">
            <scale value="0.6"/><rotate y="1" angle="20"/><translate value="-0.6, 0.6, -0.3"/>
        </transform>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="images/normalmap-waves.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.7, 0.5"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0.6" y="0.45" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="images/normalmap-waves.png"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv"><scale x="2" y="1"/></transform>
            </texture>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="120"/><translate value="0.5, 2.2, 1.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
</scene>
