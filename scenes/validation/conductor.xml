<?xml version="1.0" encoding="utf-8"?>
<!-- Smooth conductors: an ideal mirror sphere (material none), a gold one (Au) and one
     with RGB eta/k and a checkerboard specular_reflectance, on a diffuse floor under a
     sphere area light and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.5, 0.6, 0.8"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="mirror">
        <point name="center" x="-0.75" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor"/>
    </shape>
    <shape type="sphere" id="gold">
        <point name="center" x="0.5" y="0.45" z="-0.2"/>
        <float name="radius" value="0.45"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="sphere" id="tinted">
        <point name="center" x="0.3" y="0.25" z="0.9"/>
        <float name="radius" value="0.25"/>
        <bsdf type="conductor">
            <rgb name="eta" value="1.2, 0.6, 0.3"/>
            <rgb name="k" value="3.0, 2.5, 4.0"/>
            <texture type="checkerboard" name="specular_reflectance">
                <rgb name="color0" value="0.9, 0.9, 0.6"/>
                <float name="color1" value="0.4"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="lamp">
        <point name="center" x="-0.3" y="2.0" z="0.8"/>
        <float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
</scene>
