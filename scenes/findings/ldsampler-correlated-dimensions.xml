<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3.9.1's ldsampler gives every 1D and 2D draw of a pixel the same random
     shift, so its dimensions are correlated. A diffuse wall and floor lit by a
     rectangle and a sphere light, one indirect bounce (path, max_depth 3): rendered
     with sampler=ldsampler and sampler=independent, the two must agree in expectation.
     mitsuba -D sampler=ldsampler ldsampler-correlated-dimensions.xml -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="max_depth" value="3"/>
    <default name="sampler" value="independent"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 3.6" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="$sampler">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="32"/>
            <integer name="height" value="32"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2.5"/><translate value="0, 2.5, -1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.35, 0.2, 1"/><rotate x="1" angle="90"/><translate value="0.6, 2.0, -0.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="14"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="1.3" z="0.4"/>
        <float name="radius" value="0.15"/>
        <emitter type="area"><rgb name="radiance" value="20"/></emitter>
    </shape>
</scene>
