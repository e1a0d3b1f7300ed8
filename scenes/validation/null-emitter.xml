<?xml version="1.0" encoding="utf-8"?>
<!-- A one-sided rectangle lamp with a null BSDF, facing the camera, above a diffuse floor
     and a sphere, and no environment emitter, with max_depth 2. Mitsuba's path starts a
     camera ray valid only when the scene has an environment emitter, and a null
     interaction does not make it valid: the pixels that see the lamp directly are black,
     and so is the lamp's reflection in nothing but its own light path. gptrace follows
     it (issue 20); a black constant environment would make them show the lamp. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="2"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.0, 4" target="0, 0.7, 0" up="0, 1, 0"/>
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
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0.7" y="0.4" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <!-- Faces +z (towards the camera), tilted down a little to light the floor. -->
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.6, 0.4, 1"/><rotate x="1" angle="30"/><translate value="-0.4, 1.2, -0.5"/></transform>
        <bsdf type="null"/>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
</scene>
