<?xml version="1.0" encoding="utf-8"?>
<!-- Rough plastic: two spheres of one distribution ($distribution) that differ in
     roughness and index (their transmittance tables are read per lane), one of them
     with $nonlinear internal scattering, on a diffuse floor; a sphere area light and a
     constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="distribution" value="beckmann"/>
    <default name="nonlinear" value="false"/>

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
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.55"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.45" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughplastic">
            <string name="distribution" value="$distribution"/>
            <float name="alpha" value="0.15"/>
            <rgb name="diffuse_reflectance" value="0.1, 0.35, 0.7"/>
            <boolean name="nonlinear" value="$nonlinear"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="small">
        <point name="center" x="0.6" y="0.35" z="0.3"/>
        <float name="radius" value="0.35"/>
        <bsdf type="roughplastic">
            <string name="distribution" value="$distribution"/>
            <float name="alpha" value="0.4"/>
            <float name="int_ior" value="1.9"/>
            <rgb name="diffuse_reflectance" value="0.8, 0.3, 0.1"/>
            <boolean name="nonlinear" value="$nonlinear"/>
        </bsdf>
    </shape>
</scene>
