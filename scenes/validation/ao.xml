<?xml version="1.0" encoding="utf-8"?>
<!-- Ambient occlusion and its reference: a corner of two walls and a floor, a cube, a
     sphere resting on the floor, a leaning panel and a mesh, all white two-sided
     Lambertian (reflectance 1) under a uniform environment of radiance 1. What `direct`
     renders here with hidden emitters is the cosine-weighted ambient occlusion, the
     expectation of the `ao` integrator (which ignores materials and emitters); the
     suite renders this scene with `ao` in gptrace and as it stands in Mitsuba. `direct`
     samples the BSDF only: Mitsuba 3.9.1 merges the meshes that share `white` into one
     that its scene bounds leave out, and the environment's shadow rays, as long as the
     bounding sphere's diameter, stop short of the walls (emitter samples see the sky
     through them); BSDF-sampled rays do not depend on the bounds. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="0"/>
        <boolean name="hide_emitters" value="true"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="1.2, 1.6, 3.2" target="-0.1, 0.4, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="1, 1, 1"/>
    </emitter>
    <bsdf type="twosided" id="white">
        <bsdf type="diffuse"><rgb name="reflectance" value="1, 1, 1"/></bsdf>
    </bsdf>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="1.5"/><rotate x="1" angle="-90"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="back">
        <transform name="to_world"><scale value="1.5"/><translate value="0, 1.5, -1.5"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="left">
        <transform name="to_world">
            <scale value="1.5"/><rotate y="1" angle="90"/><translate value="-1.5, 1.5, 0"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="25"/><translate value="-0.9, 0.3, -0.8"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0.3" y="0.45" z="0.1"/>
        <float name="radius" value="0.45"/>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="panel">
        <transform name="to_world">
            <scale value="0.35, 0.5, 1"/><rotate x="1" angle="-60"/><translate value="-0.6, 0.25, 0.6"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="obj" id="gem">
        <string name="filename" value="meshes/icosphere.obj"/>
        <transform name="to_world"><scale value="0.25"/><translate value="0.9, 0.25, -0.7"/></transform>
        <ref id="white"/>
    </shape>
</scene>
