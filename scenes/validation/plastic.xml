<?xml version="1.0" encoding="utf-8"?>
<!-- Smooth plastic: a coloured sphere that mirrors the lamp, a nonlinear one of another
     index, and a floor whose diffuse reflectance is a checkerboard (its mean steers the
     lobe choice); a sphere area light and a constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 3.6" target="0, 0.45, 0" up="0, 1, 0"/>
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
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.3, 0.4"/></emitter>
    <shape type="sphere" id="lamp">
        <point name="center" x="-0.9" y="2.2" z="1.2"/>
        <float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="8, 7, 6"/></emitter>
    </shape>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="plastic">
            <texture type="checkerboard" name="diffuse_reflectance">
                <rgb name="color0" value="0.8, 0.7, 0.6"/>
                <rgb name="color1" value="0.1, 0.2, 0.3"/>
                <transform name="to_uv"><scale x="6" y="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.45" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.1, 0.35, 0.7"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="small">
        <point name="center" x="0.6" y="0.35" z="0.3"/>
        <float name="radius" value="0.35"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.8, 0.3, 0.1"/>
            <float name="int_ior" value="1.9"/>
            <boolean name="nonlinear" value="true"/>
        </bsdf>
    </shape>
</scene>
