<?xml version="1.0" encoding="utf-8"?>
<!-- Thin principled sheets, seen from both sides: a leaf-like diffuse transmitter and a
     glossy translucent sheet (specular transmission) standing between the camera and a
     rectangle area light, and a sphere whose base colour, spec_trans and diff_trans are
     checkerboards; a diffuse floor and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0.4, 1.6, 4" target="0, 0.6, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.35, 0.4, 0.5"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>

    <shape type="rectangle" id="leaf">
        <transform name="to_world">
            <scale x="0.45" y="0.6"/><rotate y="1" angle="25"/><translate value="-0.8, 0.65, -0.2"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.3, 0.7, 0.15"/>
            <float name="roughness" value="0.6"/>
            <float name="diff_trans" value="1.3"/>
            <float name="sheen" value="0.4"/>
            <float name="flatness" value="0.5"/>
        </bsdf>
    </shape>
    <shape type="rectangle" id="sheet">
        <!-- Facing away from the camera: seen from its back side. -->
        <transform name="to_world">
            <scale x="0.45" y="0.6"/><rotate y="1" angle="160"/><translate value="0.3, 0.65, -0.6"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.9, 0.6, 0.5"/>
            <float name="roughness" value="0.35"/>
            <float name="spec_trans" value="0.8"/>
            <float name="spec_tint" value="0.4"/>
            <float name="anisotropic" value="0.5"/>
            <float name="eta" value="1.4"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="patterned">
        <point name="center" x="0.8" y="0.35" z="0.6"/>
        <float name="radius" value="0.35"/>
        <bsdf type="principledthin">
            <texture type="checkerboard" name="base_color">
                <rgb name="color0" value="0.9, 0.3, 0.2"/>
                <rgb name="color1" value="0.2, 0.4, 0.9"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
            <texture type="checkerboard" name="spec_trans">
                <float name="color0" value="0.9"/>
                <float name="color1" value="0.1"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <texture type="checkerboard" name="diff_trans">
                <float name="color0" value="0.2"/>
                <float name="color1" value="1.0"/>
                <transform name="to_uv"><scale x="2" y="1"/></transform>
            </texture>
            <float name="roughness" value="0.4"/>
        </bsdf>
    </shape>

    <shape type="rectangle" id="lamp">
        <!-- Behind the sheets (hidden by the glossy one), facing the camera and the leaf. -->
        <transform name="to_world">
            <scale value="0.3"/><rotate y="1" angle="15"/><translate value="0.1, 0.75, -1.3"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="14, 13.5, 13"/></emitter>
    </shape>
</scene>
