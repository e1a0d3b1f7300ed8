<?xml version="1.0" encoding="utf-8"?>
<!-- Principled spheres in two rows on a diffuse floor, under a rectangle area light and a
     constant environment. Back row: a dielectric-like one with sheen, a tinted metal, a
     clearcoated one. Front row: rough glass (spec_trans, light enters and leaves it),
     a brushed metal (anisotropic, its axis tilted towards the camera) and one whose
     base colour, roughness, metallic and clearcoat are checkerboards. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 2.2, 4.2" target="0, 0.35, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.4, 0.45, 0.55"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.55, 0.5, 0.45"/></bsdf>
    </shape>

    <shape type="sphere" id="dielectric">
        <point name="center" x="-0.9" y="0.4" z="-0.5"/>
        <float name="radius" value="0.4"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.8, 0.2, 0.15"/>
            <float name="roughness" value="0.4"/>
            <float name="specular" value="0.6"/>
            <float name="sheen" value="0.8"/>
            <float name="sheen_tint" value="0.5"/>
            <float name="flatness" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="metal">
        <point name="center" x="0" y="0.4" z="-0.5"/>
        <float name="radius" value="0.4"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.95, 0.7, 0.3"/>
            <float name="metallic" value="0.9"/>
            <float name="roughness" value="0.3"/>
            <float name="spec_tint" value="0.5"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="clearcoated">
        <point name="center" x="0.9" y="0.4" z="-0.5"/>
        <float name="radius" value="0.4"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.1, 0.25, 0.7"/>
            <float name="roughness" value="0.7"/>
            <float name="clearcoat" value="1.0"/>
            <float name="clearcoat_gloss" value="0.6"/>
        </bsdf>
    </shape>

    <shape type="sphere" id="glass">
        <point name="center" x="-0.8" y="0.33" z="0.55"/>
        <float name="radius" value="0.33"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.9, 0.95, 1.0"/>
            <float name="spec_trans" value="0.9"/>
            <float name="roughness" value="0.35"/>
            <float name="eta" value="1.45"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="brushed">
        <transform name="to_world">
            <scale value="0.33"/><rotate x="1" angle="-60"/><translate value="0, 0.33, 0.55"/>
        </transform>
        <bsdf type="principled">
            <rgb name="base_color" value="0.8, 0.8, 0.85"/>
            <float name="metallic" value="1.0"/>
            <float name="roughness" value="0.45"/>
            <float name="anisotropic" value="0.9"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="patterned">
        <point name="center" x="0.8" y="0.33" z="0.55"/>
        <float name="radius" value="0.33"/>
        <bsdf type="principled">
            <texture type="checkerboard" name="base_color">
                <rgb name="color0" value="0.9, 0.8, 0.2"/>
                <rgb name="color1" value="0.1, 0.5, 0.3"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
            <texture type="checkerboard" name="roughness">
                <float name="color0" value="0.2"/>
                <float name="color1" value="0.8"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
            <texture type="checkerboard" name="metallic">
                <float name="color0" value="0.0"/>
                <float name="color1" value="1.0"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <texture type="checkerboard" name="clearcoat">
                <float name="color0" value="1.0"/>
                <float name="color1" value="0.0"/>
                <transform name="to_uv"><scale x="2" y="1"/></transform>
            </texture>
        </bsdf>
    </shape>

    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="0.3, 2.4, 0.8"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>
</scene>
