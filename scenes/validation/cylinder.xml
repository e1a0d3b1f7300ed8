<?xml version="1.0" encoding="utf-8"?>
<!-- Cylinders: a tilted cylinder area light, an open two-sided tube whose inside is seen,
     and a flipped, axis-stretched one (lit from inside) above a floor; box filter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2.8, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <shape type="cylinder" id="lamp">
        <point name="p0" x="-1.2" y="1.5" z="-0.6"/>
        <point name="p1" x="0.4" y="1.9" z="-0.9"/>
        <float name="radius" value="0.12"/>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <shape type="cylinder" id="tube">
        <float name="radius" value="0.45"/>
        <transform name="to_world">
            <scale value="1.2"/><rotate x="1" angle="-75"/><translate value="0.5, 0.02, 0.3"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf></bsdf>
    </shape>
    <shape type="cylinder" id="stretched">
        <float name="radius" value="0.3"/>
        <boolean name="flip_normals" value="true"/>
        <transform name="to_world">
            <scale x="1" y="1" z="0.8"/><rotate x="1" angle="-90"/><translate value="-1.0, 0.0, 0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
</scene>
