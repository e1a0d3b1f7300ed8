<?xml version="1.0" encoding="utf-8"?>
<!-- Bump maps of an 8-bit grey PNG height field (images/bumpmap-dimples.png, read
     raw: 0.5 + 0.5 cos 8πu cos 8πv) and its bilinear gradient: on a diffuse panel
     standing on the floor (scale 0.06) and, repeated 2 x 1 times, on a rough-copper
     sphere (scale 0.03); under a rectangle area light and a dim constant environment. -->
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
        <bsdf type="bumpmap">
            <texture type="bitmap" name="height">
                <string name="filename" value="images/bumpmap-dimples.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <float name="scale" value="0.06"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.7, 0.5"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0.6" y="0.45" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="bumpmap">
            <texture type="bitmap" name="height">
                <string name="filename" value="images/bumpmap-dimples.png"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv"><scale x="2" y="1"/></transform>
            </texture>
            <float name="scale" value="0.03"/>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="120"/><translate value="0.5, 2.2, 1.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
</scene>
