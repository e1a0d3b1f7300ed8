<?xml version="1.0" encoding="utf-8"?>
<!-- The planted bias: albedo-ref.xml with the ball's reflectance 2% lower, 0.98 x (0.25, 0.5, 0.8). Validated against albedo-ref.xml it must fail, against itself pass (docs/validation.md). -->
<scene version="3.0.0">
    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 0.1, 3.6" target="0, -0.1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="480"/><integer name="height" value="320"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.75, 0.72, 0.68"/></bsdf>
    <shape type="rectangle" id="light">
        <transform name="to_world"><scale value="0.3, 0.3, 0.3"/><rotate x="1" angle="90"/><translate value="0, 0.99, 0"/></transform>
        <emitter type="area"><rgb name="radiance" value="15, 13, 10"/></emitter>
    </shape>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="1.5, 1, 1"/><rotate x="1" angle="-90"/><translate value="0, -1, 0"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="ceiling">
        <transform name="to_world"><scale value="1.5, 1, 1"/><rotate x="1" angle="90"/><translate value="0, 1, 0"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="back">
        <transform name="to_world"><scale value="1.5, 1, 1"/><translate value="0, 0, -1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="left">
        <transform name="to_world"><rotate y="1" angle="90"/><translate value="-1.5, 0, 0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.1, 0.1"/></bsdf>
    </shape>
    <shape type="rectangle" id="right">
        <transform name="to_world"><rotate y="1" angle="-90"/><translate value="1.5, 0, 0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.4, 0.1"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.45" y="-0.45" z="0.1"/>
        <float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.245, 0.49, 0.784"/></bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.3, 0.5, 0.3"/><rotate y="1" angle="25"/><translate value="0.7, -0.5, -0.3"/></transform>
        <ref id="white"/>
    </shape>
</scene>
