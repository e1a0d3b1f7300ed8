<?xml version="1.0" encoding="utf-8"?>
<!-- sdfgrid: two bumpy tori from one 24^3 signed distance grid (volumes/torus.vol, written
     by make_volumes.py), one with smooth shading normals, one with analytic normals under
     a glossy plastic, each scaled per axis and translated by to_world, above a floor under
     a rectangular light. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 3.2" target="0, 0.3, 0" up="0, 1, 0"/>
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
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.6"/><rotate x="1" angle="90"/><translate value="0, 2.5, 0.5"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <shape type="sdfgrid" id="smooth">
        <string name="filename" value="volumes/torus.vol"/>
        <transform name="to_world">
            <scale x="1.4" y="1.0" z="1.2"/><translate value="-1.2, -0.3, -0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.3"/></bsdf>
    </shape>
    <shape type="sdfgrid" id="analytic">
        <string name="filename" value="volumes/torus.vol"/>
        <string name="normals" value="analytic"/>
        <transform name="to_world">
            <scale x="1.2" y="1.6" z="1.2"/><translate value="-0.1, -0.45, -0.4"/>
        </transform>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.2, 0.5, 0.7"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>
</scene>
