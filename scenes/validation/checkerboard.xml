<?xml version="1.0" encoding="utf-8"?>
<!-- Checkerboard textures on a floor (rectangle uvs, scaled by to_uv), a sphere (its
     (phi, theta) uvs) and a cube (per-face uvs), reflectances that vary per lane; the
     lamp's radiance and a glowing disk are textured too (Mitsuba bounds a checkerboard's
     colours to [0, 1] even there), so emitter sampling must see the texture at the points
     it samples. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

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
    <shape type="sphere" id="ball">
        <point name="center" x="-0.6" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="30"/><translate value="0.6, 0.3, 0.2"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <float name="color0" value="0.9"/>
                <transform name="to_uv"><scale x="3" y="3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.9"/><rotate x="1" angle="90"/><translate value="0.2, 2.2, -0.3"/>
        </transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="1, 0.9, 0.8"/>
                <rgb name="color1" value="0.2, 0.3, 0.4"/>
                <transform name="to_uv"><scale x="2" y="2"/></transform>
            </texture>
        </emitter>
    </shape>
    <shape type="disk" id="glow">
        <transform name="to_world">
            <scale value="0.4"/><rotate y="1" angle="-40"/><translate value="-1.4, 0.9, -0.8"/>
        </transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <float name="color0" value="1"/>
                <float name="color1" value="0.1"/>
                <transform name="to_uv"><scale x="3" y="4"/></transform>
            </texture>
        </emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.3, 0.3, 0.3"/></emitter>
</scene>
