<?xml version="1.0" encoding="utf-8"?>
<!-- Two projectors (delta lights: emitter sampling only) over a floor and a back wall, a
     sphere and a cube: one throws images/tiles.png (24 x 16 texels, aspect 1.5, fov along
     x) across the wall, the floor and the sphere, the other a constant colour through a
     frustum given along y (on a square image) onto the cube; a dim constant environment
     fills the rest. Their parameters are gathered per lane where they agree in kind; the
     integrator (path, volpath or volpathmis) is a parameter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="integrator" value="path"/>
    <default name="max_depth" value="-1"/>

    <integrator type="$integrator">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 4" target="0, 0.5, 0" up="0, 1, 0"/>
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
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate value="0, 0, -1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="25"/><translate value="0.8, 0.3, 0.1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.3"/></bsdf>
    </shape>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="-1.0, 2.2, 2.5" target="-0.2, 0.6, -1.0" up="0, 1, 0"/>
        </transform>
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="images/tiles.png"/>
        </texture>
        <float name="fov" value="40"/>
        <float name="scale" value="12"/>
    </emitter>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="2.0, 2.0, 1.5" target="0.8, 0.3, 0.1" up="0, 1, 0"/>
        </transform>
        <rgb name="irradiance" value="0.9, 0.6, 0.3"/>
        <float name="fov" value="15"/>
        <string name="fov_axis" value="y"/>
        <float name="scale" value="6"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.05, 0.05, 0.06"/>
    </emitter>
</scene>
