<?xml version="1.0" encoding="utf-8"?>
<!-- Texture-driven parameters (issue 20): a floor of rough conductor whose alpha_u,
     alpha_v (checkerboards) and specular_reflectance (tiles.png) vary; spheres of rough
     glass (alpha and specular_transmittance), rough plastic (diffuse and specular
     reflectance), principled (roughness, metallic, clearcoat from tiles.png, raw) and
     a blend whose weight is a checkerboard; a masked thin principled pane (opacity, eta)
     in front; a lamp with textured radiance and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 4" target="0, 0.45, 0" up="0, 1, 0"/>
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
    <texture type="bitmap" id="tiles">
        <string name="filename" value="images/tiles.png"/>
        <boolean name="raw" value="true"/>
    </texture>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <string name="material" value="Cu"/>
            <texture type="checkerboard" name="alpha_u">
                <float name="color0" value="0.05"/>
                <float name="color1" value="0.4"/>
                <transform name="to_uv"><scale x="5" y="5"/></transform>
            </texture>
            <texture type="checkerboard" name="alpha_v">
                <float name="color0" value="0.3"/>
                <float name="color1" value="0.1"/>
                <transform name="to_uv"><scale x="3" y="7"/></transform>
            </texture>
            <texture type="bitmap" name="specular_reflectance">
                <string name="filename" value="images/tiles.png"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="glass">
        <point name="center" x="-1.1" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="beckmann"/>
            <texture type="checkerboard" name="alpha">
                <float name="color0" value="0.05"/>
                <float name="color1" value="0.35"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
            <texture type="checkerboard" name="specular_transmittance">
                <rgb name="color0" value="1, 0.9, 0.7"/>
                <rgb name="color1" value="0.6, 0.8, 1"/>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="plastic">
        <point name="center" x="0" y="0.45" z="-0.5"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughplastic">
            <float name="alpha" value="0.2"/>
            <ref name="diffuse_reflectance" id="tiles"/>
            <texture type="checkerboard" name="specular_reflectance">
                <float name="color0" value="1"/>
                <float name="color1" value="0.3"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="principled">
        <point name="center" x="1.1" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.8, 0.3, 0.1"/>
            <texture type="checkerboard" name="roughness">
                <float name="color0" value="0.15"/>
                <float name="color1" value="0.7"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
            <texture type="checkerboard" name="metallic">
                <float name="color0" value="0"/>
                <float name="color1" value="1"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <ref name="clearcoat" id="tiles"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="blend">
        <point name="center" x="0.55" y="0.3" z="0.8"/>
        <float name="radius" value="0.3"/>
        <bsdf type="blendbsdf">
            <texture type="checkerboard" name="weight">
                <float name="color0" value="0.1"/>
                <float name="color1" value="0.9"/>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.3"/></bsdf>
            <bsdf type="roughconductor"><float name="alpha" value="0.15"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle" id="pane">
        <transform name="to_world">
            <scale x="0.35" y="0.45"/><rotate y="1" angle="25"/><translate value="-0.5, 0.45, 1"/>
        </transform>
        <bsdf type="mask">
            <texture type="checkerboard" name="opacity">
                <float name="color0" value="1"/>
                <float name="color1" value="0.2"/>
                <transform name="to_uv"><scale x="4" y="4"/></transform>
            </texture>
            <bsdf type="principledthin">
                <rgb name="base_color" value="0.9, 0.8, 0.5"/>
                <float name="roughness" value="0.3"/>
                <float name="spec_trans" value="0.7"/>
                <texture type="checkerboard" name="eta">
                    <float name="color0" value="1.2"/>
                    <float name="color1" value="1.7"/>
                    <transform name="to_uv"><scale x="3" y="3"/></transform>
                </texture>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.8"/><rotate x="1" angle="90"/><translate value="0.3, 2.4, 0.2"/>
        </transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="1, 0.95, 0.85"/>
                <rgb name="color1" value="0.3, 0.35, 0.5"/>
                <transform name="to_uv"><scale x="2" y="2"/></transform>
            </texture>
        </emitter>
    </shape>
</scene>
