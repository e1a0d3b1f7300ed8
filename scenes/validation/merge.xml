<?xml version="1.0" encoding="utf-8"?>
<!-- merge: two icospheres and a cube that share a BSDF by reference become one mesh; a
     cube with its own BSDF and a sphere are handed on as they are; so are the two lamps
     (rectangles sharing a BSDF: each carries an emitter of its own, and Mitsuba attaches
     an emitter to one shape only). -->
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
    <bsdf type="diffuse" id="clay"><rgb name="reflectance" value="0.8, 0.4, 0.3"/></bsdf>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="merge" id="merged">
        <shape type="obj">
            <string name="filename" value="meshes/icosphere.obj"/>
            <transform name="to_world"><scale value="0.6"/><translate value="-0.7, 0.6, 0"/></transform>
            <ref id="clay"/>
        </shape>
        <shape type="obj">
            <string name="filename" value="meshes/icosphere.obj"/>
            <transform name="to_world"><scale value="0.4"/><translate value="0.8, 0.4, -0.3"/></transform>
            <ref id="clay"/>
        </shape>
        <shape type="cube">
            <transform name="to_world"><scale value="0.25"/><rotate y="1" angle="30"/><translate value="0.1, 0.25, 0.7"/></transform>
            <ref id="clay"/>
        </shape>
        <shape type="cube">
            <transform name="to_world"><scale value="0.2"/><translate value="-0.1, 0.2, -0.6"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.7, 0.4"/></bsdf>
        </shape>
        <shape type="sphere">
            <point name="center" x="0.2" y="0.9" z="-0.2"/>
            <float name="radius" value="0.2"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.8"/></bsdf>
        </shape>
        <shape type="rectangle">
            <transform name="to_world">
                <scale value="0.4"/><rotate x="1" angle="90"/><translate value="-0.6, 2.5, 0.5"/>
            </transform>
            <ref id="white"/>
            <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
        </shape>
        <shape type="rectangle">
            <transform name="to_world">
                <scale value="0.3"/><rotate x="1" angle="90"/><translate value="0.7, 2.3, 0.2"/>
            </transform>
            <ref id="white"/>
            <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
        </shape>
    </shape>
</scene>
