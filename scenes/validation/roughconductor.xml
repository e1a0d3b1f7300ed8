<?xml version="1.0" encoding="utf-8"?>
<!-- Rough conductors of one microfacet distribution ($distribution, $sample_visible): an
     isotropic copper sphere, an anisotropic aluminium one (alpha_u along the sphere's
     dp/du, around its axis) and an isotropic one of RGB eta/k whose roughness is a
     checkerboard, on a diffuse floor under a rectangle area light and a constant
     environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="distribution" value="beckmann"/>
    <default name="sample_visible" value="true"/>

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
        <rgb name="radiance" value="0.4, 0.5, 0.7"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="copper">
        <point name="center" x="-0.75" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="$distribution"/>
            <boolean name="sample_visible" value="$sample_visible"/>
            <string name="material" value="Cu"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="brushed">
        <!-- Its axis (and the brushing around it) tilted towards the camera. -->
        <transform name="to_world">
            <scale value="0.45"/><rotate x="1" angle="-60"/><translate value="0.5, 0.45, -0.2"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="$distribution"/>
            <boolean name="sample_visible" value="$sample_visible"/>
            <string name="material" value="Al"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.4"/>
        </bsdf>
    </shape>
    <shape type="sphere" id="patterned">
        <point name="center" x="0.3" y="0.25" z="0.9"/>
        <float name="radius" value="0.25"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="$distribution"/>
            <boolean name="sample_visible" value="$sample_visible"/>
            <rgb name="eta" value="1.2, 0.6, 0.3"/>
            <rgb name="k" value="3.0, 2.5, 4.0"/>
            <texture type="checkerboard" name="alpha">
                <float name="color0" value="0.08"/>
                <float name="color1" value="0.5"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.4"/><rotate x="1" angle="90"/><translate value="-0.2, 2.2, 0.6"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="10, 9, 8"/></emitter>
    </shape>
</scene>
