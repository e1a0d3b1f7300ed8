<?xml version="1.0" encoding="utf-8"?>
<!-- ellipsoidsmesh: the 48 ellipsoids of ellipsoids.xml (meshes/ellipsoids.ply) twice, as
     tessellated shells: on the left as uv_sphere shells (72 flat facets each) with a
     scale_factor, on the right as box shells (12) at extent 2.5, each placed by a
     rotating, scaling to_world, above a floor under a rectangular light. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.8, 4" target="0, 0.6, 0" up="0, 1, 0"/>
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
    <shape type="ellipsoidsmesh" id="spheres">
        <string name="filename" value="meshes/ellipsoids.ply"/>
        <string name="shell" value="uv_sphere"/>
        <float name="scale_factor" value="0.9"/>
        <transform name="to_world">
            <rotate y="1" angle="25"/><scale value="0.6"/><translate value="-0.6, 0.1, 0"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.3"/></bsdf>
    </shape>
    <shape type="ellipsoidsmesh" id="boxes">
        <string name="filename" value="meshes/ellipsoids.ply"/>
        <string name="shell" value="box"/>
        <float name="extent" value="2.5"/>
        <transform name="to_world">
            <rotate y="1" angle="-40"/><scale value="0.6"/><translate value="0.6, 0.1, 0"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.8"/></bsdf>
    </shape>
</scene>
