<?xml version="1.0" encoding="utf-8"?>
<!-- Light tracing (ptracer) through glass, seen by a thin-lens camera: a spherical area
     light and a dim constant environment over a floor and a back wall, a smooth glass
     sphere (dielectric: refraction in importance mode, without radiance's eta^2), a rough
     glass cube (roughdielectric) and a glossy rough-conductor sphere. The camera sees the
     smooth sphere, and what it shows comes by delta scattering into the camera, which no
     light path finds (as in Mitsuba's ptracer); with glass "rough" (a roughdielectric)
     every path is found from both ends (no delta lights), so path has the same
     expectation. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>
    <default name="glass" value="smooth"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="thinlens">
        <float name="fov" value="45"/>
        <float name="aperture_radius" value="0.05"/>
        <float name="focus_distance" value="4"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <bsdf type="dielectric" id="smooth"><float name="int_ior" value="1.5"/></bsdf>
    <bsdf type="roughdielectric" id="rough">
        <float name="alpha" value="0.4"/>
        <float name="int_ior" value="1.5"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate value="0, 0, -1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.0" y="0.45" z="0.3"/>
        <float name="radius" value="0.45"/>
        <ref id="$glass"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="30"/><translate value="1.0, 0.3, -0.5"/></transform>
        <bsdf type="roughdielectric">
            <float name="alpha" value="0.3"/>
            <float name="int_ior" value="1.4"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.0" y="0.4" z="-0.4"/>
        <float name="radius" value="0.4"/>
        <bsdf type="roughconductor"><float name="alpha" value="0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="2.6" z="1.0"/>
        <float name="radius" value="0.5"/>
        <emitter type="area"><rgb name="radiance" value="3, 2.8, 2.3"/></emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.1, 0.1, 0.12"/>
    </emitter>
</scene>
