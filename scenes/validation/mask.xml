<?xml version="1.0" encoding="utf-8"?>
<!-- Opacity masks: a leaf-like panel (a two-sided textured diffuse BSDF, cut out by a
     checkerboard opacity of 0 and 1, as a leaf's alpha mask), tilted over a floor so
     that the camera sees both its sides and the shadow it casts; a half-transparent
     rough-metal sphere (constant opacity 0.4) in front of a diffuse cube; a rectangle
     lamp and a constant environment. -->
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
        <rgb name="radiance" value="0.3, 0.35, 0.45"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle" id="leaf">
        <transform name="to_world">
            <scale value="0.6, 0.45, 1"/><rotate x="1" angle="-60"/><rotate y="1" angle="35"/>
            <translate value="-0.6, 0.8, 0.3"/>
        </transform>
        <bsdf type="mask">
            <texture type="checkerboard" name="opacity">
                <float name="color0" value="1"/>
                <float name="color1" value="0"/>
                <transform name="to_uv"><scale x="4" y="3"/></transform>
            </texture>
            <bsdf type="twosided">
                <bsdf type="diffuse">
                    <texture type="checkerboard" name="reflectance">
                        <rgb name="color0" value="0.2, 0.6, 0.15"/>
                        <rgb name="color1" value="0.5, 0.7, 0.1"/>
                        <transform name="to_uv"><scale x="8" y="6"/></transform>
                    </texture>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere" id="glassy">
        <point name="center" x="0.55" y="0.45" z="0.5"/>
        <float name="radius" value="0.45"/>
        <bsdf type="mask">
            <float name="opacity" value="0.4"/>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.25"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="25"/><translate value="0.6, 0.3, -0.7"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.7"/><rotate x="1" angle="90"/><translate value="0.3, 2.5, 0.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
</scene>
