<?xml version="1.0" encoding="utf-8"?>
<!-- Blends of BSDFs with non-delta lobes: a sphere blending diffuse and rough gold by a
     checkerboard weight, one blending rough aluminium and rough plastic by a constant
     0.35, and a floor blending two diffuse colours by a checkerboard; a rectangle lamp
     and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.4, 0.45, 0.6"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="blendbsdf">
            <texture type="checkerboard" name="weight">
                <float name="color0" value="0.9"/>
                <float name="color1" value="0.2"/>
                <transform name="to_uv"><scale x="5" y="5"/></transform>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.4"/></bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.6"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere" id="gold">
        <point name="center" x="-0.6" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="blendbsdf">
            <texture type="checkerboard" name="weight">
                <float name="color0" value="0.8"/>
                <float name="color1" value="0.1"/>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.15"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere" id="mixed">
        <point name="center" x="0.6" y="0.45" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.35"/>
            <bsdf type="roughconductor">
                <string name="material" value="Al"/>
                <string name="distribution" value="ggx"/>
                <float name="alpha" value="0.3"/>
            </bsdf>
            <bsdf type="roughplastic">
                <rgb name="diffuse_reflectance" value="0.1, 0.5, 0.2"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.7"/><rotate x="1" angle="90"/><translate value="0.3, 2.5, 0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
</scene>
