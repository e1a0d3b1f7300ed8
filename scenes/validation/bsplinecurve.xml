<?xml version="1.0" encoding="utf-8"?>
<!-- bsplinecurve: three cubic B-spline curves of one curve file (curves/strands.txt,
     written by make_curves.py): a spiral thinning upwards, a wave thickening, one
     segment with its open ends; turned upright, scaled and moved by to_world (which
     leaves the radii as they are), under a glossy plastic, above a floor under a
     rectangular light. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 3.4" target="0, 0.6, 0" up="0, 1, 0"/>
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
            <scale value="0.6"/><rotate x="1" angle="90"/><translate value="0, 2.6, 0.6"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <shape type="bsplinecurve" id="curves">
        <string name="filename" value="curves/strands.txt"/>
        <transform name="to_world">
            <rotate x="1" angle="-90"/><rotate y="1" angle="20"/><scale value="1.1"/>
            <translate value="0, 0.1, 0"/>
        </transform>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.8, 0.4, 0.2"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
</scene>
