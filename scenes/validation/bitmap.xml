<?xml version="1.0" encoding="utf-8"?>
<!-- Bitmap textures on diffuse objects: an 8-bit sRGB PNG on the floor (filter, wrap mode
     and raw decoding are parameters; to_uv tiles it past [0, 1]) and on a sphere (clamped
     at its edges), a grey + alpha PNG read raw on a cube, and the PNG as the radiance of
     the lamp, so that emitter sampling must see the texture where it samples. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="filter" value="bilinear"/>
    <default name="wrap" value="repeat"/>
    <default name="raw" value="false"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 3.5" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <texture type="bitmap" id="tiles">
        <string name="filename" value="images/tiles.png"/>
        <string name="filter_type" value="$filter"/>
        <string name="wrap_mode" value="$wrap"/>
        <boolean name="raw" value="$raw"/>
        <transform name="to_uv"><scale x="2.5" y="2"/><translate x="-0.3" y="0.2"/></transform>
    </texture>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="2"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><ref name="reflectance" id="tiles"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.6" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="images/tiles.png"/>
                <string name="wrap_mode" value="clamp"/>
                <transform name="to_uv"><scale x="1.4" y="1.4"/><translate x="-0.2" y="-0.2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="30"/><translate value="0.6, 0.3, 0.2"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="images/marks.png"/>
                <boolean name="raw" value="true"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="0.2, 2.2, -0.3"/>
        </transform>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="images/tiles.png"/>
                <string name="filter_type" value="nearest"/>
            </texture>
        </emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.3, 0.3, 0.3"/></emitter>
</scene>
