<?xml version="1.0" encoding="utf-8"?>
<!-- A glass sphere (dielectric, bk7 in air) on a checkerboard floor: the floor and a
     small lamp behind the sphere seen refracted through it, a lamp inside it (whose
     radiance leaving the glass shows the eta² scaling of refraction; light that enters
     and leaves again is scaled both ways), the area light and the environment reflected
     in it, and its caustic on the floor. Lit by a rectangle light and a constant
     environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="10"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 3.2" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <texture type="checkerboard" id="tiles">
        <rgb name="color0" value="0.8, 0.75, 0.7"/>
        <rgb name="color1" value="0.1, 0.15, 0.3"/>
        <transform name="to_uv"><scale x="6" y="6"/></transform>
    </texture>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="2"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><ref name="reflectance" id="tiles"/></bsdf>
    </shape>
    <shape type="sphere" id="glass">
        <point name="center" x="0" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="dielectric"/>
    </shape>
    <shape type="sphere" id="lamp-behind">
        <point name="center" x="0.1" y="0.3" z="-1.5"/>
        <float name="radius" value="0.06"/>
        <emitter type="area"><rgb name="radiance" value="6, 4, 2"/></emitter>
    </shape>
    <shape type="sphere" id="lamp-inside">
        <point name="center" x="-0.15" y="0.4" z="0.1"/>
        <float name="radius" value="0.07"/>
        <emitter type="area"><rgb name="radiance" value="2, 4, 6"/></emitter>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.4"/><rotate x="1" angle="90"/><translate value="0.6, 2.0, 0.3"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.3, 0.35, 0.4"/></emitter>
</scene>
