<?xml version="1.0" encoding="utf-8"?>
<!-- A scene for the samplers ($sampler): a checkerboard floor (edges inside pixels), a
     rectangular and a spherical area light (2D light samples), a diffuse and a rough
     metal ball (BSDF samples), a wall, and unbounded depth (Russian roulette draws past
     the first dimensions); box filter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="sampler" value="independent"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 3.6" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="$sampler">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="2.5"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.75, 0.7"/>
                <rgb name="color1" value="0.15, 0.2, 0.35"/>
                <transform name="to_uv"><scale x="10" y="10"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle" id="wall">
        <transform name="to_world">
            <scale value="2.5"/><translate value="0, 2.5, -1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.65, 0.55"/></bsdf>
    </shape>
    <shape type="rectangle" id="panel">
        <transform name="to_world">
            <scale value="0.35, 0.2, 1"/><rotate x="1" angle="90"/><translate value="0.6, 2.0, -0.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="14, 12, 10"/></emitter>
    </shape>
    <shape type="sphere" id="bulb">
        <point name="center" x="-1.1" y="1.3" z="0.4"/>
        <float name="radius" value="0.15"/>
        <emitter type="area"><rgb name="radiance" value="20, 18, 30"/></emitter>
    </shape>
    <shape type="sphere" id="chalk">
        <point name="center" x="-0.5" y="0.45" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.4, 0.3"/></bsdf>
    </shape>
    <shape type="sphere" id="metal">
        <point name="center" x="0.6" y="0.4" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
</scene>
