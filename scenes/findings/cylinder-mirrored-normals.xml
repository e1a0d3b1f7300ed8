<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3.9.1's cylinder, placed by a mirroring to_world, samples positions with
     normals opposite to those its ray hits report. A diffuse floor lit by a cylinder
     area light (one-sided, emitting outwards) mirrored in x: direct light by emitter
     sampling only (emitter_samples=1, bsdf_samples=0) and by BSDF sampling only
     (emitter_samples=0, bsdf_samples=1) must agree in expectation; with mirror=1 (no
     mirroring) they do.
     mitsuba -D emitter_samples=0 -D bsdf_samples=1 cylinder-mirrored-normals.xml -->
<scene version="3.0.0">
    <default name="spp" value="256"/>
    <default name="emitter_samples" value="1"/>
    <default name="bsdf_samples" value="0"/>
    <default name="mirror" value="-1"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="$emitter_samples"/>
        <integer name="bsdf_samples" value="$bsdf_samples"/>
        <boolean name="hide_emitters" value="true"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world">
            <lookat origin="0, 3, 3" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="16"/>
            <integer name="height" value="16"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>

    <shape type="cylinder">
        <point name="p0" value="0, 0, -1"/>
        <point name="p1" value="0, 0, 1"/>
        <float name="radius" value="0.1"/>
        <transform name="to_world">
            <scale x="$mirror" y="1" z="1"/><translate value="0, 0.5, 0"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
</scene>
