<?xml version="1.0" encoding="utf-8"?>
<!-- moment around two integrators, as Mitsuba's render tests wrap theirs: a path tracer
     (unnamed, its layers _arg_0.X/Y/Z and m2__arg_0.X/Y/Z), whose radiance is the
     image, and direct (layers direct.X/Y/Z, m2_direct.X/Y/Z), whose expectation
     differs. A constant environment, a visible sphere area light, a diffuse sphere on a
     disk. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="moment">
        <integrator type="path">
            <integer name="max_depth" value="4"/>
        </integrator>
        <integrator type="direct" name="direct"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.6, 0.7, 0.9"/>
    </emitter>
    <shape type="disk">
        <transform name="to_world"><scale value="1.6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.9" z="0.6"/>
        <float name="radius" value="0.25"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="4, 3, 2"/></emitter>
    </shape>
</scene>
