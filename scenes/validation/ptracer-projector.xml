<?xml version="1.0" encoding="utf-8"?>
<!-- Light tracing (ptracer) from a projector that projects images/tiles.png over a floor
     and a back wall, with a diffuse and a glossy (rough conductor) sphere: the light
     paths leave through image points drawn in proportion to the image's luminance
     (Mitsuba's bitmap sample_position), which path, sampling the delta light from the
     camera side, never uses: the two agree in expectation. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>
    <default name="filter" value="bilinear"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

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
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate value="0, 0, -1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="0.4" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.4, 0.3"/></bsdf>
    </shape>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="-0.4, 2.4, 2.6" target="0.0, 0.3, -0.4" up="0, 1, 0"/>
        </transform>
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="images/tiles.png"/>
            <string name="filter_type" value="$filter"/>
        </texture>
        <float name="fov" value="45"/>
        <float name="scale" value="3"/>
    </emitter>
</scene>
