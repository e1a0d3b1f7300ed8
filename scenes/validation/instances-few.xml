<?xml version="1.0" encoding="utf-8"?>
<!-- Nine instances of one shapegroup (an icosphere on a cube beside a thin cylinder, three
     BSDFs) over a floor: turned, scaled unevenly, some mirrored (a negative scale); a
     rectangle light above; box filter. instances.xml places such a group 1000 times. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 1.6" target="0, 0.1, 0" up="0, 1, 0"/>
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
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="light">
        <transform name="to_world"><scale value="1.5"/><rotate x="1" angle="90"/><translate value="0.5, 5, 1"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 7, 6"/></emitter>
    </shape>
    <shape type="shapegroup" id="thing">
        <shape type="obj">
            <string name="filename" value="meshes/icosphere.obj"/>
            <transform name="to_world"><scale value="0.09"/><translate value="0, 0.17, 0"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
        </shape>
        <shape type="cylinder">
            <point name="p0" x="0.05" y="0" z="0.05"/>
            <point name="p1" x="0.05" y="0.3" z="0.05"/>
            <float name="radius" value="0.015"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.2"/></bsdf>
        </shape>
        <shape type="cube">
            <transform name="to_world"><scale x="0.04" y="0.08" z="0.04"/><translate value="0, 0.08, 0"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
        </shape>
    </shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="0"/><rotate x="1" angle="0"/><translate value="-0.5, 0, -0.4"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.8" y="1" z="1"/><rotate y="1" angle="40"/><rotate x="1" angle="10"/><translate value="0, 0, -0.4"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="-1.2" y="1.2" z="1.2"/><rotate y="1" angle="80"/><rotate x="1" angle="20"/><translate value="0.5, 0, -0.4"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.8" y="1" z="1"/><rotate y="1" angle="120"/><rotate x="1" angle="0"/><translate value="-0.5, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="-1.2" y="1.2" z="1.2"/><rotate y="1" angle="160"/><rotate x="1" angle="10"/><translate value="0, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1.6"/><rotate y="1" angle="200"/><rotate x="1" angle="20"/><translate value="0.5, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="-1.2" y="1.2" z="1.2"/><rotate y="1" angle="240"/><rotate x="1" angle="0"/><translate value="-0.5, 0, 0.4"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1.3"/><rotate y="1" angle="280"/><rotate x="1" angle="10"/><translate value="0, 0, 0.4"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.8" y="1" z="1"/><rotate y="1" angle="320"/><rotate x="1" angle="20"/><translate value="0.5, 0, 0.4"/></transform></shape>
</scene>
